#pragma once
/// @file detail/ss_collision_impl.hpp
/// Internals of the Schweighart-Sedwick coast-arc extrema of cw/collision.hpp: the SS coast arc in
/// two-frequency harmonic form and the derivative bounds the certified scan of
/// cw/detail/collision_impl.hpp needs for it.
///
/// Frame RSW, state [x, y, z, vx, vy, vz], km, s, km/s, rad/s.
///
/// In the phase tau = w t (w the SS in-plane frequency) the SS coast arc (cw/schweighart_sedwick.hpp,
/// with u = v0 / w, kappa the coupling, g = kappa^2 - 1 the radial gain) is
///   x = ((1 + g) x0 + kappa u_y) - (g x0 + kappa u_y) cos tau + u_x sin tau,
///   y = (y0 - kappa u_x) + ((1 - kappa^2) u_y - kappa g x0) tau + kappa u_x cos tau
///       + (kappa g x0 + kappa^2 u_y) sin tau,
///   z = z0 cos(rho tau) + (vz0 / q) sin(rho tau),     rho = q / w,
/// the CW harmonic arc (kappa = 2, g = 3, rho = 1) with the cross-track motion at its own
/// frequency. The scan of range_extremum is unchanged; only its derivative bounds change: the j-th
/// derivative of z is bounded by A_z rho^j, so with B_j the Euclidean norms of the componentwise
/// bounds of |r^(j)| (B_j = B_2 for every j >= 2 when rho = 1, which gives the CW bounds)
///   |g''| = |3 r'.r'' + r.r'''| <= 3 B1 B2 + B0 B3,
///   |g'''| = |3 r''.r'' + 4 r'.r''' + r.r''''| <= 3 B2^2 + 4 B1 B3 + B0 B4.
/// The cross-track phase rho tau is formed in floating point (its cos and sin are not rotated
/// from the in-plane ones): its rounding, eps |rho tau|, enters the rounding margins of g and g'.

#include <cmath>
#include <limits>

#include "cw/detail/collision_impl.hpp"
#include "cw/relative_model.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/types.hpp"

