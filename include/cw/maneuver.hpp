#pragma once
/// @file maneuver.hpp
/// Maneuver design for a collision-avoidance burn (issue 7, beyond the dissertation): the
/// response of the miss vector to a linear-mass burn and its derivatives, the thrust direction
/// that maximizes the miss at t_c (free, single-axis, or the dissertation's equal components),
/// the direction that maximizes the minimum distance over a window, and the minimum-propellant
/// burn-then-coast maneuver that reaches a required miss distance.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle (deputy minus chief). Units: km, s, kg, km/s, rad/s. Times are on the
/// axis of the initial state x0 (t = 0), like the burns' `start` in cw/burn.hpp.
///
/// Burn model: one linear-mass arc (cw/linear_mass.hpp, dissertation eqs. (38), (64)): start s,
/// duration d, total mass m0 at the start, flow mdot, exhaust velocity ve = |ve| u (u a unit vector
/// fixed in RSW), thruster sgn (+1 chief, -1 deputy). Its thrust part is linear in ve, so the
/// state at t_c >= s + d is
///   x(t_c) = Phi(t_c) x0 + M(s, d, mdot) ve,   M = sgn Phi(t_c - s - d) P(d),
///   P(d) = int_0^d Phi(d - sigma) B mdot / (m0 - mdot sigma) dsigma,   B = [0; I]   (6x3),
/// P's columns being linear_mass_particular with ve = e_x, e_y, e_z. Derivatives (A the CW system
/// matrix, Phi' = A Phi):
///   dM/dd    = sgn Phi(t_c - s - d) B mdot / (m0 - mdot d)           (end of the burn moves)
///   dM/ds    = -A M                                                  (the whole burn shifts)
///   dM/dmdot = sgn Phi(t_c - s - d) Q,  Q = int_0^d Phi(d - sigma) B m0 / (m0 - mdot sigma)^2,
/// and by parts (d/dsigma of 1/(m0 - mdot sigma) is mdot / (m0 - mdot sigma)^2)
///   Q = (m0 / mdot) [B / (m0 - mdot d) - Phi(d) B / m0] + (m0 / mdot^2) A P.
/// The by-parts form cancels like 1/u for a small burnt fraction u = mdot d / m0 (its three terms
/// are O(1 / m0), their sum O(1 / m0) u^0 only after cancellation of the O(1) parts), so below
/// u = kSmallBurn Q is integrated instead by Gauss-Legendre quadrature of its smooth integrand.
///
/// Miss at t_c for a direction u: |c + G u|, c = r(t_c) of the coast (0 on an exact collision
/// trajectory), G = |ve| M_r (M_r the position rows of M). Its gradient with respect to a burn
/// parameter p (envelope theorem: the optimal u need not be differentiated) is
///   d miss / dp = |ve| e^T (dM_r/dp) u,   e = (c + G u) / |c + G u|.
///
/// Everything is computed in double for both float and double Scalar (float results are the
/// double results rounded), like cw/linear_mass.hpp; noexcept, no heap, cw::Result for bad input.

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <type_traits>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/frames.hpp"
#include "cw/linear_mass.hpp"
#include "cw/orbit.hpp"
#include "cw/parallel.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

template <typename Scalar>
using Mat63 = Eigen::Matrix<Scalar, 6, 3>;

/// Response of the state at t_c to the exhaust-velocity vector, and its derivatives.
template <typename Scalar>
struct BurnResponse {
  Mat63<Scalar> m;          ///< M: x(t_c) = Phi(t_c) x0 + M ve (km per km/s; s in the v rows)
  Mat63<Scalar> d_start;    ///< dM/ds (per s)
  Mat63<Scalar> d_duration; ///< dM/dd (per s)
  Mat63<Scalar> d_mdot;     ///< dM/dmdot (per kg/s)
};

/// How the thrust direction is chosen.
enum class DirectionMode {
  kFree = 0,        ///< any unit vector (the optimum of |c + G u| over the sphere)
  kRadial = 1,      ///< +-x only (best sign)
  kAlongTrack = 2,  ///< +-y only (best sign)
  kNormal = 3,      ///< +-z only (best sign)
  kBestAxis = 4,    ///< the best of the six +-axis directions
  kFixed = 5,       ///< a given unit vector (e.g. the dissertation's equal components)
};

