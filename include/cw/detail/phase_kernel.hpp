#pragma once
/// @file detail/phase_kernel.hpp
/// One source for the homogeneous propagation, scalar and vectorized: every function here is a
/// template over the value type V (double, or an xsimd batch of doubles through PhaseOps in
/// detail/simd_math.hpp) written with +, -, * and bit operations only, no fused multiply-add and
/// no library call, so cw::propagate and the batch kernels of every instruction set give the same
/// bits (the kernel files are compiled with -ffp-contract=off; a caller compiling this header with
/// FMA contraction gets results within the same bounds, not the same bits).
/// Frame RSW, state [x, y, z, vx, vy, vz], km, km/s, s; phases in rad, n in rad/s.
///
/// sincos_omc: sin x, cos x, 1 - cos x for |x| <= kPhaseMax:
///  - reduction x = k pi/2 + r with pi/2 in four parts (three of 33 bits, so k c_i is exact for
///    |k| < 2^20, and a 53-bit tail; together 7e-49 short of pi/2), r carried as hi + lo with the
///    exact TwoSum error, so r keeps full relative precision next to the multiples of pi/2;
///  - sin r = r + r^3 P(r^2) (Taylor through r^17), 1 - cos r = r^2/2 - r^4 Q(r^2) (through r^18)
///    on |r| <= pi/4: the first dropped terms are 8e-20 and 3e-21 relative;
///  - the quadrant k mod 4 picks +-sin r, +-cos r; 1 - cos x is 1 - cos r's polynomial in
///    quadrant 0 (no cancellation, no division) and 1 - cos x elsewhere (cos x <= cos(pi/4)).
/// Measured against long double (tests/simd/test_simd.cpp, CW_TEST_REPORT=1): sin 0.99 ulp,
/// cos 0.99 ulp, 1 - cos 1.6 ulp, on 2e5 phases in [-1e6, 1e6], 3e4 tiny ones and 4e4 within
/// 1e-12 of multiples of pi/2 (glibc's sin, cos: 0.51 ulp; 1 - cos from them: 2.9 ulp).
/// Beyond kPhaseMax (or not finite) the callers use std::sin, std::cos (phase_needs_libm).

#include <cmath>
#include <cstdint>
#include <cstring>

#include "cw/detail/trig.hpp"

