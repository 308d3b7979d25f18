#pragma once
/// @file inertial.hpp
/// Relative RSW states <-> geocentric inertial states (dissertation sec. 6.2.1, eqs. (113)-(119)).
///
/// The chief moves on a circular orbit of radius a, inclination i, right ascension of the
/// ascending node raan, argument of latitude u(t) = u0 + n t, n = sqrt(mu / a^3). Its RSW axes in
/// the inertial frame are the columns of C = [R S W]:
///   R = (cos raan cos u - sin raan sin u cos i, sin raan cos u + cos raan sin u cos i, sin u sin i),
///   S = dR/du,  W = (sin raan sin i, -cos raan sin i, cos i).
/// Position: r_deputy = r_chief + C rho (113). Velocity (exact, with the transport term of the
/// rotating frame, omega = n W): v_deputy = v_chief + C (rho' + omega x rho), omega x rho in RSW
/// components = n (-rho_y, rho_x, 0). The dissertation's (118)-(119) are the equatorial case
/// i = raan = 0, u0 = Phi0 = 0, with its CW1960 frame: X = (R_v + y) cos Phi + x sin Phi,
/// Y = (R_v + y) sin Phi - x cos Phi (its x = -rho_S, y = rho_R).
///
/// `relative_state_from_inertial` is the exact nonlinear conversion for any chief state (real
/// ephemerides): R = r_c / |r_c|, W = h / |h| with h = r_c x v_c, S = W x R, and the frame's
/// angular velocity omega = h / |r_c|^2 along W (exact for a chief whose acceleration lies in its
/// orbital plane, e.g. two-body motion).
///
/// Units: km, s, km/s, rad (angles here in radians); mu in km^3/s^2.

#include <Eigen/Geometry>
#include <cmath>

#include "cw/constants.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// The chief's circular orbit.
template <typename Scalar>
struct CircularOrbit {
  Scalar a = Scalar(0);     ///< radius (km)
  Scalar inc = Scalar(0);   ///< inclination (rad)
  Scalar raan = Scalar(0);  ///< right ascension of the ascending node (rad)
  Scalar u0 = Scalar(0);    ///< argument of latitude at t = 0 (rad); the dissertation's Phi0
  Scalar mu = Scalar(kMuEarth);
};

/// Inertial states of both objects at one time (km, km/s).
template <typename Scalar>
struct InertialPair {
  Vec6<Scalar> chief;
  Vec6<Scalar> deputy;
};

namespace detail {

template <typename Scalar>
Error check_circular_orbit(const CircularOrbit<Scalar>& o) noexcept {
  if (!(std::isfinite(o.a) && o.a > Scalar(0))) {
    return {Status::kInvalidArgument, "a: chief orbit radius must be finite and > 0 (km)"};
  }
  if (!(std::isfinite(o.inc) && std::isfinite(o.raan) && std::isfinite(o.u0))) {
    return {Status::kInvalidArgument, "inc, raan, u0: chief orbit angles must be finite (rad)"};
  }
  if (!(std::isfinite(o.mu) && o.mu > Scalar(0))) {
    return {Status::kInvalidArgument, "mu: gravitational parameter must be finite and > 0 (km^3/s^2)"};
  }
  return {};
}

/// The chief's mean motion (checked: a tiny a overflows it) and a phase n t that is finite.
template <typename Scalar>
Result<Scalar> chief_mean_motion(const CircularOrbit<Scalar>& o, Scalar t) noexcept {
  const Result<Scalar> n = mean_motion(o.a, o.mu);
  if (n && !std::isfinite(n.value * t)) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "t: too large: the chief's phase n t overflows (s)");
  }
  return n;
}

/// C = [R S W] of the circular chief at argument of latitude u.
template <typename Scalar>
Mat3<Scalar> rsw_axes(Scalar inc, Scalar raan, Scalar u) noexcept {
  using std::cos;
  using std::sin;
  const Scalar cO = cos(raan), sO = sin(raan), ci = cos(inc), si = sin(inc), cu = cos(u), su = sin(u);
  Mat3<Scalar> c;
  c.col(0) << cO * cu - sO * su * ci, sO * cu + cO * su * ci, su * si;
  c.col(1) << -cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si;
  c.col(2) << sO * si, -cO * si, ci;
  return c;
}

}  // namespace detail

