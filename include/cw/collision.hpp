#pragma once
/// @file collision.hpp
/// Collision conditions on a coast arc (dissertation sec. 4.3 and 6.1, "Strategy II"): the
/// collision velocity of a debris placed on the sphere (109), the true continuous maximum of the
/// range |r(t)| and of the radial coordinate over [0, t_c], the linearization checks (110) and
/// 2 y_max / R (Tables 3, 4), the closest approach of a coasting pair, the same extrema over a
/// window with a burn plan (cw/burn.hpp; coast pieces certified, thrust pieces refined), and the
/// counts/histograms of Figs 9-12. The multi-threaded grid engine is in cw/collision_batch.hpp.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); the dissertation's radial
/// coordinate "y" is RSW x. Units: km, s, km/s, rad/s; angles of the sphere in degrees.
///
/// Extrema of the range. On a coast arc, in the phase tau = n t (stm.hpp, homework eq. (3)),
///   r(tau) = p + q tau + a cos tau + b sin tau,      q = (0, q_y, 0)   (the along-track drift),
/// so F = |r|^2 and g = F'/2 = r . r' are known in closed form, and so are bounds on their
/// derivatives over the arc: with componentwise bounds |r_k| <= |p_k| + |q_k| T + A_k,
/// |r'_k| <= |q_k| + A_k and |r''_k|, |r'''_k|, |r''''_k| <= A_k = hypot(a_k, b_k) (T = max |tau|),
///   |g''|  = |3 r'.r'' + r.r'''|                 <= M2 = (3 B1 + B0) B2,
///   |g'''| = |r.r'''' + 4 r'.r''' + 3 r''.r''|   <= M3 = (B0 + 4 B1 + 3 B2) B2,
/// B_j the Euclidean norms of the componentwise bounds. On a sub-interval [u, w] of width h, the
/// linear interpolant of g is within M2 h^2 / 8 of g, so if g(u), g(w) have the same sign and
/// min(|g(u)|, |g(w)|) > M2 h^2 / 8 (+ a rounding margin), g has NO root in [u, w]; likewise with g'
/// and M3: then g is strictly monotone and has at most one root, present iff g changes sign.
/// The scan samples tau at a fixed step (pi/16: g has harmonics up to 2, so at most a 1/32 of the
/// shortest period per step) and bisects every sub-interval that passes neither test (down to a
/// width of 2^-40 of the step, where F differs from its value at the end points by a relative
/// ~1e-13 of |r| |r'| h, below any use). Each certified single root of the wanted kind (a maximum:
/// g from + to -; a minimum: - to +) is refined by Brent's bracketed root finder
/// (cw/detail/roots.hpp). Candidates are the end points, every sample, and every
/// refined root, so no interior extremum can be missed: every extremum of F is a root of g, and
/// every root of g lies in a certified interval or in a final (negligible) one.
///
/// Grids (collision_case and the grid engine of cw/collision_batch.hpp). For a collision case the
/// velocity is linear in r0 (v0 = M(t_c) r0), so r(t) = A(t, t_c) r0 and |r|^2 = r0^T Q(t) r0 is a
/// quadratic form in the direction whose coefficients, like the phase samples of the scan above,
/// depend on t_c only. What depends on t_c alone is computed once per t_c
/// (detail::CollisionTime): the checks on t_c, the STM terms and the in-plane Cramer factors of
/// collision_velocity (so v0 keeps its bits), and a table of the uniform phases with their cos and
/// sin (up to two orbits; a longer arc takes the scan above). Per direction the scan then costs
/// no libm call: F at every table sample (a few multiply-adds each); an interval [u, w] is dropped
/// at once when max(F(u), F(w)) + mf h^2 / 8 + rounding is below the best sample (mf >= |F''|:
/// F - its linear interpolant is within mf h^2 / 8), which leaves the one or two intervals next to
/// the maximum; those get the certificates above (no root of g; a single root, refined by Newton
/// from the root of g's cubic Hermite interpolant with cos/sin rotated from the table by a Taylor
/// series; else bisection). So r_max is the same certified continuous maximum, to rounding (the
/// grid test compares every entry with max_range and max_radial).
///
/// The maximum of a single component c(tau) = c0 + c1 tau + cc cos tau + cs sin tau is in closed
/// form: c' = c1 + rho cos(tau + alpha) with rho = hypot(cc, cs), alpha = atan2(cc, cs), so the
/// interior maxima are tau = acos(-c1 / rho) - alpha + 2 pi k.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "cw/burn.hpp"
#include "cw/detail/collision_impl.hpp"
#include "cw/detail/plan_extremum_impl.hpp"
#include "cw/detail/ss_collision_impl.hpp"
#include "cw/constants.hpp"
#include "cw/frames.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "cw/types.hpp"

