/// @file reference_encounter.cpp
/// Conjunction truth with a collision-avoidance burn (see include/cw/reference_encounter.hpp).

#include "cw/reference_encounter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cvode_support.hpp"
#include "cw/burn.hpp"
#include "cw/reference_burn_plan.hpp"

namespace cw::reference {
namespace {

using support::Context;
using support::LinearSolver;
using support::Matrix;
using support::Solver;
using support::Vector;

// Layout of the integrated state: [X1n (6), m, delta (6), rho_n (6)].
constexpr sunindextype kDim = 19;
constexpr int kMassIndex = 6;
constexpr int kDelta = 7;
constexpr int kRho = 13;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Fault { kNone, kForcing, kMassExhausted, kCancelled };

struct EncounterProblem {
  double mu = 0.0;
  Gravity gravity = Gravity::kPointMass;
  double jk[3] = {0.0, 0.0, 0.0};  // kZonal: J2, J3, J4
  double body_radius = 0.0;        // kZonal
  const BurnForcing* forcing = nullptr;  // nullptr: coast
  Cancellation* cancel = nullptr;        // EncounterOptions::cancel
  double plan_origin = 0.0;              // plan time of the forcing = t - plan_origin
  // The current arc in plan time: the forcing is evaluated only strictly inside (lo, hi).
  double lo = -kInf;
  double hi = kInf;
  mutable Fault fault = Fault::kNone;

  [[nodiscard]] double plan_time(double t) const noexcept {
    const double s = t - plan_origin;
    if (s <= lo) return std::nextafter(lo, hi);
    if (s >= hi) return std::nextafter(hi, lo);
    return s;
  }

  /// Object 1's thrust acceleration in its RSW axes and m' (= -flow). 0, 1 (recoverable) or -1.
  int thrust(double t, double m, double own[3], double* mdot) const noexcept {
    own[0] = own[1] = own[2] = 0.0;
    *mdot = 0.0;
    if (forcing == nullptr) return 0;
    if (!(m > 0.0)) {
      fault = Fault::kMassExhausted;
      return 1;
    }
    double chief[3], deputy[3], flow = 0.0;
    forcing->evaluate_objects(plan_time(t), m, chief, deputy, &flow);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(chief[k])) flow = -1.0;
      own[k] = chief[k];
    }
    if (!std::isfinite(flow) || flow < 0.0) {
      fault = Fault::kForcing;
      return -1;
    }
    *mdot = -flow;
    return 0;
  }

  /// Non-Keplerian part of the gravity field at p (km/s^2): none for the point mass, the zonal
  /// terms for kZonal (the header's file comment).
  void perturbation(const double p[3], double out[3]) const noexcept {
    if (gravity == Gravity::kZonal) {
      support::zonal_gravity(mu, body_radius, jk, p, out);
      return;
    }
    out[0] = out[1] = out[2] = 0.0;
  }

  /// Adds perturbation(base + d) - perturbation(base) to out.
  void add_perturbation_difference(const double base[3], const double d[3],
                                   double out[3]) const noexcept {
    if (gravity == Gravity::kPointMass) return;
    const double p[3] = {base[0] + d[0], base[1] + d[1], base[2] + d[2]};
    double a[3], b[3];
    perturbation(p, a);
    perturbation(base, b);
    for (int i = 0; i < 3; ++i) out[i] += a[i] - b[i];
  }

  int rhs(double t, const double* y, double* yd) const noexcept {
    double own[3], mdot = 0.0;
    if (const int rc = thrust(t, y[kMassIndex], own, &mdot); rc != 0) return rc;
    const double* r1n = y;
    const double* delta = y + kDelta;
    const double* rho = y + kRho;
    // Object 1's actual RSW axes (burned state X1n + delta).
    const double r1[3] = {r1n[0] + delta[0], r1n[1] + delta[1], r1n[2] + delta[2]};
    const double v1[3] = {r1n[3] + delta[3], r1n[4] + delta[4], r1n[5] + delta[5]};
    double q[9], omega[3];
    support::rsw_frame(r1, v1, q, omega);
    double g1[3], gd[3], gr[3];
    support::gravity(mu, r1n, g1);
    support::gravity_difference(mu, r1n, delta, gd);  // g(r1n + delta) - g(r1n)
    support::gravity_difference(mu, r1n, rho, gr);    // g(r1n + rho_n) - g(r1n)
    double p1[3];
    perturbation(r1n, p1);
    add_perturbation_difference(r1n, delta, gd);
    add_perturbation_difference(r1n, rho, gr);
    for (int i = 0; i < 3; ++i) {
      const double thrust_i = q[3 * i] * own[0] + q[3 * i + 1] * own[1] + q[3 * i + 2] * own[2];
      yd[i] = r1n[3 + i];
      yd[3 + i] = g1[i] + p1[i];
      yd[kDelta + i] = delta[3 + i];
      yd[kDelta + 3 + i] = gd[i] + thrust_i;
      yd[kRho + i] = rho[3 + i];
      yd[kRho + 3 + i] = gr[i];
    }
    yd[kMassIndex] = mdot;
    return 0;
  }

