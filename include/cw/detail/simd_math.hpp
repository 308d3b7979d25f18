#pragma once
/// @file detail/simd_math.hpp
/// detail/phase_kernel.hpp's operations on xsimd batches of double (any instruction set), so its
/// templates run W states at a time with the same bits as the scalar code. No frame, state or
/// units (pure functions of phases in rad).

#include <cstdint>
#include <type_traits>
#include <xsimd/xsimd.hpp>

#include "cw/detail/phase_kernel.hpp"

/// Inlined whatever the compiler's size heuristics say: a kernel's per-block helpers (transposes,
/// phase_sincos) left out of line pass their registers through the stack (and vzeroupper) per call.
#define CW_SIMD_INLINE inline __attribute__((always_inline))
/// A kernel entry point with everything it calls inlined (but the noinline cold paths). Not in
/// sanitized builds: there inlining every instrumented xsimd call takes minutes and GBs to compile
/// (kernels_avx512.cpp: 188 s, 1.8 GB), and their speed is not the point.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CW_SIMD_FLATTEN
#else
#define CW_SIMD_FLATTEN [[gnu::flatten]]
#endif

namespace cw::detail {

/// True for instruction sets whose xsimd::fms is one fused operation (FMA3 on AVX2; xsimd 8.1's
/// AVX-512 fms is a multiply and a subtract, so that level calls the intrinsic itself).
template <class A>
inline constexpr bool kFusedFms = std::is_base_of<xsimd::fma3<xsimd::avx2>, A>::value;
template <class A>
inline constexpr bool kAvx512 = std::is_base_of<xsimd::avx512f, A>::value;

template <class A>
struct PhaseOps<xsimd::batch<double, A>> {
  using V = xsimd::batch<double, A>;
  using Bits = xsimd::batch<std::uint64_t, A>;
  static Bits to_bits(const V& v) noexcept { return xsimd::bitwise_cast<Bits>(v); }
  static V from_bits(const Bits& b) noexcept { return xsimd::bitwise_cast<V>(b); }
  static V if_abs_below(const V& x, double limit, const V& a, const V& b) noexcept {
    return xsimd::select(xsimd::abs(x) < V(limit), a, b);
  }
  /// a * b = p + e exactly (Dekker 1971): the fused a b - p, else Veltkamp's split (the same bits).
  static V product_error(const V& a, const V& b, const V& p) noexcept {
    if constexpr (kAvx512<A>) {
      return V(_mm512_fmsub_pd(a, b, p));
    } else if constexpr (kFusedFms<A>) {
      return xsimd::fms(a, b, p);
    } else {
      const V split(134217729.0);  // 2^27 + 1
      const V ca = split * a, cb = split * b;
      const V ah = ca - (ca - a), bh = cb - (cb - b);
      const V al = a - ah, bl = b - bh;
      return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    }
  }
};

/// Two registers computed in lockstep. phase_kernel.hpp's templates on Twin<B> run two blocks' identical
/// operations side by side, so their long dependency chains (the Horner polynomials, ~150 cycles a
/// block) overlap in the out-of-order window instead of one block's chain waiting on the previous
/// one's. Element by element these are B's operations: the same bits.
template <class B>
struct Twin {
  B a, b;
  Twin() = default;
  Twin(const B& first, const B& second) noexcept : a(first), b(second) {}
  template <class S, class = std::enable_if_t<std::is_arithmetic<S>::value>>
  Twin(S v) noexcept : a(v), b(v) {}  // NOLINT: a broadcast, as B(v)
};

#define CW_SIMD_TWIN_OPERATOR(op)                                                          \
  template <class B>                                                                       \
  CW_SIMD_INLINE Twin<B> operator op(const Twin<B>& x, const Twin<B>& y) noexcept {        \
    return {x.a op y.a, x.b op y.b};                                                       \
  }
CW_SIMD_TWIN_OPERATOR(+)
CW_SIMD_TWIN_OPERATOR(-)
CW_SIMD_TWIN_OPERATOR(*)
CW_SIMD_TWIN_OPERATOR(&)
CW_SIMD_TWIN_OPERATOR(|)
CW_SIMD_TWIN_OPERATOR(^)
#undef CW_SIMD_TWIN_OPERATOR
template <class B>
CW_SIMD_INLINE Twin<B> operator~(const Twin<B>& x) noexcept {
  return {~x.a, ~x.b};
}
template <class B>
CW_SIMD_INLINE Twin<B> operator<<(const Twin<B>& x, int bits) noexcept {
  return {x.a << bits, x.b << bits};
}
template <class B>
CW_SIMD_INLINE Twin<B> operator>>(const Twin<B>& x, int bits) noexcept {
  return {x.a >> bits, x.b >> bits};
}

template <class A>
struct PhaseOps<Twin<xsimd::batch<double, A>>> {
  using B = xsimd::batch<double, A>;
  using V = Twin<B>;
  using Bits = Twin<xsimd::batch<std::uint64_t, A>>;
  using Half = PhaseOps<B>;
  static Bits to_bits(const V& v) noexcept { return {Half::to_bits(v.a), Half::to_bits(v.b)}; }
  static V from_bits(const Bits& v) noexcept { return {Half::from_bits(v.a), Half::from_bits(v.b)}; }
  static V if_abs_below(const V& x, double limit, const V& a, const V& b) noexcept {
    return {Half::if_abs_below(x.a, limit, a.a, b.a), Half::if_abs_below(x.b, limit, a.b, b.b)};
  }
  static V product_error(const V& a, const V& b, const V& p) noexcept {
    return {Half::product_error(a.a, b.a, p.a), Half::product_error(a.b, b.b, p.b)};
  }
};

namespace simd {

/// True in the lanes sincos_omc does not serve (phase_needs_libm per lane).
template <class A>
xsimd::batch_bool<double, A> needs_libm(const xsimd::batch<double, A>& x) noexcept {
  return !(xsimd::abs(x) <= xsimd::batch<double, A>(kPhaseMax));
}

/// The lanes of k whose phase needs std::sin, std::cos (needs_libm) redone with sincos_omc_libm.
/// Out of line: rare, and its stack round trip must not be part of the kernels' inner loops.
template <class A>
[[gnu::noinline]] void patch_libm_lanes(const xsimd::batch<double, A>& x, SinCosOmc<xsimd::batch<double, A>>& k) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  alignas(64) double xs[W], ss[W], cs[W], os[W];
  x.store_aligned(xs);
  k.s.store_aligned(ss);
  k.c.store_aligned(cs);
  k.omc.store_aligned(os);
  for (std::size_t l = 0; l < W; ++l) {
    if (!phase_needs_libm(xs[l])) continue;
    const SinCosOmc<double> m = sincos_omc_libm(xs[l]);
    ss[l] = m.s;
    cs[l] = m.c;
    os[l] = m.omc;
  }
  k = {B::load_aligned(ss), B::load_aligned(cs), B::load_aligned(os)};
}

/// phase_sincos per lane: sincos_omc, and sincos_omc_libm in the lanes beyond it, so each lane's
/// result depends on its own phase only.
template <class A>
CW_SIMD_INLINE SinCosOmc<xsimd::batch<double, A>> phase_sincos(const xsimd::batch<double, A>& x) noexcept {
  const SinCosOmc<xsimd::batch<double, A>> k = sincos_omc<xsimd::batch<double, A>>(x);
  if (!xsimd::any(needs_libm<A>(x))) return k;
  SinCosOmc<xsimd::batch<double, A>> patched = k;  // (a copy: k's address is not taken, it stays in registers)
  patch_libm_lanes<A>(x, patched);
  return patched;
}

}  // namespace simd
}  // namespace cw::detail