namespace cw {

/// An extremum on an arc: where (s, from the epoch of the initial state) and how much (km).
template <typename Scalar>
struct ArcExtremum {
  Scalar t = Scalar(0);
  Scalar value = Scalar(0);
};

/// Coast arc in harmonic form, r(tau) = p + q tau + a cos tau + b sin tau (km), tau = n t.
template <typename Scalar>
struct HarmonicArc {
  Vec3<Scalar> p, q, a, b;
};

/// Harmonic form of the coast arc from x0 (RSW, km and km/s) with mean motion n (homework eq. (3)
/// regrouped; dissertation (28)-(30) in RSW). With u = v0 / n:
///   x = (4 x0 + 2 u_y) - (3 x0 + 2 u_y) cos tau + u_x sin tau,
///   y = (y0 - 2 u_x) - (6 x0 + 3 u_y) tau + 2 u_x cos tau + (6 x0 + 4 u_y) sin tau,
///   z = z0 cos tau + u_z sin tau.
template <typename Scalar>
HarmonicArc<Scalar> harmonic_arc(const Vec6<Scalar>& x0, Scalar n) noexcept {
  const Scalar x = x0(0), y = x0(1), z = x0(2);
  const Scalar ux = x0(3) / n, uy = x0(4) / n, uz = x0(5) / n;
  HarmonicArc<Scalar> h;
  h.p << Scalar(4) * x + Scalar(2) * uy, y - Scalar(2) * ux, Scalar(0);
  h.q << Scalar(0), -(Scalar(6) * x + Scalar(3) * uy), Scalar(0);
  h.a << -(Scalar(3) * x + Scalar(2) * uy), Scalar(2) * ux, z;
  h.b << ux, Scalar(6) * x + Scalar(4) * uy, uz;
  return h;
}

/// Maximum range max |r(t)| over t in [t0, t1] on the coast arc from x0 (state at t = 0; RSW,
/// km, km/s). The true continuous maximum (file comment); `t` is where it is reached.
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                      MeanMotion<Scalar> n) noexcept {
  return detail::range_extremum_checked(x0, n.value, t0, t1, true);
}

/// Closest approach min |r(t)| over t in [t0, t1] on the coast arc from x0 (state at t = 0).
/// Same certified root finding as `max_range`. The distance is evaluated with the STM, so it is
/// accurate to rounding of the state itself, ~eps |x0| (km), even for a near-collision.
template <typename Scalar>
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                             MeanMotion<Scalar> n) noexcept {
  return detail::range_extremum_checked(x0, n.value, t0, t1, false);
}

/// Maximum of the radial coordinate (RSW x; the dissertation's y, eq. (29)) over [t0, t1] on the
/// coast arc from x0 (closed form, file comment; the end values from the STM, as max_range's).
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                       MeanMotion<Scalar> mean_n) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  const Scalar n = mean_n.value;
  if (const Error e = detail::check_arc(x0, n, t0, t1); !e.ok()) return R::failure(e.status, e.message);
  const HarmonicArc<Scalar> h = harmonic_arc(x0, n);
  if (!detail::harmonic_finite(h, Scalar(0))) return R::failure(Status::kInvalidArgument, detail::kArcOverflow);
  const Vec2<Scalar> m = detail::component_max(h.p(0), h.q(0), h.a(0), h.b(0), n * t0, n * t1,
                                               propagate(x0, t0, mean_n)(0), propagate(x0, t1, mean_n)(0));
  ArcExtremum<Scalar> out;
  out.t = m(0) == n * t0 ? t0 : (m(0) == n * t1 ? t1 : m(0) / n);
  out.value = m(1);
  return R::success(out);
}

