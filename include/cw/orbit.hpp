#pragma once
/// @file orbit.hpp
/// Circular reference orbit: mean motion from the semi-major axis or the period, and the input
/// checks shared by every entry point that takes a mean motion or a time.
///
/// Units: km, s, rad/s; mu in km^3/s^2 (default: Earth, `kMuEarth`).

#include <cmath>

#include "cw/constants.hpp"
#include "cw/status.hpp"

namespace cw {

/// Checks a mean motion: finite and > 0.
template <typename Scalar>
Error check_mean_motion(Scalar n) noexcept {
  using std::isfinite;
  if (!(isfinite(n) && n > Scalar(0))) {
    return {Status::kInvalidArgument, "n: mean motion must be finite and > 0 (rad/s)"};
  }
  return {};
}

/// Checks a time: finite.
template <typename Scalar>
Error check_time(Scalar t) noexcept {
  using std::isfinite;
  if (!isfinite(t)) return {Status::kInvalidArgument, "t: time must be finite (s)"};
  return {};
}

/// Mean motion n = sqrt(mu / a^3) of a circular orbit of radius a (Kepler's third law).
template <typename Scalar>
Result<Scalar> mean_motion(Scalar a, Scalar mu = Scalar(kMuEarth)) noexcept {
  using std::isfinite;
  using std::sqrt;
  if (!(isfinite(a) && a > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "a: semi-major axis must be finite and > 0 (km)");
  }
  if (!(isfinite(mu) && mu > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "mu: gravitational parameter must be finite and > 0 (km^3/s^2)");
  }
  // sqrt(mu / a) / a instead of sqrt(mu / a^3): a^3 overflows float for a > 7e12 km.
  const Scalar n = sqrt(mu / a) / a;
  if (!isfinite(n)) {  // a tiny radius: n is beyond the largest Scalar
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "a: too small: the mean motion sqrt(mu / a^3) overflows (km)");
  }
  return Result<Scalar>::success(n);
}

/// Mean motion n = 2 pi / T from the orbital period T.
template <typename Scalar>
Result<Scalar> mean_motion_from_period(Scalar period) noexcept {
  using std::isfinite;
  if (!(isfinite(period) && period > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "period: orbital period must be finite and > 0 (s)");
  }
  const Scalar n = Scalar(2 * kPi) / period;
  if (!isfinite(n)) {  // a denormal period: 2 pi / T overflows
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "period: too small: 2 pi / period overflows (s)");
  }
  return Result<Scalar>::success(n);
}

/// Semi-major axis a = (mu T^2 / (4 pi^2))^(1/3) of the orbit with period T (homework, sec. 1),
/// evaluated as cbrt(mu) cbrt(T / (2 pi))^2: no intermediate over- or underflows, so every period
/// whose axis is representable gets it (T = 1e300 s: 2.2e201 km; a subnormal T: a ~ 1e-213 km).
template <typename Scalar>
Result<Scalar> semi_major_axis_from_period(Scalar period, Scalar mu = Scalar(kMuEarth)) noexcept {
  using std::cbrt;
  using std::isfinite;
  if (!(isfinite(period) && period > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "period: orbital period must be finite and > 0 (s)");
  }
  if (!(isfinite(mu) && mu > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "mu: gravitational parameter must be finite and > 0 (km^3/s^2)");
  }
  // cbrt(T) / cbrt(2 pi): T / (2 pi) would underflow to 0 for the smallest subnormal T
  const Scalar root = cbrt(period) / cbrt(Scalar(2 * kPi));
  const Scalar a = cbrt(mu) * root * root;
  if (!isfinite(a)) {  // float only: a > 3.4e38 km needs T > 2e51 s (mu = Earth's)
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "period: too large: the semi-major axis overflows (s)");
  }
  if (!(a > Scalar(0))) {  // a subnormal period with a subnormal mu: below the smallest Scalar
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "period, mu: too small: the semi-major axis underflows to 0");
  }
  return Result<Scalar>::success(a);
}

}  // namespace cw
