#pragma once
/// @file schweighart_sedwick.hpp
/// Schweighart-Sedwick (SS) linearized J2 relative dynamics about a circular reference orbit:
/// the model type, its closed-form state-transition matrix and the cross-track solution with the
/// differential nodal precession.
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal) of the reference orbit.
/// State order: [x, y, z, vx, vy, vz]. Units: km, s, km/s; angles in rad, rates in rad/s.
///
/// Model (Schweighart & Sedwick 2002, J. Guid. Control Dyn. 25(6) 1073-1080, "High-fidelity
/// linearized J2 model for satellite formation flight"; the in-plane equations and the definitions
/// of s, c and k are the paper's, re-derived here; the equation numbers of the paper are not cited
/// because its text could not be found: docs/j2_validity.md, "Comparison with the paper", says
/// where it was searched):
///   x'' - 2 (n c) y' - (5 c^2 - 2) n^2 x = ax
///   y'' + 2 (n c) x' = ay
///   z'' + q^2 z = az                                  (homogeneous cross-track, see below)
/// with n = sqrt(mu / r^3), s = 3 J2 R^2 / (8 r^2) (1 + 3 cos 2i), c = sqrt(1 + s), r the reference
/// radius and i the reference inclination. (The J2 forcing terms of the paper's equations for one
/// satellite about the reference are functions of time only, common to both satellites: they cancel
/// in the relative state of two satellites and are not modelled.)
///
/// In-plane solution (derived: y' + 2 n c x = K is a first integral, so x'' + w^2 x = 2 n c K):
/// with w = n sqrt(2 - c^2) = n sqrt(1 - s), phase p = w t, kappa = 2 n c / w and
/// kappa^2 - 1 = (5 c^2 - 2) / (2 - c^2) = (3 + 5 s) / (1 - s),
///   x  = [1 + (kappa^2 - 1)(1 - cos p)] x0 + sin p vx0 / w + kappa (1 - cos p) vy0 / w
///   y  = y0 - kappa (kappa^2 - 1)(p - sin p) x0 - kappa (1 - cos p) vx0 / w
///        + [p - kappa^2 (p - sin p)] vy0 / w
///   vx = (kappa^2 - 1) w sin p x0 + cos p vx0 + kappa sin p vy0
///   vy = -kappa (kappa^2 - 1) w (1 - cos p) x0 - kappa sin p vx0 + [1 - kappa^2 (1 - cos p)] vy0
/// which is cw/stm.hpp with n -> w, 2 -> kappa, 3 -> kappa^2 - 1, 4 -> kappa^2, 6 -> kappa (kappa^2 - 1).
/// At J2 = 0: s = 0, c = 1, w = n, kappa = 2, and every entry is the CW entry (bit for bit).
///
/// Cross-track (derived from the geometry of two precessing circular orbit planes, linear in the
/// differential inclination di = i_d - i and node dO = O_d - O): the deputy's distance from the
/// reference plane is
///   z(t) = r [ di sin u(t) - sin i (dO0 + dOdot t) cos u(t) ],   u(t) = u0 + k t,
///   dOdot = (d Omega_dot / d i) di = (3/2) n J2 (R/r)^2 sin i di,
/// with Omega_dot = -(3/2) n J2 (R/r)^2 cos i the secular nodal rate and k = n c + (3/2) n J2
/// (R/r)^2 cos^2 i the paper's rate of the argument of latitude u of the reference. It solves
///   z'' + k^2 z = 2 l k cos(k t + phi),   l = r (3/2) n J2 (R/r)^2 sin^2 i di,   phi = u0 - pi/2,
/// the paper's resonant cross-track equation z'' + q^2 z = 2 l q cos(q t + phi) to first order in
/// the differential elements (the paper's q, l and phi come from the exact spherical geometry of the
/// two planes; to first order q = k and l, phi are as above). The homogeneous cross-track block of
/// the STM uses q = k: for dO0 != 0, di = 0 it is exact (no differential precession), and the
/// differential-precession term, which needs di and the reference's u0 rather than (z0, vz0) alone,
/// is given by ss_cross_track below.
///
/// Accuracy of the STM: the entries are formed from 1 - cos p and p - sin p without cancellation,
/// as cw/stm.hpp; measured against exp(A t) in long double (tests/cw/test_schweighart_sedwick.cpp).
///
/// Preconditions of the noexcept functions (checked by make_schweighart_sedwick): finite inputs,
/// r > 0, mu > 0, 1 - s > 0. Any sign of t is valid: Phi(-t) = Phi(t)^-1.