/// What "miss" means in the design.
enum class MissMetric {
  kAtTc = 0,            ///< |r(t_c)|: the dissertation's r(t_c)
  kEncounterPlane = 1,  ///< |P r(t_c)|, P the projector orthogonal to the coast relative velocity
                        ///< at t_c: the closest approach of a rectilinear encounter (b-plane)
  kClosestApproach = 2, ///< min |r(t)| over the window [window_start, window_end] with the burn
                        ///< (certified; detail/closest_approach_design_impl.hpp): the default
};

/// A direction and the miss it gives.
template <typename Scalar>
struct DirectionChoice {
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar miss = Scalar(0);                ///< |c + G u| (km)
};

/// The encounter: relative state at t = 0 and the predicted collision (or evaluation) time.
template <typename Scalar>
struct Encounter {
  Vec6<Scalar> x0 = Vec6<Scalar>::Zero();  ///< debris relative to the vehicle at t = 0 (km, km/s)
  Scalar n = Scalar(0);                    ///< mean motion (rad/s)
  Scalar tc = Scalar(0);                   ///< time at which the miss is measured (s, > 0)
  /// The Schweighart-Sedwick J2 model in place of CW (cw/relative_model.hpp, docs/j2.md); empty:
  /// CW of mean motion n. n still sets the default closest-approach window (a quarter of 2 pi / n).
  std::optional<SchweighartSedwick<Scalar>> model{};
};

/// The maneuvering vehicle: a linear-mass engine with a range of mass flows.
template <typename Scalar>
struct ManeuverVehicle {
  Scalar m0 = Scalar(0);        ///< total mass before the burn (kg)
  Scalar dry_mass = Scalar(0);  ///< mass with no propellant left (kg, 0 < dry_mass < m0)
  Scalar mdot_min = Scalar(0);  ///< smallest mass flow (kg/s, > 0)
  Scalar mdot_max = Scalar(0);  ///< largest mass flow (kg/s, >= mdot_min)
  Scalar ve = Scalar(0);        ///< exhaust speed |ve| (km/s, > 0)
  Thruster thruster = Thruster::kChief;
};

/// Options of the minimum-propellant search.
template <typename Scalar>
struct DesignOptions {
  DirectionMode mode = DirectionMode::kFree;
  Vec3<Scalar> fixed = Vec3<Scalar>::Zero();  ///< direction for kFixed (normalized here)
  /// The miss that must reach the requirement. The default is the safe one, the closest approach
  /// over the encounter window; kAtTc reproduces the dissertation's |r(t_c)| (which a burn along
  /// the relative velocity satisfies without moving the closest approach).
  MissMetric metric = MissMetric::kClosestApproach;
  Scalar start_min = Scalar(0);               ///< earliest burn start (s, >= 0)
  Scalar end_max = detail::kNaN<Scalar>;      ///< latest burn end (s); NaN = tc
  int start_samples = 48;                     ///< grid over the start before the refinement
  int mdot_samples = 7;                       ///< grid over mdot (when mdot_min < mdot_max)
  int duration_samples = 24;                  ///< scan for the first crossing in the duration
  Scalar window_start = detail::kNaN<Scalar>;  ///< kClosestApproach window (s); NaN = tc - T/4 (>= 0)
  Scalar window_end = detail::kNaN<Scalar>;    ///< (s); NaN = tc + T/4, T = 2 pi / n
  /// Polled by the search (cw/parallel.hpp, on the calling thread); once set the search stops and
  /// returns Status::kCancelled. Null: never cancelled.
  Cancellation* cancel = nullptr;
};

/// A designed burn (burn, then coast to t_c).
template <typename Scalar>
struct BurnDesign {
  Scalar start = Scalar(0);       ///< s
  Scalar duration = Scalar(0);    ///< s (0: no burn needed)
  Scalar mdot = Scalar(0);        ///< kg/s
  Scalar propellant = Scalar(0);  ///< mdot duration (kg)
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar miss = Scalar(0);        ///< the metric's miss achieved (km; kClosestApproach: certified)
  Scalar miss_tc = Scalar(0);     ///< |r(t_c)| achieved (km; = miss for MissMetric::kAtTc)
  Scalar coast_miss = Scalar(0);  ///< the metric's miss without a burn (km)
  Scalar dmiss_dstart = Scalar(0);     ///< km/s
  Scalar dmiss_dduration = Scalar(0);  ///< km/s
  Scalar dmiss_dmdot = Scalar(0);      ///< km per kg/s
  bool depletes = false;          ///< the burn ends at the dry mass
};

/// The direction that maximizes the minimum distance over a window after the burn.
template <typename Scalar>
struct MaxMinDirection {
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar distance = Scalar(0);  ///< min over the window of |r(t)| with u (km)
  Scalar t = Scalar(0);         ///< where that minimum is reached (s)
};

