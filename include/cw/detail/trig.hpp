#pragma once
/// @file detail/trig.hpp
/// Cancellation-free trigonometric combinations that appear in the CW state-transition matrix.
/// For small |x| the naive forms 1 - cos x and x - sin x lose all their digits; these do not.

#include <cmath>
#include <limits>

namespace cw::detail {

/// 1 - cos x = 2 sin^2(x / 2), exact to a few ulp for every x.
template <typename Scalar>
Scalar one_minus_cos(Scalar x) noexcept {
  using std::sin;
  const Scalar h = sin(x / Scalar(2));
  return Scalar(2) * h * h;
}

/// x - sin x, accurate to a few ulp for every x.
/// For |x| < 2 the Taylor series x^3/3! - x^5/5! + ... (alternating, each term at most x^2/20 of the
/// previous) is summed to the working precision; beyond, x - sin x >= x / 2, so the subtraction
/// loses less than one bit.
template <typename Scalar>
Scalar x_minus_sin(Scalar x) noexcept {
  using std::abs;
  using std::sin;
  if (!(abs(x) < Scalar(2))) return x - sin(x);
  const Scalar x2 = x * x;
  Scalar term = x * x2 / Scalar(6);
  Scalar sum = term;
  for (int k = 2; k < 20; ++k) {  // at |x| = 2 the 16th term is below 1e-24 of the sum
    term *= -x2 / Scalar((2 * k) * (2 * k + 1));
    const Scalar next = sum + term;
    if (next == sum) break;
    sum = next;
  }
  return sum;
}

/// Exact rounding error of a product: a * b = p + e exactly, with p = fl(a * b) (Dekker 1971;
/// an fma where the hardware has one). Lets the phase n t be carried to twice the working precision,
/// so results near sin(n t) = 0 are correct for the given n and t, not for fl(n t).
template <typename Scalar>
Scalar product_error(Scalar a, Scalar b, Scalar p) noexcept {
#if defined(FP_FAST_FMA) && defined(FP_FAST_FMAF)
  return std::fma(a, b, -p);
#else
  // Veltkamp splitting into halves of ceil(digits / 2) bits.
  constexpr int kShift = (std::numeric_limits<Scalar>::digits + 1) / 2;
  const Scalar split = Scalar((1 << kShift) + 1);
  auto hi = [split](Scalar v) {
    const Scalar c = split * v;
    return c - (c - v);
  };
  const Scalar ah = hi(a), al = a - ah, bh = hi(b), bl = b - bh;
  return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}

}  // namespace cw::detail
