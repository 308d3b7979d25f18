#pragma once
/// @file collision_probability.hpp
/// Probability of collision (Pc) of a short encounter, in the encounter plane.
///
/// Frame: any Cartesian frame shared by the inputs (RSW for the CW helpers below). Relative state
/// of the secondary with respect to the primary (the sign does not matter). Units: km, km/s, km^2
/// (covariance), km (hard-body radius); any consistent length unit works for the 2D functions.
///
/// Assumptions (the "short encounter"): near the time of closest approach (TCA) the relative
/// motion is rectilinear and the velocity uncertainty negligible, so the relative position is
/// Gaussian, N(r, C) with C the combined (sum of both objects', or relative) 3x3 position
/// covariance, and a collision is the pass of the combined hard-body sphere of radius R through
/// it. Integrating the density along the relative velocity leaves the 2D integral over the
/// hard-body disk in the encounter plane (B-plane) perpendicular to the relative velocity v:
///     Pc = 1 / (2 pi sqrt(det C2)) * Int_{|p - m| <= R} exp(-p^T C2^-1 p / 2) dp,      (F)
/// m the miss vector projected on the plane, C2 = E^T C E the projected covariance, E = [e1 e2]
/// (Foster & Estes 1992, NASA JSC-25898; Chan 2008, "Spacecraft Collision Probability", ch. 3).
///
/// Foster's method evaluates (F) by quadrature. In the principal axes of C2 (sigma_x >= sigma_y,
/// miss (x_m, y_m)), with the disk parametrised by x = x_m + R sin t, |y - y_m| <= R cos t,
/// t in [-pi/2, pi/2], the integral over y is exact:
///     Pc = Int R cos t * phi((x_m + R sin t) / s_x) / s_x * P(|Z - y_m / s_y| <= R cos t / s_y) dt,
/// phi the standard normal density, Z ~ N(0, 1). The substitution removes the square-root end
/// point singularity of the chord; the remaining sharp features (the Gaussian peak, of width
/// ~ s_x / R in t, and the steps of the inner probability at R cos t = |y_m|, width ~ s_y / R) are
/// known in closed form, so the partition starts with break points there, graded geometrically
/// (ratio 8) down to the feature width, and an adaptive Gauss-Kronrod 7-15 rule
/// (detail/adaptive_gk15.hpp) refines it to a relative error estimate eps^(3/4) (1.8e-12 double,
/// 6.4e-6 float). The inner probability avoids the erf cancellation of short intervals (see
/// detail::normal_interval). Where Pc underflows (miss of ~38 sigma in double, ~13 in float) the
/// result is 0, cleanly; where the disk swallows the distribution, hbr - |m| >= k s_x with the
/// 2D tail exp(-k^2/2) = eps/8 (k = 8.73 double, 6.00 float; detail::disk_swallows), it is
/// exactly 1, the true value rounded (1 - Pc <= exp(-(hbr - |m|)^2 / (2 s_x^2)) <= eps/8).
///
/// Chan's method (Chan 1997, AAS 97-173; Chan 2008 ch. 5) replaces the ellipse by the circle of
/// equal area (the "equivalent area" transformation), after which (F) is a Rician integral with
/// the convergent series
///     Pc = exp(-v/2) sum_{m>=0} (v/2)^m / m! [1 - exp(-u/2) sum_{k=0}^m (u/2)^k / k!],
///     u = R^2 / (s_x s_y),   v = x_m^2 / s_x^2 + y_m^2 / s_y^2,                       (C)
/// i.e. Pc = P(K > M) for independent Poisson K (mean u/2) and M (mean v/2). It is exact for an
/// isotropic covariance and a good approximation when R is small against s_y; it is NOT for
/// elongated covariances with R ~ s_y (Alfano's case 5: Chan 1.7e-202, true 0.044). The terms
/// are summed in log space, so tiny results do not underflow early.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "cw/detail/collision_probability_impl.hpp"
#include "cw/detail/adaptive_gk15.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Which evaluation of the 2D encounter-plane integral (F).
enum class PcMethod {
  kFoster,  ///< adaptive quadrature of the exact 2D integral (default)
  kChan,    ///< Chan's equivalent-area series (C): approximate, see the file comment
};

/// The encounter plane at TCA: orthonormal basis (e1 along the projected miss, e2 = e3 x e1,
/// e3 along the relative velocity), the 2D miss vector (|m|, 0) and the projected covariance.
template <typename Scalar>
struct EncounterPlane {
  Vec3<Scalar> e1, e2, e3;
  Vec2<Scalar> miss;
  Mat2<Scalar> cov;
};

/// Pc of the 2D encounter-plane integral (F): miss vector and 2x2 covariance in any orthonormal
/// basis of the plane, hard-body radius hbr > 0, by Foster's quadrature or Chan's series.
template <typename Scalar>
Result<Scalar> collision_probability_2d(const Vec2<Scalar>& miss, const Mat2<Scalar>& cov,
                                        Scalar hbr, PcMethod method = PcMethod::kFoster) noexcept {
  const Error e = detail::check_2d(miss, cov, hbr);
  if (!e.ok()) return Result<Scalar>::failure(e.status, e.message);
  const detail::PrincipalMiss<Scalar> p = detail::principal_miss(miss, cov);
  if (!(p.sy > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "cov: encounter-plane covariance must be positive definite");
  }
  if (method == PcMethod::kChan) return detail::chan_principal(p, hbr);
  return Result<Scalar>::success(detail::foster_principal(p, hbr).value);
}