/// The dissertation's direction: equal components ve/sqrt(3) on the CW1960 axes (sec. 6.3),
/// in RSW (1, -1, 1) / sqrt(3).
template <typename Scalar>
Vec3<Scalar> equal_components_direction() noexcept {
  const Vec3<Scalar> d = Vec3<Scalar>::Constant(Scalar(1) / std::sqrt(Scalar(3)));
  return convert_vector<Scalar>(d, Frame::kCw1960, Frame::kRsw);
}

}  // namespace cw

// The internals take the types above.
#include "cw/detail/maneuver_impl.hpp"  // IWYU pragma: export

namespace cw {

namespace detail {
// MissMetric::kClosestApproach (cw/detail/closest_approach_design_impl.hpp, included at the end).
template <typename Scalar>
Result<BurnDesign<Scalar>> design_closest_approach(const Encounter<Scalar>& enc,
                                                   const ManeuverVehicle<Scalar>& vehicle,
                                                   Scalar required,
                                                   const DesignOptions<Scalar>& opt) noexcept;
template <typename Scalar>
Result<BurnDesign<Scalar>> evaluate_closest_approach(const Encounter<Scalar>& enc,
                                                     const ManeuverVehicle<Scalar>& vehicle,
                                                     Scalar start, Scalar duration, Scalar mdot,
                                                     const DesignOptions<Scalar>& opt) noexcept;
}  // namespace detail

/// Response M of x(t_c) to ve and its derivatives (file comment) for a linear-mass arc starting at
/// `start` with `duration`, mass m0 at its start and flow mdot, thrust by `who`.
/// Preconditions (unchecked; see design_min_propellant for a checked entry point): n > 0,
/// start >= 0, duration >= 0, start + duration <= tc, m0 > 0, mdot > 0, m0 - mdot duration > 0.
template <typename Scalar>
BurnResponse<Scalar> burn_response(Scalar tc, MeanMotion<Scalar> n, Scalar start, Scalar duration,
                                   Scalar m0, Scalar mdot, Thruster who) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::burn_response: Scalar must be float or double");
  const BurnResponse<double> r = detail::response(
      double(n.value), double(tc), double(start), double(duration), double(m0), double(mdot),
      thrust_sign<double>(who), true);
  return {r.m.cast<Scalar>(), r.d_start.cast<Scalar>(), r.d_duration.cast<Scalar>(),
          r.d_mdot.cast<Scalar>()};
}

/// burn_response under the Schweighart-Sedwick model (docs/j2.md, "Maneuver design under SS"):
/// Phi and A of the SS system, P(d) from the SS linear-mass closed forms. Preconditions as above,
/// with a valid model (check_model).
template <typename Scalar>
BurnResponse<Scalar> burn_response(Scalar tc, const SchweighartSedwick<Scalar>& model, Scalar start,
                                   Scalar duration, Scalar m0, Scalar mdot, Thruster who) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::burn_response: Scalar must be float or double");
  const BurnResponse<double> r = detail::response(
      detail::ss_in_double(model), double(tc), double(start), double(duration), double(m0),
      double(mdot), thrust_sign<double>(who), true);
  return {r.m.cast<Scalar>(), r.d_start.cast<Scalar>(), r.d_duration.cast<Scalar>(),
          r.d_mdot.cast<Scalar>()};
}

