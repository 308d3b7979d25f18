#pragma once
/// @file targeting.hpp
/// Impulsive targeting on a coast arc: the initial velocity that brings the relative position to a
/// target at time t (collision when the target is the origin), and two-impulse rendezvous.
///
/// Frame: RSW (x radial, y along-track, z orbit normal). State [r; v]. Units: km, s, km/s, rad/s.
///
/// From r(t) = Phi_rr r0 + Phi_rv v0 (stm.hpp):  v0 = Phi_rv^-1 (r_f - Phi_rr r0).
/// With r_f = 0 this is the dissertation's collision velocity, eqs. (32)-(34), in general form.
/// Phi_rv splits into an in-plane 2x2 block and the out-of-plane scalar sin(nt)/n; either can be
/// singular: sin(nt) = 0 out of plane, det = (8 (1 - cos nt) - 3 nt sin nt) / n^2 = 0 in plane,
/// i.e. at whole periods nt = 2 pi k and where tan(nt/2) = 3 nt / 8 (first at nt = 8.83874284...).
/// Near those times the answer is ill-conditioned; instead of huge or NaN velocities the functions
/// return a failure that names the singular block. A target that coasting already reaches (the
/// right-hand side is exactly zero) is met with zero velocity even there.
///
/// radial_free_transfer_time solves the homework's eq. (16) for the transfer time: the time at
/// which the in-plane target is reached with no radial impulse (order: r0, v0x, rf, t_min, t_max,
/// MeanMotion(n)).

#include <algorithm>
#include <cmath>
#include <limits>

#include "cw/detail/roots.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Knobs of the singularity test.
template <typename Scalar>
struct TargetingOptions {
  /// Smallest accepted reciprocal condition number (sigma_min / sigma_max) of each Phi_rv block.
  /// The default sqrt(eps) keeps at least half of the working digits in the velocity.
  Scalar min_rcond = std::sqrt(std::numeric_limits<Scalar>::epsilon());
};

/// Reciprocal condition number below which a targeting solve is reported as ill-conditioned
/// (cwpy.IllConditionedWarning; docs/contract.md). Near a singular time the relative sensitivity
/// of the velocity to the transfer time is |d ln |v0| / d ln t| ~ 1 / rcond (measured: the product
/// is 0.98..1.00 within 30 s of half a period at 220 km, <= 0.3 elsewhere), so below 1e-2 a
/// relative error of t is amplified more than a hundredfold in v0.
template <typename Scalar>
inline constexpr Scalar kIllConditionedRcond = Scalar(1e-2);

/// A targeting velocity and the conditioning of the solve that produced it.
template <typename Scalar>
struct TargetingSolution {
  Vec3<Scalar> v = Vec3<Scalar>::Zero();  ///< initial velocity (km/s, RSW)
  /// The smallest reciprocal condition number of the Phi_rv blocks the solve used: sigma_min /
  /// sigma_max of the in-plane 2x2 block, |sin nt| / |nt| out of plane (a block whose right-hand
  /// side is exactly zero is not solved and does not count). 1 when no block was solved.
  Scalar rcond = Scalar(1);
};

/// The two impulses of a rendezvous: at departure and at arrival (km/s, RSW).
template <typename Scalar>
struct TwoImpulse {
  Vec3<Scalar> depart = Vec3<Scalar>::Zero();
  Vec3<Scalar> arrive = Vec3<Scalar>::Zero();
};

namespace detail {

/// sigma_min / sigma_max of a 2x2 matrix (closed form: sigma1 sigma2 = |det|, sum of squares = |A|_F^2).
template <typename Scalar>
Scalar rcond_2x2(const Mat2<Scalar>& a) noexcept {
  using std::abs;
  using std::sqrt;
  const Scalar scale = a.cwiseAbs().maxCoeff();
  if (!(scale > Scalar(0))) return Scalar(0);
  const Mat2<Scalar> b = a / scale;  // avoid under/overflow in the squares
  const Scalar det = abs(b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0));
  const Scalar fro2 = b.squaredNorm();
  const Scalar disc = sqrt((fro2 - Scalar(2) * det) * (fro2 + Scalar(2) * det));
  const Scalar smax2 = (fro2 + disc) / Scalar(2);
  return det / smax2;  // sigma_min / sigma_max = |det| / sigma_max^2
}

