#pragma once
/// @file detail/simd_sici.hpp
/// Si(x), Ci(x) over an array, vectorized across arguments: the fits of detail/sici_impl.hpp
/// (sici_tables.hpp) evaluated W arguments at a time. No frame or units (x dimensionless).
///
/// Per batch of W arguments each lane falls in one range of sici_impl.hpp's algorithm
/// ((0, 1/2), [1/2, 1), [1, 2), [2, 4), the octaves up to 64, [64, kPhaseMax]); when all lanes share
/// one (sorted or smooth input: almost every batch) that range's fits run once, with its
/// coefficients as broadcast constants, else each range present runs on the whole batch and its
/// lanes are blended in. Lanes outside (0, kPhaseMax] in |x| (0, inf, NaN, |x| > 1e6) are
/// recomputed by the scalar cw::sici (`scalar`, a function compiled for the baseline CPU).
///
/// Accuracy. Below x = 2 (Si) and x = 4 (Ci) the operations, fused multiply-adds included, are
/// sici_impl.hpp's, so the results are its bits (std::log per lane, as there). From x = 2 on, sin x
/// and cos x come from detail/phase_kernel.hpp's reduction, kept unrounded as hi + tail, and
/// Si = pi/2 - (f cos x + g sin x), Ci = f sin x - g cos x are formed with one rounding each for the
/// hi products; this is at least as accurate as sici_impl.hpp's rounded std::sin / std::cos
/// (tests/simd/test_simd.cpp measures both against the mpmath reference with test_sici.cpp's ulp
/// bounds). Needs a fused multiply-add instruction (AVX2 + FMA3, AVX-512): the SSE2 level runs the
/// scalar code.

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <xsimd/xsimd.hpp>

#include "cw/detail/sici_tables.hpp"
#include "cw/detail/simd_math.hpp"

namespace cw::detail::simd {

/// The scalar Si/Ci of one argument (cw::sici<double>), for the lanes the vector path leaves.
using SiciScalar = void (*)(double x, double* si, double* ci);

/// a b + c rounded once (the instruction: xsimd 8.1's AVX-512 fma is not fused).
template <class A>
xsimd::batch<double, A> fused(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                              const xsimd::batch<double, A>& c) noexcept {
  if constexpr (kAvx512<A>) {
    return xsimd::batch<double, A>(_mm512_fmadd_pd(a, b, c));
  } else {
    static_assert(kFusedFms<A>, "simd_sici: needs a fused multiply-add");
    return xsimd::fma(a, b, c);
  }
}

/// sici_horner: sum_k c[k] t^k.
template <class A, std::size_t N>
xsimd::batch<double, A> sici_horner(const double (&c)[N], const xsimd::batch<double, A>& t) noexcept {
  using B = xsimd::batch<double, A>;
  B r(c[N - 1]);
  for (std::size_t k = N - 1; k-- > 0;) r = fused<A>(r, t, B(c[k]));
  return r;
}

/// sici_clenshaw: c[0] + sum_{k>=1} c[k] T_k(u) (c[0] stored halved).
template <class A, std::size_t N>
xsimd::batch<double, A> sici_clenshaw(const double (&c)[N], const xsimd::batch<double, A>& u) noexcept {
  using B = xsimd::batch<double, A>;
  const B u2 = B(2.0) * u;
  B b1(0.0), b2(0.0);
  for (std::size_t k = N - 1; k >= 1; --k) {
    const B b0 = fused<A>(u2, b1, B(c[k]) - b2);
    b2 = b1;
    b1 = b0;
  }
  return fused<A>(u, b1, B(c[0]) - b2);
}

/// The ranges of sici_impl.hpp, in order of x.
enum SiciRange : int {
  kBelowHalf = 0,  // (0, 1/2)
  kHalfToOne,      // [1/2, 1)
  kOneToTwo,       // [1, 2)
  kTwoToFour,      // [2, 4)
  kOctave4,        // [4, 8)
  kOctave8,        // [8, 16)
  kOctave16,       // [16, 32)
  kOctave32,       // [32, 64)
  kAsymptotic,     // [64, kPhaseMax]
  kRangeCount
};

/// Lower ends of the ranges (the first is 0, exclusive).
inline constexpr double kSiciRangeLow[kRangeCount] = {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0};

/// The range of one finite x in (0, kPhaseMax].
inline int sici_range(double x) noexcept {
  int r = 0;
  while (r + 1 < kRangeCount && x >= kSiciRangeLow[r + 1]) ++r;
  return r;
}

/// sin x = s_hi + s_tail, cos x = c_hi + c_tail from phase_core (|x| <= kPhaseMax), unrounded.
template <class A>
struct SinCosSplit {
  xsimd::batch<double, A> s_hi, s_tail, c_hi, c_tail;
};

template <class A>
SinCosSplit<A> sincos_split(const xsimd::batch<double, A>& x) noexcept {
  using B = xsimd::batch<double, A>;
  using Ops = PhaseOps<B>;
  using U = typename Ops::Bits;
  const PhaseCore<B> pc = phase_core<B>(x);
  // sin r = hi + sin_tail, cos r = 1 + (-omc_r); the quadrant swaps them and sets the signs.
  const U one(1), two(2);
  const U odd = U(0) - (pc.kbits & one);
  const U sin_sign = (pc.kbits & two) << 62;
  const U cos_sign = ((pc.kbits + one) & two) << 62;
  const B unit(1.0);
  const B m_omc = B(0.0) - pc.omc_r;
  auto flip = [](const B& v, const U& sign) { return Ops::from_bits(Ops::to_bits(v) ^ sign); };
  return {flip(blend<B>(odd, unit, pc.hi), sin_sign), flip(blend<B>(odd, m_omc, pc.sin_tail), sin_sign),
          flip(blend<B>(odd, pc.hi, unit), cos_sign), flip(blend<B>(odd, pc.sin_tail, m_omc), cos_sign)};
}

/// gamma + ln x for the lanes of x in (0, 1/2) (sici_gamma_plus_log; std::log per lane).
template <class A>
xsimd::batch<double, A> gamma_plus_log(const xsimd::batch<double, A>& x) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  const B p = x * B(kExpGammaHi);
  const B p_lo = fused<A>(x, B(kExpGammaHi), B(0.0) - p) + x * B(kExpGammaLo);
  alignas(64) double xs[W], ps[W], logs[W];
  x.store_aligned(xs);
  p.store_aligned(ps);
  bool tiny = false;
  for (std::size_t l = 0; l < W; ++l) {
    tiny = tiny || xs[l] < 0x1p-1000;
    logs[l] = std::log(ps[l]);
  }
  const B near = B::load_aligned(logs) + p_lo / p;
  if (!tiny) return near;
  for (std::size_t l = 0; l < W; ++l) logs[l] = std::log(xs[l]);
  const B far = B::load_aligned(logs) + B(kEulerGamma);  // |result| > 690: no cancellation
  return xsimd::select(x < B(0x1p-1000), far, near);
}