/// max_range under the Schweighart-Sedwick model: the same certified scan on the SS coast arc
/// (two frequencies, cw/detail/ss_collision_impl.hpp); the value from the SS propagate.
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                      const SchweighartSedwick<Scalar>& model) noexcept {
  return detail::ss_range_extremum_checked(x0, model, t0, t1, true);
}

/// closest_approach under the Schweighart-Sedwick model (as max_range above).
template <typename Scalar>
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                             const SchweighartSedwick<Scalar>& model) noexcept {
  return detail::ss_range_extremum_checked(x0, model, t0, t1, false);
}

/// max_radial under the Schweighart-Sedwick model: x is the in-plane harmonic
/// c0 + c cos tau + s sin tau at tau = w t (closed form, as for CW; the end values from the SS
/// propagate).
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                       const SchweighartSedwick<Scalar>& model) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  if (const Error e = detail::check_ss_arc(x0, model, t0, t1); !e.ok()) return R::failure(e.status, e.message);
  const Scalar w = model.in_plane_frequency;
  const detail::SsHarmonicArc<Scalar> a = detail::ss_harmonic_arc(x0, model);
  if (!detail::harmonic_finite(a, Scalar(0))) return R::failure(Status::kInvalidArgument, detail::kArcOverflow);
  const HarmonicArc<Scalar>& h = a.plane;
  const Vec2<Scalar> m = detail::component_max(h.p(0), h.q(0), h.a(0), h.b(0), w * t0, w * t1,
                                               propagate(x0, t0, model)(0), propagate(x0, t1, model)(0));
  ArcExtremum<Scalar> out;
  out.t = m(0) == w * t0 ? t0 : (m(0) == w * t1 ? t1 : m(0) / w);
  out.value = m(1);
  return R::success(out);
}

/// Extremum over the window [t0, t1] (s, on the axis of x0 and of the arcs' `start`) of the motion
/// from x0 (state at t = 0; RSW, km, km/s) under a burn plan: by `kind` (PlanExtremumKind,
/// cw/detail/plan_extremum_impl.hpp) the closest approach min |r| (kMinRange), the maximum range
/// (kMaxRange) or the maximum radial coordinate x (kMaxRadial), and the time `t` where it occurs.
/// The window is cut at every arc's start and effective end: coast pieces are certified by the
/// coast-arc scan above (exact continuous extrema), thrust pieces sampled on a step <= max_step
/// (s; at least 64 samples per piece) with every turn of the slope (r . v = (d|r|^2/dt) / 2, or
/// vx) refined by Brent's method on the arc's closed form (method and its limit in the detail
/// file). Fails (kInvalidArgument, message naming the parameter) on a bad kind, n, x0, window,
/// max_step or plan (plan.validate()); with `cancel` (cw/parallel.hpp), Status::kCancelled once it
/// is set (polled every few hundred thrust samples). `n` is the model: MeanMotion(n) for CW or a
/// SchweighartSedwick (cw/relative_model.hpp; the coast pieces then take the SS scan above).
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<ArcExtremum<Scalar>> plan_extremum(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                          const Model& n, const BurnPlan<Scalar, K>& plan,
                                          PlanExtremumKind kind, Scalar max_step = Scalar(1),
                                          Cancellation* cancel = nullptr) noexcept {
  return detail::plan_extremum_in(kind, x0, n, plan, t0, t1, max_step, cancel);
}

/// Closest approach min |r(t)| over [t0, t1] with a burn plan (plan_extremum, kMinRange).
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                             const Model& n, const BurnPlan<Scalar, K>& plan,
                                             Scalar max_step = Scalar(1)) noexcept {
  return detail::plan_extremum_in(PlanExtremumKind::kMinRange, x0, n, plan, t0, t1, max_step);
}

/// Maximum range max |r(t)| over [t0, t1] with a burn plan (plan_extremum, kMaxRange).
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                      const Model& n, const BurnPlan<Scalar, K>& plan,
                                      Scalar max_step = Scalar(1)) noexcept {
  return detail::plan_extremum_in(PlanExtremumKind::kMaxRange, x0, n, plan, t0, t1, max_step);
}