/// Solves the in-plane rows of Phi_rv v = b for (vx, vy); returns false when singular.
template <typename Scalar>
Result<Vec2<Scalar>> solve_in_plane(const Mat3<Scalar>& rv, const Vec2<Scalar>& b,
                                    Scalar min_rcond) noexcept {
  if (b.isZero(Scalar(0))) return Result<Vec2<Scalar>>::success(Vec2<Scalar>::Zero());
  const Mat2<Scalar> a = rv.template topLeftCorner<2, 2>();
  if (!(rcond_2x2(a) >= min_rcond)) {
    return Result<Vec2<Scalar>>::failure(
        Status::kSingularInPlane,
        "t: the in-plane block of Phi_rv is singular at this time (n t = 2 pi k, or tan(n t / 2) = "
        "3 n t / 8); use the along-track solution (no radial impulse) or another time");
  }
  // Cramer's rule on A / max|a_ij|: Phi_rv ~ t I for short transfers, and det ~ t^2 would
  // underflow into the subnormals (t = 3e-162 s lost 6 % of the answer) without the scaling.
  const Scalar scale = a.cwiseAbs().maxCoeff();
  const Mat2<Scalar> u = a / scale;
  const Scalar det = u(0, 0) * u(1, 1) - u(0, 1) * u(1, 0);
  Vec2<Scalar> v;
  v << (u(1, 1) * b(0) - u(0, 1) * b(1)) / det, (u(0, 0) * b(1) - u(1, 0) * b(0)) / det;
  v /= scale;
  return Result<Vec2<Scalar>>::success(v);
}

/// Solves sin(nt)/n vz = b; fails when sin(nt) is (numerically) zero. The relative condition
/// number of vz with respect to the phase is |nt cot nt|, so the test is |sin nt| >= min_rcond |nt|
/// (always true for small nt, where sin(nt)/n -> t).
template <typename Scalar>
Result<Scalar> solve_out_of_plane(const StmTerms<Scalar>& k, Scalar n, Scalar b,
                                  Scalar min_rcond) noexcept {
  using std::abs;
  if (b == Scalar(0)) return Result<Scalar>::success(Scalar(0));
  const Scalar s = k.s;
  if (!(abs(s) >= min_rcond * abs(k.x))) {
    return Result<Scalar>::failure(
        Status::kSingularOutOfPlane,
        "t: sin(n t) = 0, the out-of-plane motion cannot be targeted at this time; coast to z = 0 "
        "and null it (null_out_of_plane) or choose another time");
  }
  return Result<Scalar>::success(b * n / s);
}

/// A velocity too large for the working precision (|r| / t overflows, e.g. t = 1e-310 s).
inline constexpr const char* kVelocityOverflow =
    "t: the required velocity is not representable (overflow): the transfer time is too short for "
    "these distances";

template <typename Scalar>
Error check_targeting_inputs(const Vec3<Scalar>& r0, const Vec3<Scalar>& rf, Scalar t,
                             Scalar n) noexcept {
  if (const Error e = check_mean_motion(n); !e.ok()) return e;
  if (!(std::isfinite(t) && t != Scalar(0))) {
    return {Status::kInvalidArgument, "t: transfer time must be finite and non-zero (s)"};
  }
  // A subnormal phase carries only a few bits (and its rounding error is not representable), so
  // no velocity computed from it would be accurate.
  if (!(std::abs(n * t) >= std::numeric_limits<Scalar>::min())) {
    return {Status::kInvalidArgument,
            "t: transfer too short, the required velocity is not representable (n t is below the "
            "smallest normal number)"};
  }
  if (!r0.allFinite()) return {Status::kInvalidArgument, "r0: initial position must be finite (km)"};
  if (!rf.allFinite()) return {Status::kInvalidArgument, "rf: target position must be finite (km)"};
  return {};
}

}  // namespace detail