/// p / x^2 with x^2 held exactly (sici_over_square, x < 2^500).
template <class A>
xsimd::batch<double, A> over_square(const xsimd::batch<double, A>& p, const xsimd::batch<double, A>& x) noexcept {
  using B = xsimd::batch<double, A>;
  const B xx = x * x;
  const B xx_lo = fused<A>(x, x, B(0.0) - xx);
  const B q = p / xx;
  return fused<A>(B(0.0) - q, xx_lo / xx, q);
}

/// x f and x^2 g of range R >= kTwoToFour (sici_aux_large's fits).
template <class A, int R>
void scaled_aux(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& pf,
                xsimd::batch<double, A>& pg) noexcept {
  using B = xsimd::batch<double, A>;
  if constexpr (R == kTwoToFour) {
    const B u = x - B(3.0);
    pf = sici_clenshaw<A>(kFCheb2, u), pg = sici_clenshaw<A>(kGCheb2, u);
  } else if constexpr (R == kOctave4) {
    const B u = B(0.5) * x - B(3.0);
    pf = sici_clenshaw<A>(kFCheb4, u), pg = sici_clenshaw<A>(kGCheb4, u);
  } else if constexpr (R == kOctave8) {
    const B u = B(0.25) * x - B(3.0);
    pf = sici_clenshaw<A>(kFCheb8, u), pg = sici_clenshaw<A>(kGCheb8, u);
  } else if constexpr (R == kOctave16) {
    const B u = B(0.125) * x - B(3.0);
    pf = sici_clenshaw<A>(kFCheb16, u), pg = sici_clenshaw<A>(kGCheb16, u);
  } else if constexpr (R == kOctave32) {
    const B u = B(0.0625) * x - B(3.0);
    pf = sici_clenshaw<A>(kFCheb32, u), pg = sici_clenshaw<A>(kGCheb32, u);
  } else {
    const B r = B(1.0) / x;
    const B t = r * r;
    pf = sici_horner<A>(kFAsymptotic, t), pg = sici_horner<A>(kGAsymptotic, t);
  }
}