#include <cmath>
#include <type_traits>

#include "cw/constants.hpp"
#include "cw/detail/phase_kernel.hpp"
#include "cw/detail/trig.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Earth's J2 (dimensionless, unnormalized zonal coefficient of EGM96/EGM2008: 1.0826267e-3).
inline constexpr double kJ2Earth = 1.08262668e-3;

/// The Schweighart-Sedwick model of one reference orbit: every frequency the closed forms need.
/// Build it with make_schweighart_sedwick (checked) or detail::schweighart_sedwick_unchecked.
template <typename Scalar>
struct SchweighartSedwick {
  Scalar radius;                  ///< r, reference orbit radius (km)
  Scalar inclination;             ///< i, reference inclination (rad)
  Scalar j2_ratio;                ///< J2 (R / r)^2 (dimensionless)
  Scalar n;                       ///< sqrt(mu / r^3), Keplerian mean motion (rad/s)
  Scalar s;                       ///< 3 J2 R^2 / (8 r^2) (1 + 3 cos 2i)
  Scalar c;                       ///< sqrt(1 + s)
  Scalar in_plane_frequency;      ///< w = n sqrt(2 - c^2) (rad/s)
  Scalar coupling;                ///< kappa = 2 n c / w (2 at J2 = 0)
  Scalar radial_gain;             ///< kappa^2 - 1 = (5 c^2 - 2) / (2 - c^2) (3 at J2 = 0)
  Scalar cross_track_frequency;   ///< q = k = n c + (3/2) n J2 (R/r)^2 cos^2 i (rad/s)
  Scalar nodal_rate;              ///< Omega_dot = -(3/2) n J2 (R/r)^2 cos i (rad/s)
  Scalar nodal_rate_per_inclination;  ///< d Omega_dot / d i = (3/2) n J2 (R/r)^2 sin i (rad/s/rad)
  Scalar inv_in_plane_frequency;      ///< 1 / w, rounded once (s)
  Scalar inv_cross_track_frequency;   ///< 1 / q, rounded once (s)
};

namespace detail {

/// The model from the reference radius r (km), inclination i (rad), J2 (R/r)^2 and n = sqrt(mu/r^3).
template <typename Scalar>
SchweighartSedwick<Scalar> schweighart_sedwick_from_reduced(Scalar radius, Scalar inclination,
                                                            Scalar j2_ratio, Scalar n) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  SchweighartSedwick<Scalar> m{};
  m.radius = radius;
  m.inclination = inclination;
  m.j2_ratio = j2_ratio;
  m.n = n;
  const Scalar ci = cos(inclination), si = sin(inclination);
  m.s = Scalar(3) * j2_ratio / Scalar(8) * (Scalar(1) + Scalar(3) * cos(Scalar(2) * inclination));
  m.c = sqrt(Scalar(1) + m.s);
  const Scalar two_minus_c2 = Scalar(1) - m.s;  // 2 - c^2, exactly 1 at J2 = 0
  const Scalar root = sqrt(two_minus_c2);
  m.in_plane_frequency = n * root;
  m.coupling = Scalar(2) * m.c / root;
  m.radial_gain = (Scalar(3) + Scalar(5) * m.s) / two_minus_c2;  // (5 c^2 - 2) / (2 - c^2)
  const Scalar precession = Scalar(3) / Scalar(2) * n * j2_ratio;
  m.cross_track_frequency = n * m.c + precession * ci * ci;
  m.nodal_rate = -precession * ci;
  m.nodal_rate_per_inclination = precession * si;
  m.inv_in_plane_frequency = Scalar(1) / m.in_plane_frequency;
  m.inv_cross_track_frequency = Scalar(1) / m.cross_track_frequency;
  return m;
}

/// The model from (r, i, J2, R, mu) without checks (preconditions in the file comment).
template <typename Scalar>
SchweighartSedwick<Scalar> schweighart_sedwick_unchecked(Scalar radius, Scalar inclination, Scalar j2,
                                                         Scalar r_earth, Scalar mu) noexcept {
  using std::sqrt;
  const Scalar ratio = r_earth / radius;
  return schweighart_sedwick_from_reduced(radius, inclination, j2 * ratio * ratio,
                                          sqrt(mu / radius) / radius);
}

}  // namespace detail

