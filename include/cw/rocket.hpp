#pragma once
/// @file rocket.hpp
/// Rocket relations of a thrust arc (dissertation ch. 3): Tsiolkovsky Delta v, specific impulse
/// <-> exhaust velocity, thrust, time to depletion, propellant used, and the log-existence
/// condition (108) of the linear-mass model.
///
/// Units: kg, s, km/s; thrust in kN (kg km/s^2 = 1000 N); Isp in s; g0 = kStandardGravity
/// (9.80665e-3 km/s^2), overridable.
///
/// Sign convention: here (as everywhere in cw) the mass flow `mdot` is the propellant flow, > 0
/// while burning, and the mass decreases as m(t) = m0 - mdot t. The dissertation writes the mass as
/// M(t) = M0 + mdot t with mdot < 0 (eq. (64)); `check_log_existence` takes *its* signed mdot, and
/// is the only function here that does.
///
/// Every function validates its inputs and returns a Result whose message names the parameter and
/// the rule, e.g. "mdot: mass flow must be finite and > 0 (kg/s)". None throws or allocates.

#include <cmath>
#include <limits>

#include "cw/constants.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

template <typename Scalar>
bool finite_positive(Scalar v) noexcept {
  using std::isfinite;
  return isfinite(v) && v > Scalar(0);
}

template <typename Scalar>
Result<Scalar> rocket_fail(const char* why) noexcept {
  return Result<Scalar>::failure(Status::kInvalidArgument, why);
}

/// `value`, or the failure `why` when it overflowed: the true result is beyond the largest Scalar.
template <typename Scalar>
Result<Scalar> representable(Scalar value, const char* why) noexcept {
  using std::isfinite;
  return isfinite(value) ? Result<Scalar>::success(value) : rocket_fail<Scalar>(why);
}

/// Which of two factors an overflowing product a b (or quotient a / (1 / b)) is due to: true for
/// a when it is the further from 1 in magnitude (|ln a| >= |ln b|), so the message names the input
/// the user gave out of range.
template <typename Scalar>
bool first_dominates(Scalar a, Scalar b) noexcept {
  using std::abs;
  using std::log;
  return abs(log(a)) >= abs(log(b));
}

}  // namespace detail

/// Checks a propellant mass flow: finite and > 0 (kg/s).
template <typename Scalar>
Error check_mass_flow(Scalar mdot) noexcept {
  if (!detail::finite_positive(mdot)) {
    return {Status::kInvalidArgument, "mdot: mass flow must be finite and > 0 (kg/s)"};
  }
  return {};
}

/// Checks an initial total mass m0 (finite, > 0) against a dry mass (finite, >= 0, < m0).
template <typename Scalar>
Error check_masses(Scalar m0, Scalar dry_mass) noexcept {
  using std::isfinite;
  if (!detail::finite_positive(m0)) {
    return {Status::kInvalidArgument, "m0: initial mass must be finite and > 0 (kg)"};
  }
  if (!(isfinite(dry_mass) && dry_mass >= Scalar(0))) {
    return {Status::kInvalidArgument, "dry_mass: must be finite and >= 0 (kg)"};
  }
  if (!(m0 > dry_mass)) {
    return {Status::kInvalidArgument, "m0: initial mass must exceed the dry mass (kg)"};
  }
  return {};
}

