#pragma once
/// @file detail/maneuver_impl.hpp
/// Internals of cw/maneuver.hpp: the response matrices of a linear-mass burn, the direction
/// choices (secular equation of the free direction), the validated problem in double, the first
/// crossing of the required miss, the minimization over the start and the window minimum
/// (equations in the public header's file comment).
///
/// Not self-contained: cw/maneuver.hpp includes it after defining the vocabulary types (Encounter,
/// ManeuverVehicle, DesignOptions, BurnDesign, ...) that these non-template functions take.

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/detail/minimize.hpp"
#include "cw/detail/roots.hpp"
#include "cw/linear_mass.hpp"
#include "cw/orbit.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

using Mat63d = Mat63<double>;

/// Burnt fraction below which Q (dM/dmdot) is integrated by quadrature (file comment): at u the
/// by-parts form loses ~log10(1/u) digits; measured (tests/cw/test_maneuver.cpp) 2e-13 relative
/// at u = 1e-2 against a long-double quadrature.
inline constexpr double kSmallBurn = 1e-2;

// The response chain below takes the model (cw/relative_model.hpp): MeanMotion<double> for CW or
// SchweighartSedwick<double> for J2; the CW instantiation is the CW code it always was.

/// Columns of P(d): the thrust part with ve = e_x, e_y, e_z. For CW the z column's entries are
/// those of the x column's S / n and C kernels (linear_mass.hpp), so two evaluations suffice.
inline Mat63d particular_matrix(MeanMotion<double> n, double d, double m0, double mdot) noexcept {
  Mat63d p = Mat63d::Zero();
  if (!(d > 0.0)) return p;
  const Vec6<double> cx = linear_mass_particular<double>(d, n, m0, mdot, Vec3<double>(1.0, 0.0, 0.0));
  const Vec6<double> cy = linear_mass_particular<double>(d, n, m0, mdot, Vec3<double>(0.0, 1.0, 0.0));
  p.col(0) = cx;
  p.col(1) = cy;
  p(2, 2) = cx(0);
  p(5, 2) = cx(3);
  return p;
}
inline Mat63d particular_matrix(double n, double d, double m0, double mdot) noexcept {
  return particular_matrix(MeanMotion<double>(n), d, m0, mdot);
}

/// Columns of P(d) under SS: the cross-track column has its own frequency q, so three evaluations.
inline Mat63d particular_matrix(const SchweighartSedwick<double>& m, double d, double m0,
                                double mdot) noexcept {
  Mat63d p = Mat63d::Zero();
  if (!(d > 0.0)) return p;
  for (int k = 0; k < 3; ++k) {
    p.col(k) = linear_mass_particular<double>(d, m, m0, mdot, Vec3<double>::Unit(k));
  }
  return p;
}

/// A M for the CW system matrix A (RSW): r' = v, v' = [3n^2 x + 2n vy, -2n vx, -n^2 z].
inline Mat63d apply_system(MeanMotion<double> mean_n, const Mat63d& m) noexcept {
  const double n = mean_n.value;
  Mat63d out;
  out.topRows<3>() = m.bottomRows<3>();
  out.row(3) = 3.0 * n * n * m.row(0) + 2.0 * n * m.row(4);
  out.row(4) = -2.0 * n * m.row(3);
  out.row(5) = -n * n * m.row(2);
  return out;
}

/// A M for the SS system matrix (cw/schweighart_sedwick.hpp): v' = [(5c^2 - 2) n^2 x + 2 n c vy,
/// -2 n c vx, -q^2 z], written with w^2 (kappa^2 - 1) = (5c^2 - 2) n^2 and w kappa = 2 n c.
inline Mat63d apply_system(const SchweighartSedwick<double>& ss, const Mat63d& m) noexcept {
  const double w = ss.in_plane_frequency, q = ss.cross_track_frequency;
  Mat63d out;
  out.topRows<3>() = m.bottomRows<3>();
  out.row(3) = ss.radial_gain * w * w * m.row(0) + ss.coupling * w * m.row(4);
  out.row(4) = -ss.coupling * w * m.row(3);
  out.row(5) = -q * q * m.row(2);
  return out;
}

