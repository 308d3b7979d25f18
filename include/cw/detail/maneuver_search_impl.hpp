#pragma once
/// @file detail/maneuver_search_impl.hpp
/// Internals of cw/maneuver.hpp: the validated problem in double (Problem), the miss and its
/// gradient for a burn (s, d, mdot), the first crossing of the required miss in the duration,
/// the minimization over the start and over mdot: the minimum-propellant search shared by
/// design_min_propellant and cw/cam.hpp.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle. Units: km, s, kg, km/s, rad/s. Everything in double (the float API
/// rounds the double results, cw/maneuver.hpp).
///
/// Not self-contained: cw/maneuver.hpp (through detail/maneuver_impl.hpp) includes it after
/// defining the vocabulary types (DesignOptions, BurnResponse, ...).
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "cw/detail/maneuver_direction_impl.hpp"
#include "cw/detail/maneuver_response_impl.hpp"
#include "cw/detail/minimize.hpp"
#include "cw/detail/roots.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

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
template <typename Scalar = double>
BurnResponse<double> problem_response(const Problem& pb, double s, double d, double mdot,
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

template <typename Scalar = double>
MissEval miss_eval(const Problem& pb, double s, double d, double mdot, bool grad) noexcept {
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
template <typename Scalar = double>
double first_crossing(const Problem& pb, double s, double mdot, double required,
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
template <typename Scalar = double>
Vec2<double> best_start(const Problem& pb, double mdot, double required,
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
template <typename Scalar = double>
SearchBest search_min_propellant(const Problem& pb, double req,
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

}  // namespace cw