/// Maximum radial coordinate (RSW x) over [t0, t1] with a burn plan (plan_extremum, kMaxRadial).
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                       const Model& n, const BurnPlan<Scalar, K>& plan,
                                       Scalar max_step = Scalar(1)) noexcept {
  return detail::plan_extremum_in(PlanExtremumKind::kMaxRadial, x0, n, plan, t0, t1, max_step);
}

/// Point of the dissertation's sphere (109) in its CW1960 frame, converted to RSW:
/// (x_d, y_d, z_d) = r0 (sin phi cos theta, sin phi sin theta, cos phi); angles in degrees.
template <typename Scalar>
Vec3<Scalar> sphere_point_rsw(Scalar r0, Scalar theta_deg, Scalar phi_deg) noexcept {
  using std::cos;
  using std::sin;
  const Scalar deg = Scalar(kPi) / Scalar(180);
  const Scalar th = theta_deg * deg, ph = phi_deg * deg;
  const Vec3<Scalar> d(r0 * sin(ph) * cos(th), r0 * sin(ph) * sin(th), r0 * cos(ph));
  return convert_vector<Scalar>(d, Frame::kCw1960, Frame::kRsw);
}

/// One collision condition (Strategy II, one grid point).
template <typename Scalar>
struct CollisionCase {
  Vec3<Scalar> v0 = Vec3<Scalar>::Zero();  ///< collision velocity, eqs. (32)-(34) (km/s, RSW)
  Scalar speed = Scalar(0);                ///< V0 = |v0|, eq. (35) (km/s)
  Scalar r_max = Scalar(0);                ///< max |r(t)| on [0, t_c] (km)
  Scalar t_r_max = Scalar(0);              ///< where (s)
  Scalar y_max = Scalar(0);                ///< max radial coordinate on [0, t_c] (km)
  Scalar t_y_max = Scalar(0);              ///< where (s)
};