/// The encounter plane at TCA from the relative position r and velocity v and the combined 3x3
/// position covariance (short-encounter assumption). The component of r along v is dropped (the
/// rectilinear pass), so r need not be exactly at TCA. Fails on non-finite input, v = 0, a
/// non-symmetric or indefinite cov, or a covariance singular in the plane.
template <typename Scalar>
Result<EncounterPlane<Scalar>> encounter_plane(const Vec3<Scalar>& r, const Vec3<Scalar>& v,
                                               const Mat3<Scalar>& cov) noexcept {
  using R = Result<EncounterPlane<Scalar>>;
  if (!detail::finite_all(r.data(), 3)) {
    return R::failure(Status::kInvalidArgument, "r: relative position must be finite");
  }
  const Scalar speed = v.norm();
  if (!detail::finite_all(v.data(), 3) || !(speed > Scalar(0)) || !std::isfinite(speed)) {
    return R::failure(Status::kInvalidArgument, "v: relative velocity must be finite and non-zero");
  }
  if (!detail::finite_all(cov.data(), 9) || !detail::symmetric(cov)) {
    return R::failure(Status::kInvalidArgument, "cov: covariance must be finite and symmetric");
  }
  if (!detail::positive_semidefinite(cov)) {
    return R::failure(Status::kInvalidArgument, "cov: covariance must be positive semi-definite");
  }
  EncounterPlane<Scalar> ep;
  ep.e3 = v / speed;
  const Vec3<Scalar> m = r - ep.e3 * ep.e3.dot(r);
  const Scalar miss = m.norm();
  if (miss > Scalar(0)) {
    ep.e1 = m / miss;
  } else {  // head-on: any direction in the plane; take the axis least aligned with v
    Eigen::Index k = 0;
    ep.e3.cwiseAbs().minCoeff(&k);
    const Vec3<Scalar> axis = Vec3<Scalar>::Unit(k);
    ep.e1 = (axis - ep.e3 * ep.e3.dot(axis)).normalized();
  }
  ep.e2 = ep.e3.cross(ep.e1);
  ep.miss = Vec2<Scalar>(miss, Scalar(0));
  Eigen::Matrix<Scalar, 3, 2> basis;
  basis << ep.e1, ep.e2;
  const Mat3<Scalar> sym = (cov + cov.transpose()) / Scalar(2);
  ep.cov = basis.transpose() * sym * basis;
  const Scalar b = ep.cov(0, 1);
  ep.cov(1, 0) = b;
  if (!(ep.cov(0, 0) > Scalar(0) && ep.cov(1, 1) > Scalar(0) &&
        detail::det_sym2(ep.cov(0, 0), ep.cov(1, 1), b) > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "cov: covariance projected on the encounter plane must be positive definite");
  }
  return R::success(ep);
}

/// Pc of a short encounter: relative position r (km) and velocity v (km/s) at TCA, combined 3x3
/// position covariance cov (km^2: the sum of both objects' covariances, or the relative one),
/// combined hard-body radius hbr (km, the sum of both radii).
template <typename Scalar>
Result<Scalar> collision_probability(const Vec3<Scalar>& r, const Vec3<Scalar>& v,
                                     const Mat3<Scalar>& cov, Scalar hbr,
                                     PcMethod method = PcMethod::kFoster) noexcept {
  const Result<EncounterPlane<Scalar>> ep = encounter_plane(r, v, cov);
  if (!ep.ok()) return Result<Scalar>::failure(ep.status, ep.message);
  return collision_probability_2d(ep.value.miss, ep.value.cov, hbr, method);
}

/// Pc at a given time of closest approach of a CW relative trajectory: the relative state x0
/// (RSW, km, km/s) and its 6x6 covariance p0 at t = 0 are propagated with the CW STM to t_ca,
/// x = Phi x0 and P = Phi p0 Phi^T (exact for linear dynamics), and the short-encounter Pc is
/// evaluated with r, v = x and the position block of P.
template <typename Scalar>
Result<Scalar> collision_probability_cw(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0, Scalar t_ca,
                                        MeanMotion<Scalar> mean_n, Scalar hbr,
                                        PcMethod method = PcMethod::kFoster) noexcept {
  const Scalar n = mean_n.value;
  if (!detail::finite_all(x0.data(), 6)) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "x0: relative state must be finite");
  }
  if (!(std::isfinite(n) && n > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "n: mean motion must be finite and > 0");
  }
  if (!std::isfinite(t_ca)) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "t_ca: time of closest approach must be finite");
  }
  if (!detail::finite_all(p0.data(), 36) || !detail::symmetric(p0) ||
      !detail::positive_semidefinite(p0)) {
    return Result<Scalar>::failure(
        Status::kInvalidArgument,
        "P0: relative covariance must be finite, symmetric and positive semi-definite");
  }
  const Mat6<Scalar> phi = stm(t_ca, mean_n);
  const Vec6<Scalar> x = phi * x0;
  const Mat6<Scalar> p = phi * p0 * phi.transpose();
  return collision_probability<Scalar>(x.template head<3>(), x.template tail<3>(),
                                       p.template topLeftCorner<3, 3>(), hbr, method);
}

/// Deprecated spelling (mean motion before the time, as a bare number), kept for one release.
template <typename Scalar>
CW_DEPRECATED("use collision_probability_cw(x0, P0, tc, MeanMotion(n), hbr, method)")
Result<Scalar> collision_probability_cw(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0, Scalar n,
                                        Scalar t_ca, Scalar hbr,
                                        PcMethod method = PcMethod::kFoster) noexcept {
  return collision_probability_cw(x0, p0, t_ca, MeanMotion<Scalar>(n), hbr, method);
}

}  // namespace cw
