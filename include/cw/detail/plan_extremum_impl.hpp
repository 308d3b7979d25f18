#pragma once
/// @file detail/plan_extremum_impl.hpp
/// Internals of the burn-plan extrema of cw/collision.hpp (closest approach, maximum range and
/// maximum radial coordinate over a window with thrust arcs).
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [x, y, z, vx, vy, vz].
/// Units: km, s, km/s, rad/s.
///
/// The window [t0, t1] is cut at every arc's start and effective end (burnout included). A coast
/// piece is solved by the certified coast-arc scan (max_range / closest_approach / max_radial of
/// cw/collision.hpp) from the state at its start. On a thrust piece the closed form of the arc
/// (cw/burn.hpp arc_propagate) is sampled at m = max(64, ceil(length / max_step)) equal steps; the
/// slope of the objective (r . v = (d|r|^2/dt) / 2 for the ranges, vx for the radial coordinate)
/// changing sign between two samples in the wanted direction (+ to - for a maximum, - to + for a
/// minimum) brackets a stationary point, refined by Brent's root finder (cw/detail/roots.hpp) on
/// the closed form. Candidates: the piece's ends, every refined point and the best sample, so the
/// answer is never worse than the dense samples. A stationary point of a thrust piece is missed
/// only if the slope changes sign twice within one step (two extrema closer than max_step).

#include <cmath>
#include <cstddef>

#include "cw/burn.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/detail/roots.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Which extremum over a burn plan (cw/collision.hpp plan_extremum).
enum class PlanExtremumKind {
  kMinRange = 0,   ///< closest approach, min |r(t)|
  kMaxRange = 1,   ///< max |r(t)|
  kMaxRadial = 2,  ///< max of the radial coordinate RSW x (the dissertation's y)
};

template <typename Scalar>
struct ArcExtremum;
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                      MeanMotion<Scalar> n) noexcept;
template <typename Scalar>
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                             MeanMotion<Scalar> n) noexcept;
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                       MeanMotion<Scalar> n) noexcept;
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_range(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                      const SchweighartSedwick<Scalar>& model) noexcept;
template <typename Scalar>
Result<ArcExtremum<Scalar>> closest_approach(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                             const SchweighartSedwick<Scalar>& model) noexcept;
template <typename Scalar>
Result<ArcExtremum<Scalar>> max_radial(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                       const SchweighartSedwick<Scalar>& model) noexcept;

namespace detail {

/// Most samples the thrust-arc scan takes on one arc (~0.1 s of work): a bound on max_step.
inline constexpr double kMaxThrustSamples = 1e7;

/// The objective and its sign-carrying slope at one state.
template <typename Scalar>
Scalar plan_objective(PlanExtremumKind kind, const Vec6<Scalar>& x) noexcept {
  return kind == PlanExtremumKind::kMaxRadial ? x(0) : x.template head<3>().norm();
}

template <typename Scalar>
Scalar plan_slope(PlanExtremumKind kind, const Vec6<Scalar>& x) noexcept {
  return kind == PlanExtremumKind::kMaxRadial ? x(3)
                                              : x.template head<3>().dot(x.template tail<3>());
}

/// The running best candidate (the minimum for kMinRange, else the maximum).
template <typename Scalar>
struct PlanBest {
  PlanExtremumKind kind;
  bool found = false;
  Scalar t = Scalar(0);
  Scalar value = Scalar(0);