namespace detail {

/// Everything of one Strategy II case that depends on the collision time only (the grid engine
/// builds it once per t_c and shares it across directions): the checks on t_c, the STM terms and
/// blocks of collision_velocity with its in-plane Cramer factors (the same operations as
/// targeting_solve, so v0 has the same bits), and the phase table of the r_max scan.
template <typename Scalar>
struct CollisionTime {
  Scalar tc = Scalar(0), n = Scalar(0), tau1 = Scalar(0), min_rcond = Scalar(0);
  Error pre;              ///< failure before the velocity (t_c, n), in collision_case's order
  bool phase_ok = false;  ///< n t_c within kMaxArcPhase
  StmTerms<Scalar> terms{};
  StmBlocks<Scalar> blk{};
  bool in_plane_regular = false;
  Mat2<Scalar> u = Mat2<Scalar>::Zero();  ///< in-plane Phi_rv / scale
  Scalar scale = Scalar(1), det = Scalar(1);
  PhaseTable<Scalar> table;
};

template <typename Scalar>
void collision_time(CollisionTime<Scalar>& ct, Scalar tc, Scalar n, Scalar min_rcond) noexcept {
  ct.tc = tc;
  ct.n = n;
  ct.min_rcond = min_rcond;
  ct.table.count = 0;
  if (!(tc > Scalar(0))) {
    ct.pre = {Status::kInvalidArgument, "tc: collision time must be finite and > 0 (s)"};
    return;
  }
  const Vec3<Scalar> zero = Vec3<Scalar>::Zero();
  ct.pre = check_targeting_inputs(zero, zero, tc, n);
  if (!ct.pre.ok()) return;
  ct.terms = stm_terms(n, tc);
  ct.blk = blocks_from_terms(ct.terms, n);
  const Mat2<Scalar> a = ct.blk.rv.template topLeftCorner<2, 2>();
  ct.in_plane_regular = rcond_2x2(a) >= min_rcond;
  if (ct.in_plane_regular) {  // solve_in_plane's scaled Cramer factors
    ct.scale = a.cwiseAbs().maxCoeff();
    ct.u = a / ct.scale;
    ct.det = ct.u(0, 0) * ct.u(1, 1) - ct.u(0, 1) * ct.u(1, 0);
  }
  ct.tau1 = n * tc;
  ct.phase_ok = ct.tau1 <= Scalar(kMaxArcPhase);
  if (ct.phase_ok) fill_phase_table(ct.table, ct.tau1);
}

/// collision_velocity(r0, t_c) from the shared factors (targeting_solve with rf = 0, same operations).
template <typename Scalar>
Result<Vec3<Scalar>> collision_velocity_at(const CollisionTime<Scalar>& ct,
                                           const Vec3<Scalar>& r0) noexcept {
  using R = Result<Vec3<Scalar>>;
  if (!r0.allFinite()) return R::failure(Status::kInvalidArgument, "r0: initial position must be finite (km)");
  const Vec3<Scalar> b = Vec3<Scalar>::Zero() - ct.blk.rr * r0;
  const Vec2<Scalar> b_in = b.template head<2>();
  Vec2<Scalar> v_in = Vec2<Scalar>::Zero();
  if (!b_in.isZero(Scalar(0))) {
    if (!ct.in_plane_regular) {  // the failure (and its message) of solve_in_plane itself
      const auto f = solve_in_plane(ct.blk.rv, b_in, ct.min_rcond);
      return R::failure(f.status, f.message);
    }
    v_in << (ct.u(1, 1) * b_in(0) - ct.u(0, 1) * b_in(1)) / ct.det,
        (ct.u(0, 0) * b_in(1) - ct.u(1, 0) * b_in(0)) / ct.det;
    v_in /= ct.scale;
  }
  const auto vz = solve_out_of_plane(ct.terms, ct.n, b(2), ct.min_rcond);
  if (!vz) return R::failure(vz.status, vz.message);
  const Vec3<Scalar> v(v_in(0), v_in(1), vz.value);
  if (!v.allFinite()) return R::failure(Status::kInvalidArgument, kVelocityOverflow);
  return R::success(v);
}

/// One case from its collision time's shared factors: the body of collision_case, used as is by
/// the grid engine, so a grid entry and collision_case agree bit for bit. `want_t_y` computes
/// t_y_max (a closed form with atan2, which the grid does not output).
template <typename Scalar>
Result<CollisionCase<Scalar>> collision_case_at(const CollisionTime<Scalar>& ct, const Vec3<Scalar>& r0,
                                                bool want_t_y) noexcept {
  using R = Result<CollisionCase<Scalar>>;
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (!ct.pre.ok()) return R::failure(ct.pre.status, ct.pre.message);
  const auto v = collision_velocity_at(ct, r0);
  if (!v) return R::failure(v.status, v.message);
  if (!ct.phase_ok) {
    return R::failure(Status::kInvalidArgument,
                      "tc: collision time too long for the certified scan: n tc must be <= 1e5 rad");
  }
  const Scalar n = ct.n, tc = ct.tc, tau1 = ct.tau1;
  CollisionCase<Scalar> c;
  c.v0 = v.value;
  c.speed = v.value.norm();
  Vec6<Scalar> x0;
  x0 << r0, v.value;
  const HarmonicArc<Scalar> h = harmonic_arc(x0, n);
  const TableBounds<Scalar> bd = table_bounds(h, tau1);
  if (!bd.finite && !harmonic_finite(h, tau1)) {
    return R::failure(Status::kInvalidArgument,
                      "r0: position too large for the scan (|r0| + |v0| / n overflows)");
  }
  ArcSample<Scalar> m{};
  if (bd.finite && ct.table.count > 0) {
    m = table_range_max(h, ct.table, bd);
  } else {
    m = range_extremum(h, Scalar(0), tau1, true);
  }
  // The start is exact: |r(0)|^2 from r0 itself. The harmonic form's p + a cancels to
  // ~eps |v0| / n, a relative ~eps / (n t_c) of |r0| when n t_c << 1, where the maximum is the
  // start: its sample's value would be that far off (below or above |r0|).
  take_exact_start(r0.squaredNorm(), m.f, m.tau);
  c.r_max = sqrt(m.f);
  c.t_r_max = m.tau == tau1 ? tc : m.tau / n;
  const int last = ct.table.count - 1;
  const Scalar c1 = last >= 0 ? ct.table.c[last] : cos(tau1);
  const Scalar s1 = last >= 0 ? ct.table.s[last] : sin(tau1);
  const Scalar x_end = radial_end(h.p(0), h.a(0), h.b(0), c1, s1);
  c.y_max = radial_max(r0(0), x_end, h.p(0), h.a(0), h.b(0), tau1, c1, s1);
  if (want_t_y) {
    const Vec2<Scalar> y = component_max(h.p(0), h.q(0), h.a(0), h.b(0), Scalar(0), tau1, r0(0), x_end);
    c.t_y_max = y(0) == tau1 ? tc : y(0) / n;
  }
  return R::success(c);
}

}  // namespace detail

