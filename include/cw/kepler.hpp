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
#include "cw/detail/trig.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"

namespace cw {

/// Checks an eccentricity: finite and in [0, 1).
template <typename Scalar>
Error check_eccentricity(Scalar e) noexcept {
  if (!(e >= Scalar(0) && e < Scalar(1))) {  // false for NaN as well
    return {Status::kInvalidArgument, "e: eccentricity must be finite and in [0, 1)"};
  }
  return {};
}

namespace detail {

/// x = 2 pi k + r with |r| <= pi; returns r and writes 2 pi k to `turns`.
template <typename Scalar>
Scalar reduce_angle(Scalar x, Scalar* turns) noexcept {
  const Scalar two_pi = Scalar(2 * kPi);
  const Scalar r = std::remainder(x, two_pi);
  *turns = x - r;  // k fl(2 pi): the revolutions, added back unchanged after the reduced map
  return r;
}

/// M = E - e sin E for |E| <= pi, as (1 - e) E + e (E - sin E): no cancellation as E -> 0.
template <typename Scalar>
Scalar mean_from_eccentric_reduced(Scalar ecc_anomaly, Scalar e) noexcept {
  return (Scalar(1) - e) * ecc_anomaly + e * x_minus_sin(ecc_anomaly);
}

/// Root E of E - e sin E = M for |M| <= pi, e in [0, 1) (see the file comment).
template <typename Scalar>
Scalar solve_kepler_reduced(Scalar mean_anomaly, Scalar e) noexcept {
  using std::abs;
  const Scalar m = abs(mean_anomaly);
  if (m == Scalar(0) || e == Scalar(0)) return mean_anomaly;
  const Scalar pi = Scalar(kPi);
  Scalar lo = m;
  Scalar hi = m + e < pi ? m + e : pi;
  // Starter (Danby 1987, E0 = M + 0.85 e for M in [0, pi]) clamped to the bracket.
  Scalar ecc = m + Scalar(0.85) * e;
  if (ecc > hi) ecc = hi;
  for (int iter = 0; iter < 100; ++iter) {
    const Scalar f = mean_from_eccentric_reduced(ecc, e) - m;
    if (f == Scalar(0)) break;
    if (f > Scalar(0)) {
      hi = ecc;
    } else {
      lo = ecc;
    }
    const Scalar fp = (Scalar(1) - e) + e * one_minus_cos(ecc);
    Scalar next = ecc - f / fp;
    if (!(next > lo && next < hi)) next = lo + (hi - lo) / Scalar(2);  // bisection fallback
    if (next == ecc || next == lo || next == hi) {
      ecc = next;
      break;
    }
    const Scalar step = abs(next - ecc);
    ecc = next;
    // Newton converges quadratically: once the step is at the rounding level, the next one is 0.
    if (step <= Scalar(4) * std::numeric_limits<Scalar>::epsilon() * ecc) {
      const Scalar f2 = mean_from_eccentric_reduced(ecc, e) - m;
      ecc -= f2 / ((Scalar(1) - e) + e * one_minus_cos(ecc));
      break;
    }
  }
  return mean_anomaly < Scalar(0) ? -ecc : ecc;
}

template <typename Scalar>
Scalar eccentric_from_mean(Scalar mean_anomaly, Scalar e) noexcept {
  Scalar turns;
  const Scalar r = reduce_angle(mean_anomaly, &turns);
  return turns + solve_kepler_reduced(r, e);
}

template <typename Scalar>
Scalar mean_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  Scalar turns;
  const Scalar r = reduce_angle(ecc_anomaly, &turns);
  return turns + mean_from_eccentric_reduced(r, e);
}

/// nu = 2 atan2(sqrt(1 + e) sin(E / 2), sqrt(1 - e) cos(E / 2)), same revolution as E.
template <typename Scalar>
Scalar true_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  Scalar turns;
  const Scalar r = reduce_angle(ecc_anomaly, &turns);
  const Scalar h = r / Scalar(2);
  return turns + Scalar(2) * atan2(sqrt(Scalar(1) + e) * sin(h), sqrt(Scalar(1) - e) * cos(h));
}

/// E = 2 atan2(sqrt(1 - e) sin(nu / 2), sqrt(1 + e) cos(nu / 2)), same revolution as nu.
template <typename Scalar>
Scalar eccentric_from_true(Scalar true_anomaly, Scalar e) noexcept {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  Scalar turns;
  const Scalar r = reduce_angle(true_anomaly, &turns);
  const Scalar h = r / Scalar(2);
  return turns + Scalar(2) * atan2(sqrt(Scalar(1) - e) * sin(h), sqrt(Scalar(1) + e) * cos(h));
}

template <typename Scalar>
Scalar true_anomaly_at(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  const Scalar m0 = mean_from_eccentric(eccentric_from_true(nu0, e), e);
  return true_from_eccentric(eccentric_from_mean(m0 + n * t, e), e);
}

template <typename Scalar>
Error check_angle(Scalar x, const char* message) noexcept {
  if (!std::isfinite(x)) return {Status::kInvalidArgument, message};
  return {};
}

template <typename Scalar>
Result<Scalar> checked(Error e, Scalar value) noexcept {
  if (!e.ok()) return Result<Scalar>::failure(e.status, e.message);
  return Result<Scalar>::success(value);
}

}  // namespace detail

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
Result<Scalar> true_anomaly_at(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  if (const Error err = check_mean_motion(n); !err.ok()) return detail::checked(err, Scalar(0));
  if (const Error err = check_eccentricity(e); !err.ok()) return detail::checked(err, Scalar(0));
  if (const Error err = detail::check_angle(nu0, "nu0: true anomaly must be finite (rad)"); !err.ok()) {
    return detail::checked(err, Scalar(0));
  }
  if (const Error err = check_time(t); !err.ok()) return detail::checked(err, Scalar(0));
  return Result<Scalar>::success(detail::true_anomaly_at(n, e, nu0, t));
}

}  // namespace cw
