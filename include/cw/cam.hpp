#pragma once
/// @file cam.hpp
/// Collision-avoidance maneuver (CAM, issue 12): the least-propellant linear-mass burn of object 1
/// (the maneuvering vehicle, the chief) that brings the short-encounter Pc at TCA under pc_max and
/// the encounter-plane miss over the hard-body radius, and its impulsive limit.
///
/// Frame: RSW (= RTN) of object 1 at TCA; relative quantities are object 2 minus object 1.
/// State order [r; v]. Units: km, s, kg, km/s, rad/s, km^2 (covariance).
///
/// Model. The burn only moves object 1: its deviation delta(t) from its own unburned trajectory
/// follows CW about object 1 (mean motion n) from delta = 0 at the burn start, and the relative
/// position at the CDM TCA becomes r_after = r - delta_r(t_c). When object 1's eccentricity e is
/// at least opt.eccentricity_bound, delta follows the Yamanaka-Ankersen model about its ellipse
/// instead: M_r of (1) is the position block of cw::eccentric_burn_response (the Duhamel integral
/// of the YA STM, chief true anomaly from its value nu at TCA), and the impulsive G below is
/// -Phi_rv of the YA STM. When opt.model holds a Schweighart-Sedwick model (the user's choice,
/// built from object 1's orbit radius and inclination, cw/schweighart_sedwick.hpp), delta follows
/// SS instead: M_r of (1) is the SS closed-form linear-mass response (the same search, its
/// derivatives included: Encounter::model of cw/maneuver.hpp) and G = -Phi_rv of the SS STM; SS
/// is refused (kInvalidArgument, "model: ...") when e >= opt.eccentricity_bound, where it does
/// not describe object 1's orbit. CamPlan::model says which model was used. With the package's
/// chief-thrust convention this is the relative-state response of cw/maneuver.hpp,
///   r_after = r + |ve| M_r(s, d, mdot) u,                                              (1)
/// on the axis t = 0 at TCA - lead_max with x0 = Phi(-t_c) [r; v_rot] (t_c = lead_max): the
/// formal back-mapping by the STM, Phi(t_c) Phi(-t_c) = I, which only the TCA quantities use. For
/// a fast encounter the new closest approach is the rectilinear one: the miss is the projection
/// E^T r_after on the encounter plane of the relative velocity v (E = [e1 e2], e1 along the nominal
/// miss) and the TCA shifts by -v.r_after / |v|^2. The covariance (combined, RSW) is unchanged by a
/// deterministic burn; C2 = E^T C E.
///
/// Pc requirement. For a hard-body radius R small against C2,
///   Pc ~ R^2 / (2 sqrt(det C2)) exp(-k^2 / 2),   k = |W r_after|,  W = [L^-1 E^T; 0],  C2 = L L^T,
/// so the Pc is (near) a decreasing function of the Mahalanobis distance k, and the least
/// propellant burn with k >= k_req is design_min_propellant's search (detail::
/// search_min_propellant) with the miss |W r(t_c)| in place of |P r(t_c)|: the sphere problem of
/// best_direction with c = W r, G = |ve| W M_r. The exact requirement (Foster's or Chan's Pc
/// <= pc_max, cw/collision_probability.hpp, and |E^T r_after| >= R) is then met by iterating k_req:
/// Brent's root of h(k) = max(log(Pc / pc_max), log(R / miss)) for the burn of the shortest
/// duration reaching k (first_crossing) at the searched (start, mdot), re-searched once at the
/// converged k (detail/cam_impl.hpp). The direction is the Mahalanobis-best one; at finite R the
/// exact-Pc-best direction differs by O((R / sigma)^2) (measured in tests/python/test_cam.py).
///
/// Impulsive limit: one delta-v at the burn's start (lead time T before TCA), r_after = r + G dv,
/// G = -Phi_rv(T); min |dv| with |W (r + G dv)| >= k is the min-norm problem with a quadratic
/// constraint solved by its secular equation (detail::min_norm_impulse), k iterated as above.
/// When that impulse exceeds the budget dv_max = ve ln(m0 / dry_mass) (or none clears the
/// requirement, e.g. an HBR beyond any reachable miss), the budget-limited impulse is reported,
/// flagged infeasible: |dv| = dv_max in the direction maximizing |W (r + G dv)| (the sphere
/// problem of cw::optimal_direction).