/// Phi(t) B: the velocity columns of the STM.
template <class Model>
Mat63d stm_velocity_columns(const Model& n, double t) noexcept {
  const StmBlocks<double> b = stm_blocks(t, n);
  Mat63d out;
  out << b.rv, b.vv;
  return out;
}

/// Q = int_0^d Phi(d - sigma) B m0 / (m0 - mdot sigma)^2 dsigma by composite 8-point
/// Gauss-Legendre, panels of at most 0.5 rad of phase (the integrand is smooth for a small burnt
/// fraction: the kernel varies by less than 2 %).
template <class Model>
Mat63d q_quadrature(const Model& model, double d, double m0, double mdot) noexcept {
  static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const double n = max_frequency(model);
  const int panels = static_cast<int>(std::ceil(n * d / 0.5)) > 0
                         ? static_cast<int>(std::ceil(n * d / 0.5)) : 1;
  const double h = d / static_cast<double>(panels);
  Mat63d q = Mat63d::Zero();
  for (int k = 0; k < panels; ++k) {
    const double mid = (static_cast<double>(k) + 0.5) * h;
    for (int j = 0; j < 4; ++j) {
      for (int side = -1; side <= 1; side += 2) {
        const double sigma = mid + static_cast<double>(side) * 0.5 * h * kX[j];
        const double mass = std::fma(-mdot, sigma, m0);
        q += (0.5 * h * kW[j] * m0 / (mass * mass)) * stm_velocity_columns(model, d - sigma);
      }
    }
  }
  return q;
}

/// dP/dmdot (see the file comment).
template <class Model>
Mat63d particular_d_mdot(const Model& n, double d, double m0, double mdot, const Mat63d& p) noexcept {
  if (!(d > 0.0)) return Mat63d::Zero();
  if (mdot * d / m0 < kSmallBurn) return q_quadrature(n, d, m0, mdot);
  const double rem = std::fma(-mdot, d, m0);
  Mat63d b = Mat63d::Zero();
  b.bottomRows<3>().setIdentity();
  const Mat63d phib = stm_velocity_columns(n, d);
  return (m0 / mdot) * (b / rem - phib / m0) + (m0 / (mdot * mdot)) * apply_system(n, p);
}

/// Phi(t) M for a 6x3 M.
template <class Model>
Mat63d stm_times(const Model& n, double t, const Mat63d& m) noexcept {
  const StmBlocks<double> b = stm_blocks(t, n);
  Mat63d out;
  out.topRows<3>() = b.rr * m.topRows<3>() + b.rv * m.bottomRows<3>();
  out.bottomRows<3>() = b.vr * m.topRows<3>() + b.vv * m.bottomRows<3>();
  return out;
}

template <class Model>
BurnResponse<double> response(const Model& n, double tc, double s, double d, double m0,
                              double mdot, double sgn, bool derivatives) noexcept {
  BurnResponse<double> r;
  const double coast = (tc - s) - d;
  const Mat63d p = particular_matrix(n, d, m0, mdot);
  r.m = sgn * stm_times(n, coast, p);
  if (!derivatives) return r;
  const double rem = std::fma(-mdot, d, m0);
  r.d_duration = (sgn * mdot / rem) * stm_velocity_columns(n, coast);
  r.d_start = -apply_system(n, r.m);
  r.d_mdot = sgn * stm_times(n, coast, particular_d_mdot(n, d, m0, mdot, p));
  return r;
}
inline BurnResponse<double> response(double n, double tc, double s, double d, double m0,
                                     double mdot, double sgn, bool derivatives) noexcept {
  return response(MeanMotion<double>(n), tc, s, d, m0, mdot, sgn, derivatives);
}

/// Deterministic sign for a direction defined up to sign: its largest component positive.
inline Vec3<double> canonical_sign(const Vec3<double>& u) noexcept {
  Eigen::Index k = 0;
  u.cwiseAbs().maxCoeff(&k);
  return u(k) < 0.0 ? Vec3<double>(-u) : u;
}