/// The Schweighart-Sedwick model of the circular reference orbit of radius `radius` (km) and
/// inclination `inclination` (rad), with the zonal coefficient j2, the body's equatorial radius
/// r_earth (km) and gravitational parameter mu (km^3/s^2). J2 = 0 gives the CW model of mean
/// motion sqrt(mu / r^3). Fails (kInvalidArgument) on a non-finite input, radius <= 0, r_earth < 0,
/// mu <= 0, or a J2 so large that 2 - c^2 <= 0 (no oscillating in-plane mode).
template <typename Scalar>
Result<SchweighartSedwick<Scalar>> make_schweighart_sedwick(
    Scalar radius, Scalar inclination, Scalar j2 = Scalar(kJ2Earth),
    Scalar r_earth = Scalar(kEarthRadiusWgs84), Scalar mu = Scalar(kMuEarth)) noexcept {
  using std::isfinite;
  using R = Result<SchweighartSedwick<Scalar>>;
  if (!(isfinite(radius) && radius > Scalar(0)))
    return R::failure(Status::kInvalidArgument, "radius: reference orbit radius must be finite and > 0");
  if (!isfinite(inclination))
    return R::failure(Status::kInvalidArgument, "inclination: must be finite");
  if (!isfinite(j2)) return R::failure(Status::kInvalidArgument, "j2: must be finite");
  if (!(isfinite(r_earth) && r_earth >= Scalar(0)))
    return R::failure(Status::kInvalidArgument, "r_earth: body radius must be finite and >= 0");
  if (!(isfinite(mu) && mu > Scalar(0)))
    return R::failure(Status::kInvalidArgument, "mu: gravitational parameter must be finite and > 0");
  const auto m = detail::schweighart_sedwick_unchecked(radius, inclination, j2, r_earth, mu);
  if (!(m.s < Scalar(1) && m.s > Scalar(-1)))
    return R::failure(Status::kInvalidArgument,
                      "j2: 3 J2 (R/r)^2 (1 + 3 cos 2i) / 8 must be in (-1, 1) (2 - c^2 > 0)");
  return R::success(m);
}

/// Blocks of the SS state-transition matrix Phi(t) (file comment, RSW).
template <typename Scalar>
StmBlocks<Scalar> stm_blocks(Scalar t, const SchweighartSedwick<Scalar>& m) noexcept {
  const Scalar w = m.in_plane_frequency;
  const Scalar q = m.cross_track_frequency;
  const Scalar kap = m.coupling;
  const Scalar gain = m.radial_gain;
  const Scalar kap2 = kap * kap;
  const detail::StmTerms<Scalar> k = detail::stm_terms(w, t);
  const detail::StmTerms<Scalar> z = detail::stm_terms(q, t);
  const Scalar o = Scalar(0);
  StmBlocks<Scalar> b;
  b.rr << Scalar(1) + gain * k.omc, o, o,  //
      -kap * gain * k.xms, Scalar(1), o,   //
      o, o, z.c;
  b.rv << k.s / w, kap * k.omc / w, o,                  //
      -kap * k.omc / w, (k.x - kap2 * k.xms) / w, o,    //
      o, o, z.s / q;
  b.vr << gain * w * k.s, o, o,      //
      -kap * gain * w * k.omc, o, o,  //
      o, o, -q * z.s;
  b.vv << k.c, kap * k.s, o,                    //
      -kap * k.s, Scalar(1) - kap2 * k.omc, o,  //
      o, o, z.c;
  return b;
}

/// The 6x6 SS state-transition matrix Phi(t), RSW, state [r; v]; cw::stm at J2 = 0.
template <typename Scalar>
Mat6<Scalar> stm(Scalar t, const SchweighartSedwick<Scalar>& m) noexcept {
  const auto b = stm_blocks(t, m);
  Mat6<Scalar> phi;
  phi << b.rr, b.rv, b.vr, b.vv;
  return phi;
}

