#pragma once
/// @file detail/simd_math.hpp
/// Vectorized building blocks of the batch kernels (xsimd batches of double, any instruction set):
/// the exact product error, and sin, cos, 1 - cos of a phase in one pass. No frame, state or units
/// (pure functions of a phase in rad).
///
/// sincos_omc (below) on |x| <= kSimdPhaseMax:
///  - reduction x = k pi/2 + r with pi/2 in four parts (three of 33 bits, so k c_i is exact for
///    |k| < 2^20, and a 53-bit tail; together 2^-151 short of pi/2), r carried as hi + lo with the
///    exact TwoSum error, so |r| keeps full relative precision next to the multiples of pi/2;
///  - sin r = r + r^3 P(r^2) (Taylor through r^17) and 1 - cos r = r^2/2 - r^4 Q(r^2) (through
///    r^18) on |r| <= pi/4: the first dropped terms are 8e-20 and 3e-21 relative;
///  - the quadrant picks +-sin r, +-cos r; 1 - cos x is 1 - cos r's polynomial in quadrant 0 (no
///    cancellation, no division) and 1 - (cos x) elsewhere (cos x <= cos(pi/4), at most 2 bits lost).
/// Measured against mpmath (tests/cw/test_simd.cpp prints it; docs in bench/RESULTS.md): sin, cos,
/// 1 - cos within 1.5 ulp of the correctly rounded value, relative, on 2e5 phases in [-1e6, 1e6] and
/// 2e4 phases within 1e-12 of multiples of pi/2. Lanes beyond kSimdPhaseMax are the caller's to
/// patch (std::sin / std::cos per lane): see needs_scalar_phase.

#include <cstdint>
#include <type_traits>
#include <xsimd/xsimd.hpp>

