#pragma once
/// @file detail/maneuver_impl.hpp
/// Internals of cw/maneuver.hpp: the input checks, the conversion to double, the validated problem
/// (make_problem), the finished design and the window minimum of the closest-approach metric. The
/// response matrices, the direction choices and the minimum-propellant search are in the
/// concept-sized headers included below (equations in the public header's file comment).
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle. Units: km, s, kg, km/s, rad/s. Everything in double (the float API
/// rounds the double results, cw/maneuver.hpp).
///
/// Not self-contained: cw/maneuver.hpp includes it after defining the vocabulary types (Encounter,
/// ManeuverVehicle, DesignOptions, BurnDesign, ...) that these functions take.
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <cmath>
#include <optional>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/detail/maneuver_direction_impl.hpp"
#include "cw/detail/maneuver_response_impl.hpp"
#include "cw/detail/maneuver_search_impl.hpp"
#include "cw/orbit.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

template <typename Scalar = double>
Error check_encounter(const Encounter<double>& enc) noexcept {
  if (const Error e = check_mean_motion(enc.n); !e.ok()) return e;
  if (enc.model) {
    if (const Error e = check_model(*enc.model); !e.ok()) return e;
  }
  if (!enc.x0.allFinite()) return {Status::kInvalidArgument, "x0: initial state must be finite"};
  if (!(std::isfinite(enc.tc) && enc.tc > 0.0)) {
    return {Status::kInvalidArgument, "tc: miss time must be finite and > 0 (s)"};
  }
  if (!(enc.n * enc.tc <= kMaxArcPhase)) {
    return {Status::kInvalidArgument, "tc: n tc must be <= 1e5 rad"};
  }
  return {};
}

template <typename Scalar = double>
Error check_vehicle(const ManeuverVehicle<double>& v) noexcept {
  constexpr Status kBad = Status::kInvalidArgument;
  if (!(std::isfinite(v.m0) && v.m0 > 0.0)) return {kBad, "m0: vehicle mass must be finite and > 0 (kg)"};
  if (!(std::isfinite(v.dry_mass) && v.dry_mass > 0.0 && v.dry_mass < v.m0)) {
    return {kBad, "dry_mass: must be finite with 0 < dry_mass < m0 (kg): the propellant budget"};
  }
  if (!(std::isfinite(v.mdot_min) && v.mdot_min > 0.0)) {
    return {kBad, "mdot_min: smallest mass flow must be finite and > 0 (kg/s)"};
  }
  if (!(std::isfinite(v.mdot_max) && v.mdot_max >= v.mdot_min)) {
    return {kBad, "mdot_max: largest mass flow must be finite and >= mdot_min (kg/s)"};
  }
  if (!(std::isfinite(v.ve) && v.ve > 0.0)) return {kBad, "ve: exhaust speed must be finite and > 0 (km/s)"};
  if (!valid_thruster(v.thruster)) return {kBad, "on: who thrusts must be chief or deputy"};
  return {};
}

template <typename Scalar = double>
Encounter<double> to_double(const Encounter<float>& e) noexcept {
  Encounter<double> out{e.x0.cast<double>(), double(e.n), double(e.tc), {}};
  if (e.model) out.model = ss_in_double(*e.model);
  return out;
}
inline const Encounter<double>& to_double(const Encounter<double>& e) noexcept { return e; }
template <typename Scalar = double>
ManeuverVehicle<double> to_double(const ManeuverVehicle<float>& v) noexcept {
  return {double(v.m0), double(v.dry_mass), double(v.mdot_min), double(v.mdot_max), double(v.ve),
          v.thruster};
}
inline const ManeuverVehicle<double>& to_double(const ManeuverVehicle<double>& v) noexcept { return v; }
template <typename Scalar = double>
DesignOptions<double> to_double(const DesignOptions<float>& o) noexcept {
  DesignOptions<double> d;
  d.mode = o.mode;
  d.fixed = o.fixed.cast<double>();
  d.metric = o.metric;
  d.start_min = double(o.start_min);
  d.end_max = double(o.end_max);
  d.start_samples = o.start_samples;
  d.mdot_samples = o.mdot_samples;
  d.duration_samples = o.duration_samples;
  d.window_start = double(o.window_start);
  d.window_end = double(o.window_end);
  d.cancel = o.cancel;
  return d;
}
inline const DesignOptions<double>& to_double(const DesignOptions<double>& o) noexcept { return o; }

template <typename Scalar = double>
Result<Problem> make_problem(const Encounter<double>& enc, const ManeuverVehicle<double>& v,
                             const DesignOptions<double>& opt) noexcept {
  using R = Result<Problem>;
  if (const Error e = check_encounter(enc); !e.ok()) return R::failure(e.status, e.message);
  if (const Error e = check_vehicle(v); !e.ok()) return R::failure(e.status, e.message);
  if (const Error e = check_mode(opt.mode, opt.fixed); !e.ok()) return R::failure(e.status, e.message);
  const double end_max = std::isnan(opt.end_max) ? enc.tc : opt.end_max;
  if (!(std::isfinite(opt.start_min) && opt.start_min >= 0.0)) {
    return R::failure(Status::kInvalidArgument, "start_min: earliest start must be finite and >= 0 (s)");
  }
  if (!(end_max > opt.start_min && end_max <= enc.tc)) {
    return R::failure(Status::kInvalidArgument,
                      "end_max: latest burn end must satisfy start_min < end_max <= tc (s)");
  }
  if (opt.start_samples < 2 || opt.mdot_samples < 2 || opt.duration_samples < 2) {
    return R::failure(Status::kInvalidArgument,
                      "samples: start_samples, mdot_samples and duration_samples must be >= 2");
  }
  Problem p;
  p.x0 = enc.x0;
  p.n = enc.n;
  p.tc = enc.tc;
  p.m0 = v.m0;
  p.dry = v.dry_mass;
  p.mdot_lo = v.mdot_min;
  p.mdot_hi = v.mdot_max;
  p.ve = v.ve;
  p.sgn = thrust_sign<double>(v.thruster);
  p.mode = opt.mode;
  p.fixed = opt.mode == DirectionMode::kFixed ? Vec3<double>(opt.fixed.normalized()) : opt.fixed;
  p.start_min = opt.start_min;
  p.end_max = end_max;
  p.start_max = end_max;
  p.cancel = opt.cancel;
  p.ss = enc.model;
  const Vec6<double> xc =
      with_model(p.ss, p.n, [&](const auto& m) { return propagate(enc.x0, enc.tc, m); });
  p.proj.setIdentity();
  if (opt.metric == MissMetric::kEncounterPlane || opt.metric == MissMetric::kClosestApproach) {
    const double vn = xc.tail<3>().norm();
    if (!(vn > 0.0)) {
      return R::failure(Status::kInvalidArgument,
                        "metric: the encounter plane needs a non-zero relative velocity at tc");
    }
    const Vec3<double> vh = xc.tail<3>() / vn;
    p.proj -= vh * vh.transpose();
  } else if (opt.metric != MissMetric::kAtTc) {
    return R::failure(Status::kInvalidArgument, "metric: unknown miss metric");
  }
  p.c = p.proj * xc.head<3>();
  return R::success(p);
}

template <typename Scalar = double>
BurnDesign<double> finish_design(const Problem& pb, double s, double d, double mdot) noexcept {
  BurnDesign<double> out;
  out.start = s;
  out.duration = d;
  out.mdot = mdot;
  out.propellant = mdot * d;
  out.coast_miss = pb.c.norm();
  const MissEval e = miss_eval(pb, s, d, mdot, d > 0.0);
  out.u = e.u;
  out.miss = d > 0.0 ? e.miss : out.coast_miss;
  {
    const BurnResponse<double> r = with_model(pb.ss, pb.n, [&](const auto& m) {
      return response(m, pb.tc, s, d, pb.m0, mdot, pb.sgn, false);
    });
    const Vec6<double> xc =
        with_model(pb.ss, pb.n, [&](const auto& m) { return propagate(pb.x0, pb.tc, m); });
    out.miss_tc = (xc.head<3>() + pb.ve * (r.m.topRows<3>() * e.u)).norm();
  }
  out.dmiss_dstart = e.d_start;
  out.dmiss_dduration = e.d_duration;
  out.dmiss_dmdot = e.d_mdot;
  out.depletes = d >= (pb.m0 - pb.dry) / mdot * (1.0 - 1e-12);
  return out;
}

template <typename Scalar>
BurnDesign<Scalar> cast_design(const BurnDesign<double>& d) noexcept {
  BurnDesign<Scalar> o;
  o.start = Scalar(d.start);
  o.duration = Scalar(d.duration);
  o.mdot = Scalar(d.mdot);
  o.propellant = Scalar(d.propellant);
  o.u = d.u.cast<Scalar>();
  o.miss = Scalar(d.miss);
  o.miss_tc = Scalar(d.miss_tc);
  o.coast_miss = Scalar(d.coast_miss);
  o.dmiss_dstart = Scalar(d.dmiss_dstart);
  o.dmiss_dduration = Scalar(d.dmiss_dduration);
  o.dmiss_dmdot = Scalar(d.dmiss_dmdot);
  o.depletes = d.depletes;
  return o;
}

}  // namespace detail