///
/// Everything is computed in double for float and double Scalar; noexcept, no heap,
/// cw::Result for bad input (messages name the parameter).
/// The double-only internals are function templates on Scalar = double so that only a translation
/// unit calling design_cam, impulsive_cam or evaluate_cam_burn instantiates them (compile time,
/// docs/compile-time.md).

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "cw/collision_probability.hpp"
#include "cw/eccentric_burn.hpp"
#include "cw/maneuver.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// The conjunction at TCA as the CAM design sees it.
template <typename Scalar>
struct CamEncounter {
  Vec3<Scalar> r = Vec3<Scalar>::Zero();      ///< relative position (km, RSW of object 1)
  Vec3<Scalar> v = Vec3<Scalar>::Zero();      ///< relative velocity defining the encounter plane
                                              ///< (km/s; the inertial v2 - v1 in RSW axes)
  Vec3<Scalar> v_rot = Vec3<Scalar>::Zero();  ///< relative velocity in the rotating RSW frame
                                              ///< (km/s; v - omega x r), the CW state's
  Mat3<Scalar> cov = Mat3<Scalar>::Zero();    ///< combined position covariance (km^2, RSW)
  Scalar hbr = Scalar(0);                     ///< combined hard-body radius (km)
  Scalar n = Scalar(0);                       ///< mean motion of object 1 (rad/s)
  Scalar e = Scalar(0);                       ///< eccentricity of object 1's orbit, in [0, 1)
  Scalar nu = Scalar(0);                      ///< true anomaly of object 1 at TCA (rad)
};

/// The linear model of object 1's deviation under the burn.
enum class CamModel {
  kCw = 0,                ///< Clohessy-Wiltshire about object 1 (e < eccentricity_bound)
  kYamanakaAnkersen = 1,  ///< Yamanaka-Ankersen about object 1's ellipse (cw/eccentric_burn.hpp)
  kSchweighartSedwick = 2,  ///< Schweighart-Sedwick J2 about object 1's orbit (CamOptions::model)
};

/// The requirement and the burn window.
template <typename Scalar>
struct CamOptions {
  Scalar pc_max = Scalar(1e-4);             ///< Pc threshold, 0 < pc_max < 1
  Scalar lead_min = Scalar(600);            ///< latest burn start, s before TCA (> margin)
  Scalar lead_max = detail::kNaN<Scalar>;   ///< earliest burn start, s before TCA; NaN: 2 pi / n
  Scalar margin = Scalar(60);               ///< the burn ends >= margin s before TCA
  PcMethod method = PcMethod::kFoster;
  DirectionMode mode = DirectionMode::kFree;
  Vec3<Scalar> fixed = Vec3<Scalar>::Zero();  ///< direction for DirectionMode::kFixed
  int start_samples = 48;                     ///< as DesignOptions (cw/maneuver.hpp)
  int mdot_samples = 7;
  int duration_samples = 24;
  /// Object 1's eccentricity from which the Yamanaka-Ankersen model replaces CW (>= 0).
  Scalar eccentricity_bound = Scalar(0.01);
  /// The Schweighart-Sedwick J2 model of object 1's orbit (make_schweighart_sedwick of its radius
  /// and inclination) for the deviation in place of CW; requires e < eccentricity_bound. Empty:
  /// CW or Yamanaka-Ankersen by the eccentricity (file comment).
  std::optional<SchweighartSedwick<Scalar>> model{};
  /// Stops the search (design_cam returns Status::kCancelled). Null: never cancelled.
  Cancellation* cancel = nullptr;
};

/// Why a CAM is infeasible.
enum class CamInfeasibility {
  kNone = 0,        ///< feasible
  kPropellant = 1,  ///< the propellant bounds the longest burn where the best Pc is reached
  kTime = 2,        ///< the burn window (lead time, margin) bounds it
};

/// The impulsive limit: one delta-v at the burn start.
template <typename Scalar>
struct CamImpulse {
  bool feasible = false;                          ///< dv within ve ln(m0 / dry_mass)
  Scalar start_before_tca = Scalar(0);            ///< s
  Vec3<Scalar> delta_v_vector = Vec3<Scalar>::Zero();  ///< chief velocity change (km/s, RSW)
  Scalar delta_v = Scalar(0);                     ///< km/s
  Scalar propellant = Scalar(0);                  ///< m0 (1 - exp(-dv / ve)) (kg)
  Scalar pc_after = Scalar(0);
  Scalar miss_after = Scalar(0);                  ///< km (encounter plane)
  Vec3<Scalar> miss_vector_after = Vec3<Scalar>::Zero();  ///< km, RSW, at TCA (before projection)
};