/// max |c + G u| over |u| = 1 (file comment). The stationarity condition of the Lagrangian is
/// (lambda I - H) u = g with H = G^T G, g = G^T c, and the global maximum is the solution with
/// lambda >= mu_max, the largest eigenvalue of H (the maximization counterpart of the
/// trust-region subproblem, More and Sorensen 1983). With H = V diag(mu) V^T and beta = V^T g,
/// u = V w, w_i = beta_i / (lambda - mu_i), and lambda solves the secular equation
/// sum beta_i^2 / (lambda - mu_i)^2 = 1 on (mu_max, inf), where the left side decreases
/// monotonically from +inf; the root lies in (mu_max, mu_max + |beta|]. In the "hard case"
/// (beta_max = 0, e.g. c = 0 on an exact collision trajectory) lambda = mu_max and the remaining
/// length of u goes along the top eigenvector.
inline DirectionChoice<double> free_direction(const Vec3<double>& c, const Mat3<double>& g) noexcept {
  const Mat3<double> h = g.transpose() * g;
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es(h);
  const Vec3<double> mu = es.eigenvalues();  // ascending
  const Mat3<double> v = es.eigenvectors();
  const Vec3<double> beta = v.transpose() * (g.transpose() * c);
  const double bn = beta.norm();
  const double scale = mu(2) > 0.0 ? mu(2) : 1.0;
  const double eps = std::numeric_limits<double>::epsilon();
  Vec3<double> w;
  auto phi = [&](double lam) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += (beta(i) / (lam - mu(i))) * (beta(i) / (lam - mu(i)));
    return sum;
  };
  // The top eigenspace (eigenvalues within rounding of mu_max): the hard case is decided on the
  // part of beta there, and inside it u has no preferred axis.
  const double cluster = 64.0 * eps * scale;
  double beta_top2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (mu(2) - mu(i) <= cluster) beta_top2 += beta(i) * beta(i);
  }
  const double beta_top = std::sqrt(beta_top2);
  // c negligible against G (|beta| within rounding of the eigenvalues, e.g. the coast miss of a
  // collision trajectory, 0 up to rounding): the secular root mu_max + O(|beta|) is not
  // resolvable from mu_max (lambda - mu_max would round to 0), and the answer is the hard case's.
  const bool c_negligible = bn <= cluster;
  if (c_negligible || beta_top <= 64.0 * eps * bn) {
    double rest = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double gap = mu(2) - mu(i);
      w(i) = gap > cluster ? beta(i) / gap : 0.0;
      rest += w(i) * w(i);
    }
    if (rest <= 1.0) {
      w(2) = std::sqrt(1.0 - rest);
      Vec3<double> u = v * w;
      u.normalize();
      if (c_negligible) u = canonical_sign(u);  // no preferred sign: make it deterministic
      return {u, (c + g * u).norm()};
    }
  }
  // psi(lambda) = 1 / sqrt(phi(lambda)) - 1 is increasing and nearly linear in lambda, -1 at
  // mu_max (phi -> inf there, beta_top > 0) and >= 0 at mu_max + |beta|.
  const double lo = mu(2);
  const double hi = mu(2) + bn > lo ? mu(2) + bn : lo;
  auto psi = [&](double lam) { return lam == lo ? -1.0 : 1.0 / std::sqrt(phi(lam)) - 1.0; };
  const RootResult<double> root = brent_root(psi, lo, hi, -1.0, psi(hi), 0.0);
  const double lam = root.x;
  for (int i = 0; i < 3; ++i) w(i) = beta(i) / (lam - mu(i));
  Vec3<double> u = v * w;
  u.normalize();
  if (!u.allFinite()) {  // lambda within rounding of mu_max (|c| at rounding level): the hard case
    u = canonical_sign(Vec3<double>(v.col(2)));
  }
  return {u, (c + g * u).norm()};
}

inline DirectionChoice<double> axis_direction(const Vec3<double>& c, const Mat3<double>& g,
                                              int first, int last) noexcept {
  DirectionChoice<double> best{Vec3<double>::Unit(first), -1.0};
  for (int k = first; k <= last; ++k) {
    for (int sgn = 1; sgn >= -1; sgn -= 2) {
      const Vec3<double> u = static_cast<double>(sgn) * Vec3<double>::Unit(k);
      const double m = (c + g * u).norm();
      if (m > best.miss) best = {u, m};
    }
  }
  return best;
}

