#pragma once
/// @file detail/trig.hpp
/// Cancellation-free trigonometric combinations that appear in the CW state-transition matrix.
/// For small |x| the naive forms 1 - cos x and x - sin x lose all their digits; these do not.

#include <cmath>
#include <cstdint>
#include <limits>

namespace cw::detail {

/// 1 - cos x = 2 sin^2(x / 2), exact to a few ulp for every x.
template <typename Scalar>
Scalar one_minus_cos(Scalar x) noexcept {
  using std::sin;
  const Scalar h = sin(x / Scalar(2));
  return Scalar(2) * h * h;
}

/// 1 - cos x from s = sin x and c = cos x (each with a few ulp of relative error), to a few ulp,
/// without a second sine: 1 - c where c <= 1/2 (the subtraction is exact for c >= 1/2 and the result
/// is >= 1/2), else s^2 / (1 + c) (no cancellation: 1 + c > 3/2).
template <typename Scalar>
Scalar one_minus_cos_from(Scalar s, Scalar c) noexcept {
  return c <= Scalar(0.5) ? Scalar(1) - c : s * s / (Scalar(1) + c);
}

/// (x - sin x) / x^3 for |x| < 2: the Taylor series 1/3! - x^2/5! + x^4/7! - ... (alternating,
/// each term at most x^2/20 <= 1/5 of the previous) as a fixed Horner polynomial in x^2 through
/// x^22/25!, branch-free. At |x| = 2 the first dropped term, 2^24/27!, is 9e-21 of the first.
template <typename Scalar>
Scalar x_minus_sin_over_cube(Scalar x) noexcept {
  const Scalar u = x * x;
  Scalar p = Scalar(-1.0 / 15511210043330985984000000.0);  // -1/25!
  p = p * u + Scalar(1.0 / 25852016738884976640000.0);      // 1/23!
  p = p * u - Scalar(1.0 / 51090942171709440000.0);         // 1/21!
  p = p * u + Scalar(1.0 / 121645100408832000.0);           // 1/19!
  p = p * u - Scalar(1.0 / 355687428096000.0);              // 1/17!
  p = p * u + Scalar(1.0 / 1307674368000.0);                // 1/15!
  p = p * u - Scalar(1.0 / 6227020800.0);                   // 1/13!
  p = p * u + Scalar(1.0 / 39916800.0);                     // 1/11!
  p = p * u - Scalar(1.0 / 362880.0);                       // 1/9!
  p = p * u + Scalar(1.0 / 5040.0);                         // 1/7!
  p = p * u - Scalar(1.0 / 120.0);                          // 1/5!
  return p * u + Scalar(1.0 / 6.0);                         // 1/3!
}

/// x - sin x, accurate to a few ulp for every x.
/// For |x| < 2 the Taylor series (x_minus_sin_over_cube); beyond, x - sin x >= x / 2, so the
/// subtraction loses less than one bit.
template <typename Scalar>
Scalar x_minus_sin(Scalar x) noexcept {
  using std::abs;
  using std::sin;
  if (!(abs(x) < Scalar(2))) return x - sin(x);
  return x * (x * x) * x_minus_sin_over_cube(x);
}

/// Exact rounding error of a product: a * b = p + e exactly, with p = fl(a * b) (Dekker 1971;
/// an fma where the hardware has one). Lets the phase n t be carried to twice the working precision,
/// so results near sin(n t) = 0 are correct for the given n and t, not for fl(n t).
/// Factors near the overflow threshold (where Veltkamp's split c = (2^k + 1) v would overflow) are
/// scaled by a power of two first, which is exact; a non-finite p gives a non-finite e.
template <typename Scalar>
Scalar product_error(Scalar a, Scalar b, Scalar p) noexcept {
#if defined(FP_FAST_FMA) && defined(FP_FAST_FMAF)
  return std::fma(a, b, -p);
#else
  // Veltkamp splitting into halves of ceil(digits / 2) bits.
  constexpr int kShift = (std::numeric_limits<Scalar>::digits + 1) / 2;
  static_assert(kShift < 64, "cw::detail::product_error: Scalar has too many digits");
  constexpr int kScale = kShift + 2;  // 2^kScale (1 + 2^-kShift) |v| stays finite below the cut
  using std::abs;
  using std::ldexp;
  const Scalar cut = ldexp(Scalar(1), std::numeric_limits<Scalar>::max_exponent - kScale);
  if (abs(a) > cut || abs(b) > cut) {
    if (!(abs(p) <= std::numeric_limits<Scalar>::max())) return p - p;  // inf or NaN: NaN
    const bool scale_a = abs(a) >= abs(b);
    const Scalar as = scale_a ? ldexp(a, -kScale) : a;
    const Scalar bs = scale_a ? b : ldexp(b, -kScale);
    return ldexp(product_error(as, bs, ldexp(p, -kScale)), kScale);
  }
  // 2^kShift + 1 (an unsigned 64-bit shift: long double's kShift = 32 overflows an int's)
  const Scalar split = static_cast<Scalar>((std::uint64_t(1) << kShift) + 1u);
  auto hi = [split](Scalar v) {
    const Scalar c = split * v;
    return c - (c - v);
  };
  const Scalar ah = hi(a), al = a - ah, bh = hi(b), bl = b - bh;
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}

/// m - p * q with about one rounding (p * q and its exact error by product_error, the leading
/// difference by TwoSum): what std::fma(-p, q, m) gives, without the libm call.
inline double minus_product(double m, double p, double q) noexcept {
  const double pq = p * q;
  const double e = product_error(p, q, pq);
  const double d = m - pq;
  const double z = d - m;
  const double d_err = (m - (d - z)) + (-pq - z);  // TwoSum: m - pq = d + d_err exactly
  return d + (d_err - e);
}

}  // namespace cw::detail
