// The lanes' Strategy II kernels (include/cw/detail/collision_lanes.hpp), included inside
// namespace cw::simd::<level> by collision_lanes_<level>.cpp. The kernels are templates on a tag
// local to that file (kVectorBytes: the level's register width), so none of their code is shared
// with another level's build.

namespace {
struct Tag {};

/// The level's operations the generic vector code lacks: sqrt (IEEE correctly rounded, so every
/// lane has std::sqrt's bits), gather v[l] = base[idx[l]] (AVX2 and AVX-512 gather instructions;
/// element loads at SSE2), and the lanes of a mask (all ones / zero per lane) as bits.
struct LaneOps {
  /// The prologue's quotients by FMA (detail::lanes_quotient) at AVX-512 only: there the case is
  /// 3-15% faster than with the divisions (median of eight A/B pairs -8%); at AVX2 (which has FMA3
  /// too) it was 4-7% slower (a ymm division is half a zmm one's divider time, the FMA chain and its guard the same
  /// count of instructions per register: docs/strategy-ii-simd.md); SSE2 has no FMA.
  static constexpr bool kFma = kVectorBytes == 64;
  /// RN(a b + c), one rounding (the kernel is built with -ffp-contract=off: no implicit FMA).
  template <typename Scalar, class V>
  static V fma(const V& a, const V& b, const V& c) noexcept {
    constexpr bool kDouble = sizeof(Scalar) == 8;
    if constexpr (kVectorBytes == 64) {
      if constexpr (kDouble) return (V)_mm512_fmadd_pd((__m512d)a, (__m512d)b, (__m512d)c);
      else return (V)_mm512_fmadd_ps((__m512)a, (__m512)b, (__m512)c);
    } else {
      static_assert(sizeof(Scalar) == 0, "FMA quotients at AVX-512 only (kFma)");
      return a * b + c;
    }
  }
  template <typename Scalar, class V>
  static V sqrt(const V& v) noexcept {
    constexpr bool kDouble = sizeof(Scalar) == 8;
    if constexpr (kVectorBytes == 16) {
      if constexpr (kDouble) return (V)_mm_sqrt_pd((__m128d)v); else return (V)_mm_sqrt_ps((__m128)v);
    } else if constexpr (kVectorBytes == 32) {
      if constexpr (kDouble) return (V)_mm256_sqrt_pd((__m256d)v); else return (V)_mm256_sqrt_ps((__m256)v);
    } else {
      if constexpr (kDouble) return (V)_mm512_sqrt_pd((__m512d)v); else return (V)_mm512_sqrt_ps((__m512)v);
    }
  }
  template <typename Scalar, class V, class I>
  static V gather(const Scalar* base, const I& idx) noexcept {
    constexpr bool kDouble = sizeof(Scalar) == 8;
    static_assert(sizeof(idx[0]) == sizeof(Scalar), "indices as wide as the lanes");
    if constexpr (kVectorBytes == 32 && kDouble) {
      return (V)_mm256_i64gather_pd(base, (__m256i)idx, 8);
    } else if constexpr (kVectorBytes == 32) {
      return (V)_mm256_i32gather_ps(base, (__m256i)idx, 4);
    } else if constexpr (kVectorBytes == 64 && kDouble) {
      return (V)_mm512_i64gather_pd((__m512i)idx, base, 8);
    } else if constexpr (kVectorBytes == 64) {
      return (V)_mm512_i32gather_ps((__m512i)idx, base, 4);
    } else {
      V v;
      for (int l = 0; l < int(sizeof(V) / sizeof(Scalar)); ++l) v[l] = base[idx[l]];
      return v;
    }
  }
  template <typename Scalar, class U>
  static unsigned bits(const U& m) noexcept {
    constexpr bool kDouble = sizeof(Scalar) == 8;
    if constexpr (kVectorBytes == 16) {
      return unsigned(kDouble ? _mm_movemask_pd((__m128d)m) : _mm_movemask_ps((__m128)m));
    } else if constexpr (kVectorBytes == 32) {
      return unsigned(kDouble ? _mm256_movemask_pd((__m256d)m) : _mm256_movemask_ps((__m256)m));
    } else {
      if constexpr (kDouble) return unsigned(_mm512_movepi64_mask((__m512i)m));
      else return unsigned(_mm512_movepi32_mask((__m512i)m));
    }
  }
};
}  // namespace

