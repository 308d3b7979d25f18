#pragma once
/// @file detail/cam_impl.hpp
/// Internals of cw/cam.hpp (equations in its file comment): the encounter-plane geometry and its
/// whitening W, the deviation model (CW, Yamanaka-Ankersen or Schweighart-Sedwick), the exact
/// evaluation of a burn, the outer iteration on the required Mahalanobis distance k, the impulsive
/// limit (secular equation) and the best Pc of an infeasible case.
///
/// Not self-contained: cw/cam.hpp includes it after defining CamEncounter, CamOptions, CamPlan.
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "cw/collision_probability.hpp"
#include "cw/detail/maneuver_impl.hpp"
#include "cw/detail/roots.hpp"
#include "cw/eccentric_burn.hpp"
#include "cw/maneuver.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {
namespace detail {

using Mat23d = Eigen::Matrix<double, 2, 3>;
using Mat32d = Eigen::Matrix<double, 3, 2>;

/// The encounter plane of the nominal pass and its whitening: E = [e1 e2] (e1 along the nominal
/// miss), C2 = E^T C E, W = [L^-1 E^T; 0] with C2 = L L^T, so |W r| is the Mahalanobis distance of
/// the encounter-plane miss of r.
struct CamGeometry {
  Mat32d basis;       ///< E (RSW columns)
  Vec3<double> e3;    ///< unit relative velocity
  Mat2<double> cov2;  ///< C2 (km^2)
  Mat3<double> w;     ///< W (1/km), third row zero
};

/// The time axis of the search: t = 0 at TCA - lead_max (the earliest start), t_c = lead_max.
struct CamAxis {
  double tc, start_max, end_max;
};

/// The exact figures of a post-burn miss vector.
struct CamEval {
  Vec3<double> r_after;  ///< relative position at the CDM TCA after the burn (km, RSW)
  Vec2<double> m2;       ///< its encounter-plane components (km)
  double pc, miss, mahalanobis;
  /// The requirement's margin, <= 0 when met: max(log(pc / pc_max), log(hbr / miss)).
  double h;
};

template <typename Scalar = double>
CamEncounter<double> to_double(const CamEncounter<float>& e) noexcept {
  return {e.r.cast<double>(), e.v.cast<double>(), e.v_rot.cast<double>(), e.cov.cast<double>(),
          double(e.hbr), double(e.n), double(e.e), double(e.nu)};
}
inline const CamEncounter<double>& to_double(const CamEncounter<double>& e) noexcept { return e; }
template <typename Scalar = double>
CamOptions<double> to_double(const CamOptions<float>& o) noexcept {
  CamOptions<double> d;
  d.pc_max = double(o.pc_max);
  d.lead_min = double(o.lead_min);
  d.lead_max = double(o.lead_max);
  d.margin = double(o.margin);
  d.method = o.method;
  d.mode = o.mode;
  d.fixed = o.fixed.cast<double>();
  d.start_samples = o.start_samples;
  d.mdot_samples = o.mdot_samples;
  d.duration_samples = o.duration_samples;
  d.eccentricity_bound = double(o.eccentricity_bound);
  if (o.model) d.model = ss_in_double(*o.model);
  d.cancel = o.cancel;
  return d;
}
inline const CamOptions<double>& to_double(const CamOptions<double>& o) noexcept { return o; }

template <typename Scalar = double>
Error check_cam_encounter(const CamEncounter<double>& e) noexcept {
  constexpr Status kBad = Status::kInvalidArgument;
  if (!(e.r.allFinite() && e.v.allFinite() && e.v_rot.allFinite())) {
    return {kBad, "r, v, v_rot: the relative state at TCA must be finite"};
  }
  if (!(e.v.norm() > 0.0)) return {kBad, "v: the relative velocity at TCA must be non-zero"};
  if (!(std::isfinite(e.hbr) && e.hbr > 0.0)) return {kBad, "hbr: hard-body radius must be finite and > 0 (km)"};
  if (const Error m = check_mean_motion(e.n); !m.ok()) return m;
  if (!(e.e >= 0.0 && e.e < 1.0)) return {kBad, "e: eccentricity of object 1 must be finite and in [0, 1)"};
  if (!std::isfinite(e.nu)) return {kBad, "nu: true anomaly of object 1 at TCA must be finite (rad)"};
  return {};
}

template <typename Scalar = double>
Error check_cam_options(const CamOptions<double>& o, double n) noexcept {
  constexpr Status kBad = Status::kInvalidArgument;
  if (!(std::isfinite(o.pc_max) && o.pc_max > 0.0 && o.pc_max < 1.0)) {
    return {kBad, "pc_max: the Pc threshold must satisfy 0 < pc_max < 1"};
  }
  if (!(std::isfinite(o.margin) && o.margin >= 0.0)) {
    return {kBad, "margin: the burn must end margin >= 0 s before TCA (finite)"};
  }
  const double hi = std::isnan(o.lead_max) ? 2.0 * kPi / n : o.lead_max;
  if (!(std::isfinite(o.lead_min) && std::isfinite(hi) && o.lead_min > 0.0 && hi >= o.lead_min)) {
    return {kBad, "lead_time: (earliest, latest) burn start before TCA must be finite with "
                  "0 < lead_time[0] <= lead_time[1] (s)"};
  }
  if (!(o.lead_min > o.margin)) {
    return {kBad, "lead_time: the latest burn start lead_time[0] must lie more than margin s "
                  "before TCA (a burn starting later cannot end margin s before TCA)"};
  }
  if (!(n * hi <= kMaxArcPhase)) return {kBad, "lead_time: n lead_time[1] must be <= 1e5 rad"};
  if (o.start_samples < 2 || o.mdot_samples < 2 || o.duration_samples < 2 ||
      o.start_samples > 100000 || o.mdot_samples > 100000 || o.duration_samples > 100000) {
    return {kBad, "samples: start_samples, mdot_samples and duration_samples must be in [2, 1e5]"};
  }
  if (!(std::isfinite(o.eccentricity_bound) && o.eccentricity_bound >= 0.0)) {
    return {kBad, "eccentricity_bound: must be finite and >= 0"};
  }
  return check_mode(o.mode, o.fixed);
}

/// Whether object 1's orbit counts as eccentric: e at or above the bound (cw/cam.hpp's file
/// comment).
inline bool is_eccentric(const CamEncounter<double>& e, const CamOptions<double>& o) noexcept {
  return e.e > 0.0 && e.e >= o.eccentricity_bound;
}

/// The model of object 1's deviation: SS when the options carry one, else YA for an eccentric
/// object 1, else CW.
inline CamModel cam_model(const CamEncounter<double>& e, const CamOptions<double>& o) noexcept {
  if (o.model) return CamModel::kSchweighartSedwick;
  return is_eccentric(e, o) ? CamModel::kYamanakaAnkersen : CamModel::kCw;
}

/// The SS model, when given, must be a valid one and object 1 near-circular: SS linearizes
/// about a circular reference orbit.
template <typename Scalar = double>
Error check_cam_model(const CamEncounter<double>& e, const CamOptions<double>& o) noexcept {
  if (!o.model) return {};
  if (const Error m = check_model(*o.model); !m.ok()) return m;
  if (is_eccentric(e, o)) {
    return {Status::kInvalidArgument,
            "model: Schweighart-Sedwick linearizes about a circular orbit, and object 1's "
            "eccentricity e is >= eccentricity_bound (use Yamanaka-Ankersen: no model)"};
  }
  return {};
}

/// The checks every CAM entry point makes on the encounter and the options.
template <typename Scalar = double>
Error check_cam_inputs(const CamEncounter<double>& e, const CamOptions<double>& o) noexcept {
  if (const Error er = check_cam_encounter(e); !er.ok()) return er;
  if (const Error er = check_cam_options(o, e.n); !er.ok()) return er;
  return check_cam_model(e, o);
}

/// Object 1's true anomaly `lead` s before TCA.
inline double anomaly_before_tca(const CamEncounter<double>& e, double lead) noexcept {
  return true_anomaly_at(e.n, e.e, e.nu, -lead);
}

/// The YA response (6x3, chief thrust) at TCA of a burn starting `lead` s before TCA: the
/// Duhamel integral of cw/eccentric_burn.hpp (its quadrature meets its tolerance for every
/// admissible burn, the mass staying above the dry mass, and its best estimate is used if it
/// ever did not).
template <typename Scalar = double>
Mat63d ya_cam_response(const CamEncounter<double>& e, double lead, double d, double m0,
                       double mdot) noexcept {
  return eccentric_burn_matrix(e.n, e.e, anomaly_before_tca(e, lead), d, m0, mdot, lead).value;
}

/// Response (6x3, chief thrust: sgn = +1) at TCA of a burn starting `lead` s before TCA with
/// duration d, mass m0 and flow mdot, in the deviation model of the design (cam_model): the CW
/// or SS closed form, or the YA Duhamel integral.
template <typename Scalar = double>
Mat63d cam_response(const CamEncounter<double>& e, const CamOptions<double>& o, double lead,
                    double d, double m0, double mdot) noexcept {
  switch (cam_model(e, o)) {
    case CamModel::kYamanakaAnkersen: return ya_cam_response(e, lead, d, m0, mdot);
    case CamModel::kSchweighartSedwick:
      return response(*o.model, lead, 0.0, d, m0, mdot, 1.0, false).m;
    case CamModel::kCw: break;
  }
  return response(e.n, lead, 0.0, d, m0, mdot, 1.0, false).m;
}

template <typename Scalar = double>
Mat3<double> cam_position_response(const CamEncounter<double>& e,
                                   const CamOptions<double>& o, double lead, double d,
                                   double m0, double mdot) noexcept {
  return cam_response(e, o, lead, d, m0, mdot).topRows<3>();
}

/// What the search's YA response hook (Problem::response_hook) needs: s on the axis is
/// lead = tc - s.
struct CamResponseContext {
  const CamEncounter<double>* encounter;
  double tc, m0;
};

template <typename Scalar = double>
Mat63d cam_response_hook(const void* context, double s, double d, double mdot) noexcept {
  const CamResponseContext& c = *static_cast<const CamResponseContext*>(context);
  return ya_cam_response(*c.encounter, c.tc - s, d, c.m0, mdot);
}

template <typename Scalar = double>
Result<CamGeometry> cam_geometry(const CamEncounter<double>& e) noexcept {
  using R = Result<CamGeometry>;
  const Result<EncounterPlane<double>> ep = encounter_plane(e.r, e.v, e.cov);
  if (!ep) return R::failure(ep.status, ep.message);
  CamGeometry g;
  g.basis << ep.value.e1, ep.value.e2;
  g.e3 = ep.value.e3;
  g.cov2 = ep.value.cov;
  const Eigen::LLT<Mat2<double>> llt(g.cov2);
  if (llt.info() != Eigen::Success) {
    return R::failure(Status::kInvalidArgument,
                      "cov: covariance projected on the encounter plane must be positive definite");
  }
  const Mat2<double> linv = llt.matrixL().solve(Mat2<double>::Identity());
  g.w.setZero();
  g.w.topRows<2>() = linv * g.basis.transpose();
  return R::success(g);
}

inline CamAxis cam_axis(const CamOptions<double>& o, double n) noexcept {
  const double hi = std::isnan(o.lead_max) ? 2.0 * kPi / n : o.lead_max;
  return {hi, hi - o.lead_min, hi - o.margin};
}

template <typename Scalar = double>
CamEval cam_evaluate(const CamEncounter<double>& e, const CamGeometry& g,
                     const CamOptions<double>& o, const Vec3<double>& r_after) noexcept {
  CamEval ev;
  ev.r_after = r_after;
  ev.m2 = g.basis.transpose() * r_after;
  ev.miss = ev.m2.norm();
  ev.mahalanobis = (g.w * r_after).norm();
  const Result<double> pc = collision_probability_2d<double>(ev.m2, g.cov2, e.hbr, o.method);
  ev.pc = pc.ok() ? pc.value : 1.0;
  const double tiny = std::numeric_limits<double>::min();
  ev.h = std::max(std::log(std::max(ev.pc, tiny) / o.pc_max),
                  std::log(e.hbr / std::max(ev.miss, tiny)));
  return ev;
}

/// The search problem of cw/maneuver.hpp with the Mahalanobis miss |W r(t_c)| (file comment of
/// cw/cam.hpp): x0 = Phi(-t_c) [r; v_rot] on the axis t = 0 at TCA - lead_max, Phi of the
/// deviation model (the SS one through Encounter::model, the YA one through the response hook).
template <typename Scalar = double>
Result<Problem> cam_problem(const CamEncounter<double>& e, const ManeuverVehicle<double>& v,
                            const CamOptions<double>& o, const CamGeometry& g,
                            const CamAxis& ax, const CamResponseContext& context) noexcept {
  Encounter<double> enc;
  Vec6<double> x;
  x << e.r, e.v_rot;
  enc.model = o.model;
  enc.x0 = with_model(enc.model, e.n, [&](const auto& m) { return propagate(x, -ax.tc, m); });
  enc.n = e.n;
  enc.tc = ax.tc;
  DesignOptions<double> d;
  d.mode = o.mode;
  d.fixed = o.fixed;
  d.metric = MissMetric::kAtTc;
  d.start_min = 0.0;
  d.end_max = ax.end_max;
  d.start_samples = o.start_samples;
  d.mdot_samples = o.mdot_samples;
  d.duration_samples = o.duration_samples;
  d.cancel = o.cancel;
  Result<Problem> p = make_problem(enc, v, d);
  if (!p) return p;
  if (cam_model(e, o) == CamModel::kYamanakaAnkersen) {
    p.value.response_hook = &cam_response_hook<double>;
    p.value.response_context = &context;
  }
  p.value.proj = g.w;
  p.value.c = g.w * e.r;
  p.value.start_max = ax.start_max;
  return p;
}

template <typename Scalar = double>
DesignOptions<double> cam_search_options(const CamOptions<double>& o) noexcept {
  DesignOptions<double> d;
  d.start_samples = o.start_samples;
  d.mdot_samples = o.mdot_samples;
  d.duration_samples = o.duration_samples;
  return d;
}

/// A burn and its exact figures.
struct CamBurn {
  double start = 0.0, duration = 0.0, mdot = 0.0;
  Vec3<double> u = Vec3<double>::Zero();
  CamEval eval{};
  bool valid = false;
};

template <typename Scalar = double>
CamBurn cam_burn(const CamEncounter<double>& e, const CamGeometry& g,
                 const CamOptions<double>& o, const Problem& pb, double s, double d,
                 double mdot) noexcept {
  CamBurn b;
  b.start = s;
  b.duration = d;
  b.mdot = mdot;
  const MissEval me = miss_eval(pb, s, d, mdot, false);
  b.u = me.u;
  const BurnResponse<double> r = problem_response(pb, s, d, mdot, false);
  b.eval = cam_evaluate(e, g, o, e.r + pb.ve * (r.m.topRows<3>() * me.u));
  b.valid = true;
  return b;
}

/// For a fixed (start, mdot): the shortest burn meeting the exact requirement (h <= 0), found as
/// the smallest required Mahalanobis distance k (first_crossing of |W r| = k) whose burn meets it:
/// a bracket grown from k_lo (h > 0 there), then Brent's root of h(k). Invalid when no duration
/// within the window and the propellant reaches.
template <typename Scalar = double>
CamBurn cam_fixed_start(const CamEncounter<double>& e, const CamGeometry& g,
                        const CamOptions<double>& o, const Problem& pb, double s,
                        double mdot, double k_lo, double k_guess) noexcept {
  auto burn_at = [&](double k) {
    const double d = first_crossing(pb, s, mdot, k, o.duration_samples);
    if (!std::isfinite(d)) return CamBurn{};
    return cam_burn(e, g, o, pb, s, d, mdot);
  };
  auto h = [&](double k) {
    const CamBurn b = burn_at(k);
    return b.valid ? b.eval.h : std::numeric_limits<double>::infinity();
  };
  double a = k_lo, b = std::max(k_guess, k_lo * (1.0 + 1e-3) + 1e-6);
  double hb = h(b);
  for (int i = 0; i < 60 && hb > 0.0 && std::isfinite(hb); ++i) {
    a = b;
    b = b * 1.25 + 0.1;
    hb = h(b);
  }
  // k = b unreachable (no duration in the window and budget): the requirement may still be met
  // between a and b, e.g. by a burn that ends at the dry mass; bisect for a reachable k with h <= 0.
  for (int i = 0; i < 80 && !std::isfinite(hb); ++i) {
    const double mid = 0.5 * (a + b);
    const double hm = h(mid);
    if (!std::isfinite(hm)) {
      b = mid;
    } else if (hm > 0.0) {
      a = mid;
    } else {
      b = mid;
      hb = hm;
    }
  }
  if (!(hb <= 0.0)) return CamBurn{};
  // Shrink the bracket from below while the lower end is far (keeps the root finder's bracket
  // where h is finite).
  double ha = h(a);
  if (!std::isfinite(ha)) ha = 1e3;
  if (ha <= 0.0) return burn_at(a);
  auto hf = [&](double k) {
    const double v = h(k);
    return std::isfinite(v) ? v : 1e3;
  };
  const RootResult<double> root = brent_root(hf, a, b, ha, hb, 1e-12 * b, 100);
  const double k = root.fx <= 0.0 ? root.x : root.other;
  return burn_at(k);
}

/// Small-HBR estimate of the required Mahalanobis distance: Pc ~ R^2 / (2 sqrt det C2)
/// exp(-k^2 / 2) = pc_max; and k >= R / sigma_max for the miss >= R.
template <typename Scalar = double>
double cam_k_guess(const CamEncounter<double>& e, const CamGeometry& g, double pc_max) noexcept {
  const double det = g.cov2.determinant();
  const double arg = e.hbr * e.hbr / (2.0 * std::sqrt(det) * pc_max);
  const double k_pc = arg > 1.0 ? std::sqrt(2.0 * std::log(arg)) : 0.0;
  const double smax = std::sqrt(std::max(g.cov2(0, 0), g.cov2(1, 1)) + std::abs(g.cov2(0, 1)));
  return std::max(k_pc, e.hbr / smax);
}

/// The lowest exact Pc found over a grid of starts x durations x {mdot_lo, mdot_hi}, each with
/// its Mahalanobis-best direction, and whether the propellant (not the time) bounds the
/// longest burn there.
struct CamBest {
  double pc = 1.0;
  bool by_mass = false;
};

template <typename Scalar = double>
CamBest cam_best_pc(const CamEncounter<double>& e, const CamGeometry& g,
                    const CamOptions<double>& o, const Problem& pb) noexcept {
  CamBest best;
  const int ks = o.start_samples, kd = o.duration_samples;
  const double flows[2] = {pb.mdot_lo, pb.mdot_hi};
  for (double q : flows) {
    for (int i = 0; i <= ks && !stop_requested(pb.cancel, true); ++i) {
      const double s = pb.start_min + (pb.start_max - pb.start_min) * double(i) / double(ks);
      const double dmax = max_duration(pb, s, q);
      if (!(dmax > 0.0)) continue;
      for (int j = 1; j <= kd; ++j) {
        const double d = dmax * double(j) / double(kd);
        const CamBurn b = cam_burn(e, g, o, pb, s, d, q);
        if (b.eval.pc < best.pc) {
          best.pc = b.eval.pc;
          best.by_mass = (pb.m0 - pb.dry) / q <= pb.end_max - s;
        }
      }
    }
  }
  return best;
}

/// Min |dv| with |a + B dv| >= k (a = W r, B = W G, G = -Phi_rv(T)): in the SVD B = U S V^T,
/// z = U^T (a + B dv), alpha = U^T a, the nearest point of the circle |z| = k to alpha in the
/// metric sum (z_i - alpha_i)^2 / s_i^2 is z_i = alpha_i / (1 - mu s_i^2) with mu in
/// (0, 1 / s_1^2) the root of the secular equation sum alpha_i^2 / (1 - mu s_i^2)^2 = k^2
/// (increasing in mu); the hard case alpha_1 = 0 puts the rest of |z| on the top axis.
template <typename Scalar = double>
Vec3<double> min_norm_impulse(const Vec2<double>& a, const Mat23d& bm, double k) noexcept {
  if (!(a.norm() < k)) return Vec3<double>::Zero();
  const Eigen::JacobiSVD<Mat23d> svd(bm, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec2<double> s = svd.singularValues();
  if (!(s(0) > 0.0)) return Vec3<double>::Zero();
  const Mat2<double> u = svd.matrixU();
  const Mat3<double> v = svd.matrixV();
  const Vec2<double> alpha = u.transpose() * a;
  Vec2<double> z;
  const double s1 = s(0) * s(0), s2 = s(1) * s(1);
  const bool hard = std::abs(alpha(0)) <= 1e-12 * std::max(a.norm(), k);
  const double z2_hard = s2 < s1 ? alpha(1) / (1.0 - s2 / s1) : 0.0;
  if (hard && std::abs(z2_hard) <= k) {
    z << std::sqrt(k * k - z2_hard * z2_hard), z2_hard;
  } else {
    auto f = [&](double mu) {
      const double z1 = alpha(0) / (1.0 - mu * s1), zz2 = alpha(1) / (1.0 - mu * s2);
      return std::sqrt(z1 * z1 + zz2 * zz2) - k;
    };
    const double top = std::abs(alpha(0)) > 0.0 ? std::abs(alpha(0)) : std::abs(alpha(1));
    const double mu_hi = (1.0 - std::min(top, k) / k) / (top == std::abs(alpha(0)) ? s1 : s2);
    const RootResult<double> r = brent_root(f, 0.0, mu_hi, f(0.0), f(mu_hi), 0.0);
    const double mu = r.fx >= 0.0 ? r.x : r.other;
    z << alpha(0) / (1.0 - mu * s1), alpha(1) / (1.0 - mu * s2);
  }
  Vec3<double> y = Vec3<double>::Zero();
  y(0) = (z(0) - alpha(0)) / s(0);
  y(1) = s(1) > 0.0 ? (z(1) - alpha(1)) / s(1) : 0.0;
  return v * y;
}

/// Position rows of the impulse response of the relative state at TCA to a chief delta-v at
/// `lead` s before TCA: G = -Phi_rv(lead) (the chief's velocity +dv is the relative's -dv), of
/// the CW, SS or YA STM.
template <typename Scalar = double>
Mat3<double> impulse_response(const CamEncounter<double>& e, const CamOptions<double>& o,
                              double lead) noexcept {
  switch (cam_model(e, o)) {
    case CamModel::kYamanakaAnkersen:
      return -ya_stm(e.n, e.e, anomaly_before_tca(e, lead), lead).block<3, 3>(0, 3);
    case CamModel::kSchweighartSedwick: return -stm_blocks(lead, *o.model).rv;
    case CamModel::kCw: break;
  }
  return -stm_blocks(lead, MeanMotion<double>(e.n)).rv;
}

}  // namespace detail
}  // namespace cw