/// Tsiolkovsky (dissertation eq. (5)): Delta v = ve ln(m0 / m1) (km/s), for an exhaust speed
/// ve > 0 (km/s) and masses m0 >= m1 > 0 (kg). Evaluated as ve log1p((m0 - m1) / m1), which keeps
/// full relative precision when little propellant is burnt; when that ratio overflows (a subnormal
/// m1) as ve (ln m0 - ln m1), the log form, which is then exact to rounding (the logs are large).
/// A Delta v beyond the largest Scalar (huge ve) fails naming ve.
template <typename Scalar>
Result<Scalar> delta_v(Scalar ve, Scalar m0, Scalar m1) noexcept {
  using std::log1p;
  if (!detail::finite_positive(ve)) {
    return detail::rocket_fail<Scalar>("ve: exhaust speed must be finite and > 0 (km/s)");
  }
  if (!detail::finite_positive(m0)) {
    return detail::rocket_fail<Scalar>("m0: initial mass must be finite and > 0 (kg)");
  }
  if (!detail::finite_positive(m1)) {
    return detail::rocket_fail<Scalar>("m1: final mass must be finite and > 0 (kg)");
  }
  if (m1 > m0) {
    return detail::rocket_fail<Scalar>("m1: final mass must not exceed the initial mass m0 (kg)");
  }
  using std::isfinite;
  using std::log;
  const Scalar ratio = (m0 - m1) / m1;
  const Scalar ln_ratio = isfinite(ratio) ? log1p(ratio) : log(m0) - log(m1);
  const Scalar dv = ve * ln_ratio;
  if (!isfinite(dv)) {
    return detail::rocket_fail<Scalar>("ve: too large: Delta v = ve ln(m0 / m1) overflows (km/s)");
  }
  return Result<Scalar>::success(dv);
}

/// Vector form (dissertation eq. (112), per component): Delta v = ve ln(m0 / m1) for a fixed
/// exhaust-velocity vector ve (km/s, finite, non-zero). This is the velocity change of the relative
/// state for a thrusting chief (the thrusting vehicle itself changes by minus this).
template <typename Scalar>
Result<Vec3<Scalar>> delta_v(const Vec3<Scalar>& ve, Scalar m0, Scalar m1) noexcept {
  using R = Result<Vec3<Scalar>>;
  if (!ve.allFinite() || !(ve.cwiseAbs().maxCoeff() > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "ve: exhaust velocity must be finite and non-zero (km/s)");
  }
  const Result<Scalar> f = delta_v(Scalar(1), m0, m1);
  if (!f) return R::failure(f.status, f.message);
  return R::success(ve * f.value);
}

/// Exhaust speed from the specific impulse (dissertation eq. (7)): ve = Isp g0 (km/s). Beyond the
/// largest Scalar it fails naming isp or g0, whichever is further from 1 (first_dominates).
template <typename Scalar>
Result<Scalar> exhaust_velocity_from_isp(Scalar isp, Scalar g0 = Scalar(kStandardGravity)) noexcept {
  if (!detail::finite_positive(isp)) {
    return detail::rocket_fail<Scalar>("isp: specific impulse must be finite and > 0 (s)");
  }
  if (!detail::finite_positive(g0)) {
    return detail::rocket_fail<Scalar>("g0: standard gravity must be finite and > 0 (km/s^2)");
  }
  return detail::representable(isp * g0, detail::first_dominates(isp, g0)
                                             ? "isp: too large: ve = Isp g0 overflows (s)"
                                             : "g0: too large: ve = Isp g0 overflows (km/s^2)");
}

/// Specific impulse from the exhaust speed: Isp = ve / g0 (s); an overflow names ve or g0 as above.
template <typename Scalar>
Result<Scalar> isp_from_exhaust_velocity(Scalar ve, Scalar g0 = Scalar(kStandardGravity)) noexcept {
  if (!detail::finite_positive(ve)) {
    return detail::rocket_fail<Scalar>("ve: exhaust speed must be finite and > 0 (km/s)");
  }
  if (!detail::finite_positive(g0)) {
    return detail::rocket_fail<Scalar>("g0: standard gravity must be finite and > 0 (km/s^2)");
  }
  return detail::representable(ve / g0, detail::first_dominates(ve, g0)
                                             ? "ve: too large: Isp = ve / g0 overflows (km/s)"
                                             : "g0: too small: Isp = ve / g0 overflows (km/s^2)");
}

/// Thrust (dissertation eq. (6)): T = mdot ve, in kN for mdot in kg/s and ve in km/s.
template <typename Scalar>
Result<Scalar> thrust(Scalar mdot, Scalar ve) noexcept {
  if (const Error e = check_mass_flow(mdot); !e.ok()) return detail::rocket_fail<Scalar>(e.message);
  if (!detail::finite_positive(ve)) {
    return detail::rocket_fail<Scalar>("ve: exhaust speed must be finite and > 0 (km/s)");
  }
  return detail::representable(mdot * ve, "mdot, ve: too large: the thrust mdot ve overflows");
}