/// Collision velocity and extrema for a debris at r0 (RSW, km) that collides at t_c (s). Fails
/// (kSingularOutOfPlane / kSingularInPlane / kInvalidArgument, message naming the parameter) where
/// collision_velocity does. v0 is collision_velocity's, bit for bit. r_max is the certified
/// continuous maximum ("Grids" in the file comment), to the harmonic form's cancellation
/// ~eps |v0| / n in absolute terms: a relative ~eps / (n t_c), ~2e-10 at n t_c = 1e-6, ~2e-16 at
/// n t_c = 1 (docs/strategy-ii-scan.md), except at the start, which is exact: r_max >= |r0|, and
/// r_max = |r0| where the start is the maximum. y_max is p_x + |(a_x, b_x)| when that crest lies
/// inside the arc, else the larger end value, the start's being r0_x (exact; so y_max >= r0_x).
template <typename Scalar>
Result<CollisionCase<Scalar>> collision_case(const Vec3<Scalar>& r0, Scalar tc, MeanMotion<Scalar> mean_n,
                                             const TargetingOptions<Scalar>& opt = {}) noexcept {
  detail::CollisionTime<Scalar> ct;
  detail::collision_time(ct, tc, mean_n.value, opt.min_rcond);
  return detail::collision_case_at(ct, r0, true);
}

/// collision_case under the Schweighart-Sedwick model: v0 from the SS blocks of Phi(t_c) (the
/// in-plane solve of targeting_solve; z from sin(q t_c), kSingularOutOfPlane where it vanishes),
/// r_max by the certified SS scan and y_max (with t_y_max) in closed form (max_range, max_radial
/// above), with the exact start of the CW collision_case (r_max >= |r0|, y_max >= r0_x). Fails
/// where those fail, with their messages.
template <typename Scalar>
Result<CollisionCase<Scalar>> collision_case(const Vec3<Scalar>& r0, Scalar tc,
                                             const SchweighartSedwick<Scalar>& model,
                                             const TargetingOptions<Scalar>& opt = {}) noexcept {
  using R = Result<CollisionCase<Scalar>>;
  if (!(std::isfinite(tc) && tc > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "tc: collision time must be finite and > 0 (s)");
  }
  if (const Error e = check_model(model); !e.ok()) return R::failure(e.status, e.message);
  if (!r0.allFinite()) return R::failure(Status::kInvalidArgument, "r0: initial position must be finite (km)");
  const StmBlocks<Scalar> blk = stm_blocks(tc, model);
  const Vec3<Scalar> b = Vec3<Scalar>::Zero() - blk.rr * r0;
  const auto in_plane = detail::solve_in_plane(blk.rv, Vec2<Scalar>(b.template head<2>()), opt.min_rcond);
  if (!in_plane) return R::failure(in_plane.status, in_plane.message);
  const Scalar q = model.cross_track_frequency;
  const auto vz = detail::solve_out_of_plane(detail::stm_terms(q, tc), q, b(2), opt.min_rcond);
  if (!vz) return R::failure(vz.status, vz.message);
  const Vec3<Scalar> v(in_plane.value(0), in_plane.value(1), vz.value);
  if (!v.allFinite()) return R::failure(Status::kInvalidArgument, detail::kVelocityOverflow);
  Vec6<Scalar> x0;
  x0 << r0, v;
  const auto range = max_range(x0, Scalar(0), tc, model);
  if (!range) return R::failure(range.status, range.message);
  const auto radial = max_radial(x0, Scalar(0), tc, model);
  if (!radial) return R::failure(radial.status, radial.message);
  CollisionCase<Scalar> c;
  c.v0 = v;
  c.speed = v.norm();
  c.r_max = range.value.value;
  c.t_r_max = range.value.t;
  c.y_max = radial.value.value;
  c.t_y_max = radial.value.t;
  detail::take_exact_start(r0.norm(), c.r_max, c.t_r_max);  // as collision_case_at
  detail::take_exact_start(r0(0), c.y_max, c.t_y_max);
  return R::success(c);
}