/// Initial velocity v0 with r(t) = rf on a coast arc from r0, v0 = Phi_rv^-1 (rf - Phi_rr r0),
/// with the reciprocal condition number of the blocks solved (TargetingSolution::rcond; compare
/// with kIllConditionedRcond). Fails like targeting_velocity.
template <typename Scalar>
Result<TargetingSolution<Scalar>> targeting_solve(const Vec3<Scalar>& r0, const Vec3<Scalar>& rf,
                                                  Scalar t, MeanMotion<Scalar> mean_n,
                                                  const TargetingOptions<Scalar>& opt = {}) noexcept {
  using std::abs;
  using R = Result<TargetingSolution<Scalar>>;
  const Scalar n = mean_n.value;
  if (const Error e = detail::check_targeting_inputs(r0, rf, t, n); !e.ok()) {
    return R::failure(e.status, e.message);
  }
  const auto terms = detail::stm_terms(n, t);
  const auto blk = detail::blocks_from_terms(terms, n);
  const Vec3<Scalar> b = rf - blk.rr * r0;
  const Vec2<Scalar> b_in = b.template head<2>();
  const auto in_plane = detail::solve_in_plane(blk.rv, b_in, opt.min_rcond);
  if (!in_plane) return R::failure(in_plane.status, in_plane.message);
  const auto out_of_plane = detail::solve_out_of_plane(terms, n, b(2), opt.min_rcond);
  if (!out_of_plane) return R::failure(out_of_plane.status, out_of_plane.message);
  TargetingSolution<Scalar> out;
  out.v = Vec3<Scalar>(in_plane.value(0), in_plane.value(1), out_of_plane.value);
  if (!out.v.allFinite()) return R::failure(Status::kInvalidArgument, detail::kVelocityOverflow);
  // The same numbers the singularity test judged (solve_in_plane, solve_out_of_plane).
  if (!b_in.isZero(Scalar(0))) {
    out.rcond = std::min(out.rcond, detail::rcond_2x2<Scalar>(blk.rv.template topLeftCorner<2, 2>()));
  }
  if (b(2) != Scalar(0)) out.rcond = std::min(out.rcond, Scalar(abs(terms.s) / abs(terms.x)));
  return R::success(out);
}

/// Initial velocity v0 with r(t) = rf on a coast arc from r0: v0 = Phi_rv^-1 (rf - Phi_rr r0).
/// t may be negative (the velocity at the end of an arc that started at rf). Dissertation (32)-(34)
/// for rf = 0.
template <typename Scalar>
Result<Vec3<Scalar>> targeting_velocity(const Vec3<Scalar>& r0, const Vec3<Scalar>& rf, Scalar t,
                                        MeanMotion<Scalar> mean_n,
                                        const TargetingOptions<Scalar>& opt = {}) noexcept {
  using R = Result<Vec3<Scalar>>;
  const auto s = targeting_solve(r0, rf, t, mean_n, opt);
  if (!s) return R::failure(s.status, s.message);
  return R::success(s.value.v);
}

/// Collision velocity: the v0 that brings the relative position r0 to the origin at t_c
/// (dissertation (32)-(34), here in RSW). V0 = |v0| is its eq. (35).
template <typename Scalar>
Result<Vec3<Scalar>> collision_velocity(const Vec3<Scalar>& r0, Scalar tc, MeanMotion<Scalar> n,
                                        const TargetingOptions<Scalar>& opt = {}) noexcept {
  return targeting_velocity<Scalar>(r0, Vec3<Scalar>::Zero(), tc, n, opt);
}