namespace cw {
namespace detail {

/// The SS coast arc (file comment): `plane` holds x, y (its z coefficients are zero).
template <typename Scalar>
struct SsHarmonicArc {
  HarmonicArc<Scalar> plane;
  Scalar za = Scalar(0), zb = Scalar(0);  ///< z = za cos(rho tau) + zb sin(rho tau) (km)
  Scalar rho = Scalar(1);                 ///< q / w
};

/// The SS coast arc of x0 (file comment).
template <typename Scalar>
SsHarmonicArc<Scalar> ss_harmonic_arc(const Vec6<Scalar>& x0, const SchweighartSedwick<Scalar>& m) noexcept {
  const Scalar w = m.in_plane_frequency, kap = m.coupling, g = m.radial_gain;
  const Scalar x = x0(0), y = x0(1);
  const Scalar ux = x0(3) / w, uy = x0(4) / w;
  const Scalar o = Scalar(0);
  SsHarmonicArc<Scalar> h;
  h.plane.p << (Scalar(1) + g) * x + kap * uy, y - kap * ux, o;
  h.plane.q << o, (Scalar(1) - kap * kap) * uy - kap * g * x, o;
  h.plane.a << -(g * x + kap * uy), kap * ux, o;
  h.plane.b << ux, kap * g * x + kap * kap * uy, o;
  h.za = x0(2);
  h.zb = x0(5) / m.cross_track_frequency;
  h.rho = m.cross_track_frequency / w;
  return h;
}

/// F, g, g' at phase tau, with c, s = cos, sin tau (the in-plane phase; z from its own phase).
template <typename Scalar>
ArcSample<Scalar> arc_sample(const SsHarmonicArc<Scalar>& h, Scalar tau, Scalar c, Scalar s) noexcept {
  using std::cos;
  using std::sin;
  const Scalar pz = h.rho * tau;
  const Scalar cz = cos(pz), sz = sin(pz);
  ArcPoint<Scalar> p = arc_point(h.plane, tau, c, s);  // in plane; z at its own phase
  const Scalar z = h.za * cz + h.zb * sz;
  p.r(2) = z;
  p.r1(2) = h.rho * (h.zb * cz - h.za * sz);
  p.osc(2) = h.rho * h.rho * z;
  return arc_sample(p, tau, c, s);
}

/// Derivative bounds of g over |tau| <= tmax and rounding margins (file comment).
template <typename Scalar>
ArcBounds<Scalar> arc_bounds(const SsHarmonicArc<Scalar>& h, Scalar tmax) noexcept {
  using std::abs;
  using std::hypot;
  const HarmonicArc<Scalar>& p = h.plane;
  const Scalar rho = abs(h.rho);
  Vec3<Scalar> b[5];
  for (int k = 0; k < 3; ++k) {
    const Scalar f = k == 2 ? rho : Scalar(1);
    const Scalar amp = k == 2 ? hypot(h.za, h.zb) : hypot(p.a(k), p.b(k));
    b[0](k) = abs(p.p(k)) + abs(p.q(k)) * tmax + amp;
    b[1](k) = abs(p.q(k)) + amp * f;
    b[2](k) = amp * f * f;
    b[3](k) = b[2](k) * f;
    b[4](k) = b[3](k) * f;
  }
  const Scalar n0 = b[0].norm(), n1 = b[1].norm(), n2 = b[2].norm(), n3 = b[3].norm(),
               n4 = b[4].norm();
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar k = Scalar(256) * eps;
  // The cross-track phase rho tau carries a rounding of eps rho tmax: z, z', z'' by that much
  // times their amplitudes, which moves g and g' by at most that times (B0 + B1 + B2).
  const Scalar phase = Scalar(4) * eps * rho * tmax * (b[0](2) + b[1](2) + b[2](2)) *
                       (n0 + n1 + n2);
  return {Scalar(3) * n1 * n2 + n0 * n3, Scalar(3) * n2 * n2 + Scalar(4) * n1 * n3 + n0 * n4,
          k * (n0 * n1 + n0 * n2 + n1 * n1) + phase,
          k * (n1 * n1 + n0 * n2 + n1 * n2 + n2 * n2) + phase, Scalar(16) * eps * n0 * n0};
}

template <typename Scalar>
bool harmonic_finite(const SsHarmonicArc<Scalar>& h, Scalar tmax) noexcept {
  using std::isfinite;
  if (!(isfinite(h.za) && isfinite(h.zb) && isfinite(h.rho))) return false;
  const HarmonicArc<Scalar>& p = h.plane;
  if (!(p.p.allFinite() && p.q.allFinite() && p.a.allFinite() && p.b.allFinite())) return false;
  return bounds_finite(arc_bounds(h, tmax));
}

/// check_arc for an SS model: the model, x0, t0 <= t1 and the phase span w (t1 - t0).
template <typename Scalar>
Error check_ss_arc(const Vec6<Scalar>& x0, const SchweighartSedwick<Scalar>& m, Scalar t0,
                   Scalar t1) noexcept {
  if (const Error e = check_model(m); !e.ok()) return e;
  return check_arc_span(x0, max_frequency(m), t0, t1);
}

/// range_extremum_checked for an SS model: the certified scan on the SS arc, the value from the
/// SS propagate (no cancellation).
template <typename Scalar>
Result<ArcExtremum<Scalar>> ss_range_extremum_checked(const Vec6<Scalar>& x0,
                                                      const SchweighartSedwick<Scalar>& m, Scalar t0,
                                                      Scalar t1, bool want_max) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  if (const Error e = check_ss_arc(x0, m, t0, t1); !e.ok()) return R::failure(e.status, e.message);
  return arc_extremum(ss_harmonic_arc(x0, m), m.in_plane_frequency, t0, t1, want_max,
                      [&](Scalar t) { return Vec3<Scalar>(propagate(x0, t, m).template head<3>()); });
}

}  // namespace detail
}  // namespace cw