/// The direction u (unit, RSW) that maximizes |c + G u| under `mode` (file comment): c the coast
/// position at t_c (km), G = |ve| M_r (km per unit direction). `fixed` is used for kFixed only
/// (normalized here). For a single axis the better sign is taken. u does not depend on the scale
/// of (c, G), so beyond 2^+-500 both are divided by the power of two of their largest entry and the
/// miss multiplied back (no square overflows); fails only when that miss itself is beyond the
/// range of Scalar.
template <typename Scalar>
Result<DirectionChoice<Scalar>> best_direction(const Vec3<Scalar>& c, const Mat3<Scalar>& g,
                                               DirectionMode mode,
                                               const Vec3<Scalar>& fixed = Vec3<Scalar>::Zero()) noexcept {
  using R = Result<DirectionChoice<Scalar>>;
  const Vec3<double> fd = fixed.template cast<double>();
  if (const Error e = detail::check_mode(mode, fd); !e.ok()) return R::failure(e.status, e.message);
  if (!c.allFinite()) return R::failure(Status::kInvalidArgument, "c: coast miss vector must be finite");
  if (!g.allFinite()) return R::failure(Status::kInvalidArgument, "G: response matrix must be finite");
  const Vec3<double> unit = mode == DirectionMode::kFixed ? Vec3<double>(fd.normalized()) : fd;
  // A power of two (exact scaling), and only far from 1 (the results inside are unchanged bits).
  const double scale = std::max(c.template cast<double>().cwiseAbs().maxCoeff(),
                                g.template cast<double>().cwiseAbs().maxCoeff());
  const bool extreme = scale > 0x1p500 || (scale > 0.0 && scale < 0x1p-500);
  const double s = extreme ? std::ldexp(1.0, std::ilogb(scale)) : 1.0;
  const DirectionChoice<double> d = detail::choose_direction(
      mode, unit, Vec3<double>(c.template cast<double>() / s), Mat3<double>(g.template cast<double>() / s));
  const Scalar miss = Scalar(d.miss * s);
  if (!std::isfinite(miss)) {
    return R::failure(Status::kInvalidArgument, "c, G: the miss |c + G u| overflows (km)");
  }
  return R::success({d.u.cast<Scalar>(), miss});
}

/// Miss at t_c of a given burn (start, duration, mdot) with the direction chosen by opt.mode, and
/// the gradient of the miss with respect to the burn parameters (envelope theorem). Checks the
/// inputs; the burn must fit: start >= 0, start + duration <= tc, mdot duration <= m0 - dry_mass
/// (mdot need not lie in the vehicle's range here: the dissertation's flows may not).
template <typename Scalar>
Result<BurnDesign<Scalar>> evaluate_burn(const Encounter<Scalar>& enc,
                                         const ManeuverVehicle<Scalar>& vehicle, Scalar start,
                                         Scalar duration, Scalar mdot,
                                         const DesignOptions<Scalar>& opt = {}) noexcept {
  using R = Result<BurnDesign<Scalar>>;
  if (opt.metric == MissMetric::kClosestApproach) {
    return detail::evaluate_closest_approach<Scalar>(enc, vehicle, start, duration, mdot, opt);
  }
  const Result<detail::Problem> pb =
      detail::make_problem(detail::to_double(enc), detail::to_double(vehicle), detail::to_double(opt));
  if (!pb) return R::failure(pb.status, pb.message);
  const double s = double(start), d = double(duration), q = double(mdot);
  if (!(std::isfinite(s) && s >= 0.0)) return R::failure(Status::kInvalidArgument, "start: must be finite and >= 0 (s)");
  if (!(std::isfinite(q) && q > 0.0)) return R::failure(Status::kInvalidArgument, "mdot: mass flow must be finite and > 0 (kg/s)");
  if (!(std::isfinite(d) && d >= 0.0 && s + d <= pb.value.tc)) {
    return R::failure(Status::kInvalidArgument, "duration: must be >= 0 with start + duration <= tc (s)");
  }
  if (!(q * d <= (pb.value.m0 - pb.value.dry) * (1.0 + 1e-12))) {
    return R::failure(Status::kInvalidArgument,
                      "duration: mdot duration exceeds the propellant m0 - dry_mass (kg)");
  }
  return R::success(detail::cast_design<Scalar>(detail::finish_design(pb.value, s, d, q)));
}

