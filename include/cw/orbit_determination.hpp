#pragma once
/// @file orbit_determination.hpp
/// Orbit determination for the debris of the evasive-maneuver study (dissertation sec. 6.2.1,
/// Figs 19, 25-27): the Gibbs method (velocity at r2 from three geocentric positions, Curtis 2013,
/// Algorithm 5.1) and the classical orbital elements from (r, v) (Curtis Algorithm 4.2), with
/// every angle in its correct quadrant (atan2), unlike the dissertation, which printed bare arccos
/// principal values (see `principal_value`).
///
/// Units: km, s, km/s, rad; mu in km^3/s^2 (default Earth).
///
/// Conventions of the elements (inertial frame X, Y, Z; node vector N = Z x h):
///  - i in [0, pi]; raan, argp, nu in [0, 2 pi).
///  - Equatorial orbit (|N| <= tol |h|, i = 0 or pi): the node is undefined; raan = 0 and argp is
///    the longitude of periapsis measured from X (in the sense of the motion).
///  - Circular orbit (e <= tol): periapsis is undefined; argp = 0 and nu is the argument of
///    latitude (from the node; from X when also equatorial: the true longitude).
///  - a = 1 / (2 / r - v^2 / mu): negative for a hyperbola, infinite for a parabola. The flags tell
///    which convention applied.

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "cw/constants.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// Knobs of the Gibbs degeneracy tests.
template <typename Scalar>
struct GibbsOptions {
  /// Largest accepted |gibbs_coplanarity(r1, r2, r3)|: the three positions must be coplanar with
  /// the centre. Exact conic points give ~eps; positions printed to 5 significant digits carry a
  /// relative rounding error up to 5e-5 per coordinate, and Curtis (2013) Example 5.1 as printed
  /// measures 6.1e-6, so the default 1e-4 accepts textbook data and still refuses positions that
  /// are off their plane by 1e-3 of their size.
  Scalar coplanar_tol = Scalar(1e-4);
};

/// Coplanarity of three positions with the centre: u_r1 . (r2 x r3) / |r2 x r3|, the sine of the
/// angle between r1 and the plane of r2, r3 (signed; 0 for points of one orbit). Fails when a
/// position is zero or not finite, or when r2 and r3 are parallel (no plane). It does not depend on
/// the length of each position, so each is scaled by its largest component first (no overflow).
template <typename Scalar>
Result<Scalar> gibbs_coplanarity(const Vec3<Scalar>& p1, const Vec3<Scalar>& p2,
                                 const Vec3<Scalar>& p3) noexcept {
  using R = Result<Scalar>;
  if (!(p1.allFinite() && p2.allFinite() && p3.allFinite())) {
    return R::failure(Status::kInvalidArgument, "r1, r2, r3: positions must be finite (km)");
  }
  const Scalar s1 = p1.cwiseAbs().maxCoeff(), s2 = p2.cwiseAbs().maxCoeff(), s3 = p3.cwiseAbs().maxCoeff();
  if (!(s1 > Scalar(0) && s2 > Scalar(0) && s3 > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "r1, r2, r3: positions must be non-zero (km)");
  }
  const Vec3<Scalar> r1 = p1 / s1, r2 = p2 / s2, r3 = p3 / s3;
  const Scalar n1 = r1.norm();
  const Vec3<Scalar> c23 = r2.cross(r3);
  const Scalar c23n = c23.norm();
  if (!(c23n > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "r2, r3: positions are parallel (no orbital plane)");
  }
  return R::success(r1.dot(c23) / (n1 * c23n));
}