namespace detail {

/// Below this |(q - w) t|, the cross-track phase's sine and cosine are those of the in-plane
/// phase rotated by the small angle (Taylor series, terms below 1e-20), which is cheaper than a
/// second argument reduction.
inline constexpr double kSsSmallPhaseGap = 0.0625;

/// sin and cos of the exact cross-track phase q t: from {s, c} = sin, cos of fl(w t) (its rounding
/// error dp) rotated by e = dp + (q - w) t, when |e| <= kSsSmallPhaseGap (q - w is exact: Sterbenz,
/// q / w is within a factor 2 of 1; (q - w) t carries its product error), else from its own
/// reduction. Errors: a few ulp of 1.
inline void ss_cross_track_sincos(double w, double q, double t, double dp, double s, double c,
                                  double& sz, double& cz) noexcept {
  const double gap = q - w;
  const double d = gap * t;
  const double e = dp + (d + product_error(gap, t, d));
  if (std::fabs(e) <= kSsSmallPhaseGap) {
    const double e2 = e * e;
    // sin e = e (1 - e^2/3! + e^4/5! - ...), 1 - cos e = e^2/2 (1 - e^2/(3 4) + ...), to e^10
    const double sin_e = e * (1.0 - e2 / 6.0 * (1.0 - e2 / 20.0 * (1.0 - e2 / 42.0 * (1.0 - e2 / 72.0))));
    const double omc_e = e2 / 2.0 * (1.0 - e2 / 12.0 * (1.0 - e2 / 30.0 * (1.0 - e2 / 56.0 * (1.0 - e2 / 90.0))));
    sz = s + (c * sin_e - s * omc_e);
    cz = c - (c * omc_e + s * sin_e);
    return;
  }
  const double pz = q * t;
  const double dpz = product_error(q, t, pz);
  const SinCosOmc<double> kz = phase_sincos(pz);
  sz = kz.s + dpz * kz.c;
  cz = kz.c - dpz * kz.s;
}

/// Phi(t) x0 for the SS model in double from the phases: p = fl(w t) with its rounding error dp and
/// k = phase_sincos(p) (in-plane entries, first-order corrections as cw::detail::propagate_state),
/// sz, cz = sin, cos of the exact cross-track phase q t (ss_cross_track_sincos).
inline void ss_propagate_from_phases(const SchweighartSedwick<double>& m, double p, double dp,
                                     const SinCosOmc<double>& k, double sz, double cz,
                                     const double (&r)[3], const double (&v)[3], double (&out)[6]) noexcept {
  const double w = m.in_plane_frequency, q = m.cross_track_frequency;
  const double kap = m.coupling, gain = m.radial_gain;
  const double xms0 = std::fabs(p) < 2.0 ? p * (p * p) * x_minus_sin_over_cube(p) : p - k.s;
  const double s = k.s + dp * k.c;
  const double c = k.c - dp * k.s;
  const double omc = k.omc + dp * k.s;
  const double xms = xms0 + dp * k.omc;
  const double phase = p + dp;
  const double iw = m.inv_in_plane_frequency;
  const double kap_omc = kap * omc;
  const double kap_s = kap * s;
  out[0] = (1.0 + gain * omc) * r[0] + (s * v[0] + kap_omc * v[1]) * iw;
  out[1] = r[1] - kap * gain * xms * r[0] + ((phase - kap * kap * xms) * v[1] - kap_omc * v[0]) * iw;
  out[2] = cz * r[2] + sz * v[2] * m.inv_cross_track_frequency;
  out[3] = gain * w * s * r[0] + c * v[0] + kap_s * v[1];
  out[4] = (1.0 - kap * kap_omc) * v[1] - kap_s * v[0] - kap * gain * w * omc * r[0];
  out[5] = cz * v[2] - q * sz * r[2];
}

/// Phi(t) x0 for the SS model in double (ss_propagate_from_phases at the phases of t).
inline void ss_propagate_state(const SchweighartSedwick<double>& m, double t, const double (&r)[3],
                               const double (&v)[3], double (&out)[6]) noexcept {
  const double w = m.in_plane_frequency;
  const double p = w * t;
  const double dp = product_error(w, t, p);
  const SinCosOmc<double> k = phase_sincos(p);
  double sz = 0.0, cz = 0.0;
  ss_cross_track_sincos(w, m.cross_track_frequency, t, dp, k.s, k.c, sz, cz);
  ss_propagate_from_phases(m, p, dp, k, sz, cz, r, v, out);
}

/// The model in double for the double kernels. The closed forms solve the system defined by
/// (w, kappa, q) exactly when radial_gain = kappa^2 - 1; a float model's fields are each rounded
/// to float, so that identity fails by ~1e-7 (a drift of that much per radian): the float fields
/// are widened exactly and radial_gain is recomputed in double as kappa^2 - 1.
template <typename Scalar>
SchweighartSedwick<double> ss_in_double(const SchweighartSedwick<Scalar>& m) noexcept {
  if constexpr (std::is_same_v<Scalar, double>) {
    return m;
  } else {
    const double kappa = double(m.coupling);
    return SchweighartSedwick<double>{double(m.radius),
                                      double(m.inclination),
                                      double(m.j2_ratio),
                                      double(m.n),
                                      double(m.s),
                                      double(m.c),
                                      double(m.in_plane_frequency),
                                      kappa,
                                      kappa * kappa - 1.0,
                                      double(m.cross_track_frequency),
                                      double(m.nodal_rate),
                                      double(m.nodal_rate_per_inclination),
                                      1.0 / double(m.in_plane_frequency),
                                      1.0 / double(m.cross_track_frequency)};
  }
}

}  // namespace detail