/// Minimum-propellant burn (burn, then coast) that makes the miss >= required (km; include the
/// hard-body radii). By default (MissMetric::kClosestApproach) the miss is the certified closest
/// approach over [window_start, window_end] (tc -+ T/4): the encounter-plane design is verified and
/// tightened until it holds (detail/closest_approach_design_impl.hpp). With MissMetric::kAtTc it is
/// |r(t_c)|, or with MissMetric::kEncounterPlane its part orthogonal to the
/// coast relative velocity at t_c (the closest approach of a rectilinear encounter: a burn that
/// only shifts the debris along its track moves r(t_c) but not the closest approach). Variables: start s in [start_min, end_max), duration d > 0 with s + d <=
/// end_max (default t_c) and mdot d <= m0 - dry_mass, mdot in [mdot_min, mdot_max], direction by
/// opt.mode. Method (docs/maneuver-design.md): for fixed (s, mdot) the smallest duration reaching
/// the required miss is the first crossing of miss(d) = required (scan, then Brent's root finder,
/// cw/detail/roots.hpp); the propellant mdot d*(s) is minimized over s by a grid and a Brent
/// minimization (cw/detail/minimize.hpp), and over mdot likewise (ends included). Returns kUnreachable when
/// no admissible burn reaches the required miss; a zero burn when the coast miss already does.
template <typename Scalar>
Result<BurnDesign<Scalar>> design_min_propellant(const Encounter<Scalar>& enc,
                                                 const ManeuverVehicle<Scalar>& vehicle,
                                                 Scalar required,
                                                 const DesignOptions<Scalar>& opt = {}) noexcept {
  using R = Result<BurnDesign<Scalar>>;
  if (opt.metric == MissMetric::kClosestApproach) {
    return detail::design_closest_approach<Scalar>(enc, vehicle, required, opt);
  }
  const DesignOptions<double> o = detail::to_double(opt);
  const Result<detail::Problem> pr =
      detail::make_problem(detail::to_double(enc), detail::to_double(vehicle), o);
  if (!pr) return R::failure(pr.status, pr.message);
  const detail::Problem& pb = pr.value;
  const double req = double(required);
  if (!(std::isfinite(req) && req >= 0.0)) {
    return R::failure(Status::kInvalidArgument, "required: required miss must be finite and >= 0 (km)");
  }
  if (pb.c.norm() >= req) {
    return R::success(detail::cast_design<Scalar>(detail::finish_design(pb, pb.start_min, 0.0, pb.mdot_hi)));
  }
  const detail::SearchBest best = detail::search_min_propellant(pb, req, o);
  const double inf = std::numeric_limits<double>::infinity();
  const double best_p = best.propellant, best_s = best.start, best_mdot = best.mdot;
  if (pb.cancel != nullptr && pb.cancel->cancelled()) {
    return R::failure(Status::kCancelled, "cancelled: the design search was interrupted");
  }
  if (!(best_p < inf)) {
    return R::failure(Status::kUnreachable,
                      "required: the required miss is unreachable with the available propellant "
                      "and burn window (no admissible start, duration and mass flow reaches it)");
  }
  const double d = detail::first_crossing(pb, best_s, best_mdot, req, o.duration_samples);
  return R::success(detail::cast_design<Scalar>(detail::finish_design(pb, best_s, d, best_mdot)));
}