inline DirectionChoice<double> choose_direction(DirectionMode mode, const Vec3<double>& fixed,
                                                const Vec3<double>& c,
                                                const Mat3<double>& g) noexcept {
  switch (mode) {
    case DirectionMode::kFree: return free_direction(c, g);
    case DirectionMode::kRadial: return axis_direction(c, g, 0, 0);
    case DirectionMode::kAlongTrack: return axis_direction(c, g, 1, 1);
    case DirectionMode::kNormal: return axis_direction(c, g, 2, 2);
    case DirectionMode::kBestAxis: return axis_direction(c, g, 0, 2);
    case DirectionMode::kFixed: break;
  }
  return {fixed, (c + g * fixed).norm()};
}

inline Error check_mode(DirectionMode mode, const Vec3<double>& fixed) noexcept {
  const int k = static_cast<int>(mode);
  if (k < 0 || k > 5) return {Status::kInvalidArgument, "mode: unknown direction mode"};
  if (mode == DirectionMode::kFixed && !(fixed.allFinite() && fixed.norm() > 0.0)) {
    return {Status::kInvalidArgument, "fixed: the fixed direction must be finite and non-zero"};
  }
  return {};
}

/// The problem in double, validated.
struct Problem {
  Vec6<double> x0;
  double n, tc, m0, dry, mdot_lo, mdot_hi, ve, sgn;
  DirectionMode mode;
  Vec3<double> fixed;
  double start_min, end_max;
  double start_max;   ///< latest burn start (s, in [start_min, end_max]; make_problem: end_max)
  Mat3<double> proj;  ///< identity (miss at tc) or the encounter-plane projector
  Vec3<double> c;     ///< projected coast position at tc
  Cancellation* cancel = nullptr;  ///< DesignOptions::cancel
  /// When set, replaces the CW response M at tc of the burn (s, d, mdot) (no derivatives): the
  /// Yamanaka-Ankersen one of cw/cam.hpp for an eccentric chief; `response_context` is its data.
  Mat63d (*response_hook)(const void* context, double s, double d, double mdot) noexcept = nullptr;
  const void* response_context = nullptr;
  std::optional<SchweighartSedwick<double>> ss{};  ///< Encounter::model: J2 dynamics (empty: CW)
};

/// f(model) with the problem's model: its SchweighartSedwick, else MeanMotion(n).
template <class F>
auto with_model(const std::optional<SchweighartSedwick<double>>& ss, double n, F&& f) noexcept {
  return ss ? f(*ss) : f(MeanMotion<double>(n));
}

/// The burn response of the problem: its hook (derivatives zero) or the CW closed form.
inline BurnResponse<double> problem_response(const Problem& pb, double s, double d, double mdot,
                                             bool derivatives) noexcept {
  if (pb.response_hook == nullptr) {
    return with_model(pb.ss, pb.n, [&](const auto& m) {
      return response(m, pb.tc, s, d, pb.m0, mdot, pb.sgn, derivatives);
    });
  }
  BurnResponse<double> r;
  r.m = pb.response_hook(pb.response_context, s, d, mdot);
  r.d_start = r.d_duration = r.d_mdot = Mat63d::Zero();
  return r;
}

/// Miss at tc for (s, d, mdot), the chosen direction, and (optionally) its gradient.
struct MissEval {
  double miss;
  Vec3<double> u;
  double d_start, d_duration, d_mdot;
};

