#pragma once
/// @file kepler.hpp
/// Kepler's equation for elliptic orbits: mean, eccentric and true anomaly, and the true anomaly of
/// a chief on a Keplerian orbit at a given time.
///
/// Frame: none (angles in the orbit plane, measured from periapsis in the direction of motion).
/// Units: rad, s, rad/s. Eccentricity e in [0, 1) (circular and elliptic orbits).
///
/// Equations (Vallado, Fundamentals of Astrodynamics, 4th ed., eqs. 2-4, 2-9, 2-10):
///   M = E - e sin E,   tan(nu / 2) = sqrt((1 + e) / (1 - e)) tan(E / 2),   M(t) = M0 + n t.
/// Revolutions are kept: an anomaly 2 pi k + x maps to 2 pi k + f(x), so every conversion is
/// continuous and increasing along the orbit (nu(t) keeps counting past 2 pi).
///
/// Numerics. Kepler's equation is solved on the reduced mean anomaly |M| <= pi by a safeguarded
/// Newton iteration on f(E) = (1 - e) E + e (E - sin E) - M: both f and f' = (1 - e) + e (1 - cos E)
/// are formed without cancellation (cw/detail/trig.hpp), so E keeps full relative precision for
/// tiny M and e -> 1, where the textbook form E - e sin E - M loses all its digits. f is increasing
/// and convex on [0, pi] and the root lies in [M, min(M + e, pi)]; Newton steps leaving the bracket
/// are replaced by bisection, so the iteration cannot fail to converge. Measured (tests/cw/
/// test_kepler.cpp, long-double residuals): |E - E_exact| <= 1.3 ulp(E), float and double, for
/// e up to 0.999999 and M down to 1e-30.

#include <cmath>
#include <limits>

#include "cw/constants.hpp"
#include "cw/detail/kepler_impl.hpp"
#include "cw/detail/trig.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// Checks an eccentricity: finite and in [0, 1).
template <typename Scalar>
Error check_eccentricity(Scalar e) noexcept {
  if (!(e >= Scalar(0) && e < Scalar(1))) {  // false for NaN as well
    return {Status::kInvalidArgument, "e: eccentricity must be finite and in [0, 1)"};
  }
  return {};
}

/// Eccentric anomaly E (rad) with E - e sin E = M (Kepler's equation), same revolution as M.
template <typename Scalar>
Result<Scalar> eccentric_from_mean(Scalar mean_anomaly, Scalar e) noexcept {
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  const Error err = detail::check_angle(mean_anomaly, "M: mean anomaly must be finite (rad)");
  return detail::checked(err, err.ok() ? detail::eccentric_from_mean(mean_anomaly, e) : Scalar(0));
}

/// Mean anomaly M = E - e sin E (rad).
template <typename Scalar>
Result<Scalar> mean_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  const Error err = detail::check_angle(ecc_anomaly, "E: eccentric anomaly must be finite (rad)");
  return detail::checked(err, err.ok() ? detail::mean_from_eccentric(ecc_anomaly, e) : Scalar(0));
}

/// True anomaly nu (rad) from the eccentric anomaly E.
template <typename Scalar>
Result<Scalar> true_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  const Error err = detail::check_angle(ecc_anomaly, "E: eccentric anomaly must be finite (rad)");
  return detail::checked(err, err.ok() ? detail::true_from_eccentric(ecc_anomaly, e) : Scalar(0));
}

/// Eccentric anomaly E (rad) from the true anomaly nu.
template <typename Scalar>
Result<Scalar> eccentric_from_true(Scalar true_anomaly, Scalar e) noexcept {
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  const Error err = detail::check_angle(true_anomaly, "nu: true anomaly must be finite (rad)");
  return detail::checked(err, err.ok() ? detail::eccentric_from_true(true_anomaly, e) : Scalar(0));
}

/// True anomaly nu (rad) from the mean anomaly M.
template <typename Scalar>
Result<Scalar> true_from_mean(Scalar mean_anomaly, Scalar e) noexcept {
  const Result<Scalar> ecc = eccentric_from_mean(mean_anomaly, e);
  if (!ecc) return ecc;
  return Result<Scalar>::success(detail::true_from_eccentric(ecc.value, e));
}

/// Mean anomaly M (rad) from the true anomaly nu.
template <typename Scalar>
Result<Scalar> mean_from_true(Scalar true_anomaly, Scalar e) noexcept {
  const Result<Scalar> ecc = eccentric_from_true(true_anomaly, e);
  if (!ecc) return ecc;
  return Result<Scalar>::success(detail::mean_from_eccentric(ecc.value, e));
}

/// True anomaly (rad, revolutions counted) at time t (s, either sign) after the epoch at which a
/// chief of mean motion n (rad/s) and eccentricity e had true anomaly nu0: M(t) = M(nu0) + n t.
template <typename Scalar>
Result<Scalar> true_anomaly_at(Scalar t, MeanMotion<Scalar> mean_n, Scalar e, Scalar nu0) noexcept {
  const Scalar n = mean_n.value;
  if (const Error err = check_mean_motion(n); !err.ok()) return detail::checked(err, Scalar(0));
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  if (const Error err = detail::check_angle(nu0, "nu0: true anomaly must be finite (rad)"); !err.ok()) {
    return detail::checked(err, Scalar(0));
  }
  if (const Error err = check_time(t); !err.ok()) return detail::checked(err, Scalar(0));
  return Result<Scalar>::success(detail::true_anomaly_at(n, e, nu0, t));
}

/// Deprecated spelling (the chief first, the mean motion as a bare number), kept for one release.
template <typename Scalar>
CW_DEPRECATED("use true_anomaly_at(t, MeanMotion(n), e, nu0)")
Result<Scalar> true_anomaly_at(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  return true_anomaly_at(t, MeanMotion<Scalar>(n), e, nu0);
}

}  // namespace cw