/// Inertial states of the chief and of the deputy (relative state `rel`, RSW) at time t (s).
template <typename Scalar>
Result<InertialPair<Scalar>> inertial_from_relative(const Vec6<Scalar>& rel, Scalar t,
                                                    const CircularOrbit<Scalar>& orbit) noexcept {
  using R = Result<InertialPair<Scalar>>;
  if (const Error e = detail::check_circular_orbit(orbit); !e.ok()) return R::failure(e.status, e.message);
  if (!rel.allFinite()) return R::failure(Status::kInvalidArgument, "rel: relative state must be finite");
  if (!std::isfinite(t)) return R::failure(Status::kInvalidArgument, "t: time must be finite (s)");
  const Result<Scalar> n_r = detail::chief_mean_motion(orbit, t);
  if (!n_r) return R::failure(n_r.status, n_r.message);
  const Scalar n = n_r.value;
  const Mat3<Scalar> c = detail::rsw_axes(orbit.inc, orbit.raan, orbit.u0 + n * t);
  InertialPair<Scalar> out;
  out.chief << orbit.a * c.col(0), (orbit.a * n) * c.col(1);
  const Vec3<Scalar> rho = rel.template head<3>();
  const Vec3<Scalar> rho_dot = rel.template tail<3>();
  const Vec3<Scalar> transport(-n * rho(1), n * rho(0), Scalar(0));  // omega x rho, omega = n W
  out.deputy << out.chief.template head<3>() + c * rho,
      out.chief.template tail<3>() + c * (rho_dot + transport);
  if (!(out.chief.allFinite() && out.deputy.allFinite())) {
    return R::failure(Status::kInvalidArgument,
                      "rel: too large: the inertial state overflows (km, km/s)");
  }
  return R::success(out);
}

/// Relative RSW state of the deputy at time t from its inertial state, the chief being on `orbit`
/// (the inverse of inertial_from_relative).
template <typename Scalar>
Result<Vec6<Scalar>> relative_from_inertial(const Vec6<Scalar>& deputy, Scalar t,
                                            const CircularOrbit<Scalar>& orbit) noexcept {
  using R = Result<Vec6<Scalar>>;
  if (const Error e = detail::check_circular_orbit(orbit); !e.ok()) return R::failure(e.status, e.message);
  if (!deputy.allFinite()) return R::failure(Status::kInvalidArgument, "deputy: inertial state must be finite");
  if (!std::isfinite(t)) return R::failure(Status::kInvalidArgument, "t: time must be finite (s)");
  const Result<Scalar> n_r = detail::chief_mean_motion(orbit, t);
  if (!n_r) return R::failure(n_r.status, n_r.message);
  const Scalar n = n_r.value;
  const Mat3<Scalar> c = detail::rsw_axes(orbit.inc, orbit.raan, orbit.u0 + n * t);
  const Vec3<Scalar> rho = c.transpose() * (deputy.template head<3>() - orbit.a * c.col(0));
  const Vec3<Scalar> dv = c.transpose() * (deputy.template tail<3>() - (orbit.a * n) * c.col(1));
  Vec6<Scalar> rel;
  rel << rho, dv(0) + n * rho(1), dv(1) - n * rho(0), dv(2);
  if (!rel.allFinite()) {
    return R::failure(Status::kInvalidArgument,
                      "deputy: too large: the relative state overflows (km, km/s)");
  }
  return R::success(rel);
}

// Deprecated spellings (the orbit before the time), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use inertial_from_relative(rel, t, orbit)")
Result<InertialPair<Scalar>> inertial_from_relative(const Vec6<Scalar>& rel,
                                                    const CircularOrbit<Scalar>& orbit,
                                                    Scalar t) noexcept {
  return inertial_from_relative(rel, t, orbit);
}
template <typename Scalar>
CW_DEPRECATED("use relative_from_inertial(deputy, t, orbit)")
Result<Vec6<Scalar>> relative_from_inertial(const Vec6<Scalar>& deputy,
                                            const CircularOrbit<Scalar>& orbit, Scalar t) noexcept {
  return relative_from_inertial(deputy, t, orbit);
}

