#pragma once
/// @file detail/closest_approach_design_impl.hpp
/// Internals of MissMetric::kClosestApproach (cw/maneuver.hpp): the minimum-propellant burn whose
/// certified closest approach over the encounter window reaches the requirement.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle. Units: km, s, kg, km/s, rad/s.
///
/// Method. The encounter-plane miss |P r(t_c)| (MissMetric::kEncounterPlane) is a smooth surrogate
/// with analytic gradients, exact for a rectilinear encounter; the real encounter is curved and the
/// burn may overlap the window, so the surrogate design is verified: its closest approach over
/// [window_start, window_end] is computed from the burn plan (cw/collision.hpp closest_approach:
/// coast pieces certified exactly, the thrust piece densely sampled and refined), and while it
/// misses the requirement (short: unsafe; long: wasted propellant) the surrogate's requirement is
/// solved for closest = required (bracket, then secant steps; for a fast encounter none is
/// needed, the two agree to ~1e-7 relative for short burns far from t_c). The design returned
/// always has closest >= required (within 1e-6 relative above it when the search converges), or
/// the search fails with kUnreachable.
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <cmath>
#include <limits>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {
namespace detail {

/// Most redesigns with a tightened surrogate requirement before giving up.
inline constexpr int kMaxTightenings = 16;

/// The closest-approach window in double, defaulted to tc -+ a quarter period (from t >= 0).
inline Result<Vec2<double>> approach_window(double tc, double n, double start, double end) noexcept {
  using R = Result<Vec2<double>>;
  const double quarter = 0.5 * kPi / n;
  const double a = std::isnan(start) ? std::fmax(0.0, tc - quarter) : start;
  const double b = std::isnan(end) ? tc + quarter : end;
  if (!(std::isfinite(a) && std::isfinite(b) && a >= 0.0 && b >= a)) {
    return R::failure(Status::kInvalidArgument,
                      "window: the closest-approach window must be finite with 0 <= window_start "
                      "<= window_end (s)");
  }
  return R::success(Vec2<double>(a, b));
}

/// Certified closest approach over the window of the coast (duration 0) or of the designed burn.
template <typename Scalar = double>
Result<ArcExtremum<double>> design_closest(const Encounter<double>& enc,
                                           const ManeuverVehicle<double>& v,
                                           const BurnDesign<double>& d,
                                           const Vec2<double>& w) noexcept {
  if (!(d.duration > 0.0)) {
    return with_model(enc.model, enc.n, [&](const auto& m) {
      return closest_approach<double>(enc.x0, w(0), w(1), m);
    });
  }
  LinearMassArc<double> arc;
  arc.start = d.start;
  arc.duration = d.duration;
  arc.m0 = v.m0;
  arc.mdot = d.mdot;
  arc.ve = v.ve * d.u;
  arc.thruster = v.thruster;
  arc.dry_mass = v.dry_mass;
  BurnPlan<double, 1> plan;
  if (const Error e = plan.add(arc); !e.ok()) {
    return Result<ArcExtremum<double>>::failure(e.status, e.message);
  }
  return with_model(enc.model, enc.n, [&](const auto& m) {
    return closest_approach(enc.x0, w(0), w(1), m, plan);
  });
}

inline DesignOptions<double> surrogate_options(const DesignOptions<double>& o) noexcept {
  DesignOptions<double> s = o;
  s.metric = MissMetric::kEncounterPlane;
  return s;
}

/// The surrogate design's miss fields replaced by the closest approaches (with and without it).
template <typename Scalar = double>
Result<BurnDesign<double>> with_closest(const Encounter<double>& enc,
                                        const ManeuverVehicle<double>& v,
                                        BurnDesign<double> d, const Vec2<double>& w) noexcept {
  using R = Result<BurnDesign<double>>;
  const auto with = design_closest(enc, v, d, w);
  if (!with) return R::failure(with.status, with.message);
  BurnDesign<double> coast = d;
  coast.duration = 0.0;
  const auto without = design_closest(enc, v, coast, w);
  if (!without) return R::failure(without.status, without.message);
  d.miss = with.value.value;
  d.coast_miss = without.value.value;
  return R::success(d);
}

template <typename Scalar>
Result<BurnDesign<Scalar>> cast_result(const Result<BurnDesign<double>>& r) noexcept {
  if (!r) return Result<BurnDesign<Scalar>>::failure(r.status, r.message);
  return Result<BurnDesign<Scalar>>::success(cast_design<Scalar>(r.value));
}

template <typename Scalar>
Result<BurnDesign<Scalar>> evaluate_closest_approach(const Encounter<Scalar>& enc,
                                                     const ManeuverVehicle<Scalar>& vehicle,
                                                     Scalar start, Scalar duration, Scalar mdot,
                                                     const DesignOptions<Scalar>& opt) noexcept {
  using R = Result<BurnDesign<double>>;
  const Encounter<double> e = to_double(enc);
  const ManeuverVehicle<double> v = to_double(vehicle);
  const DesignOptions<double> o = to_double(opt);
  if (const Error er = check_encounter(e); !er.ok()) return cast_result<Scalar>(R::failure(er.status, er.message));
  const auto w = approach_window(e.tc, e.n, o.window_start, o.window_end);
  if (!w) return cast_result<Scalar>(R::failure(w.status, w.message));
  const auto d = evaluate_burn<double>(e, v, double(start), double(duration), double(mdot),
                                       surrogate_options(o));
  if (!d) return cast_result<Scalar>(d);
  return cast_result<Scalar>(with_closest(e, v, d.value, w.value));
}

template <typename Scalar>
Result<BurnDesign<Scalar>> design_closest_approach(const Encounter<Scalar>& enc,
                                                   const ManeuverVehicle<Scalar>& vehicle,
                                                   Scalar required,
                                                   const DesignOptions<Scalar>& opt) noexcept {
  using R = Result<BurnDesign<double>>;
  const Encounter<double> e = to_double(enc);
  const ManeuverVehicle<double> v = to_double(vehicle);
  const DesignOptions<double> surrogate = surrogate_options(to_double(opt));
  const double req = double(required);
  if (const Error er = check_encounter(e); !er.ok()) return cast_result<Scalar>(R::failure(er.status, er.message));
  if (!(std::isfinite(req) && req >= 0.0)) {
    return cast_result<Scalar>(R::failure(Status::kInvalidArgument,
                                          "required: required miss must be finite and >= 0 (km)"));
  }
  const auto w = approach_window(e.tc, e.n, surrogate.window_start, surrogate.window_end);
  if (!w) return cast_result<Scalar>(R::failure(w.status, w.message));
  // The coast already clears the requirement: no burn (a zero requirement gives the zero design).
  const auto none = design_min_propellant<double>(e, v, 0.0, surrogate);
  if (!none) return cast_result<Scalar>(none);
  const auto coast = with_closest(e, v, none.value, w.value);
  if (!coast || coast.value.coast_miss >= req) return cast_result<Scalar>(coast);
  // closest(target) is increasing and nearly affine in the surrogate requirement, not
  // proportional (measured slope ~0.4 for a slow encounter), and the surrogate can err either
  // way: short (the design is unsafe) or long (it wastes propellant: 1.57 km for 1.0055 km with
  // equal components at t_c = 2000 s). So the target is solved for closest(target) = required:
  // scaled by required / closest, then extrapolated secant steps until the root is bracketed,
  // then secant steps inside the bracket (bisection when a step leaves it). Aimed a hair above the requirement; the answer is
  // the feasible design (closest >= required) of the lowest target met, within 1e-6 relative of
  // the requirement or after kMaxTightenings designs.
  const double aim = req * (1.0 + 1e-9);
  const double good_enough = req * (1.0 + 1e-6);
  double target = req;
  double lo_t = 0.0, lo_c = -1.0;  // a target whose closest approach falls short
  double hi_t = 0.0, hi_c = -1.0;  // the lowest target met whose closest approach suffices
  double prev_t = 0.0, prev_c = -1.0;  // the previous design
  Result<BurnDesign<double>> best = R::failure(Status::kUnreachable, "");
  for (int k = 0; k < kMaxTightenings; ++k) {
    const auto d = design_min_propellant<double>(e, v, target, surrogate);
    if (!d) {
      if (hi_c >= 0.0 && d.status != Status::kCancelled) break;
      return cast_result<Scalar>(d);
    }
    const auto checked = with_closest(e, v, d.value, w.value);
    if (!checked) return cast_result<Scalar>(checked);
    const double closest = checked.value.miss;
    if (closest >= req) {
      if (hi_c < 0.0 || target < hi_t) {
        hi_t = target;
        hi_c = closest;
        best = checked;
      }
      if (closest <= good_enough) break;
    } else if (lo_c < 0.0 || target > lo_t) {
      lo_t = target;
      lo_c = closest;
    }
    double next = closest > 0.0 ? target * (aim / closest) : 2.0 * target;
    if (prev_c >= 0.0 && closest != prev_c) {
      // not yet bracketed: extrapolate the secant through the last two designs, 1.5 times the
      // step (closest is concave in the target, so the plain secant undershoots the root)
      const double step = (aim - closest) * (target - prev_t) / (closest - prev_c);
      if (std::isfinite(step) && (step > 0.0) == (closest < req)) next = target + 1.5 * step;
    }
    prev_t = target;
    prev_c = closest;
    if (lo_c >= 0.0 && hi_c >= 0.0) {
      next = hi_c > lo_c ? lo_t + (aim - lo_c) * (hi_t - lo_t) / (hi_c - lo_c) : 0.5 * (lo_t + hi_t);
      if (!(next > lo_t && next < hi_t)) next = 0.5 * (lo_t + hi_t);
    }
    if (!(std::isfinite(next) && next > 0.0) || next == target) break;
    target = next;
  }
  if (hi_c >= 0.0) return cast_result<Scalar>(best);
  return cast_result<Scalar>(R::failure(
      Status::kUnreachable,
      "required: the closest approach over the window could not be brought to the requirement "
      "(the encounter-plane design keeps falling short; widen the burn window or lower the "
      "requirement)"));
}

}  // namespace detail
}  // namespace cw