/// Time to depletion (burnout) of a linear-mass burn: (m0 - dry_mass) / mdot (s). Beyond the
/// largest Scalar (a huge m0 or a tiny mdot) it fails naming the input further out of range.
/// dry_mass = 0 gives the time at which the linear model's mass (and its log) vanishes.
template <typename Scalar>
Result<Scalar> time_to_depletion(Scalar m0, Scalar dry_mass, Scalar mdot) noexcept {
  if (const Error e = check_masses(m0, dry_mass); !e.ok()) return detail::rocket_fail<Scalar>(e.message);
  if (const Error e = check_mass_flow(mdot); !e.ok()) return detail::rocket_fail<Scalar>(e.message);
  const Scalar budget = m0 - dry_mass;
  return detail::representable(budget / mdot,
                               detail::first_dominates(budget, mdot)
                                   ? "m0: too large: the time to depletion (m0 - dry_mass) / mdot overflows (kg)"
                                   : "mdot: too small: the time to depletion overflows (kg/s)");
}

/// Propellant used (kg) by a burn of the given duration (s, >= 0, +inf allowed: to depletion),
/// capped at burnout: min(mdot duration, m0 - dry_mass). Compared as masses, not as times, so a
/// time to depletion that overflows (subnormal mdot) does not matter: the answer is a mass.
template <typename Scalar>
Result<Scalar> propellant_used(Scalar m0, Scalar dry_mass, Scalar mdot, Scalar duration) noexcept {
  using std::isnan;
  if (const Error e = check_masses(m0, dry_mass); !e.ok()) return detail::rocket_fail<Scalar>(e.message);
  if (const Error e = check_mass_flow(mdot); !e.ok()) return detail::rocket_fail<Scalar>(e.message);
  if (isnan(duration) || duration < Scalar(0)) {
    return detail::rocket_fail<Scalar>("duration: must be >= 0 (s); +inf burns to depletion");
  }
  const Scalar budget = m0 - dry_mass;
  const Scalar burnt = mdot * duration;  // inf for duration = inf or on overflow: capped
  return Result<Scalar>::success(burnt < budget ? burnt : budget);
}

/// The dissertation's log-existence condition (108) for its linear-mass solution: the mass
/// M(t) = M0 + mdot t must stay > 0 for the burn of length t, since the solution contains
/// ln M(t). Note the sign convention: this takes the dissertation's *signed* mdot = dM/dt, which is
/// < 0 while burning (any finite value is accepted; mdot >= 0 satisfies (108) for every t >= 0).
/// The condition is necessary, not sufficient, for a physical burn: the burn must also stop at the
/// dry mass (see cw/burn.hpp), which the dissertation did not do.
/// @param M0    total mass at the arc start (kg), finite and > 0
/// @param mdot  dissertation's dM/dt (kg/s), finite, < 0 when burning
/// @param t     burn duration (s), finite and >= 0
template <typename Scalar>
Error check_log_existence(Scalar M0, Scalar mdot, Scalar t) noexcept {
  using std::fma;
  using std::isfinite;
  if (!detail::finite_positive(M0)) {
    return {Status::kInvalidArgument, "M0: initial mass must be finite and > 0 (kg)"};
  }
  if (!isfinite(mdot)) {
    return {Status::kInvalidArgument,
            "mdot: mass rate dM/dt must be finite (kg/s; < 0 while burning, dissertation sign)"};
  }
  if (!(isfinite(t) && t >= Scalar(0))) {
    return {Status::kInvalidArgument, "t: burn duration must be finite and >= 0 (s)"};
  }
  if (!(fma(mdot, t, M0) > Scalar(0))) {
    return {Status::kInvalidArgument,
            "t: the mass M0 + mdot t must stay > 0 over the burn (dissertation eq. (108), "
            "mdot < 0): the burn would exhaust the whole mass"};
  }
  return {};
}

}  // namespace cw