/// Along-track targeting with no radial impulse (homework sec. 3.1): keeps vx = v0x and solves the
/// along-track row of r(t) = rf for vy; fails with kUnreachable unless the radial row is then met
/// to `rel_tol` of its terms. The only in-plane way out at a whole period, where Phi_rv is singular.
/// Returns (vx, vy) = (v0x, vy).
template <typename Scalar>
Result<Vec2<Scalar>> along_track_velocity(const Vec3<Scalar>& r0, Scalar v0x,
                                          const Vec3<Scalar>& rf, Scalar t, MeanMotion<Scalar> mean_n,
                                          const TargetingOptions<Scalar>& opt = {}) noexcept {
  using std::abs;
  using R = Result<Vec2<Scalar>>;
  const Scalar n = mean_n.value;
  if (const Error e = detail::check_targeting_inputs(r0, rf, t, n); !e.ok()) {
    return R::failure(e.status, e.message);
  }
  if (!std::isfinite(v0x)) return R::failure(Status::kInvalidArgument, "v0: initial velocity must be finite (km/s)");
  const auto blk = stm_blocks(t, mean_n);
  const Vec3<Scalar> free_r = blk.rr * r0;
  const Scalar a = blk.rv(1, 1);  // (4 sin nt - 3 nt) / n
  const Scalar x = n * t;
  // a n = nt - 4 (nt - sin nt) has magnitude ~3 |nt|; it vanishes at nt = 0 and 4 sin nt = 3 nt.
  if (!(abs(a * n) >= opt.min_rcond * (Scalar(1) + Scalar(3) * abs(x)))) {
    return R::failure(Status::kSingularInPlane,
                      "t: the along-track coefficient (4 sin nt - 3 nt) / n vanishes at this time");
  }
  const Scalar vy = (rf(1) - free_r(1) - blk.rv(1, 0) * v0x) / a;
  const Scalar radial_miss = rf(0) - free_r(0) - blk.rv(0, 0) * v0x - blk.rv(0, 1) * vy;
  // Judge the radial miss against the size of the in-plane problem, not of the radial terms alone
  // (at a whole period those all vanish).
  const Scalar radial_scale = abs(rf(0)) + abs(rf(1)) + abs(free_r(0)) + abs(free_r(1)) +
                              abs(blk.rv(1, 0) * v0x) + abs(a * vy);
  if (abs(radial_miss) > opt.min_rcond * radial_scale) {
    return R::failure(Status::kUnreachable,
                      "rf: the radial target cannot be reached at this time without a radial impulse");
  }
  if (!std::isfinite(vy)) return R::failure(Status::kInvalidArgument, detail::kVelocityOverflow);
  return R::success(Vec2<Scalar>(v0x, vy));
}

/// Two-impulse rendezvous from x0 to the target state xf (default: the chief, the origin at rest)
/// in time t: depart = v_req - v0, arrive = vf - v(t). With `radial_impulse == false` the departure
/// impulse has no radial component (along_track_velocity); with `out_of_plane == false` z is left
/// alone (no z impulses), for a separate coast-then-burn (null_out_of_plane).
template <typename Scalar>
Result<TwoImpulse<Scalar>> rendezvous(const Vec6<Scalar>& x0, const Vec6<Scalar>& xf, Scalar t,
                                      MeanMotion<Scalar> mean_n, bool radial_impulse = true,
                                      bool out_of_plane = true,
                                      const TargetingOptions<Scalar>& opt = {}) noexcept {
  using R = Result<TwoImpulse<Scalar>>;
  const Scalar n = mean_n.value;
  if (!x0.allFinite()) return R::failure(Status::kInvalidArgument, "x0: initial state must be finite");
  if (!xf.allFinite()) return R::failure(Status::kInvalidArgument, "target: target state must be finite");
  const Vec3<Scalar> r0 = x0.template head<3>();
  const Vec3<Scalar> v0 = x0.template tail<3>();
  const Vec3<Scalar> rf = xf.template head<3>();
  if (const Error e = detail::check_targeting_inputs(r0, rf, t, n); !e.ok()) {
    return R::failure(e.status, e.message);
  }
  const auto terms = detail::stm_terms(n, t);
  const auto blk = detail::blocks_from_terms(terms, n);
  const Vec3<Scalar> b = rf - blk.rr * r0;  // what Phi_rv v_req must supply
  Vec3<Scalar> v_req = v0;
  if (radial_impulse) {
    const auto v = detail::solve_in_plane(blk.rv, Vec2<Scalar>(b.template head<2>()), opt.min_rcond);
    if (!v) return R::failure(v.status, v.message);
    v_req.template head<2>() = v.value;
  } else {
    const auto v = along_track_velocity(r0, v0(0), rf, t, mean_n, opt);
    if (!v) return R::failure(v.status, v.message);
    v_req(1) = v.value(1);
  }
  if (out_of_plane) {
    const auto vz = detail::solve_out_of_plane(terms, n, b(2), opt.min_rcond);
    if (!vz) return R::failure(vz.status, vz.message);
    v_req(2) = vz.value;
  }
  TwoImpulse<Scalar> dv;
  dv.depart = v_req - v0;
  const Vec3<Scalar> v_end = blk.vr * r0 + blk.vv * v_req;
  dv.arrive = xf.template tail<3>() - v_end;
  if (!out_of_plane) dv.arrive(2) = Scalar(0);
  if (!(dv.depart.allFinite() && dv.arrive.allFinite())) {
    return R::failure(Status::kInvalidArgument, detail::kVelocityOverflow);
  }
  return R::success(dv);
}