namespace cw::detail::simd {

/// Largest |phase| (rad) the vector reduction serves: |k| = |x| 2/pi + 1/2 < 2^20.
inline constexpr double kSimdPhaseMax = 1.0e6;

/// True for instruction sets whose xsimd::fma is one fused operation (FMA3, AVX-512).
template <class A>
inline constexpr bool kFusedFma =
    std::is_base_of<xsimd::fma3<xsimd::avx2>, A>::value || std::is_base_of<xsimd::avx512f, A>::value;

/// a * b = p + e exactly, p = fl(a b) (Dekker 1971): the fused a b - p, else Veltkamp's split.
template <class A>
xsimd::batch<double, A> product_error(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                                      const xsimd::batch<double, A>& p) noexcept {
  using B = xsimd::batch<double, A>;
  if constexpr (kFusedFma<A>) {
    return xsimd::fms(a, b, p);
  } else {
    const B split(134217729.0);  // 2^27 + 1
    const B ca = split * a, cb = split * b;
    const B ah = ca - (ca - a), bh = cb - (cb - b);
    const B al = a - ah, bl = b - bh;
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
  }
}

/// mask ? a : b for a mask of all-ones / all-zeros lanes (bitwise; the bit patterns of a and b kept).
template <class A>
xsimd::batch<double, A> blend(const xsimd::batch<double, A>& mask, const xsimd::batch<double, A>& a,
                              const xsimd::batch<double, A>& b) noexcept {
  return xsimd::bitwise_or(xsimd::bitwise_and(mask, a), xsimd::bitwise_and(xsimd::bitwise_not(mask), b));
}

/// sin x, cos x and 1 - cos x of one phase batch (file comment for the method and its bound).
template <class A>
struct SinCosOmc {
  xsimd::batch<double, A> s, c, omc;
};

template <class A>
SinCosOmc<A> sincos_omc(const xsimd::batch<double, A>& x) noexcept {
  using B = xsimd::batch<double, A>;
  using U = xsimd::batch<std::uint64_t, A>;
  // k = nearest integer to x 2/pi, by the 1.5 2^52 shift: its low mantissa bits are k mod 2^51.
  const B shift(6755399441055744.0);
  const B ks = xsimd::fma(x, B(0x1.45f306dc9c883p-1), shift);
  const B k = ks - shift;
  const U kbits = xsimd::bitwise_cast<U>(ks);
  // r = x - k pi/2 as hi + lo: x - k c1 is exact (Sterbenz), TwoSum for k c2, the rest in lo.
  const B a = x - k * B(0x1.921fb54400000p+0);
  const B p2 = k * B(0x1.0b4611a600000p-34);
  const B b = a - p2;
  const B bv = b - a;
  const B e = (a - (b - bv)) + (-p2 - bv);  // a - p2 = b + e exactly
  const B lo0 = e - (k * B(0x1.3198a2e000000p-69) + k * B(0x1.b839a252049c1p-104));
  const B hi = b + lo0;
  const B lo = lo0 - (hi - b);
  // Taylor polynomials on |r| <= pi/4 (file comment), lo to first order.
  const B w = hi * hi;
  B p(1.0 / 355687428096000.0);       // 1/17!
  p = xsimd::fma(p, w, B(-1.0 / 1307674368000.0));  // -1/15!
  p = xsimd::fma(p, w, B(1.0 / 6227020800.0));       // 1/13!
  p = xsimd::fma(p, w, B(-1.0 / 39916800.0));        // -1/11!
  p = xsimd::fma(p, w, B(1.0 / 362880.0));           // 1/9!
  p = xsimd::fma(p, w, B(-1.0 / 5040.0));            // -1/7!
  p = xsimd::fma(p, w, B(1.0 / 120.0));              // 1/5!
  p = xsimd::fma(p, w, B(-1.0 / 6.0));               // -1/3!
  const B sin_r = hi + xsimd::fma(hi * w, p, lo);
  B q(-1.0 / 6402373705728000.0);                    // -1/18!
  q = xsimd::fma(q, w, B(1.0 / 20922789888000.0));   // 1/16!
  q = xsimd::fma(q, w, B(-1.0 / 87178291200.0));     // -1/14!
  q = xsimd::fma(q, w, B(1.0 / 479001600.0));        // 1/12!
  q = xsimd::fma(q, w, B(-1.0 / 3628800.0));         // -1/10!
  q = xsimd::fma(q, w, B(1.0 / 40320.0));            // 1/8!
  q = xsimd::fma(q, w, B(-1.0 / 720.0));             // -1/6!
  q = xsimd::fma(q, w, B(1.0 / 24.0));               // 1/4!
  // 1 - cos r = r^2/2 - r^4 Q, with r^2 = hi^2 + 2 hi lo
  const B omc_r = xsimd::fma(B(0.5), w, xsimd::fma(hi, lo, -(w * w) * q));
  const B cos_r = B(1.0) - omc_r;
  // Quadrant k mod 4: (sin, cos) x = (s, c), (c, -s), (-s, -c), (-c, s) of r.
  const U one(1), two(2);
  const B odd = xsimd::bitwise_cast<B>(U(0) - (kbits & one));  // all ones where k is odd
  const B sin_sign = xsimd::bitwise_cast<B>((kbits & two) << 62);
  const B cos_sign = xsimd::bitwise_cast<B>(((kbits + one) & two) << 62);
  const B s = xsimd::bitwise_xor(blend(odd, cos_r, sin_r), sin_sign);
  const B c = xsimd::bitwise_xor(blend(odd, sin_r, cos_r), cos_sign);
  const B bit1 = xsimd::bitwise_cast<B>(U(0) - ((kbits >> 1) & one));  // all ones where k & 2
  const B omc = blend(xsimd::bitwise_or(odd, bit1), B(1.0) - c, omc_r);  // k mod 4 != 0: 1 - cos x
  return {s, c, omc};
}

/// True where the phase is beyond the vector reduction (or not finite).
template <class A>
xsimd::batch_bool<double, A> needs_scalar_phase(const xsimd::batch<double, A>& x) noexcept {
  return !(xsimd::abs(x) <= xsimd::batch<double, A>(kSimdPhaseMax));
}

/// (x - sin x) / x^3 for |x| < 2: the Taylor polynomial of detail/trig.hpp's
/// x_minus_sin_over_cube, same coefficients, same Horner order.
template <class A>
xsimd::batch<double, A> x_minus_sin_over_cube(const xsimd::batch<double, A>& x) noexcept {
  using B = xsimd::batch<double, A>;
  const B u = x * x;
  B p(-1.0 / 15511210043330985984000000.0);
  p = xsimd::fma(p, u, B(1.0 / 25852016738884976640000.0));
  p = xsimd::fma(p, u, B(-1.0 / 51090942171709440000.0));
  p = xsimd::fma(p, u, B(1.0 / 121645100408832000.0));
  p = xsimd::fma(p, u, B(-1.0 / 355687428096000.0));
  p = xsimd::fma(p, u, B(1.0 / 1307674368000.0));
  p = xsimd::fma(p, u, B(-1.0 / 6227020800.0));
  p = xsimd::fma(p, u, B(1.0 / 39916800.0));
  p = xsimd::fma(p, u, B(-1.0 / 362880.0));
  p = xsimd::fma(p, u, B(1.0 / 5040.0));
  p = xsimd::fma(p, u, B(-1.0 / 120.0));
  return xsimd::fma(p, u, B(1.0 / 6.0));
}

}  // namespace cw::detail::simd