/// Gibbs method: velocity at r2 (km/s) from three positions of one conic (km).
/// N = r1 (r2 x r3) + r2 (r3 x r1) + r3 (r1 x r2),  D = r1 x r2 + r2 x r3 + r3 x r1,
/// S = r1 (r2 - r3) + r2 (r3 - r1) + r3 (r1 - r2),  v2 = sqrt(mu / (N D)) (D x r2 / r2 + S).
/// Fails when the positions are not coplanar with the centre (|gibbs_coplanarity| above
/// opt.coplanar_tol: rounded data within it are accepted), are collinear or coincide
/// (D = 0), or do not lie on one conic about the centre (N . D <= 0).
template <typename Scalar>
Result<Vec3<Scalar>> gibbs(const Vec3<Scalar>& r1, const Vec3<Scalar>& r2, const Vec3<Scalar>& r3,
                           Scalar mu = Scalar(kMuEarth),
                           const GibbsOptions<Scalar>& opt = {}) noexcept {
  using R = Result<Vec3<Scalar>>;
  using std::abs;
  using std::sqrt;
  if (!(r1.allFinite() && r2.allFinite() && r3.allFinite())) {
    return R::failure(Status::kInvalidArgument, "r1, r2, r3: positions must be finite (km)");
  }
  if (!(std::isfinite(mu) && mu > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "mu: gravitational parameter must be finite and > 0 (km^3/s^2)");
  }
  const auto coplanarity = gibbs_coplanarity(r1, r2, r3);
  if (!coplanarity) return R::failure(coplanarity.status, coplanarity.message);
  if (!(abs(coplanarity.value) <= opt.coplanar_tol)) {
    return R::failure(Status::kInvalidArgument,
                      "r1, r2, r3: positions are not coplanar with the centre (not one orbit)");
  }
  // stableNorm: |r|^2 underflows for a subnormal position (|(5e-324, 0, 0)| would be 0).
  const Scalar n1 = r1.stableNorm(), n2 = r2.stableNorm(), n3 = r3.stableNorm();
  const Vec3<Scalar> c12 = r1.cross(r2), c23 = r2.cross(r3), c31 = r3.cross(r1);
  const Vec3<Scalar> nvec = n1 * c23 + n2 * c31 + n3 * c12;
  const Vec3<Scalar> dvec = c12 + c23 + c31;
  if (!(dvec.norm() > Scalar(0)) || !(nvec.dot(dvec) > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "r1, r2, r3: positions are collinear or do not lie on one conic about the centre");
  }
  const Vec3<Scalar> svec = r1 * (n2 - n3) + r2 * (n3 - n1) + r3 * (n1 - n2);
  // sqrt(mu / (N D)) as a quotient of square roots of stable norms: N D (and |N|^2) under- or
  // overflow for a position near the centre (r3 = 5e-324 km: |N| ~ 5e-316, N D ~ 2e-308,
  // mu / (N D) = inf) while v2 fits.
  const Scalar scale = sqrt(mu) / (sqrt(nvec.stableNorm()) * sqrt(dvec.stableNorm()));
  const Vec3<Scalar> v2 = scale * (dvec.cross(r2) / n2 + svec);
  if (!v2.allFinite()) {
    return R::failure(Status::kInvalidArgument,
                      "r1, r2, r3: the velocity at r2 overflows (a position too close to the centre)");
  }
  return R::success(v2);
}

/// Classical orbital elements (angles in rad).
template <typename Scalar>
struct OrbitalElements {
  Scalar a = Scalar(0);     ///< semi-major axis (km); < 0 hyperbola, inf parabola
  Scalar e = Scalar(0);     ///< eccentricity
  Scalar inc = Scalar(0);   ///< inclination, [0, pi]
  Scalar raan = Scalar(0);  ///< right ascension of the ascending node, [0, 2 pi)
  Scalar argp = Scalar(0);  ///< argument of periapsis, [0, 2 pi)
  Scalar nu = Scalar(0);    ///< true anomaly, [0, 2 pi)
  Scalar p = Scalar(0);     ///< semi-latus rectum h^2 / mu (km)
  bool equatorial = false;  ///< raan set to 0, argp measured from X
  bool circular = false;    ///< argp set to 0, nu measured from the node (or X)
};