/// Si and Ci of the lanes of x (> 0) in range R.
template <class A, int R>
void sici_range_lanes(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& si,
                      xsimd::batch<double, A>& ci) noexcept {
  using B = xsimd::batch<double, A>;
  if constexpr (R <= kOneToTwo) {
    si = x * sici_horner<A>(kSiTaylor, x * x);
    if constexpr (R == kBelowHalf) {
      const B t = x * x;
      ci = gamma_plus_log<A>(x) + t * sici_horner<A>(kCinTaylor, t);
    } else if constexpr (R == kHalfToOne) {
      const B d = (x - B(kCiZero0Hi)) - B(kCiZero0Lo);
      ci = d * sici_clenshaw<A>(kCiChebHalf, B(4.0) * x - B(3.0));
    } else {
      ci = sici_clenshaw<A>(kCiCheb1, B(2.0) * x - B(3.0));
    }
  } else {
    B pf, pg;
    scaled_aux<A, R>(x, pf, pg);
    const B f = pf / x;
    const B g = over_square<A>(pg, x);
    const SinCosSplit<A> k = sincos_split<A>(x);
    // f cos x + g sin x and f sin x - g cos x, the hi products rounded once with the rest
    const B fc_gs = fused<A>(f, k.c_hi, fused<A>(g, k.s_hi, f * k.c_tail + g * k.s_tail));
    si = B(kHalfPiHi) + (B(kHalfPiLo) - fc_gs);
    if constexpr (R == kTwoToFour) {
      const B d = (x - B(kCiZero1Hi)) - B(kCiZero1Lo);
      ci = d * sici_clenshaw<A>(kCiCheb2, x - B(3.0));
    } else {
      ci = fused<A>(f, k.s_hi, fused<A>(B(0.0) - g, k.c_hi, f * k.s_tail - g * k.c_tail));
    }
  }
}

/// f and g of the lanes of x (>= 1/2) in range R >= kHalfToOne (sici_aux_large).
template <class A, int R>
void aux_range_lanes(const xsimd::batch<double, A>& x, xsimd::batch<double, A>& f,
                     xsimd::batch<double, A>& g) noexcept {
  using B = xsimd::batch<double, A>;
  if constexpr (R == kHalfToOne) {
    const B u = B(4.0) * x - B(3.0);
    f = sici_clenshaw<A>(kFChebHalf, u), g = sici_clenshaw<A>(kGChebHalf, u);
  } else if constexpr (R == kOneToTwo) {
    const B u = B(2.0) * x - B(3.0);
    f = sici_clenshaw<A>(kFCheb1, u), g = sici_clenshaw<A>(kGCheb1, u);
  } else {
    B pf, pg;
    scaled_aux<A, R>(x, pf, pg);
    f = pf / x;
    g = over_square<A>(pg, x);
  }
}

/// Si, Ci (kAux false) or f, g (kAux true) of range `range` (run time) over the batch.
template <class A, bool kAux>
void range_dispatch(int range, const xsimd::batch<double, A>& x, xsimd::batch<double, A>& a,
                    xsimd::batch<double, A>& b) noexcept {
  auto run = [&](auto r) {
    if constexpr (kAux) {
      if constexpr (decltype(r)::value > kBelowHalf) aux_range_lanes<A, decltype(r)::value>(x, a, b);
    } else {
      sici_range_lanes<A, decltype(r)::value>(x, a, b);
    }
  };
  switch (range) {
    case kBelowHalf: return run(std::integral_constant<int, kBelowHalf>{});
    case kHalfToOne: return run(std::integral_constant<int, kHalfToOne>{});
    case kOneToTwo: return run(std::integral_constant<int, kOneToTwo>{});
    case kTwoToFour: return run(std::integral_constant<int, kTwoToFour>{});
    case kOctave4: return run(std::integral_constant<int, kOctave4>{});
    case kOctave8: return run(std::integral_constant<int, kOctave8>{});
    case kOctave16: return run(std::integral_constant<int, kOctave16>{});
    case kOctave32: return run(std::integral_constant<int, kOctave32>{});
    default: return run(std::integral_constant<int, kAsymptotic>{});
  }
}