  /// Range rate times range of the nominal (g[0]) and the burned (g[1]) pair.
  static void range_rates(const double* y, double g[2]) noexcept {
    const double* d = y + kDelta;
    const double* r = y + kRho;
    double nominal = 0.0, burned = 0.0;
    for (int i = 0; i < 3; ++i) {
      nominal += r[i] * r[3 + i];
      burned += (r[i] - d[i]) * (r[3 + i] - d[3 + i]);
    }
    g[0] = nominal;
    g[1] = burned;
  }
};

int rhs_callback(double t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* p = static_cast<const EncounterProblem*>(user_data);
  if (stop_requested(p->cancel, true)) {
    p->fault = Fault::kCancelled;
    return -1;  // unrecoverable: CVode returns at once
  }
  return p->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

int root_callback(double /*t*/, N_Vector y, double* g, void* /*user_data*/) {
  EncounterProblem::range_rates(N_VGetArrayPointer(y), g);
  return 0;
}

// Jacobian (19x19): exact point-mass gravity gradients G(P) = mu / |P|^3 (3 P^ P^T - I) at r1n,
// r1n + delta, r1n + rho_n; the zonal terms' gradients (~1e-3 of them) and the thrust's dependence
// on the RSW axes are left out (they only drive the Newton iteration, never the accuracy); the
// mass column by a forward difference of the thrust.
int jac_callback(double t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                 N_Vector /*t1*/, N_Vector /*t2*/, N_Vector /*t3*/) {
  const auto* p = static_cast<const EncounterProblem*>(user_data);
  const double* yv = N_VGetArrayPointer(y);
  SUNMatZero(jac);
  const double r1[3] = {yv[0] + yv[kDelta], yv[1] + yv[kDelta + 1], yv[2] + yv[kDelta + 2]};
  const double r2[3] = {yv[0] + yv[kRho], yv[1] + yv[kRho + 1], yv[2] + yv[kRho + 2]};
  double gn[9], g1[9], g2[9];
  support::gravity_gradient(p->mu, yv, gn);
  support::gravity_gradient(p->mu, r1, g1);
  support::gravity_gradient(p->mu, r2, g2);
  for (sunindextype i = 0; i < 3; ++i) {
    SM_ELEMENT_D(jac, i, 3 + i) = 1.0;
    SM_ELEMENT_D(jac, kDelta + i, kDelta + 3 + i) = 1.0;
    SM_ELEMENT_D(jac, kRho + i, kRho + 3 + i) = 1.0;
    for (sunindextype j = 0; j < 3; ++j) {
      const auto ij = static_cast<std::size_t>(3 * i + j);
      SM_ELEMENT_D(jac, 3 + i, j) = gn[ij];
      SM_ELEMENT_D(jac, kDelta + 3 + i, j) = g1[ij] - gn[ij];
      SM_ELEMENT_D(jac, kDelta + 3 + i, kDelta + j) = g1[ij];
      SM_ELEMENT_D(jac, kRho + 3 + i, j) = g2[ij] - gn[ij];
      SM_ELEMENT_D(jac, kRho + 3 + i, kRho + j) = g2[ij];
    }
  }
  if (p->forcing != nullptr) {
    const double m = yv[kMassIndex];
    const double dm = std::sqrt(kEps) * std::max(std::fabs(m), 1.0);
    double a0[3], a1[3], md0 = 0.0, md1 = 0.0;
    if (const int rc = p->thrust(t, m, a0, &md0); rc != 0) return rc;
    if (const int rc = p->thrust(t, m + dm, a1, &md1); rc != 0) return rc;
    const double v1[3] = {yv[3] + yv[kDelta + 3], yv[4] + yv[kDelta + 4], yv[5] + yv[kDelta + 5]};
    double q[9], omega[3];
    support::rsw_frame(r1, v1, q, omega);
    const double inv = 1.0 / ((m + dm) - m);
    for (sunindextype i = 0; i < 3; ++i) {
      double d = 0.0;
      for (sunindextype j = 0; j < 3; ++j) d += q[3 * i + j] * (a1[j] - a0[j]);
      SM_ELEMENT_D(jac, kDelta + 3 + i, kMassIndex) = d * inv;
    }
    SM_ELEMENT_D(jac, kMassIndex, kMassIndex) = (md1 - md0) * inv;
  }
  return 0;
}

const char* fault_message(Fault f, int flag) noexcept {
  switch (f) {
    case Fault::kForcing: return "burn: thrust and mass flow must stay finite";
    case Fault::kMassExhausted: return "mass: became <= 0 during integration (mass flow exhausted it)";
    case Fault::kCancelled: return "cancelled: the encounter integration was interrupted";
    case Fault::kNone: break;
  }
  return support::cvode_message(flag);
}

/// [Q^T r, Q^T (v - omega x r)] of a relative state x in the RSW axes of the inertial state `frame`.
Vec6<double> in_rsw(const double* frame, const double* x) noexcept {
  double q[9], omega[3], wr[3];
  support::rsw_frame(frame, frame + 3, q, omega);
  support::cross(omega, x, wr);
  const double v[3] = {x[3] - wr[0], x[4] - wr[1], x[5] - wr[2]};
  Vec6<double> out;
  for (int j = 0; j < 3; ++j) {
    out[j] = q[j] * x[0] + q[3 + j] * x[1] + q[6 + j] * x[2];
    out[3 + j] = q[j] * v[0] + q[3 + j] * v[1] + q[6 + j] * v[2];
  }
  return out;
}

/// The two pairs' states (nominal, burned) at one time, from the integrated state.
EncounterApproach approach_of(const double* y, double t, bool burned, bool local_minimum) noexcept {
  EncounterApproach c;
  c.time = t;
  c.local_minimum = local_minimum;
  for (int k = 0; k < 6; ++k) {
    c.object1[k] = y[k] + (burned ? y[kDelta + k] : 0.0);
    c.relative[k] = y[kRho + k] - (burned ? y[kDelta + k] : 0.0);
  }
  c.miss = c.relative.head<3>().norm();
  c.relative_rsw = in_rsw(c.object1.data(), c.relative.data());
  return c;
}

/// The closest approaches met so far, and the deviation at the burned one.
struct ApproachTracker {
  Encounter* out = nullptr;
  bool have_nominal = false;
  bool have_burned = false;

  /// Offers the state y at time t as a candidate for the nominal and/or the burned pair.
  void offer(const double* y, double t, bool nominal, bool burned, bool local_minimum) noexcept {
    if (nominal) {
      const EncounterApproach c = approach_of(y, t, false, local_minimum);
      if (!have_nominal || c.miss < out->nominal.miss) {
        out->nominal = c;
        have_nominal = true;
      }
    }
    if (burned) {
      const EncounterApproach c = approach_of(y, t, true, local_minimum);
      if (!have_burned || c.miss < out->burned.miss) {
        out->burned = c;
        have_burned = true;
        for (int k = 0; k < 6; ++k) out->deviation_at_tca[k] = y[kDelta + k];
      }
    }
  }
};

// What happens at one stop of the forward run.
struct Stop {
  double time = 0.0;
  bool breakpoint = false;    // the forcing's arc changes here
  bool window_begin = false;  // the root search starts here
  bool epoch = false;         // t = 0: the deviation is recorded
  bool window_end = false;
};

class EncounterIntegrator {
 public:
  explicit EncounterIntegrator(const EncounterOptions& o) noexcept
      : opt_(o), y_(kDim, ctx_.ctx), atol_(kDim, ctx_.ctx), a_(kDim, ctx_.ctx),
        ls_(y_.v, a_.a, ctx_.ctx), cv_(o.method == Method::kBdf ? CV_BDF : CV_ADAMS, ctx_.ctx) {
    p_.mu = o.mu;
    p_.gravity = o.gravity;
    p_.jk[0] = o.j2;
    p_.jk[1] = o.j3;
    p_.jk[2] = o.j4;
    p_.body_radius = o.body_radius;
    p_.cancel = o.cancel;
  }

  EncounterProblem& problem() noexcept { return p_; }
  double* y() noexcept { return N_VGetArrayPointer(y_.v); }

  const char* setup(double t0) noexcept {
    if (ctx_.ctx == nullptr || y_.v == nullptr || atol_.v == nullptr || a_.a == nullptr ||
        ls_.ls == nullptr || cv_.mem == nullptr) {
      return "integrator: could not allocate CVODE objects";
    }
    double* at = N_VGetArrayPointer(atol_.v);
    for (int block : {0, kDelta, kRho}) {
      for (int k = 0; k < 3; ++k) {
        at[block + k] = opt_.tol.atol_position;
        at[block + 3 + k] = opt_.tol.atol_velocity;
      }
    }
    at[kMassIndex] = opt_.tol.atol_mass;
    t_ = t0;
    void* m = cv_.mem;
    if (CVodeInit(m, rhs_callback, t0, y_.v) != CV_SUCCESS ||
        CVodeSetErrHandlerFn(m, support::silent_error_handler, nullptr) != CV_SUCCESS ||
        CVodeSetUserData(m, &p_) != CV_SUCCESS ||
        CVodeSVtolerances(m, opt_.tol.rtol, atol_.v) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(m, opt_.tol.max_steps) != CV_SUCCESS ||
        CVodeSetMaxHnilWarns(m, -1) != CV_SUCCESS ||
        CVodeSetLinearSolver(m, ls_.ls, a_.a) != CV_SUCCESS ||
        CVodeSetJacFn(m, jac_callback) != CV_SUCCESS) {
      return "integrator: CVODE setup failed";
    }
    if (opt_.max_step > 0.0 && CVodeSetMaxStep(m, opt_.max_step) != CV_SUCCESS) {
      return "integrator: CVODE setup failed";
    }
    return nullptr;
  }

  /// Restarts the multistep history at the current (t, y) (after a breakpoint, a change of
  /// direction, or the start of the root search, whose functions CVODE checks at the restart).
  const char* restart(bool with_roots) noexcept {
    accumulate_stats();
    if (with_roots && !roots_on_) {
      if (CVodeRootInit(cv_.mem, 2, root_callback) != CV_SUCCESS) {
        return "integrator: CVodeRootInit failed";
      }
      roots_on_ = true;
    }
    if (CVodeReInit(cv_.mem, t_, y_.v) != CV_SUCCESS) return "integrator: CVodeReInit failed";
    ++stats_.restarts;
    return nullptr;
  }

  /// Advances exactly to target; every root of the range rates met on the way is passed to
  /// on_root(t, y, rootsfound). Returns nullptr or a static failure message.
  template <typename OnRoot>
  const char* advance(double target, OnRoot on_root) noexcept {
    if (target == t_) return nullptr;
    if (CVodeSetStopTime(cv_.mem, target) != CV_SUCCESS) return "integrator: CVodeSetStopTime failed";
    while (true) {
      double t_reached = t_;
      p_.fault = Fault::kNone;
      const int flag = CVode(cv_.mem, target, y_.v, &t_reached, CV_NORMAL);
      if (flag < 0) return fault_message(p_.fault, flag);
      if (flag == CV_ROOT_RETURN) {
        int found[2] = {0, 0};
        if (CVodeGetRootInfo(cv_.mem, found) != CV_SUCCESS) return "integrator: CVodeGetRootInfo failed";
        on_root(t_reached, y(), found);
        continue;
      }
      if (t_reached != target) return "integrator: CVODE did not stop at the requested time";
      t_ = target;
      return nullptr;
    }
  }

  Stats finish() noexcept {
    accumulate_stats();
    return stats_;
  }

 private:
  void accumulate_stats() noexcept {
    support::add_stats(cv_.mem, stats_);
  }

  EncounterOptions opt_;
  EncounterProblem p_{};
  // Declaration order = construction order; destruction runs in reverse (solver memory first).
  Context ctx_;
  Vector y_;
  Vector atol_;
  Matrix a_;
  LinearSolver ls_;
  Solver cv_;
  double t_ = 0.0;
  bool roots_on_ = false;
  Stats stats_{};
};

const char* validate(const Vec6<double>& x1, const Vec6<double>& x2, double begin, double end,
                     const EncounterOptions& o) noexcept {
  if (!x1.allFinite()) return "object1: state must be finite";
  if (!x2.allFinite()) return "object2: state must be finite";
  if (!(x1.head<3>().norm() > 0.0) || !(x1.head<3>().cross(x1.tail<3>()).norm() > 0.0)) {
    return "object1: position and velocity must be non-zero and not parallel (RSW axes undefined)";
  }
  if (!(x2.head<3>().norm() > 0.0)) return "object2: position must be non-zero";
  if (!std::isfinite(begin) || !std::isfinite(end)) return "window: bounds must be finite (s)";
  if (!(begin <= 0.0 && end >= 0.0 && begin < end)) {
    return "window: must contain the epoch t = 0 of the states (begin <= 0 <= end, begin < end)";
  }
  if (const char* e = support::solver_settings_message(o.tol, o.max_step, o.method)) return e;
  if (!support::finite_positive(o.mu)) {
    return "mu: gravitational parameter must be finite and > 0 (km^3/s^2)";
  }
  if (o.gravity != Gravity::kPointMass && o.gravity != Gravity::kZonal) {
    return "gravity: unknown or unimplemented gravity model";
  }
  if (o.gravity == Gravity::kZonal) {
    if (!std::isfinite(o.j2) || !std::isfinite(o.j3) || !std::isfinite(o.j4)) {
      return "j2: zonal coefficients j2, j3, j4 must be finite";
    }
    if (!(std::isfinite(o.body_radius) && o.body_radius >= 0.0)) {
      return "body_radius: the body's equatorial radius must be finite and >= 0 (km)";
    }
  }
  return nullptr;
}

/// The burn as a one-arc plan on the plan axis s = t - origin (origin <= burn.start).
Error burn_plan(const EncounterBurn& burn, double origin, BurnPlan<double>* plan) noexcept {
  if (!std::isfinite(burn.start)) return {Status::kInvalidArgument, "burn.start: must be finite (s)"};
  LinearMassArc<double> arc;
  arc.start = burn.start - origin;
  arc.duration = burn.duration;
  arc.m0 = burn.m0;
  arc.mdot = burn.mdot;
  arc.dry_mass = burn.dry_mass;
  arc.ve = burn.ve;
  arc.thruster = Thruster::kChief;
  if (const Error e = plan->add(arc); !e.ok()) return e;
  return plan->validate();
}

/// Merges stop times closer than CVODE can separate (8 eps max(|t|, 1)) into the earlier one.
std::vector<Stop> merged(std::vector<Stop> stops) {
  std::sort(stops.begin(), stops.end(), [](const Stop& a, const Stop& b) { return a.time < b.time; });
  std::vector<Stop> out;
  for (const Stop& s : stops) {
    if (!out.empty() &&
        s.time - out.back().time <= 8.0 * kEps * std::max({std::fabs(s.time), std::fabs(out.back().time), 1.0})) {
      Stop& b = out.back();
      b.breakpoint = b.breakpoint || s.breakpoint;
      b.window_begin = b.window_begin || s.window_begin;
      b.epoch = b.epoch || s.epoch;
      b.window_end = b.window_end || s.window_end;
    } else {
      out.push_back(s);
    }
  }
  return out;
}

/// The stops of the forward run from t_start: the burn's breakpoints (plan time + t_start) up to
/// the window end, the window's bounds and the epoch t = 0, in time order.
std::vector<Stop> forward_stops(const std::vector<double>& plan_breaks, double t_start,
                                double window_begin, double window_end) {
  std::vector<Stop> stops;
  for (double b : plan_breaks) {
    Stop s;
    s.time = b + t_start;
    s.breakpoint = true;
    if (s.time > t_start && s.time < window_end) stops.push_back(s);
  }
  Stop begin;
  begin.time = window_begin;
  begin.window_begin = true;
  Stop epoch;
  epoch.epoch = true;
  Stop end;
  end.time = window_end;
  end.window_end = true;
  stops.push_back(begin);
  stops.push_back(epoch);
  stops.push_back(end);
  return merged(std::move(stops));
}

/// The status of a failed advance: kCancelled when the options' cancellation stopped it.
Status advance_failure(const EncounterOptions& o) noexcept {
  return o.cancel != nullptr && o.cancel->cancelled() ? Status::kCancelled : Status::kIntegratorFailure;
}

}  // namespace