/// A departure that reaches the in-plane target without a radial impulse (homework eq. (16)).
template <typename Scalar>
struct RadialFreeTransfer {
  Scalar t = Scalar(0);                    ///< transfer time (s)
  Vec2<Scalar> v = Vec2<Scalar>::Zero();   ///< required in-plane velocity (vx = v0x, vy), km/s
};

namespace detail {

/// In-plane required velocity of targeting_velocity (RSW), written with the half phase
/// S = sin(nt/2), C = cos(nt/2): det(n Phi_rv) = 2 S (8 S - 3 nt C) and, with
/// b = rf - Phi_rr r0 (bx = rfx - (1 + 6 S^2) x0, by = rfy + 6 (nt - sin nt) x0 - y0),
///   vx = n ((8 S C - 3 nt) bx - 4 S^2 by) / (2 S (8 S - 3 nt C)),
///   vy = n (2 S bx + C by) / (8 S - 3 nt C).
/// The common factor S is cancelled in vy, so vy stays finite at whole periods (S = 0), where the
/// homework's transfer lands; vx keeps it (0/0 only at S = 0 exactly, which the root search does
/// not evaluate: near it S^2 / S is computed without loss).
template <typename Scalar>
struct InPlaneRequired {
  Scalar vx;
  Scalar vy;
};

template <typename Scalar>
InPlaneRequired<Scalar> in_plane_required(const Vec3<Scalar>& r0, const Vec3<Scalar>& rf, Scalar n,
                                          Scalar t) noexcept {
  using std::cos;
  using std::sin;
  const StmTerms<Scalar> k = stm_terms(n, t);
  const Scalar half = k.x / Scalar(2);
  const Scalar sh = sin(half), ch = cos(half);
  const Scalar bx = rf(0) - (Scalar(1) + Scalar(6) * sh * sh) * r0(0);
  const Scalar by = rf(1) + Scalar(6) * k.xms * r0(0) - r0(1);
  const Scalar q = Scalar(8) * sh - Scalar(3) * k.x * ch;
  const Scalar vx = n * ((Scalar(8) * sh * ch - Scalar(3) * k.x) * bx - Scalar(4) * sh * sh * by) /
                    (Scalar(2) * sh * q);
  const Scalar vy = n * (Scalar(2) * sh * bx + ch * by) / q;
  return {vx, vy};
}

}  // namespace detail