namespace cw::detail {

/// Largest |phase| (rad) the reduction serves: |k| <= |x| 2/pi + 1/2 < 2^20.
inline constexpr double kPhaseMax = 1.0e6;

/// Phases |n t| from which the rounding error of fl(n t) may be beyond the kernels' first-order
/// correction (cw::detail::phase_error_is_first_order): 2^26 rad, ~1e7 orbits. There cw::propagate
/// corrects the phase exactly, so the dispatcher (src/simd/dispatch.cpp) redoes those (rare) states
/// with it: the batch keeps cw::propagate's bits at every phase.
inline constexpr double kRedoPhase = 67108864.0;

/// The batch kernels' return value (detail/simd_propagate.hpp): bits kBatchFinite (every output
/// finite in its storage type) and kBatchLargePhase (some state has |n t| >= kRedoPhase).
inline constexpr unsigned kBatchFinite = 1;
inline constexpr unsigned kBatchLargePhase = 2;

/// The operations of the kernels that are not arithmetic operators, per value type.
template <class V>
struct PhaseOps;

template <>
struct PhaseOps<double> {
  using Bits = std::uint64_t;
  static Bits to_bits(double v) noexcept {
    Bits b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  static double from_bits(Bits b) noexcept {
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }
  /// |x| < limit ? a : b
  static double if_abs_below(double x, double limit, double a, double b) noexcept {
    return std::fabs(x) < limit ? a : b;
  }
  static double product_error(double a, double b, double p) noexcept {
    return detail::product_error(a, b, p);  // exact: the same bits as any exact method
  }
};

/// mask ? a : b for a mask of all-ones / all-zeros bit patterns.
template <class V>
V blend(typename PhaseOps<V>::Bits mask, const V& a, const V& b) noexcept {
  using Ops = PhaseOps<V>;
  return Ops::from_bits((mask & Ops::to_bits(a)) | (~mask & Ops::to_bits(b)));
}

template <class V>
struct SinCosOmc {
  V s, c, omc;
};

/// The reduced phase r = x - k pi/2 (|r| <= pi/4) and its two polynomials: sin r = hi + sin_tail
/// and 1 - cos r = omc_r (kbits: k in the low bits). What sincos_omc rounds into sin/cos, and what
/// the Si/Ci batch (detail/simd_sici.hpp) keeps unrounded.
template <class V>
struct PhaseCore {
  typename PhaseOps<V>::Bits kbits;
  V hi, sin_tail, omc_r;
};

/// PhaseCore of x for |x| <= kPhaseMax (file comment for the method and its bound).
template <class V>
PhaseCore<V> phase_core(const V& x) noexcept {
  using Ops = PhaseOps<V>;
  using U = typename Ops::Bits;
  // k = nearest integer to x 2/pi, by the 1.5 2^52 shift: the low mantissa bits hold k mod 2^51.
  const V shift(6755399441055744.0);
  const V ks = x * V(0x1.45f306dc9c883p-1) + shift;
  const V k = ks - shift;
  const U kbits = Ops::to_bits(ks);
  // r = x - k pi/2 as hi + lo: x - k c1 is exact (Sterbenz), TwoSum for k c2, the rest in lo.
  const V a = x - k * V(0x1.921fb54400000p+0);
  const V p2 = k * V(0x1.0b4611a600000p-34);
  const V b = a - p2;
  const V bv = b - a;
  const V e = (a - (b - bv)) + (V(0.0) - p2 - bv);  // a - p2 = b + e exactly
  const V lo0 = e - (k * V(0x1.3198a2e000000p-69) + k * V(0x1.b839a252049c1p-104));
  const V hi = b + lo0;
  const V lo = lo0 - (hi - b);
  // Taylor polynomials on |r| <= pi/4, lo to first order.
  const V w = hi * hi;
  V p(1.0 / 355687428096000.0);         // 1/17!
  p = p * w + V(-1.0 / 1307674368000.0);  // -1/15!
  p = p * w + V(1.0 / 6227020800.0);      // 1/13!
  p = p * w + V(-1.0 / 39916800.0);       // -1/11!
  p = p * w + V(1.0 / 362880.0);          // 1/9!
  p = p * w + V(-1.0 / 5040.0);           // -1/7!
  p = p * w + V(1.0 / 120.0);             // 1/5!
  p = p * w + V(-1.0 / 6.0);              // -1/3!
  V q(-1.0 / 6402373705728000.0);         // -1/18!
  q = q * w + V(1.0 / 20922789888000.0);  // 1/16!
  q = q * w + V(-1.0 / 87178291200.0);    // -1/14!
  q = q * w + V(1.0 / 479001600.0);       // 1/12!
  q = q * w + V(-1.0 / 3628800.0);        // -1/10!
  q = q * w + V(1.0 / 40320.0);           // 1/8!
  q = q * w + V(-1.0 / 720.0);            // -1/6!
  q = q * w + V(1.0 / 24.0);              // 1/4!
  // 1 - cos r = r^2/2 - r^4 Q, with r^2 = hi^2 + 2 hi lo
  const V omc_r = V(0.5) * w + (hi * lo - (w * w) * q);
  return {kbits, hi, (hi * w) * p + lo, omc_r};
}

/// sin x, cos x and 1 - cos x for |x| <= kPhaseMax (file comment for the method and its bound).
template <class V>
SinCosOmc<V> sincos_omc(const V& x) noexcept {
  using Ops = PhaseOps<V>;
  using U = typename Ops::Bits;
  const PhaseCore<V> pc = phase_core<V>(x);
  const U kbits = pc.kbits;
  const V sin_r = pc.hi + pc.sin_tail;
  const V omc_r = pc.omc_r;
  const V cos_r = V(1.0) - omc_r;
  // (sin, cos) x = (s, c), (c, -s), (-s, -c), (-c, s) of r for k mod 4 = 0, 1, 2, 3.
  const U one(1), two(2);
  const U odd = U(0) - (kbits & one);                 // all ones where k is odd
  const U bit1 = U(0) - ((kbits >> 1) & one);         // all ones where k & 2
  const U sin_sign = (kbits & two) << 62;
  const U cos_sign = ((kbits + one) & two) << 62;
  const V s = Ops::from_bits(Ops::to_bits(blend<V>(odd, cos_r, sin_r)) ^ sin_sign);
  const V c = Ops::from_bits(Ops::to_bits(blend<V>(odd, sin_r, cos_r)) ^ cos_sign);
  const V omc = blend<V>(odd | bit1, V(1.0) - c, omc_r);  // k mod 4 != 0: 1 - cos x
  return {s, c, omc};
}

/// sin, cos, 1 - cos from std::sin, std::cos: the phases beyond kPhaseMax (and non-finite ones).
inline SinCosOmc<double> sincos_omc_libm(double x) noexcept {
  const double s = std::sin(x), c = std::cos(x);
  return {s, c, one_minus_cos_from(s, c)};
}

/// True where sincos_omc does not serve the phase.
inline bool phase_needs_libm(double x) noexcept { return !(std::fabs(x) <= kPhaseMax); }

/// sin x, cos x, 1 - cos x of one phase, as the batch kernels compute them.
inline SinCosOmc<double> phase_sincos(double x) noexcept {
  return phase_needs_libm(x) ? sincos_omc_libm(x) : sincos_omc<double>(x);
}

/// Phi(t) x0 (stm.hpp's entries) for the state r = (x, y, z), v = (vx, vy, vz) at phase
/// x = n t + dx (x = fl(n t), dx its exact rounding error) from sincos_omc of fl(n t); 1/n is
/// passed rounded once. First-order corrections in dx as stm_terms_from_sincos.
template <class V>
void propagate_state(const V& n, const V& inv_n, const V& x, const V& dx, const SinCosOmc<V>& k,
                     const V (&r)[3], const V (&v)[3], V (&out)[6]) noexcept {
  using Ops = PhaseOps<V>;
  const V small = x * (x * x) * x_minus_sin_over_cube<V>(x);
  const V xms0 = Ops::if_abs_below(x, 2.0, small, x - k.s);
  const V s = k.s + dx * k.c;
  const V c = k.c - dx * k.s;
  const V omc = k.omc + dx * k.s;
  const V xms = xms0 + dx * k.omc;
  const V phase = x + dx;
  const V two_omc = V(2.0) * omc;
  const V two_s = V(2.0) * s;
  out[0] = (V(1.0) + V(3.0) * omc) * r[0] + (s * v[0] + two_omc * v[1]) * inv_n;
  out[1] = r[1] - V(6.0) * xms * r[0] + ((phase - V(4.0) * xms) * v[1] - two_omc * v[0]) * inv_n;
  out[2] = c * r[2] + s * v[2] * inv_n;
  out[3] = V(3.0) * n * s * r[0] + c * v[0] + two_s * v[1];
  out[4] = (V(1.0) - V(4.0) * omc) * v[1] - two_s * v[0] - V(6.0) * n * omc * r[0];
  out[5] = c * v[2] - n * s * r[2];
}

}  // namespace cw::detail
