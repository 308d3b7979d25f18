#pragma once
/// @file detail/incomplete_beta.hpp
/// The regularized incomplete beta function I_x(a, b) and its inverse in x, for the
/// Clopper-Pearson interval (cw/binomial_interval.hpp). No frame or units (probabilities).
///
/// I_x(a, b) = x^a (1 - x)^b / (a B(a, b)) * 1 / (1 + d1 / (1 + d2 / (1 + ...))),
///   d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)),
///   d_{2m}   =  m (b - m) x / ((a + 2m - 1)(a + 2m)),
/// (DLMF 8.17.22), evaluated by the modified Lentz algorithm (Lentz 1976; Thompson and Barnett
/// 1986) where it converges fast, x < (a + 1) / (a + b + 2), and through I_x(a, b) =
/// 1 - I_{1-x}(b, a) elsewhere; the side not summed is the complement, so both I and 1 - I are
/// returned to full relative precision. The prefactor is taken in logarithms; for a or b above 10
/// the log-gamma differences come from Stirling's series (DLMF 5.11.1, with the Binet remainder
/// to 1/z^5), written as a log1p of the relative deviation of x from a / (a + b): the plain
/// lgamma(a + b) - lgamma(b) of a binomial with 1e10 trials loses 5 of 16 digits.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace cw {
namespace detail {

/// Binet remainder of Stirling's series, ln Gamma(z) - ((z - 1/2) ln z - z + ln(2 pi) / 2), z >= 10.
inline double stirling_remainder(double z) noexcept {
  const double w = 1.0 / (z * z);
  return (1.0 / 12.0 - w * (1.0 / 360.0 - w * (1.0 / 1260.0 - w / 1680.0))) / z;
}

/// ln(x^a y^b / B(a, b)), y = 1 - x (passed exactly by the caller).
inline double beta_log_prefactor(double a, double b, double x, double y) noexcept {
  using std::log;
  using std::log1p;
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  constexpr double kLarge = 10.0;
  if (a >= kLarge && b >= kLarge) {
    // -ln B = (a+b-1/2) ln(a+b) - (a-1/2) ln a - (b-1/2) ln b - ln(2 pi)/2 + remainders; with
    // D = x (a + b) - a:  a ln(x (a+b) / a) + b ln(y (a+b) / b) = a log1p(D/a) + b log1p(-D/b).
    const double s = a + b;
    const double d = x * s - a;
    return a * log1p(d / a) + b * log1p(-d / b) + 0.5 * log(a * b / s) - kHalfLog2Pi +
           stirling_remainder(s) - stirling_remainder(a) - stirling_remainder(b);
  }
  if (b >= kLarge) {
    // lgamma(a + b) - lgamma(b) = (b - 1/2) log1p(a / b) + a ln(a + b) - a + remainders.
    const double s = a + b;
    return a * log(x * s) + b * log1p(-x) - std::lgamma(a) + (b - 0.5) * log1p(a / b) - a +
           stirling_remainder(s) - stirling_remainder(b);
  }
  if (a >= kLarge) return beta_log_prefactor(b, a, y, x);
  return a * log(x) + b * log(y) - (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
}

/// Most continued-fraction terms (convergence takes O(sqrt(max(a, b))) terms, ~1e6 at 1e12).
inline constexpr long kMaxBetaTerms = 4000000;

/// The continued fraction 1 / (1 + d1 / (1 + d2 / ...)) of I_x(a, b) (file comment), by Lentz;
/// y = 1 - x exactly. The first denominator 1 + d1 = ((a + b) y + 1 - b) / (a + 1) is formed from
/// y when that cancels less than ((a + 1) - (a + b) x) / (a + 1): on the complement side of a
/// 1e9-sample binomial (a ~ N, x ~ 1) the latter cancels to ~1e-8 (4e-11 of the upper
/// Clopper-Pearson bound), on the direct side (b ~ N, y ~ 1) the former does.
inline double beta_continued_fraction(double a, double b, double x, double y) noexcept {
  const double tiny = 1e-300;
  const double eps = std::numeric_limits<double>::epsilon();
  double c = 1.0;
  const double ax = (a + b) * x, by = (a + b) * y;
  const bool from_y = std::fmax(a + 1.0, ax) > std::fmax(by, b);
  double d = (from_y ? by + (1.0 - b) : (a + 1.0) - ax) / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (long m = 1; m <= kMaxBetaTerms; ++m) {
    const double md = double(m);
    const double even = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
    d = 1.0 + even * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + even / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= d * c;
    const double odd = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
    d = 1.0 + odd * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + odd / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    if (std::abs(delta - 1.0) <= eps) break;
  }
  return f;
}

/// I_x(a, b) and its complement 1 - I_x(a, b), both to full relative precision.
struct BetaTail {
  double lower;  ///< I_x(a, b)
  double upper;  ///< 1 - I_x(a, b) = I_{1-x}(b, a)
};

inline BetaTail incomplete_beta(double a, double b, double x) noexcept {
  if (!(x > 0.0)) return {0.0, 1.0};
  if (!(x < 1.0)) return {1.0, 0.0};
  const double y = 1.0 - x;
  const double pref = std::exp(beta_log_prefactor(a, b, x, y));
  if (x < (a + 1.0) / (a + b + 2.0)) {
    const double lower = pref * beta_continued_fraction(a, b, x, y) / a;
    return {lower, 1.0 - lower};
  }
  const double upper = pref * beta_continued_fraction(b, a, y, x) / b;
  return {1.0 - upper, upper};
}

/// The x in [0, 1] with I_x(a, b) = q (lower tail; `upper` true: 1 - I_x(a, b) = q), by bisection
/// on the bit patterns of the doubles in [0, 1] (ordered like the values for x >= 0): 62 steps
/// reach the exact double nearest the root from below, whatever its magnitude.
inline double inverse_incomplete_beta(double a, double b, double q, bool upper) noexcept {
  auto bits = [](double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  auto value = [](std::uint64_t u) {
    double v;
    std::memcpy(&v, &u, sizeof v);
    return v;
  };
  std::uint64_t lo = bits(0.0), hi = bits(1.0);  // invariant: F(lo) below q, F(hi) at/above q
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    const BetaTail t = incomplete_beta(a, b, value(mid));
    const bool at_or_above = upper ? t.upper <= q : t.lower >= q;
    if (at_or_above) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return value(hi);
}

}  // namespace detail
}  // namespace cw