/// Homework eq. (16): the transfer time t at which the in-plane target rf (RSW, km) is reached from
/// r0 with the radial velocity kept at v0x, i.e. the first t in [t_min, t_max] where the radial
/// component of the required velocity v_req = Phi_rv^-1 (rf - Phi_rr r0) equals v0x (no radial
/// impulse). For the homework (r0 = (0, -1, 1) km, v0x = 0, rf = 0) eq. (16) reads
/// 2 pi (cos(pi t / 3000) - 1) / (24000 cos(pi t / 3000) + 3 pi t sin(pi t / 3000) - 24000) = 0,
/// which is -vx_req with n = pi / 3000; its root is t = 6000 s = one period, where Phi_rv is
/// itself singular: numerator and determinant vanish together (a removable 0/0 through which
/// vx_req changes sign), and the returned vy is the finite limit of detail::in_plane_required.
///
/// Method: sign changes of vx_req(t) - v0x are bracketed on a uniform grid (step T / 256,
/// T = 2 pi / n) and refined by Brent's method (detail/roots.hpp); a sign change where |vx_req|
/// grows instead of vanishing is a pole (det Phi_rv = 0, non-zero numerator) and is skipped. Two
/// sign changes closer than the step (a root next to a pole) can be missed: narrow the interval.
/// Fails with kUnreachable when no root lies in [t_min, t_max].
template <typename Scalar>
Result<RadialFreeTransfer<Scalar>> radial_free_transfer_time(const Vec3<Scalar>& r0, Scalar v0x,
                                                             const Vec3<Scalar>& rf, Scalar t_min,
                                                             Scalar t_max,
                                                             MeanMotion<Scalar> mean_n) noexcept {
  using std::abs;
  using R = Result<RadialFreeTransfer<Scalar>>;
  const Scalar n = mean_n.value;
  if (const Error e = check_mean_motion(n); !e.ok()) return R::failure(e.status, e.message);
  if (!r0.allFinite()) return R::failure(Status::kInvalidArgument, "r0: initial position must be finite (km)");
  if (!rf.allFinite()) return R::failure(Status::kInvalidArgument, "rf: target position must be finite (km)");
  if (!std::isfinite(v0x)) {
    return R::failure(Status::kInvalidArgument, "v0x: initial radial velocity must be finite (km/s)");
  }
  if (!(std::isfinite(t_min) && std::isfinite(t_max) && t_min > Scalar(0) && t_max > t_min)) {
    return R::failure(Status::kInvalidArgument,
                      "t_min, t_max: the search interval needs 0 < t_min < t_max, finite (s)");
  }
  const Scalar period = Scalar(2 * kPi) / n;
  const Scalar span = (t_max - t_min) / (period / Scalar(256));
  if (!(span <= Scalar(1e7))) {
    return R::failure(Status::kInvalidArgument,
                      "t_max: the search interval spans more than 39000 periods; narrow it");
  }
  auto g = [&](Scalar t) { return detail::in_plane_required(r0, rf, n, t).vx - v0x; };
  const long steps = static_cast<long>(std::ceil(span)) < 1 ? 1 : static_cast<long>(std::ceil(span));
  const Scalar h = (t_max - t_min) / static_cast<Scalar>(steps);
  Scalar a = t_min, ga = g(a);
  for (long i = 1; i <= steps; ++i) {
    const Scalar b = i == steps ? t_max : t_min + h * static_cast<Scalar>(i);
    const Scalar gb = g(b);
    Scalar root = Scalar(0);
    bool found = false;
    if (ga == Scalar(0)) {
      root = a;
      found = true;
    } else if (std::isfinite(ga) && std::isfinite(gb) && (ga < Scalar(0)) != (gb < Scalar(0))) {
      const auto rr = detail::brent_root(g, a, b, ga, gb, Scalar(0));
      root = rr.x;
      // A pole also changes sign: there |g| grows towards the final bracket instead of vanishing.
      found = rr.ok() && !(abs(rr.fx) > (abs(ga) < abs(gb) ? abs(ga) : abs(gb)));
    }
    if (found) {
      RadialFreeTransfer<Scalar> out;
      out.t = root;
      out.v = Vec2<Scalar>(v0x, detail::in_plane_required(r0, rf, n, root).vy);
      if (!out.v.allFinite()) return R::failure(Status::kInvalidArgument, detail::kVelocityOverflow);
      return R::success(out);
    }
    a = b;
    ga = gb;
  }
  if (ga == Scalar(0)) {  // the root is t_max itself
    RadialFreeTransfer<Scalar> out;
    out.t = t_max;
    out.v = Vec2<Scalar>(v0x, detail::in_plane_required(r0, rf, n, t_max).vy);
    return R::success(out);
  }
  return R::failure(Status::kUnreachable,
                    "t_min, t_max: no transfer time in [t_min, t_max] reaches the in-plane target "
                    "without a radial impulse");
}

/// Coast until the out-of-plane motion crosses z = 0, then cancel vz (homework sec. 3.2).
template <typename Scalar>
struct OutOfPlaneNull {
  Scalar t = Scalar(0);   ///< first time >= 0 with z(t) = 0 (s)
  Scalar dvz = Scalar(0); ///< impulse that cancels vz there (km/s)
};

