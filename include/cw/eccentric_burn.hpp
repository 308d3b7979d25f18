#pragma once
/// @file eccentric_burn.hpp
/// Finite linear-mass burn about an elliptic (Keplerian) chief: the Duhamel integral of the
/// Yamanaka-Ankersen state-transition matrix (cw/yamanaka_ankersen.hpp).
///
/// Frame: RSW of the chief (rotating with its true anomaly). State order [x, y, z, vx, vy, vz]
/// (deputy minus chief), velocities relative to the rotating frame. Units: km, s, kg, km/s; mean
/// motion n in rad/s, true anomaly nu0 (rad) of the chief at the burn start, eccentricity e in
/// [0, 1). Time t is measured from the burn start.
///
/// Model (the variable-mass thrust of cw/linear_mass.hpp about an eccentric chief): the thrusting
/// vehicle's mass is m(tau) = m0 - mdot tau over the burn 0 <= tau <= d, the exhaust velocity ve
/// is fixed in RSW, and the acceleration of the relative state is a(tau) = ve mdot / m(tau) per
/// unit of the signed exhaust vector (sgn ve, sgn = +1 when the chief thrusts). The thrust part
/// of the state at t (the burn cut at t when t < d) is
///   x_p(t) = M(t) ve,   M(t) = int_0^min(t, d) Phi_YA(t, tau) B mdot / m(tau) dtau,        (1)
/// B = [0; I], Phi_YA(t, tau) = ya_stm(t - tau) about the chief's true anomaly nu(tau) at tau
/// (Kepler's equation from nu0). At e = 0 Phi_YA is the CW matrix and (1) is the closed form of
/// cw/linear_mass.hpp.
///
/// Quadrature: the integrand is analytic in tau (Phi_YA is, and 1/m(tau) has its pole at m0/mdot,
/// outside the burn), so Gauss-Kronrod (7-15) on panels of <= 0.5 rad of phase with QAG bisection
/// (detail/eccentric_burn_impl.hpp) converges at the first level except near a pole close to the
/// burn end (a burn down to a small dry-mass fraction), where it bisects. The closed forms of the
/// circular case do not carry over: the Tschauner-Hempel kernels multiply 1/(m0 - mdot tau) by
/// functions of nu(tau), which has no closed form in tau for e > 0.
/// Accuracy (tests/cw/test_eccentric_burn.cpp): against a long-double RK4 integration of the
/// linearized elliptic equations of motion with the falling mass (independent of the STM and of
/// Kepler's equation), and against the CW closed form at e = 0.
///
/// Computed in double for float and double Scalar (float results are the double results rounded),
/// noexcept, no heap. Fails with kIntegratorFailure (message naming duration) when the quadrature
/// does not reach its tolerance within its interval budget.

#include <cmath>
#include <type_traits>

#include "cw/detail/collision_impl.hpp"
#include "cw/detail/eccentric_burn_impl.hpp"
#include "cw/kepler.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace cw {

namespace detail {

/// Checks of the burn and the evaluation time (chief checked by check_eccentric_chief).
inline Error check_eccentric_burn(double n, double t, double d, double m0, double mdot) noexcept {
  constexpr Status kBad = Status::kInvalidArgument;
  if (!(std::isfinite(t) && t >= 0.0)) return {kBad, "t: time since the burn start must be finite and >= 0 (s)"};
  if (!(n * t <= kMaxArcPhase)) return {kBad, "t: n t must be <= 1e5 rad"};
  if (!(std::isfinite(d) && d >= 0.0)) return {kBad, "duration: burn duration must be finite and >= 0 (s)"};
  if (!(std::isfinite(m0) && m0 > 0.0)) return {kBad, "m0: mass at the burn start must be finite and > 0 (kg)"};
  if (!(std::isfinite(mdot) && mdot >= 0.0)) return {kBad, "mdot: mass flow must be finite and >= 0 (kg/s)"};
  if (!(mdot * d < m0)) return {kBad, "mdot: the burn must end with mass left (mdot duration < m0)"};
  return {};
}

}  // namespace detail

namespace detail {

/// eccentric_burn_response in double, checked.
template <typename Scalar>
Result<Mat63e> checked_eccentric_burn(Scalar t, MeanMotion<Scalar> n, Scalar e, Scalar nu0,
                                      Scalar duration, Scalar m0, Scalar mdot) noexcept {
  using R = Result<Mat63e>;
  if (const Error err = check_eccentric_chief(n.value, e, nu0); !err.ok()) {
    return R::failure(err.status, err.message);
  }
  if (const Error err = check_eccentric_burn(double(n.value), double(t), double(duration),
                                             double(m0), double(mdot));
      !err.ok()) {
    return R::failure(err.status, err.message);
  }
  const MatrixQuadrature q = eccentric_burn_matrix(double(n.value), double(e), double(nu0),
                                                   double(duration), double(m0), double(mdot),
                                                   double(t));
  if (!q.converged) {
    return R::failure(Status::kIntegratorFailure,
                      "duration: the burn-response quadrature did not converge (burn ending too "
                      "close to zero mass?)");
  }
  return R::success(q.value);
}

}  // namespace detail

/// M(t) of eq. (1) (6x3; km per km/s in the position rows, dimensionless in the velocity rows):
/// the thrust part of the relative state t s after the start of a burn of `duration` s with mass
/// m0 (kg) at its start and flow mdot (kg/s), per unit signed exhaust vector, about a chief of
/// mean motion n, eccentricity e and true anomaly nu0 at the burn start.
template <typename Scalar>
Result<Eigen::Matrix<Scalar, 6, 3>> eccentric_burn_response(Scalar t, MeanMotion<Scalar> n, Scalar e,
                                                            Scalar nu0, Scalar duration, Scalar m0,
                                                            Scalar mdot) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::eccentric_burn_response: Scalar must be float or double");
  using R = Result<Eigen::Matrix<Scalar, 6, 3>>;
  const Result<detail::Mat63e> m = detail::checked_eccentric_burn(t, n, e, nu0, duration, m0, mdot);
  if (!m) return R::failure(m.status, m.message);
  return R::success(m.value.template cast<Scalar>());
}

/// State t s after the burn start: Phi_YA(t) x0 + M(t) accel_dir_ve (accel_dir_ve = sgn ve,
/// km/s, RSW; sgn = +1 when the chief thrusts, as cw::linear_mass_propagate).
template <typename Scalar>
Result<Vec6<Scalar>> eccentric_linear_mass_propagate(const Vec6<Scalar>& x0, Scalar t,
                                                     MeanMotion<Scalar> n, Scalar e, Scalar nu0,
                                                     Scalar duration, Scalar m0, Scalar mdot,
                                                     const Vec3<Scalar>& accel_dir_ve) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::eccentric_linear_mass_propagate: Scalar must be float or double");
  using R = Result<Vec6<Scalar>>;
  if (!(x0.allFinite() && accel_dir_ve.allFinite())) {
    return R::failure(Status::kInvalidArgument, "x0, ve: relative state and exhaust vector must be finite");
  }
  const Result<detail::Mat63e> m = detail::checked_eccentric_burn(t, n, e, nu0, duration, m0, mdot);
  if (!m) return R::failure(m.status, m.message);
  const Mat6<double> phi = detail::ya_stm(double(n.value), double(e), double(nu0), double(t));
  const Vec6<double> x = phi * x0.template cast<double>() + m.value * accel_dir_ve.template cast<double>();
  return R::success(x.template cast<Scalar>());
}

}  // namespace cw
