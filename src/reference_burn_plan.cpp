/// @file reference_burn_plan.cpp
/// CVODE forcing of a burn plan (see include/cw/reference_burn_plan.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include "cw/reference_burn_plan.hpp"

namespace cw::reference {

BurnForcing::BurnForcing(const BurnPlan<double>& plan) noexcept : plan_(plan) {
  // Running mass: starts at the first mass-flow arc's start mass (offset 0 in that arc: for a single
  // vehicle the integrated mass is its own mass), raised by everything the plan expels when that
  // would not keep it > 0 (arcs of both vehicles).
  double total = 0.0;
  for (const BurnArc<double>& a : plan_) total += a.propellant();
  std::size_t first = plan_.size();
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (plan_[i].kind != ArcKind::kConstantAcceleration) {
      first = i;
      break;
    }
  }
  double m_first = 1.0;
  if (first < plan_.size()) {
    const BurnArc<double>& a = plan_[first];
    m_first = a.kind == ArcKind::kLinearMass
                  ? a.linear.m0
                  : (a.exponential.m0 > 0.0 ? a.exponential.m0 : 1.0) * (a.exponential.chi + 1.0);
  }
  mass_start_ = m_first;
  if (!(m_first - total > 1e-3 * m_first)) mass_start_ = m_first + total;
  double m = mass_start_;
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const BurnArc<double>& a = plan_[i];
    before_[i] = m;
    double m_vehicle = 0.0;  // vehicle mass at the arc start
    if (a.kind == ArcKind::kLinearMass) {
      m_vehicle = a.linear.m0;
    } else if (a.kind == ArcKind::kExponentialMass) {
      const double m0 = a.exponential.m0 > 0.0 ? a.exponential.m0 : 1.0;
      m_vehicle = m0 * (a.exponential.chi + 1.0);
    }
    offset_[i] = m - m_vehicle;
    m -= a.propellant();
  }
}

std::size_t BurnForcing::arc_at(double t) const noexcept {
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const BurnArc<double>& a = plan_[i];
    if (t > a.start() && t < a.end()) return i;
  }
  return plan_.size();
}

void BurnForcing::arc_terms(std::size_t i, double t, double mass, double own[3],
                            double* flow) const noexcept {
  own[0] = own[1] = own[2] = 0.0;
  *flow = 0.0;
  const BurnArc<double>& a = plan_[i];
  (void)t;
  switch (a.kind) {
    case ArcKind::kLinearMass: {
      // Integrated vehicle mass. The arc (start, effective end) already ends at the analytic
      // burnout; the thrust is not also switched off by comparing m with the dry mass, since near a
      // burnout that coincides with a breakpoint such a switch flips inside CVODE's last step
      // (measured: 4e-5 s of thrust lost, 5e-8 relative error). Instead the tests check that the
      // integrated mass at the burnout equals the dry mass.
      const double m = mass - offset_[i];
      if (!(m > 0.0)) return;
      *flow = a.linear.mdot;
      for (int k = 0; k < 3; ++k) own[k] = -a.linear.ve(k) * a.linear.mdot / m;
      return;
    }
    case ArcKind::kExponentialMass: {
      const ExponentialMassArc<double>& e = a.exponential;
      const double m0 = e.m0 > 0.0 ? e.m0 : 1.0;
      const double m = mass - offset_[i];
      const double f = e.gamma * (m - e.chi * m0);  // -dM/dt of M = m0 (chi + exp(-gamma s))
      if (!(m > 0.0) || !(f > 0.0)) return;
      *flow = f;
      for (int k = 0; k < 3; ++k) own[k] = -e.ve(k) * f / m;
      return;
    }
    case ArcKind::kConstantAcceleration: {
      for (int k = 0; k < 3; ++k) own[k] = a.constant.accel(k);
      return;
    }
  }
}

void BurnForcing::evaluate_objects(double t, double mass, double chief[3], double deputy[3],
                                   double* mass_flow) const noexcept {
  chief[0] = chief[1] = chief[2] = 0.0;
  deputy[0] = deputy[1] = deputy[2] = 0.0;
  *mass_flow = 0.0;
  const std::size_t i = arc_at(t);
  if (i >= plan_.size()) return;
  double* own = plan_[i].thruster() == Thruster::kDeputy ? deputy : chief;
  arc_terms(i, t, mass, own, mass_flow);
}

void BurnForcing::evaluate(double t, double mass, double accel[3],
                           double* mass_flow) const noexcept {
  double c[3];
  double d[3];
  evaluate_objects(t, mass, c, d, mass_flow);
  for (int k = 0; k < 3; ++k) accel[k] = d[k] - c[k];
}

std::vector<double> BurnForcing::breakpoints() const {
  std::vector<double> b;
  b.reserve(3 * plan_.size());
  for (const BurnArc<double>& a : plan_) {
    b.push_back(a.start());
    b.push_back(a.end());  // cut-off or burnout, whichever is first
    if (a.kind == ArcKind::kLinearMass && std::isfinite(a.linear.duration)) {
      b.push_back(a.start() + a.linear.duration);  // nominal cut-off (after a burnout: harmless)
    }
  }
  return b;
}

double BurnForcing::integrated_mass(double t) const noexcept {
  double m = mass_start_;
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    const BurnArc<double>& a = plan_[i];
    if (!(t > a.start())) return before_[i];
    if (t >= a.end()) {
      m = before_[i] - a.propellant();
      continue;
    }
    // inside arc i: analytic mass law
    const double s = t - a.start();
    if (a.kind == ArcKind::kLinearMass) return before_[i] - a.linear.mdot * s;
    if (a.kind == ArcKind::kExponentialMass) {
      const double m0 = a.exponential.m0 > 0.0 ? a.exponential.m0 : 1.0;
      return before_[i] + m0 * std::expm1(-a.exponential.gamma * s);
    }
    return before_[i];
  }
  return m;
}

Result<Stats> integrate_burns(const Vec6<double>& x0, double t0, const double* times,
                              std::size_t count, double n, const BurnPlan<double>& plan,
                              const Options& options, double* states_out,
                              double* masses_out) noexcept {
  if (const Error e = plan.validate(); !e.ok()) return Result<Stats>::failure(e.status, e.message);
  if (plan.empty()) {
    return integrate_reference(x0, 1.0, t0, times, count, n, nullptr, options, states_out,
                               masses_out);
  }
  const BurnForcing forcing(plan);
  const double m_init = forcing.integrated_mass(t0);
  return integrate_reference(x0, m_init, t0, times, count, n, &forcing, options, states_out,
                             masses_out);
}

}  // namespace cw::reference