/// A designed CAM (the fields of cwpy.CamDesign, python/cwpy/cam.py).
template <typename Scalar>
struct CamPlan {
  bool feasible = false;
  CamInfeasibility reason = CamInfeasibility::kNone;
  Scalar start_before_tca = Scalar(0);  ///< s (> 0)
  Scalar duration = Scalar(0);          ///< s
  Scalar mdot = Scalar(0);              ///< kg/s
  Scalar propellant = Scalar(0);        ///< kg
  Scalar delta_v = Scalar(0);           ///< ve ln(m0 / (m0 - propellant)) (km/s)
  Vec3<Scalar> direction = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  bool depletes = false;                ///< the burn ends at the dry mass
  Scalar pc_before = Scalar(0), pc_after = Scalar(0), best_pc = Scalar(0);
  Scalar miss_before = Scalar(0), miss_after = Scalar(0);  ///< km (encounter plane)
  Scalar mahalanobis_before = Scalar(0), mahalanobis_after = Scalar(0);
  Vec3<Scalar> miss_vector_before = Vec3<Scalar>::Zero();  ///< km, RSW: E E^T r
  Vec3<Scalar> miss_vector_after = Vec3<Scalar>::Zero();   ///< km, RSW: E E^T r_after
  Vec3<Scalar> position_after = Vec3<Scalar>::Zero();      ///< r_after at the CDM TCA (km, RSW)
  Scalar tca_shift = Scalar(0);         ///< s, -v.r_after / |v|^2 (linear model)
  Mat2<Scalar> encounter_covariance = Mat2<Scalar>::Zero();            ///< C2 (km^2)
  Eigen::Matrix<Scalar, 2, 3> encounter_basis = Eigen::Matrix<Scalar, 2, 3>::Zero();  ///< E^T
  Scalar window_before_tca = Scalar(0); ///< lead_max: the axis origin t = 0 is TCA - this (s)
  CamModel model = CamModel::kCw;       ///< the deviation model used (CamOptions::model, else by e)
  CamImpulse<Scalar> impulsive;
};

}  // namespace cw

#include "cw/detail/cam_impl.hpp"  // IWYU pragma: export