namespace detail {

/// min over the window of |r(t)| for direction u: exact minimum of the coast arc after the burn
/// (certified scan of cw/collision.hpp). xe0 = state at the burn end without thrust, pe = thrust
/// part per unit direction at the burn end (|ve| included).
template <typename Scalar = double>
ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe, double n,
                             double tau0, double tau1, const Vec3<double>& u) noexcept {
  const Vec6<double> xe = xe0 + pe * u;
  return range_extremum(harmonic_arc(xe, n), tau0, tau1, false);
}

/// window_min under SS: tau0, tau1 are phases of the in-plane frequency w.
template <typename Scalar = double>
ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe,
                             const SchweighartSedwick<double>& m, double tau0, double tau1,
                             const Vec3<double>& u) noexcept {
  const Vec6<double> xe = xe0 + pe * u;
  return range_extremum(ss_harmonic_arc(xe, m), tau0, tau1, false);
}
template <typename Scalar = double>
ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe, MeanMotion<double> n,
                             double tau0, double tau1, const Vec3<double>& u) noexcept {
  return window_min(xe0, pe, n.value, tau0, tau1, u);
}

template <typename Scalar = double>
Vec3<double> fibonacci_point(int i, int count) noexcept {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * i + 1.0) / count;
  const double r = std::sqrt(1.0 - z * z);
  const double a = golden * i;
  return {r * std::cos(a), r * std::sin(a), z};
}

}  // namespace detail

}  // namespace cw