void collision_lanes_samples(const detail::ArcLanes<double, detail::kCollisionLanes<double>>& h,
                             const detail::PhaseTable<double>& t, double* f, double* top,
                             int* first, std::uint64_t* keep) noexcept {
  detail::lanes_samples<Tag, double, detail::kCollisionLanes<double>, kVectorBytes>(h, t, f, top, first, keep);
}

void collision_lanes_samples(const detail::ArcLanes<float, detail::kCollisionLanes<float>>& h,
                             const detail::PhaseTable<float>& t, float* f, float* top,
                             int* first, std::uint64_t* keep) noexcept {
  detail::lanes_samples<Tag, float, detail::kCollisionLanes<float>, kVectorBytes>(h, t, f, top, first, keep);
}

detail::CaseLanesExits collision_lanes_cases(const detail::CaseTime<double>& ct,
                                             detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept {
  return detail::lanes_cases<Tag, double, detail::kCollisionLanes<double>, kVectorBytes, LaneOps>(ct, io);
}

detail::CaseLanesExits collision_lanes_cases(const detail::CaseTime<float>& ct,
                                             detail::CaseLanes<float, detail::kCollisionLanes<float>>& io) noexcept {
  return detail::lanes_cases<Tag, float, detail::kCollisionLanes<float>, kVectorBytes, LaneOps>(ct, io);
}

detail::CaseLanesExits collision_lanes_floor(const detail::CaseTime<double>& ct,
                                             detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept {
  return detail::lanes_cases<Tag, double, detail::kCollisionLanes<double>, kVectorBytes, LaneOps,
                             detail::LanesStep3::kNone>(ct, io);
}

detail::CaseLanesExits collision_lanes_floor_refine(const detail::CaseTime<double>& ct,
                                                    detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept {
  return detail::lanes_cases<Tag, double, detail::kCollisionLanes<double>, kVectorBytes, LaneOps,
                             detail::LanesStep3::kOneRefinement>(ct, io);
}

namespace {
// The kernel's quotient by a t_c's divisor (detail::lanes_quotient, its divisions for the lanes
// it flags), over whole registers of a, and a scalar tail: q[i] = RN(a[i] / b) (for the test).
template <typename Scalar>
void quotients(const Scalar* a, std::size_t count, Scalar b, Scalar* q) noexcept {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  using V [[gnu::vector_size(kVectorBytes)]] = Scalar;
  using U [[gnu::vector_size(kVectorBytes)]] = Bits;
  constexpr std::size_t kL = kVectorBytes / sizeof(Scalar);
  const detail::Reciprocal<Scalar> d = detail::reciprocal(b);
  std::size_t i = 0;
  for (; i + kL <= count; i += kL) {
    V v;
    std::memcpy(&v, a + i, sizeof v);
    U slow = U{};
    V r = detail::lanes_quotient<Scalar, V, U, LaneOps>(v, d, slow);
    if (LaneOps::bits<Scalar>(slow) != 0) r = (V)((slow & (U)(v / b)) | (~slow & (U)r));
    std::memcpy(q + i, &r, sizeof r);
  }
  for (; i < count; ++i) q[i] = a[i] / b;
}
}  // namespace

void collision_lanes_quotients(const double* a, std::size_t count, double b, double* q) noexcept {
  quotients(a, count, b, q);
}

void collision_lanes_quotients(const float* a, std::size_t count, float b, float* q) noexcept {
  quotients(a, count, b, q);
}