namespace detail {
template <typename Scalar>
Scalar wrap_two_pi(Scalar x) noexcept {
  const Scalar two_pi = Scalar(2 * kPi);
  Scalar y = std::fmod(x, two_pi);
  if (y < Scalar(0)) y += two_pi;
  if (y >= two_pi) y -= two_pi;
  return y;
}
}  // namespace detail

/// Elements from the inertial state (r, v) (file comment for the conventions). `tol` is the
/// relative threshold of the circular / equatorial tests (|e| <= tol, |N| <= tol |h|).
template <typename Scalar>
Result<OrbitalElements<Scalar>> orbital_elements(
    const Vec3<Scalar>& r, const Vec3<Scalar>& v, Scalar mu = Scalar(kMuEarth),
    Scalar tol = Scalar(1e3) * std::numeric_limits<Scalar>::epsilon()) noexcept {
  using Res = Result<OrbitalElements<Scalar>>;
  using std::atan2;
  using std::sqrt;
  if (!(r.allFinite() && v.allFinite())) {
    return Res::failure(Status::kInvalidArgument, "r, v: state must be finite (km, km/s)");
  }
  if (!(std::isfinite(mu) && mu > Scalar(0))) {
    return Res::failure(Status::kInvalidArgument, "mu: gravitational parameter must be finite and > 0 (km^3/s^2)");
  }
  const Scalar rn = r.norm();
  const Vec3<Scalar> h = r.cross(v);
  const Scalar hn = h.norm();
  if (!(rn > Scalar(0) && hn > Scalar(0))) {
    return Res::failure(Status::kInvalidArgument,
                        "r, v: position and velocity must be non-zero and not parallel (rectilinear)");
  }
  OrbitalElements<Scalar> el;
  const Vec3<Scalar> evec = (v.cross(h)) / mu - r / rn;
  el.e = evec.norm();
  el.p = hn * hn / mu;
  const Scalar energy_inv = Scalar(2) / rn - v.squaredNorm() / mu;  // 1 / a
  el.a = Scalar(1) / energy_inv;
  // A mu tiny against v^2 r (e.g. a denormal) overflows e and p: refuse it rather than return inf.
  if (!(std::isfinite(el.e) && std::isfinite(el.p) && std::isfinite(energy_inv))) {
    return Res::failure(Status::kInvalidArgument,
                        "mu: too small for this state: the elements overflow (km^3/s^2)");
  }
  el.inc = atan2(std::hypot(h(0), h(1)), h(2));
  const Vec3<Scalar> node(-h(1), h(0), Scalar(0));  // Z x h
  const Scalar nn = node.norm();
  el.equatorial = !(nn > tol * hn);
  el.circular = !(el.e > tol);
  const Vec3<Scalar> w = h / hn;
  // Reference direction in the plane: the node, or X (projected) for an equatorial orbit.
  Vec3<Scalar> ref;
  if (el.equatorial) {
    el.raan = Scalar(0);
    ref = Vec3<Scalar>(Scalar(1), Scalar(0), Scalar(0));
  } else {
    el.raan = detail::wrap_two_pi(atan2(node(1), node(0)));
    ref = node / nn;
  }
  // Signed angle from ref to a vector in the plane, in the sense of the motion (about h).
  auto angle_from = [&](const Vec3<Scalar>& from, const Vec3<Scalar>& to) {
    return detail::wrap_two_pi(atan2(w.dot(from.cross(to)), from.dot(to)));
  };
  if (el.circular) {
    el.argp = Scalar(0);
    el.nu = angle_from(ref, r);
  } else {
    el.argp = angle_from(ref, evec);
    el.nu = angle_from(evec, r);
  }
  return Res::success(el);
}

/// The dissertation's convention for a printed angle: the principal value of arccos, in [0, pi]
/// (no quadrant check): principal_value(x) = x for x <= pi, 2 pi - x otherwise.
template <typename Scalar>
Scalar principal_value(Scalar angle) noexcept {
  const Scalar a = detail::wrap_two_pi(angle);
  return a <= Scalar(kPi) ? a : Scalar(2 * kPi) - a;
}

}  // namespace cw