inline MissEval miss_eval(const Problem& pb, double s, double d, double mdot, bool grad) noexcept {
  const BurnResponse<double> r = problem_response(pb, s, d, mdot, grad);
  const Mat3<double> g = pb.ve * (pb.proj * r.m.topRows<3>());
  const DirectionChoice<double> ch = choose_direction(pb.mode, pb.fixed, pb.c, g);
  MissEval e{ch.miss, ch.u, 0.0, 0.0, 0.0};
  if (!grad) return e;
  const Vec3<double> rv = pb.c + g * ch.u;
  const double nr = rv.norm();
  if (!(nr > 0.0)) return e;
  const Vec3<double> dir = rv / nr;
  const Vec3<double> pdir = pb.proj.transpose() * dir;
  e.d_start = pb.ve * pdir.dot(r.d_start.topRows<3>() * ch.u);
  e.d_duration = pb.ve * pdir.dot(r.d_duration.topRows<3>() * ch.u);
  e.d_mdot = pb.ve * pdir.dot(r.d_mdot.topRows<3>() * ch.u);
  return e;
}

/// Longest burn from s at flow mdot: the latest end and the propellant both bound it.
inline double max_duration(const Problem& pb, double s, double mdot) noexcept {
  const double by_time = pb.end_max - s;
  const double by_mass = (pb.m0 - pb.dry) / mdot;
  return by_time < by_mass ? by_time : by_mass;
}

/// Smallest duration d in (0, dmax] with miss(d) >= required: a scan for the first crossing, then
/// Brent's root of miss(d) - required in the bracket found. Returns +inf when there is none.
inline double first_crossing(const Problem& pb, double s, double mdot, double required,
                             int samples) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  const double dmax = max_duration(pb, s, mdot);
  if (!(dmax > 0.0)) return inf;
  auto excess = [&](double d) { return miss_eval(pb, s, d, mdot, false).miss - required; };
  double lo = 0.0, f_lo = excess(0.0);
  for (int k = 1; k <= samples; ++k) {
    if (stop_requested(pb.cancel, true)) return inf;  // cancelled: every start is infeasible
    const double d = k == samples ? dmax : dmax * static_cast<double>(k) / samples;
    const double f = excess(d);
    if (f >= 0.0) {
      // The feasible end of the final bracket: miss >= required there, within tol of the crossing.
      const RootResult<double> r = brent_root(excess, lo, d, f_lo, f, 1e-15 * dmax);
      return r.fx >= 0.0 ? r.x : r.other;
    }
    lo = d;
    f_lo = f;
  }
  return inf;
}

/// Minimum of f over [a, b] (Brent, cw/detail/minimize.hpp; f may be +inf where infeasible), or
/// `fallback` when that is no worse (the best grid point the bracket was built around).
template <typename F>
double minimize_or(F&& f, double a, double b, double fallback, double tol) noexcept {
  const MinimizeResult<double> m = brent_minimize(f, a, b, tol);
  return m.fx <= f(fallback) ? m.x : fallback;
}

/// Best start for a fixed mdot: grid, then a Brent minimization around the best grid point.
/// Returns (start, propellant) with propellant +inf when infeasible at every start.
inline Vec2<double> best_start(const Problem& pb, double mdot, double required,
                               const DesignOptions<double>& opt) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  const double a = pb.start_min;
  const double b = pb.start_max;
  auto prop = [&](double s) { return mdot * first_crossing(pb, s, mdot, required, opt.duration_samples); };
  const int k = opt.start_samples;
  int best = -1;
  double fbest = inf;
  for (int i = 0; i < k; ++i) {
    const double s = a + (b - a) * static_cast<double>(i) / static_cast<double>(k);
    const double f = prop(s);
    if (f < fbest) {
      fbest = f;
      best = i;
    }
  }
  if (best < 0) return {a, inf};
  const double h = (b - a) / static_cast<double>(k);
  const double s0 = a + h * static_cast<double>(best);
  const double lo = best > 0 ? s0 - h : a;
  const double hi = s0 + h < b ? s0 + h : b;
  const double s = minimize_or(prop, lo, hi, s0, 1e-10 * (b - a > 1.0 ? b - a : 1.0));
  return {s, prop(s)};
}

/// The least-propellant (start, mdot) of the search (propellant +inf when none reaches).
struct SearchBest {
  double start, mdot, propellant;
};