namespace cw {

namespace detail {

template <typename Scalar = double>
CamImpulse<double> impulsive_at(const CamEncounter<double>& e, const CamGeometry& g,
                                const CamOptions<double>& o,
                                const ManeuverVehicle<double>& veh, double lead,
                                double k_lo) noexcept {
  const Mat3<double> gm = impulse_response(e, o, lead);
  const Vec2<double> a = (g.w * e.r).head<2>();
  const Mat23d bm = (g.w * gm).topRows<2>();
  auto eval_k = [&](double k) {
    const Vec3<double> dv = min_norm_impulse(a, bm, k);
    return std::pair<Vec3<double>, CamEval>(dv, cam_evaluate(e, g, o, e.r + gm * dv));
  };
  // The most the propellant allows: a larger |dv| is never admissible.
  const double dv_max = veh.ve * std::log(veh.m0 / veh.dry_mass);
  auto over_budget = [&](const Vec3<double>& dv) { return !(dv.norm() <= dv_max); };
  CamImpulse<double> out;
  out.start_before_tca = lead;
  std::pair<Vec3<double>, CamEval> best = eval_k(0.0);
  if (best.second.h > 0.0) {
    double lo = k_lo, hi = std::max(cam_k_guess(e, g, o.pc_max), k_lo * (1.0 + 1e-3) + 1e-6);
    std::pair<Vec3<double>, CamEval> top = eval_k(hi);
    // grow the bracket while the requirement is unmet and the impulse still fits the budget
    for (int i = 0; i < 80 && top.second.h > 0.0 && !over_budget(top.first); ++i) {
      lo = hi;
      hi = hi * 1.25 + 0.1;
      top = eval_k(hi);
    }
    if (top.second.h <= 0.0 && std::isfinite(hi)) {
      auto h = [&](double k) { return eval_k(k).second.h; };
      const RootResult<double> r = brent_root(h, lo, hi, h(lo), top.second.h, 1e-13 * hi, 100);
      best = eval_k(r.fx <= 0.0 ? r.x : r.other);
    } else {
      best = top;
    }
    if (over_budget(best.first)) {  // infeasible: the budget-limited impulse
      const Vec3<double> dv = dv_max * free_direction(g.w * e.r, dv_max * (g.w * gm)).u;
      best = {dv, cam_evaluate(e, g, o, e.r + gm * dv)};
    }
  }
  out.delta_v_vector = best.first;
  out.delta_v = best.first.norm();
  out.propellant = veh.m0 * -std::expm1(-out.delta_v / veh.ve);
  out.pc_after = best.second.pc;
  out.miss_after = best.second.miss;
  out.miss_vector_after = best.second.r_after;
  out.feasible = best.second.h <= 0.0 && out.propellant <= veh.m0 - veh.dry_mass;
  return out;
}

template <typename Scalar = double>
Result<CamPlan<double>> design_cam_double(const CamEncounter<double>& e,
                                          const ManeuverVehicle<double>& veh,
                                          const CamOptions<double>& o) noexcept {
  using R = Result<CamPlan<double>>;
  if (const Error er = check_cam_inputs(e, o); !er.ok()) return R::failure(er.status, er.message);
  if (veh.thruster != Thruster::kChief) {
    return R::failure(Status::kInvalidArgument, "on: the CAM burn is object 1's (the chief's)");
  }
  const Result<CamGeometry> gr = cam_geometry(e);
  if (!gr) return R::failure(gr.status, gr.message);
  const CamGeometry& g = gr.value;
  const CamAxis ax = cam_axis(o, e.n);
  const CamResponseContext context{&e, ax.tc, veh.m0};
  const Result<Problem> pr = cam_problem(e, veh, o, g, ax, context);
  if (!pr) return R::failure(pr.status, pr.message);
  const Problem& pb = pr.value;
  const DesignOptions<double> so = cam_search_options(o);

  CamPlan<double> plan;
  plan.window_before_tca = ax.tc;
  plan.model = cam_model(e, o);
  plan.encounter_covariance = g.cov2;
  plan.encounter_basis = g.basis.transpose();
  const CamEval coast = cam_evaluate(e, g, o, e.r);
  plan.pc_before = coast.pc;
  plan.miss_before = coast.miss;
  plan.mahalanobis_before = coast.mahalanobis;
  plan.miss_vector_before = g.basis * coast.m2;

  CamBurn burn;
  burn.start = 0.0;
  burn.mdot = pb.mdot_hi;
  burn.eval = coast;
  burn.valid = coast.h <= 0.0;
  if (!burn.valid) {
    const double k_lo = coast.mahalanobis;
    const double guess = std::max(cam_k_guess(e, g, o.pc_max), k_lo * 1.01);
    const SearchBest first = search_min_propellant(pb, guess, so);
    if (std::isfinite(first.propellant)) {
      burn = cam_fixed_start(e, g, o, pb, first.start, first.mdot, k_lo, guess);
      if (burn.valid) {  // re-search at the converged k, keep the cheaper
        const SearchBest again = search_min_propellant(pb, burn.eval.mahalanobis, so);
        if (std::isfinite(again.propellant)) {
          const CamBurn b2 = cam_fixed_start(e, g, o, pb, again.start, again.mdot, k_lo,
                                             burn.eval.mahalanobis);
          if (b2.valid && b2.mdot * b2.duration < burn.mdot * burn.duration) burn = b2;
        }
      }
    }
  }
  if (o.cancel != nullptr && o.cancel->cancelled()) {
    return R::failure(Status::kCancelled, "cancelled: the CAM design search was interrupted");
  }
  plan.feasible = burn.valid;
  if (burn.valid) {
    plan.start_before_tca = ax.tc - burn.start;
    plan.duration = burn.duration;
    plan.mdot = burn.mdot;
    plan.propellant = burn.mdot * burn.duration;
    plan.direction = burn.u;
    plan.depletes = burn.duration > 0.0 &&
                    burn.duration >= (pb.m0 - pb.dry) / burn.mdot * (1.0 - 1e-12);
    plan.best_pc = burn.eval.pc;
  } else {
    const CamBest best = cam_best_pc(e, g, o, pb);
    plan.best_pc = std::min(best.pc, coast.pc);
    plan.reason = best.by_mass ? CamInfeasibility::kPropellant : CamInfeasibility::kTime;
    plan.start_before_tca = ax.tc;
    plan.mdot = pb.mdot_hi;
    burn.eval = coast;
  }
  plan.delta_v = veh.ve * -std::log1p(-plan.propellant / veh.m0);
  plan.pc_after = burn.eval.pc;
  plan.miss_after = burn.eval.miss;
  plan.mahalanobis_after = burn.eval.mahalanobis;
  plan.position_after = burn.eval.r_after;
  plan.miss_vector_after = g.basis * burn.eval.m2;
  plan.tca_shift = -e.v.dot(burn.eval.r_after) / e.v.squaredNorm();
  plan.impulsive = impulsive_at(e, g, o, veh, plan.start_before_tca, coast.mahalanobis);
  return R::success(plan);
}

template <typename Scalar>
CamImpulse<Scalar> cast_impulse(const CamImpulse<double>& i) noexcept {
  CamImpulse<Scalar> o;
  o.feasible = i.feasible;
  o.start_before_tca = Scalar(i.start_before_tca);
  o.delta_v_vector = i.delta_v_vector.cast<Scalar>();
  o.delta_v = Scalar(i.delta_v);
  o.propellant = Scalar(i.propellant);
  o.pc_after = Scalar(i.pc_after);
  o.miss_after = Scalar(i.miss_after);
  o.miss_vector_after = i.miss_vector_after.cast<Scalar>();
  return o;
}

template <typename Scalar>
CamPlan<Scalar> cast_plan(const CamPlan<double>& p) noexcept {
  CamPlan<Scalar> o;
  o.feasible = p.feasible;
  o.reason = p.reason;
  o.start_before_tca = Scalar(p.start_before_tca);
  o.duration = Scalar(p.duration);
  o.mdot = Scalar(p.mdot);
  o.propellant = Scalar(p.propellant);
  o.delta_v = Scalar(p.delta_v);
  o.direction = p.direction.cast<Scalar>();
  o.depletes = p.depletes;
  o.pc_before = Scalar(p.pc_before);
  o.pc_after = Scalar(p.pc_after);
  o.best_pc = Scalar(p.best_pc);
  o.miss_before = Scalar(p.miss_before);
  o.miss_after = Scalar(p.miss_after);
  o.mahalanobis_before = Scalar(p.mahalanobis_before);
  o.mahalanobis_after = Scalar(p.mahalanobis_after);
  o.miss_vector_before = p.miss_vector_before.cast<Scalar>();
  o.miss_vector_after = p.miss_vector_after.cast<Scalar>();
  o.position_after = p.position_after.cast<Scalar>();
  o.tca_shift = Scalar(p.tca_shift);
  o.encounter_covariance = p.encounter_covariance.cast<Scalar>();
  o.encounter_basis = p.encounter_basis.cast<Scalar>();
  o.window_before_tca = Scalar(p.window_before_tca);
  o.model = p.model;
  o.impulsive = cast_impulse<Scalar>(p.impulsive);
  return o;
}

}  // namespace detail

/// The least-propellant CAM (file comment): burn start in [TCA - lead_max, TCA - lead_min], end
/// by TCA - margin, mdot in [mdot_min, mdot_max], propellant <= m0 - dry_mass, direction by
/// opt.mode; Pc after <= pc_max and encounter-plane miss >= hbr. Infeasible plans (feasible =
/// false) carry the reason and best_pc, the lowest Pc found over the admissible burns; a zero
/// burn when the coast already meets the requirement. `vehicle.thruster` must be kChief.
template <typename Scalar>
Result<CamPlan<Scalar>> design_cam(const CamEncounter<Scalar>& enc,
                                   const ManeuverVehicle<Scalar>& vehicle,
                                   const CamOptions<Scalar>& opt = {}) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::design_cam: Scalar must be float or double");
  const ManeuverVehicle<double> v = detail::to_double(vehicle);
  if (const Error e = detail::check_vehicle(v); !e.ok()) {
    return Result<CamPlan<Scalar>>::failure(e.status, e.message);
  }
  const Result<CamPlan<double>> r =
      detail::design_cam_double(detail::to_double(enc), v, detail::to_double(opt));
  if (!r) return Result<CamPlan<Scalar>>::failure(r.status, r.message);
  return Result<CamPlan<Scalar>>::success(detail::cast_plan<Scalar>(r.value));
}