/// Upper end of range r (exclusive; the last: kPhaseMax, inclusive, as 2 kPhaseMax).
inline double range_high(int r) noexcept { return r + 1 < kRangeCount ? kSiciRangeLow[r + 1] : kPhaseMax * 2.0; }

/// The two results of W arguments xb -> a, b by range: Si, Ci (kAux false, |x| in (0, kPhaseMax]
/// served) or f, g (kAux true, x in [1/2, kPhaseMax] served); the other lanes by `scalar`.
template <class A, bool kAux>
void lanes_by_range(const xsimd::batch<double, A>& xb, xsimd::batch<double, A>& a, xsimd::batch<double, A>& b,
                    SiciScalar scalar) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  constexpr double kLowest = kAux ? 0.5 : 0.0;
  const B ax = kAux ? xb : xsimd::abs(xb);
  auto served_lane = [](double v) { return (kAux ? v >= kLowest : v > kLowest) && v <= kPhaseMax; };
  const auto served = (kAux ? ax >= B(kLowest) : ax > B(kLowest)) & (ax <= B(kPhaseMax));
  a = B(0.0);
  b = B(0.0);
  const double ax0 = ax.get(0);
  // The range of lane 0; all lanes in it: one pass (almost every batch of sorted or smooth input).
  bool done = false;
  if (served_lane(ax0)) {
    const int r0 = sici_range(ax0);
    if (xsimd::all(served & (ax >= B(kSiciRangeLow[r0])) & (ax < B(range_high(r0))))) {
      range_dispatch<A, kAux>(r0, ax, a, b);
      done = true;
    }
  }
  alignas(64) double axs[W];
  if (!done) {
    ax.store_aligned(axs);
    unsigned present = 0;
    for (std::size_t l = 0; l < W; ++l) {
      if (served_lane(axs[l])) present |= 1u << sici_range(axs[l]);
    }
    for (int r = 0; r < kRangeCount; ++r) {
      if (!(present & (1u << r))) continue;
      B ar(0.0), br(0.0);
      range_dispatch<A, kAux>(r, ax, ar, br);
      const auto in = (ax >= B(kSiciRangeLow[r])) & (ax < B(range_high(r)));
      a = xsimd::select(in, ar, a);
      b = xsimd::select(in, br, b);
    }
  }
  if constexpr (!kAux) a = xsimd::bitwise_xor(a, xsimd::bitwise_and(xb, B(-0.0)));  // Si is odd
  if (done || xsimd::all(served)) return;
  alignas(64) double xs[W], as[W], bs[W];
  xb.store_aligned(xs);
  a.store_aligned(as);
  b.store_aligned(bs);
  for (std::size_t l = 0; l < W; ++l) {
    if (!served_lane(axs[l])) scalar(xs[l], as + l, bs + l);
  }
  a = B::load_aligned(as);
  b = B::load_aligned(bs);
}

/// The two results of count arguments x -> a, b (any alignment; the tail in one padded batch).
template <class A, bool kAux>
void batch_by_range(const double* x, double* a, double* b, std::size_t count, SiciScalar scalar) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  std::size_t i = 0;
  B va, vb;
  for (; i + W <= count; i += W) {
    lanes_by_range<A, kAux>(B::load_unaligned(x + i), va, vb, scalar);
    va.store_unaligned(a + i);
    vb.store_unaligned(b + i);
  }
  if (i == count) return;
  alignas(64) double xs[W], as[W], bs[W];
  const std::size_t m = count - i;
  for (std::size_t l = 0; l < W; ++l) xs[l] = l < m ? x[i + l] : 1.0;
  lanes_by_range<A, kAux>(B::load_aligned(xs), va, vb, scalar);
  va.store_aligned(as);
  vb.store_aligned(bs);
  for (std::size_t l = 0; l < m; ++l) {
    a[i + l] = as[l];
    b[i + l] = bs[l];
  }
}

/// Si, Ci of count arguments (`scalar`: cw::sici for the lanes beyond the vector path).
template <class A>
void sici_batch(const double* x, double* si, double* ci, std::size_t count, SiciScalar scalar) noexcept {
  batch_by_range<A, false>(x, si, ci, count, scalar);
}

/// f, g of count arguments (`scalar`: cw::sici_aux for x < 1/2, x > kPhaseMax, NaN).
template <class A>
void sici_aux_batch(const double* x, double* f, double* g, std::size_t count, SiciScalar scalar) noexcept {
  batch_by_range<A, true>(x, f, g, count, scalar);
}

}  // namespace cw::detail::simd