/// The direction that maximizes min_{t in [t_a, t_b]} |r(t)| for a given linear-mass burn
/// (start, duration, mdot, |ve| of `vehicle`), the window lying on the coast after the burn
/// (start + duration <= t_a <= t_b). The inner minimum is the exact continuous one (certified
/// scan, cw/collision.hpp); the outer maximization over the unit sphere starts from `starts`
/// Fibonacci-sphere points and refines the best few by a pattern search on the sphere (the
/// objective is a minimum of smooth functions, so not differentiable where two local minima of
/// the range tie). `enc.tc` is not used.
template <typename Scalar>
Result<MaxMinDirection<Scalar>> max_min_direction(const Encounter<Scalar>& enc,
                                                  const ManeuverVehicle<Scalar>& vehicle,
                                                  Scalar start, Scalar duration, Scalar mdot,
                                                  Scalar t_a, Scalar t_b, int starts = 256,
                                                  Cancellation* cancel = nullptr) noexcept {
  using R = Result<MaxMinDirection<Scalar>>;
  Encounter<double> e = detail::to_double(enc);
  e.tc = double(t_b);
  if (const Error er = detail::check_encounter(e); !er.ok()) return R::failure(er.status, er.message);
  const ManeuverVehicle<double> v = detail::to_double(vehicle);
  if (const Error er = detail::check_vehicle(v); !er.ok()) return R::failure(er.status, er.message);
  const double s = double(start), d = double(duration), q = double(mdot);
  const double ta = double(t_a), tb = double(t_b);
  if (!(std::isfinite(s) && s >= 0.0)) return R::failure(Status::kInvalidArgument, "start: must be finite and >= 0 (s)");
  if (!(std::isfinite(q) && q > 0.0)) return R::failure(Status::kInvalidArgument, "mdot: mass flow must be finite and > 0 (kg/s)");
  if (!(std::isfinite(d) && d >= 0.0 && q * d <= (v.m0 - v.dry_mass) * (1.0 + 1e-12))) {
    return R::failure(Status::kInvalidArgument,
                      "duration: must be >= 0 with mdot duration <= m0 - dry_mass (kg)");
  }
  if (!(std::isfinite(ta) && std::isfinite(tb) && ta >= s + d && tb >= ta)) {
    return R::failure(Status::kInvalidArgument,
                      "t_a, t_b: the window must lie on the coast after the burn: "
                      "start + duration <= t_a <= t_b (s)");
  }
  if (starts < 1 || starts > 1000000) return R::failure(Status::kInvalidArgument, "starts: must be in [1, 1e6]");
  // Under the model: CW of mean motion e.n, or e.model (SS; phases of its in-plane frequency).
  const double n = e.model ? e.model->in_plane_frequency : e.n;
  const double te = s + d;
  const Vec6<double> xe0 =
      detail::with_model(e.model, e.n, [&](const auto& m) { return propagate(e.x0, te, m); });
  const detail::Mat63d pe =
      (v.ve * thrust_sign<double>(v.thruster)) *
      detail::with_model(e.model, e.n, [&](const auto& m) { return detail::particular_matrix(m, d, v.m0, q); });
  const double tau0 = n * (ta - te), tau1 = n * (tb - te);
  auto window_min = [&](const Vec3<double>& u) {
    return detail::with_model(e.model, e.n, [&](const auto& m) {
      return detail::window_min(xe0, pe, m, tau0, tau1, u);
    });
  };
  auto f = [&](const Vec3<double>& u) { return window_min(u).f; };
  // Sphere sampling; keep the best kKeep starts.
  constexpr int kKeep = 6;
  Vec3<double> keep[kKeep];
  double fk[kKeep];
  for (int i = 0; i < kKeep; ++i) fk[i] = -1.0;
  for (int i = 0; i < starts && !stop_requested(cancel, true); ++i) {
    const Vec3<double> u = detail::fibonacci_point(i, starts);
    const double fu = f(u);
    int worst = 0;
    for (int j = 1; j < kKeep; ++j) if (fk[j] < fk[worst]) worst = j;
    if (fu > fk[worst]) {
      fk[worst] = fu;
      keep[worst] = u;
    }
  }
  Vec3<double> best_u = keep[0];
  double best_f = -1.0;
  const double step0 = 2.0 * std::sqrt(4.0 * kPi / starts);
  for (int j = 0; j < kKeep; ++j) {
    if (fk[j] < 0.0) continue;
    Vec3<double> u = keep[j];
    double fu = fk[j];
    double h = step0;
    int turn = 0;
    while (h > 1e-10 && !stop_requested(cancel, true)) {
      // tangent basis at u, rotated a little every pass so that ridges oblique to it are followed
      Vec3<double> a = u.unitOrthogonal();
      Vec3<double> b = u.cross(a);
      const double rot = 0.5 * static_cast<double>(turn++);
      const Vec3<double> a2 = std::cos(rot) * a + std::sin(rot) * b;
      b = u.cross(a2);
      a = a2;
      bool improved = false;
      for (int k = 0; k < 8; ++k) {
        const double ang = kPi * k / 4.0;
        Vec3<double> cand = u + h * (std::cos(ang) * a + std::sin(ang) * b);
        cand.normalize();
        const double fc = f(cand);
        if (fc > fu) {
          fu = fc;
          u = cand;
          improved = true;
          break;
        }
      }
      if (!improved) h *= 0.5;
    }
    if (fu > best_f) {
      best_f = fu;
      best_u = u;
    }
  }
  if (cancel != nullptr && cancel->cancelled()) {
    return R::failure(Status::kCancelled, "cancelled: the direction search was interrupted");
  }
  const detail::ArcSample<double> m = window_min(best_u);
  MaxMinDirection<Scalar> out;
  out.u = best_u.cast<Scalar>();
  const double tmin = m.tau == tau0 ? ta : (m.tau == tau1 ? tb : te + m.tau / n);
  out.t = Scalar(tmin);
  const Vec6<double> xe = xe0 + pe * best_u;
  const Vec6<double> x_min =
      detail::with_model(e.model, e.n, [&](const auto& mm) { return propagate(xe, tmin - te, mm); });
  out.distance = Scalar(x_min.head<3>().norm());
  return R::success(out);
}

/// Deprecated spelling (mean motion first, as a bare number), kept for one release.
template <typename Scalar>
CW_DEPRECATED("use burn_response(tc, MeanMotion(n), start, duration, m0, mdot, who)")
BurnResponse<Scalar> burn_response(Scalar n, Scalar tc, Scalar start, Scalar duration, Scalar m0,
                                   Scalar mdot, Thruster who) noexcept {
  return burn_response(tc, MeanMotion<Scalar>(n), start, duration, m0, mdot, who);
}

}  // namespace cw

#include "cw/detail/closest_approach_design_impl.hpp"  // IWYU pragma: export