/// The impulsive limit alone (file comment) at `lead` s before TCA (lead > 0).
template <typename Scalar>
Result<CamImpulse<Scalar>> impulsive_cam(const CamEncounter<Scalar>& enc,
                                         const ManeuverVehicle<Scalar>& vehicle, Scalar lead,
                                         const CamOptions<Scalar>& opt = {}) noexcept {
  using R = Result<CamImpulse<Scalar>>;
  const CamEncounter<double> e = detail::to_double(enc);
  const CamOptions<double> o = detail::to_double(opt);
  const ManeuverVehicle<double> v = detail::to_double(vehicle);
  if (const Error er = detail::check_vehicle(v); !er.ok()) return R::failure(er.status, er.message);
  if (const Error er = detail::check_cam_inputs(e, o); !er.ok()) {
    return R::failure(er.status, er.message);
  }
  if (!(std::isfinite(double(lead)) && lead > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "lead: impulse time before TCA must be finite and > 0 (s)");
  }
  const Result<detail::CamGeometry> g = detail::cam_geometry(e);
  if (!g) return R::failure(g.status, g.message);
  const double k_lo = (g.value.w * e.r).norm();
  return R::success(detail::cast_impulse<Scalar>(
      detail::impulsive_at(e, g.value, o, v, double(lead), k_lo)));
}