/// z(t) = rho sin(nt + psi) with rho = hypot(z0, vz0 / n), psi = atan2(z0, vz0 / n); the first zero
/// at or after t = 0 is nt = k pi - psi, where vz = rho n cos(k pi) is cancelled by dvz = -vz.
template <typename Scalar>
Result<OutOfPlaneNull<Scalar>> null_out_of_plane(Scalar z0, Scalar vz0, MeanMotion<Scalar> mean_n) noexcept {
  using std::atan2;
  using std::hypot;
  using R = Result<OutOfPlaneNull<Scalar>>;
  const Scalar n = mean_n.value;
  if (const Error e = check_mean_motion(n); !e.ok()) return R::failure(e.status, e.message);
  if (!(std::isfinite(z0) && std::isfinite(vz0))) {
    return R::failure(Status::kInvalidArgument, "z0, vz0: out-of-plane state must be finite");
  }
  OutOfPlaneNull<Scalar> out;
  if (z0 == Scalar(0)) {  // already at the node
    out.dvz = -vz0;
    return R::success(out);
  }
  const Scalar u = vz0 / n;
  const Scalar psi = atan2(z0, u);  // in (-pi, pi], non-zero here
  const bool second_node = psi > Scalar(0);  // k = 1, else k = 0
  out.t = (second_node ? Scalar(kPi) - psi : -psi) / n;
  // At the node, vz = rho n cos(k pi).
  const Scalar rho_n = hypot(z0, u) * n;
  out.dvz = second_node ? rho_n : -rho_n;
  return R::success(out);
}

// Deprecated spellings (the mean motion as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use targeting_velocity(r0, rf, t, MeanMotion(n))")
Result<Vec3<Scalar>> targeting_velocity(const Vec3<Scalar>& r0, const Vec3<Scalar>& rf, Scalar t,
                                        Scalar n, const TargetingOptions<Scalar>& opt = {}) noexcept {
  return targeting_velocity(r0, rf, t, MeanMotion<Scalar>(n), opt);
}
template <typename Scalar>
CW_DEPRECATED("use collision_velocity(r0, tc, MeanMotion(n))")
Result<Vec3<Scalar>> collision_velocity(const Vec3<Scalar>& r0, Scalar tc, Scalar n,
                                        const TargetingOptions<Scalar>& opt = {}) noexcept {
  return collision_velocity(r0, tc, MeanMotion<Scalar>(n), opt);
}
template <typename Scalar>
CW_DEPRECATED("use along_track_velocity(r0, v0x, rf, t, MeanMotion(n))")
Result<Vec2<Scalar>> along_track_velocity(const Vec3<Scalar>& r0, Scalar v0x, const Vec3<Scalar>& rf,
                                          Scalar t, Scalar n,
                                          const TargetingOptions<Scalar>& opt = {}) noexcept {
  return along_track_velocity(r0, v0x, rf, t, MeanMotion<Scalar>(n), opt);
}
template <typename Scalar>
CW_DEPRECATED("use rendezvous(x0, xf, t, MeanMotion(n), ...)")
Result<TwoImpulse<Scalar>> rendezvous(const Vec6<Scalar>& x0, const Vec6<Scalar>& xf, Scalar t, Scalar n,
                                      bool radial_impulse = true, bool out_of_plane = true,
                                      const TargetingOptions<Scalar>& opt = {}) noexcept {
  return rendezvous(x0, xf, t, MeanMotion<Scalar>(n), radial_impulse, out_of_plane, opt);
}
template <typename Scalar>
CW_DEPRECATED("use radial_free_transfer_time(r0, v0x, rf, t_min, t_max, MeanMotion(n))")
Result<RadialFreeTransfer<Scalar>> radial_free_transfer_time(const Vec3<Scalar>& r0, Scalar v0x,
                                                             const Vec3<Scalar>& rf, Scalar n,
                                                             Scalar t_min, Scalar t_max) noexcept {
  return radial_free_transfer_time(r0, v0x, rf, t_min, t_max, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use null_out_of_plane(z0, vz0, MeanMotion(n))")
Result<OutOfPlaneNull<Scalar>> null_out_of_plane(Scalar z0, Scalar vz0, Scalar n) noexcept {
  return null_out_of_plane(z0, vz0, MeanMotion<Scalar>(n));
}

}  // namespace cw