/// Linearization check (110): (r_max / R)^2, R = R_E + h the chief's orbit radius (km).
template <typename Scalar>
Scalar range_ratio_squared(Scalar r_max, Scalar R) noexcept {
  const Scalar q = r_max / R;
  return q * q;
}

/// Expansion check of Tables 3-4: 2 y_max / R.
template <typename Scalar>
Scalar radial_ratio(Scalar y_max, Scalar R) noexcept {
  return Scalar(2) * y_max / R;
}

/// Status codes of a batch, one byte per case (static_cast of cw::Status; 0 = ok).
using StatusCode = std::uint8_t;

/// Number of valid cases with r_max <= limit (km): the dissertation's "condicoes iniciais" counts.
template <typename Scalar>
std::size_t count_within(const Scalar* r_max, const StatusCode* status, std::size_t count,
                         Scalar limit) noexcept {
  std::size_t k = 0;
  for (std::size_t i = 0; i < count; ++i) k += (status[i] == 0 && r_max[i] <= limit) ? 1u : 0u;
  return k;
}

/// Number of valid cases with r_max <= limit (km) AND V0 >= threshold (km/s).
template <typename Scalar>
std::size_t count_fast(const Scalar* r_max, const Scalar* speed, const StatusCode* status,
                       std::size_t count, Scalar limit, Scalar threshold) noexcept {
  std::size_t k = 0;
  for (std::size_t i = 0; i < count; ++i) {
    k += (status[i] == 0 && r_max[i] <= limit && speed[i] >= threshold) ? 1u : 0u;
  }
  return k;
}

/// Histogram of V0 over the valid cases with r_max <= limit (Figs 9-12). `edges` (km/s, strictly
/// increasing, n_edges >= 2) delimit n_edges - 1 bins [e_i, e_{i+1}), the last one closed (like
/// numpy.histogram); speeds outside [e_0, e_last] are not counted. Writes n_edges - 1 counts.
template <typename Scalar>
Error speed_histogram(const Scalar* speed, const Scalar* r_max, const StatusCode* status,
                      std::size_t count, Scalar limit, const Scalar* edges, std::size_t n_edges,
                      std::size_t* bins) noexcept {
  if (n_edges < 2) return {Status::kInvalidArgument, "edges: need at least two bin edges"};
  for (std::size_t j = 0; j + 1 < n_edges; ++j) {
    if (!(edges[j] < edges[j + 1])) {
      return {Status::kInvalidArgument, "edges: bin edges must be finite and strictly increasing"};
    }
  }
  for (std::size_t j = 0; j + 1 < n_edges; ++j) bins[j] = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (status[i] != 0 || !(r_max[i] <= limit)) continue;
    const Scalar v = speed[i];
    if (!(v >= edges[0] && v <= edges[n_edges - 1])) continue;
    std::size_t lo = 0, hi = n_edges - 1;  // edges[lo] <= v, find the last such lo
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (edges[mid] <= v) lo = mid; else hi = mid;
    }
    ++bins[lo];
  }
  return {};
}

// Deprecated spellings (mean motion before the times, as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use max_range(x0, t0, t1, MeanMotion(n))")
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar n, Scalar t0, Scalar t1) noexcept {
  return max_range(x0, t0, t1, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use closest_approach(x0, t0, t1, MeanMotion(n))")
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar n, Scalar t0,
                                             Scalar t1) noexcept {
  return closest_approach(x0, t0, t1, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use max_radial(x0, t0, t1, MeanMotion(n))")
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar n, Scalar t0, Scalar t1) noexcept {
  return max_radial(x0, t0, t1, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use collision_case(r0, tc, MeanMotion(n))")
Result<CollisionCase<Scalar>> collision_case(const Vec3<Scalar>& r0, Scalar tc, Scalar n,
                                             const TargetingOptions<Scalar>& opt = {}) noexcept {
  return collision_case(r0, tc, MeanMotion<Scalar>(n), opt);
}

}  // namespace cw