/// Exact figures of a given burn (start_before_tca, duration, mdot, unit exhaust direction u):
/// the post-burn position at TCA r_after of (1), its Pc (opt.method) and encounter-plane miss.
/// For brute-force checks and evaluation; the burn must lie in the window and the budget.
template <typename Scalar>
Result<CamImpulse<Scalar>> evaluate_cam_burn(const CamEncounter<Scalar>& enc,
                                             const ManeuverVehicle<Scalar>& vehicle,
                                             Scalar start_before_tca, Scalar duration, Scalar mdot,
                                             const Vec3<Scalar>& u,
                                             const CamOptions<Scalar>& opt = {}) noexcept {
  using R = Result<CamImpulse<Scalar>>;
  const CamEncounter<double> e = detail::to_double(enc);
  const CamOptions<double> o = detail::to_double(opt);
  const ManeuverVehicle<double> v = detail::to_double(vehicle);
  if (const Error er = detail::check_vehicle(v); !er.ok()) return R::failure(er.status, er.message);
  if (const Error er = detail::check_cam_inputs(e, o); !er.ok()) {
    return R::failure(er.status, er.message);
  }
  const double lead = double(start_before_tca), d = double(duration), q = double(mdot);
  if (!(std::isfinite(lead) && std::isfinite(d) && d >= 0.0 && lead - d >= o.margin)) {
    return R::failure(Status::kInvalidArgument,
                      "duration: the burn must end margin s before TCA (start_before_tca - duration >= margin)");
  }
  if (!(std::isfinite(q) && q > 0.0 && q * d <= (v.m0 - v.dry_mass) * (1.0 + 1e-12))) {
    return R::failure(Status::kInvalidArgument, "mdot: must be > 0 with mdot duration <= m0 - dry_mass (kg)");
  }
  const Vec3<double> ud = u.template cast<double>();
  if (!(ud.allFinite() && ud.norm() > 0.0)) return R::failure(Status::kInvalidArgument, "u: direction must be finite and non-zero");
  const Result<detail::CamGeometry> g = detail::cam_geometry(e);
  if (!g) return R::failure(g.status, g.message);
  const Mat3<double> mr = detail::cam_position_response(e, o, lead, d, v.m0, q);
  const detail::CamEval ev = detail::cam_evaluate(e, g.value, o, e.r + v.ve * (mr * ud.normalized()));
  CamImpulse<double> out;
  out.feasible = ev.h <= 0.0;
  out.start_before_tca = lead;
  out.propellant = q * d;
  out.delta_v = v.ve * -std::log1p(-out.propellant / v.m0);
  out.pc_after = ev.pc;
  out.miss_after = ev.miss;
  out.miss_vector_after = ev.r_after;
  return R::success(detail::cast_impulse<Scalar>(out));
}

}  // namespace cw