/// Minimum over mdot (log grid, then Brent in log mdot around the best grid point; the ends
/// included) of the best start's propellant (best_start): the search of design_min_propellant,
/// for any miss the Problem defines (proj: identity, encounter-plane projector, or a weight such
/// as the Mahalanobis C^-1/2 P of cw/cam.hpp).
inline SearchBest search_min_propellant(const Problem& pb, double req,
                                        const DesignOptions<double>& o) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  double best_mdot = pb.mdot_hi, best_s = pb.start_min, best_p = inf;
  auto over_start = [&](double q) {
    const Vec2<double> r = best_start(pb, q, req, o);
    if (r(1) < best_p) {
      best_p = r(1);
      best_s = r(0);
      best_mdot = q;
    }
    return r(1);
  };
  if (!(pb.mdot_hi > pb.mdot_lo)) {
    over_start(pb.mdot_lo);
  } else {
    const int k = o.mdot_samples;
    const double ratio = pb.mdot_hi / pb.mdot_lo;
    int best = 0;
    double fbest = inf;
    auto grid = [&](int i) {
      return i == k - 1 ? pb.mdot_hi : pb.mdot_lo * std::pow(ratio, double(i) / double(k - 1));
    };
    for (int i = 0; i < k; ++i) {
      const double f = over_start(grid(i));
      if (f < fbest) {
        fbest = f;
        best = i;
      }
    }
    if (fbest < inf) {
      // refine in log mdot between the neighbours of the best grid point
      const double a = std::log(grid(best > 0 ? best - 1 : 0));
      const double b = std::log(grid(best < k - 1 ? best + 1 : k - 1));
      // exp(log(q)) can land an ulp outside [mdot_lo, mdot_hi]: keep the flow admissible.
      auto admissible = [&](double lq) {
        return std::min(pb.mdot_hi, std::max(pb.mdot_lo, std::exp(lq)));
      };
      minimize_or([&](double lq) { return over_start(admissible(lq)); }, a, b,
                  std::log(grid(best)), 1e-9);
    }
  }
  return {best_s, best_mdot, best_p};
}

}  // namespace detail

namespace detail {

inline Error check_encounter(const Encounter<double>& enc) noexcept {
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

inline Error check_vehicle(const ManeuverVehicle<double>& v) noexcept {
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

inline Encounter<double> to_double(const Encounter<float>& e) noexcept {
  Encounter<double> out{e.x0.cast<double>(), double(e.n), double(e.tc), {}};
  if (e.model) out.model = ss_in_double(*e.model);
  return out;
}
inline const Encounter<double>& to_double(const Encounter<double>& e) noexcept { return e; }
inline ManeuverVehicle<double> to_double(const ManeuverVehicle<float>& v) noexcept {
  return {double(v.m0), double(v.dry_mass), double(v.mdot_min), double(v.mdot_max), double(v.ve),
          v.thruster};
}
inline const ManeuverVehicle<double>& to_double(const ManeuverVehicle<double>& v) noexcept { return v; }
inline DesignOptions<double> to_double(const DesignOptions<float>& o) noexcept {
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

inline Result<Problem> make_problem(const Encounter<double>& enc, const ManeuverVehicle<double>& v,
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

inline BurnDesign<double> finish_design(const Problem& pb, double s, double d, double mdot) noexcept {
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
inline ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe, double n,
                                    double tau0, double tau1, const Vec3<double>& u) noexcept {
  const Vec6<double> xe = xe0 + pe * u;
  return range_extremum(harmonic_arc(xe, n), tau0, tau1, false);
}

/// window_min under SS: tau0, tau1 are phases of the in-plane frequency w.
inline ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe,
                                    const SchweighartSedwick<double>& m, double tau0, double tau1,
                                    const Vec3<double>& u) noexcept {
  const Vec6<double> xe = xe0 + pe * u;
  return range_extremum(ss_harmonic_arc(xe, m), tau0, tau1, false);
}
inline ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe, MeanMotion<double> n,
                                    double tau0, double tau1, const Vec3<double>& u) noexcept {
  return window_min(xe0, pe, n.value, tau0, tau1, u);
}

inline Vec3<double> fibonacci_point(int i, int count) noexcept {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * i + 1.0) / count;
  const double r = std::sqrt(1.0 - z * z);
  const double a = golden * i;
  return {r * std::cos(a), r * std::sin(a), z};
}

}  // namespace detail

}  // namespace cw