Result<Encounter> integrate_encounter(const Vec6<double>& object1, const Vec6<double>& object2,
                                      const EncounterBurn* burn, double window_begin,
                                      double window_end, const EncounterOptions& options) noexcept {
  using R = Result<Encounter>;
  if (const char* e = validate(object1, object2, window_begin, window_end, options)) {
    return R::failure(Status::kInvalidArgument, e);
  }
  const double t_start =
      burn != nullptr && std::isfinite(burn->start) ? std::min(burn->start, window_begin) : window_begin;
  BurnPlan<double> plan;
  if (burn != nullptr) {
    if (const Error e = burn_plan(*burn, t_start, &plan); !e.ok()) return R::failure(e.status, e.message);
  }
  const BurnForcing forcing(plan);

  std::vector<Stop> stops;
  std::vector<double> plan_breaks;
  try {
    if (burn != nullptr) plan_breaks = forcing.breakpoints();
    std::sort(plan_breaks.begin(), plan_breaks.end());
    stops = forward_stops(plan_breaks, t_start, window_begin, window_end);
  } catch (const std::bad_alloc&) {
    return R::failure(Status::kIntegratorFailure, "integrate_encounter: out of memory");
  }

  EncounterIntegrator integ(options);
  EncounterProblem& p = integ.problem();
  double* y = integ.y();
  if (y == nullptr) return R::failure(Status::kIntegratorFailure, "integrator: could not allocate CVODE objects");
  const double m_start = burn != nullptr ? forcing.integrated_mass(0.0) : 1.0;
  for (int k = 0; k < 6; ++k) {
    y[k] = object1[k];
    y[kDelta + k] = 0.0;
    y[kRho + k] = object2[k] - object1[k];
  }
  y[kMassIndex] = m_start;
  if (const char* e = integ.setup(0.0)) return R::failure(Status::kIntegratorFailure, e);

  Encounter out;
  out.start_time = t_start;
  // Backward coast to t_start (no forcing: delta stays 0 and m stays m_start).
  const auto no_roots = [](double, const double*, const int*) {};
  if (const char* e = integ.advance(t_start, no_roots)) return R::failure(advance_failure(options), e);
  for (int k = 0; k < 6; ++k) {
    out.object1_start[k] = y[k];
    out.object2_start[k] = y[k] + y[kRho + k];
    y[kDelta + k] = 0.0;
  }
  y[kMassIndex] = m_start;

  // Forward run with the burn and, inside the window, the root search.
  p.forcing = burn != nullptr ? &forcing : nullptr;
  p.plan_origin = t_start;
  std::size_t next_break = 0;
  // The arc containing encounter time t_now, from the plan's breakpoints mapped as the stops were
  // (b + t_start), with the stops' merging tolerance.
  const auto set_arc = [&](double t_now) {
    const double tol = 8.0 * kEps * std::max(std::fabs(t_now), 1.0);
    while (next_break < plan_breaks.size() && plan_breaks[next_break] + t_start <= t_now + tol) {
      ++next_break;
    }
    p.lo = next_break == 0 ? -kInf : plan_breaks[next_break - 1];
    p.hi = next_break < plan_breaks.size() ? plan_breaks[next_break] : kInf;
  };
  set_arc(t_start);
  bool in_window = false;
  if (const char* e = integ.restart(false)) return R::failure(Status::kIntegratorFailure, e);

  ApproachTracker tracker;
  tracker.out = &out;
  const auto on_root = [&tracker](double t, const double* yy, const int* found) {
    // found[i] = +1: g_i increasing through the root, a local minimum of that pair's range.
    tracker.offer(yy, t, found[0] > 0, found[1] > 0, true);
  };

  for (const Stop& s : stops) {
    if (s.time < t_start) continue;
    const char* e = in_window ? integ.advance(s.time, on_root) : integ.advance(s.time, no_roots);
    if (e != nullptr) return R::failure(advance_failure(options), e);
    if (s.epoch) out.deviation_rsw = in_rsw(y, y + kDelta);
    if (s.window_begin || s.window_end) tracker.offer(y, s.time, true, true, false);
    if (s.window_end) break;
    if (s.breakpoint) set_arc(s.time);
    if (s.breakpoint || s.window_begin) {
      in_window = in_window || s.window_begin;
      if (const char* er = integ.restart(in_window)) return R::failure(Status::kIntegratorFailure, er);
    }
  }
  // The integrated mass may carry BurnForcing's offset (a burn expelling nearly all of m0).
  out.final_mass = burn != nullptr ? y[kMassIndex] - (m_start - burn->m0) : 0.0;
  out.stats = integ.finish();
  return R::success(out);
}

}  // namespace cw::reference