namespace detail {

/// The exact RSW axes of a chief given by its inertial state (columns R, S, W) and the frame's
/// rotation rate |h| / r^2 (along W); fails when r = 0 or r is parallel to v.
template <typename Scalar>
struct ChiefFrame {
  Mat3<Scalar> axes = Mat3<Scalar>::Identity();
  Scalar rate = Scalar(0);
};

/// r and v are scaled by their largest component first (the axes do not depend on the scale and
/// rate = (|r' x v'| / |r'|^2) (sv / sr)), so no square overflows or underflows for any finite
/// state; a rate beyond the range of Scalar is +inf or 0, as the true value rounds.
template <typename Scalar>
Result<ChiefFrame<Scalar>> chief_rsw_frame(const Vec6<Scalar>& chief) noexcept {
  const Scalar sr = chief.template head<3>().cwiseAbs().maxCoeff();
  const Scalar sv = chief.template tail<3>().cwiseAbs().maxCoeff();
  if (!(sr > Scalar(0) && sv > Scalar(0))) {
    return Result<ChiefFrame<Scalar>>::failure(
        Status::kInvalidArgument,
        "chief: position and velocity must be non-zero and not parallel (no RSW frame)");
  }
  const Vec3<Scalar> rc = chief.template head<3>() / sr, vc = chief.template tail<3>() / sv;
  const Vec3<Scalar> h = rc.cross(vc);
  const Scalar r2 = rc.squaredNorm(), hn = h.norm();
  if (!(r2 > Scalar(0) && hn > Scalar(0))) {
    return Result<ChiefFrame<Scalar>>::failure(
        Status::kInvalidArgument,
        "chief: position and velocity must be non-zero and not parallel (no RSW frame)");
  }
  ChiefFrame<Scalar> f;
  f.axes.col(0) = rc / std::sqrt(r2);
  f.axes.col(2) = h / hn;
  f.axes.col(1) = f.axes.col(2).cross(f.axes.col(0));
  f.rate = hn / r2 * (sv / sr);
  return Result<ChiefFrame<Scalar>>::success(f);
}

}  // namespace detail

/// Exact nonlinear relative state (RSW of the chief, km and km/s) of `deputy` with respect to
/// `chief`, both inertial [r; v] (file comment). Fails when the chief's angular momentum vanishes.
template <typename Scalar>
Result<Vec6<Scalar>> relative_state_from_inertial(const Vec6<Scalar>& chief,
                                                  const Vec6<Scalar>& deputy) noexcept {
  using R = Result<Vec6<Scalar>>;
  if (!chief.allFinite()) return R::failure(Status::kInvalidArgument, "chief: inertial state must be finite");
  if (!deputy.allFinite()) return R::failure(Status::kInvalidArgument, "deputy: inertial state must be finite");
  const Vec3<Scalar> rc = chief.template head<3>(), vc = chief.template tail<3>();
  const auto frame = detail::chief_rsw_frame(chief);
  if (!frame) return R::failure(frame.status, frame.message);
  const Mat3<Scalar>& c = frame.value.axes;
  const Scalar w = frame.value.rate;
  const Vec3<Scalar> rho = c.transpose() * (deputy.template head<3>() - rc);
  const Vec3<Scalar> dv = c.transpose() * (deputy.template tail<3>() - vc);
  Vec6<Scalar> rel;
  rel << rho, dv(0) + w * rho(1), dv(1) - w * rho(0), dv(2);
  if (!rel.allFinite()) {
    return R::failure(Status::kInvalidArgument,
                      "chief, deputy: the relative state overflows (|value| above the largest Scalar)");
  }
  return R::success(rel);
}

/// The inverse: the deputy's inertial state from the chief's inertial state and the relative RSW
/// state (same exact frame and angular velocity).
template <typename Scalar>
Result<Vec6<Scalar>> inertial_state_from_relative(const Vec6<Scalar>& chief,
                                                  const Vec6<Scalar>& rel) noexcept {
  using R = Result<Vec6<Scalar>>;
  if (!chief.allFinite()) return R::failure(Status::kInvalidArgument, "chief: inertial state must be finite");
  if (!rel.allFinite()) return R::failure(Status::kInvalidArgument, "rel: relative state must be finite");
  const Vec3<Scalar> rc = chief.template head<3>(), vc = chief.template tail<3>();
  const auto frame = detail::chief_rsw_frame(chief);
  if (!frame) return R::failure(frame.status, frame.message);
  const Mat3<Scalar>& c = frame.value.axes;
  const Scalar w = frame.value.rate;
  const Vec3<Scalar> rho = rel.template head<3>();
  const Vec3<Scalar> transport(-w * rho(1), w * rho(0), Scalar(0));
  Vec6<Scalar> out;
  out << rc + c * rho, vc + c * (rel.template tail<3>() + transport);
  if (!out.allFinite()) {
    return R::failure(Status::kInvalidArgument,
                      "chief, rel: the deputy state overflows (|value| above the largest Scalar)");
  }
  return R::success(out);
}

}  // namespace cw