/// Propagate a relative state by t on a coast arc under the SS model: Phi(t) x0 written out entry
/// by entry, in double for float and double (float rounded once, as cw::propagate).
template <typename Scalar>
Vec6<Scalar> propagate(const Vec6<Scalar>& x0, Scalar t, const SchweighartSedwick<Scalar>& m) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::propagate (Schweighart-Sedwick): Scalar must be float or double");
  const double r[3] = {double(x0(0)), double(x0(1)), double(x0(2))};
  const double v[3] = {double(x0(3)), double(x0(4)), double(x0(5))};
  double out[6];
  detail::ss_propagate_state(detail::ss_in_double(m), double(t), r, v, out);
  return Eigen::Map<const Vec6<double>>(out).template cast<Scalar>();
}

/// Covariance propagation P(t) = Phi(t) P0 Phi(t)^T under the SS model.
template <typename Scalar>
Mat6<Scalar> propagate_covariance(const Mat6<Scalar>& P0, Scalar t,
                                  const SchweighartSedwick<Scalar>& m) noexcept {
  const Mat6<Scalar> phi = stm(t, m);
  return phi * P0 * phi.transpose();
}

/// Cross-track position and velocity [z, vz] (km, km/s) of a deputy whose orbit plane differs from
/// the reference plane by the differential inclination `di` = i_d - i (rad) and node `d_node` =
/// Omega_d - Omega (rad) at t = 0, with the reference at argument of latitude `u0` (rad) at t = 0,
/// including the differential nodal precession (file comment):
///   z = r [di sin u - sin i (d_node + dOdot t) cos u],  u = u0 + k t,  dOdot = (dOmega_dot/di) di.
/// Linear in (di, d_node); it solves z'' + k^2 z = 2 l k sin(u) with l = r sin i dOdot.
template <typename Scalar>
Vec2<Scalar> ss_cross_track(Scalar t, const SchweighartSedwick<Scalar>& m, Scalar di, Scalar d_node,
                            Scalar u0) noexcept {
  using std::cos;
  using std::sin;
  const Scalar k = m.cross_track_frequency;
  const Scalar u = u0 + k * t;
  const Scalar su = sin(u), cu = cos(u);
  const Scalar si = sin(m.inclination);
  const Scalar node_rate = m.nodal_rate_per_inclination * di;  // dOdot
  const Scalar node = d_node + node_rate * t;
  Vec2<Scalar> out;
  out << m.radius * (di * su - si * node * cu),
      m.radius * (k * (di * cu + si * node * su) - si * node_rate * cu);
  return out;
}

/// The amplitude l (km) and phase phi (rad) of the forcing 2 l q cos(q t + phi) of the paper's
/// cross-track equation, to first order in di (file comment): l = r sin i dOmega_dot/di di,
/// phi = u0 - pi/2.
template <typename Scalar>
Vec2<Scalar> ss_cross_track_forcing(const SchweighartSedwick<Scalar>& m, Scalar di, Scalar u0) noexcept {
  using std::sin;
  Vec2<Scalar> out;
  out << m.radius * sin(m.inclination) * m.nodal_rate_per_inclination * di,
      u0 - Scalar(kPi) / Scalar(2);
  return out;
}

}  // namespace cw