  void consider(Scalar tc, Scalar v) noexcept {
    const bool better = kind == PlanExtremumKind::kMinRange ? v < value : v > value;
    if (!found || better) {
      found = true;
      t = tc;
      value = v;
    }
  }
};

/// Extremum over the coast piece [a, b] starting from the state xa at time a (the model's
/// certified coast-arc scan, cw/collision.hpp).
template <typename Scalar, class Model>
Error coast_piece(PlanBest<Scalar>& best, const Vec6<Scalar>& xa, const Model& model, Scalar a,
                  Scalar b) noexcept {
  const Scalar len = b - a;
  Result<ArcExtremum<Scalar>> r = best.kind == PlanExtremumKind::kMaxRadial
                                      ? max_radial(xa, Scalar(0), len, model)
                                      : (best.kind == PlanExtremumKind::kMaxRange
                                             ? max_range(xa, Scalar(0), len, model)
                                             : closest_approach(xa, Scalar(0), len, model));
  if (!r) return {r.status, r.message};
  best.consider(r.value.t == len ? b : a + r.value.t, r.value.value);
  return {};
}

/// Thrust samples between two stop checks of plan_extremum (~0.1 ms of arc propagations).
inline constexpr long kPlanSamplesPerCheck = 256;

/// Extremum over the thrust piece [a, b] of `arc`, from the state xs at the arc start (file comment).
/// Returns false when `cancel` stopped it (cw/parallel.hpp; checked every kPlanSamplesPerCheck).
template <typename Scalar, class Model>
bool thrust_piece(PlanBest<Scalar>& best, const Vec6<Scalar>& xs, const Model& model,
                  const BurnArc<Scalar>& arc, Scalar a, Scalar b, Scalar max_step,
                  Cancellation* cancel) noexcept {
  const Scalar s0 = arc.start();
  const PlanExtremumKind kind = best.kind;
  auto state = [&](Scalar t) { return arc_propagate(xs, t - s0, model, arc); };
  auto slope = [&](Scalar t) { return plan_slope(kind, state(t)); };
  const bool maximize = kind != PlanExtremumKind::kMinRange;
  const Scalar steps_real = std::ceil((b - a) / max_step);
  const long steps = steps_real > Scalar(64) ? static_cast<long>(steps_real) : 64L;
  const Scalar h = (b - a) / static_cast<Scalar>(steps);
  Scalar t_prev = a;
  Vec6<Scalar> x_prev = state(a);
  Scalar g_prev = plan_slope(kind, x_prev);
  best.consider(a, plan_objective(kind, x_prev));
  for (long k = 1; k <= steps; ++k) {
    if (k % kPlanSamplesPerCheck == 0 && stop_requested(cancel, true)) return false;
    const Scalar t = k == steps ? b : a + static_cast<Scalar>(k) * h;
    const Vec6<Scalar> x = state(t);
    const Scalar g = plan_slope(kind, x);
    best.consider(t, plan_objective(kind, x));
    const bool turns = maximize ? (g_prev > Scalar(0) && g <= Scalar(0))
                                : (g_prev < Scalar(0) && g >= Scalar(0));
    if (turns) {
      const Scalar tr = brent_root(slope, t_prev, t, g_prev, g, Scalar(0)).x;
      best.consider(tr, plan_objective(kind, state(tr)));
    }
    t_prev = t;
    g_prev = g;
  }
  return true;
}

template <typename Scalar, std::size_t K, class Model>
Error check_plan_extremum(PlanExtremumKind kind, const Vec6<Scalar>& x0, const Model& model,
                          const BurnPlan<Scalar, K>& plan, Scalar t0, Scalar t1,
                          Scalar max_step) noexcept {
  const int k = static_cast<int>(kind);
  if (k < 0 || k > 2) {
    return {Status::kInvalidArgument, "kind: must be min_range, max_range or max_radial"};
  }
  if (const Error e = check_model(model); !e.ok()) return e;
  if (!x0.allFinite()) return {Status::kInvalidArgument, "x0: initial state must be finite"};
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 <= t1)) {
    return {Status::kInvalidArgument, "t0, t1: window bounds must be finite with t0 <= t1 (s)"};
  }
  if (!(std::isfinite(max_step) && max_step > Scalar(0))) {
    return {Status::kInvalidArgument, "max_step: thrust-arc sampling step must be finite and > 0 (s)"};
  }
  if (const Error e = plan.validate(); !e.ok()) return e;
  for (const BurnArc<Scalar>& arc : plan) {
    const Scalar a = arc.start() > t0 ? arc.start() : t0;
    const Scalar b = arc.end() < t1 ? arc.end() : t1;
    if (b > a && !((b - a) / max_step <= Scalar(kMaxThrustSamples))) {
      return {Status::kInvalidArgument,
              "max_step: too small for the thrust arcs in the window (more than 1e7 samples per "
              "arc; (arc length) / max_step must be <= 1e7)"};
    }
  }
  return {};
}

/// The extremum over [t0, t1] of `kind` with `plan` under `model` (MeanMotion or
/// SchweighartSedwick, cw/relative_model.hpp; file comment). Inputs checked. With `cancel` the
/// thrust sampling stops once it is set (Status::kCancelled).
template <typename Scalar, std::size_t K, class Model>
Result<ArcExtremum<Scalar>> plan_extremum_in(PlanExtremumKind kind, const Vec6<Scalar>& x0,
                                             const Model& n, const BurnPlan<Scalar, K>& plan,
                                             Scalar t0, Scalar t1, Scalar max_step,
                                             Cancellation* cancel = nullptr) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  if (const Error e = check_plan_extremum(kind, x0, n, plan, t0, t1, max_step); !e.ok()) {
    return R::failure(e.status, e.message);
  }
  PlanBest<Scalar> best{kind};
  Scalar cursor = t0;
  for (const BurnArc<Scalar>& arc : plan) {
    const Scalar s = arc.start(), e = arc.end();
    if (!(e > cursor) || !(e > s)) continue;  // before the window (or the cursor), or empty
    if (s >= t1) break;
    if (s > cursor) {
      const Error err = coast_piece(best, propagate(x0, cursor, n, plan), n, cursor, s);
      if (!err.ok()) return R::failure(err.status, err.message);
      cursor = s;
    }
    const Scalar b = e < t1 ? e : t1;
    if (!thrust_piece(best, propagate(x0, s, n, plan), n, arc, cursor, b,
                      max_step, cancel)) {
      return R::failure(Status::kCancelled, "plan_extremum: cancelled");
    }
    cursor = b;
  }
  if (cursor < t1 || !best.found) {
    const Error err = coast_piece(best, propagate(x0, cursor, n, plan), n, cursor, t1);
    if (!err.ok()) return R::failure(err.status, err.message);
  }
  ArcExtremum<Scalar> out;
  out.t = best.t;
  out.value = best.value;
  return R::success(out);
}

/// plan_extremum_in for the CW model of mean motion n (rad/s).
template <typename Scalar, std::size_t K>
Result<ArcExtremum<Scalar>> plan_extremum(PlanExtremumKind kind, const Vec6<Scalar>& x0, Scalar n,
                                          const BurnPlan<Scalar, K>& plan, Scalar t0, Scalar t1,
                                          Scalar max_step, Cancellation* cancel = nullptr) noexcept {
  return plan_extremum_in(kind, x0, MeanMotion<Scalar>(n), plan, t0, t1, max_step, cancel);
}

}  // namespace detail
}  // namespace cw
