// Burn plans in closed form (cw/burn.hpp) against the CVODE reference (cw/reference_burn_plan.hpp): the
// issue's acceptance test. CVODE at rtol 1e-12 (default absolute tolerances) integrates the mass as
// a state and applies sgn ve mdot / m with the integrated mass, switching the thrust off when the
// integrated mass reaches the dry mass, so it checks the closed form's particular solutions, its
// coast bookkeeping between arcs and its burnout time independently. Asserted: normwise relative
// difference of the position block and of the velocity block <= 1e-9 at every output time (which
// include times inside arcs, exactly on arc boundaries and on burnouts), and the integrated mass of
// the thrusting vehicle = cw::vehicle_mass to 1e-9 relative. Measured values: CW_TEST_REPORT=1.
//
// Also: the nonlinear two-body model (Model::kNonlinear) tends to the CW model as |rho| -> 0, with
// a difference that scales like |rho|^2 / R.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cw/burn.hpp"
#include "cw/reference_burn_plan.hpp"

namespace {

using cw::Thruster;
using cw::Vec3;
using cw::Vec6;

cw::LinearMassArc<double> linear(double start, double duration, double m0, double mdot,
                                 const Vec3<double>& ve, Thruster who, double dry = 0.0) {
  cw::LinearMassArc<double> a;
  a.start = start;
  a.duration = duration;
  a.m0 = m0;
  a.mdot = mdot;
  a.ve = ve;
  a.thruster = who;
  a.dry_mass = dry;
  return a;
}

cw::ConstantAccelerationArc<double> constant(double start, double duration, const Vec3<double>& acc,
                                             Thruster who) {
  cw::ConstantAccelerationArc<double> a;
  a.start = start;
  a.duration = duration;
  a.accel = acc;
  a.thruster = who;
  return a;
}

cw::ExponentialMassArc<double> exponential(double start, double duration, double chi, double gamma,
                                           const Vec3<double>& ve, Thruster who, double m0) {
  cw::ExponentialMassArc<double> a;
  a.start = start;
  a.duration = duration;
  a.chi = chi;
  a.gamma = gamma;
  a.ve = ve;
  a.thruster = who;
  a.m0 = m0;
  return a;
}

struct Case {
  std::string name;
  double n;
  Vec6<double> x0;
  cw::BurnPlan<double> plan;
  double t_end;
};

double block_err(const Vec6<double>& got, const Vec6<double>& want, int off) {
  const double scale = want.segment<3>(off).norm();
  return (got.segment<3>(off) - want.segment<3>(off)).norm() / scale;
}

std::vector<Case> cases() {
  const double mu = 398600.4418;
  const double n220 = std::sqrt(mu / std::pow(6378.0 + 220.0, 3));
  const double n700 = std::sqrt(mu / std::pow(6378.0 + 700.0, 3));
  const double leo = 1.1e-3, geo = 7.2921e-5;
  const double ve3 = 0.5 / std::sqrt(3.0);
  Vec6<double> xa, xb, xc;
  xa << 0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4;
  xb << 3.0 * std::sin(0.1), -1.0, 0.5, -3e-3, 1e-3, 2e-3;
  xc << 100.0, -40.0, 25.0, 0.01, -0.2, 0.03;
  std::vector<Case> out;
  auto add = [&out](std::string name, double n, const Vec6<double>& x0, double t_end,
                    std::initializer_list<cw::BurnArc<double>> arcs) {
    Case c{std::move(name), n, x0, {}, t_end};
    for (const auto& a : arcs) REQUIRE(c.plan.add(a).ok());
    REQUIRE(c.plan.validate().ok());
    out.push_back(std::move(c));
  };
  auto L = [](const cw::LinearMassArc<double>& a) {
    cw::BurnArc<double> b;
    b.kind = cw::ArcKind::kLinearMass;
    b.linear = a;
    return b;
  };
  auto C = [](const cw::ConstantAccelerationArc<double>& a) {
    cw::BurnArc<double> b;
    b.kind = cw::ArcKind::kConstantAcceleration;
    b.constant = a;
    return b;
  };
  auto E = [](const cw::ExponentialMassArc<double>& a) {
    cw::BurnArc<double> b;
    b.kind = cw::ArcKind::kExponentialMass;
    b.exponential = a;
    return b;
  };
  const Vec3<double> eq(ve3, ve3, ve3);
  // Dissertation scenario (h = 220 km, Marte 1M: M_V = 650, M0 = 780 kg, ve = 0.5 km/s equal
  // components), thrust over [0, t_c = 2667 s], then a coast: the dissertation's case.
  add("h=220 Marte 1M, whole t_c, mdot 0.02", n220, xb, 4000.0,
      {L(linear(0.0, 2667.0, 780.0, 0.02, eq, Thruster::kChief))});
  // The same vehicle with a burnout at its dry mass inside t_c, then coast.
  add("h=220 Marte 1M, burnout at 650 kg (t = 1300 s)", n220, xb, 4000.0,
      {L(linear(0.0, 2667.0, 780.0, 0.1, eq, Thruster::kChief, 650.0))});
  add("h=220, burn to depletion (no cut-off), late start", n220, xa, 9000.0,
      {L(linear(1234.5, INFINITY, 893.5 * 1.2, 0.25, Vec3<double>(0.0, -1.7, 0.0), Thruster::kChief,
                893.5))});
  add("h=700 SOHO-like deputy burn, 98% of the propellant", n700, xc, 6000.0,
      {L(linear(500.0, 0.98 * 370.0 / 0.2, 2220.0, 0.2, Vec3<double>(-1.0, 0.3, 0.2),
                Thruster::kDeputy, 1850.0))});
  add("LEO chief-deputy-chief with coasts", leo, xa, 12000.0,
      {L(linear(100.0, 1500.0, 1000.0, 0.05, Vec3<double>(0.3, -2.2, 0.9), Thruster::kChief, 900.0)),
       L(linear(2000.0, 2500.0, 500.0, 0.08, Vec3<double>(-0.4, 0.5, 2.0), Thruster::kDeputy, 300.0)),
       L(linear(5000.0, INFINITY, 925.0, 0.05, Vec3<double>(0.1, 1.0, -0.5), Thruster::kChief,
                900.0))});
  add("LEO back-to-back arcs (no coast between)", leo, xb, 5000.0,
      {L(linear(0.0, 1000.0, 800.0, 0.1, Vec3<double>(0.0, 1.2, 0.0), Thruster::kChief)),
       L(linear(1000.0, 1000.0, 700.0, 0.1, Vec3<double>(1.2, 0.0, 0.0), Thruster::kChief)),
       C(constant(2000.0, 800.0, Vec3<double>(2e-6, -1e-6, 5e-7), Thruster::kDeputy))});
  add("LEO constant acceleration, both vehicles", leo, xa, 8000.0,
      {C(constant(300.0, 1200.0, Vec3<double>(1e-5, 2e-6, -3e-6), Thruster::kChief)),
       C(constant(3000.0, 2000.0, Vec3<double>(-4e-6, 1e-6, 2e-6), Thruster::kDeputy))});
  add("GEO long burn to burnout, 3 periods", geo, xb, 2.6e5,
      {L(linear(1000.0, 2.0e5, 2000.0, 0.004, Vec3<double>(1.1, 0.2, -0.6), Thruster::kDeputy,
                1400.0))});
  add("LEO linear + exponential (chi = 5) + constant", leo, xa, 9000.0,
      {L(linear(0.0, 800.0, 780.0, 0.05, eq, Thruster::kChief, 650.0)),
       E(exponential(1500.0, 2000.0, 5.0, 1e-3, Vec3<double>(0.2, -0.9, 0.4), Thruster::kDeputy,
                     130.0)),
       C(constant(4000.0, 500.0, Vec3<double>(0.0, 3e-6, 0.0), Thruster::kChief))});
  add("h=220 exponential, chief, whole t_c", n220, xb, 4000.0,
      {E(exponential(0.0, 2667.0, 5.0, 2e-4, eq, Thruster::kChief, 130.0))});
  return out;
}

}  // namespace

TEST_CASE("burn plans: closed form matches CVODE (rtol 1e-12) to 1e-9", "[burn][cvode]") {
  cw::reference::Options opt;
  opt.tol.rtol = 1e-12;
  double worst_all = 0.0;
  for (const Case& c : cases()) {
    // Output grid: 40 uniform times plus every arc boundary (start, end, burnout) and points just
    // around them.
    std::vector<double> times;
    for (int i = 1; i <= 40; ++i) times.push_back(c.t_end * i / 40.0);
    for (const auto& a : c.plan) {
      for (double t : {a.start(), a.end()}) {
        for (double dt : {-1.0, 0.0, 1e-3, 1.0}) {
          if (t + dt > 0.0 && t + dt <= c.t_end) times.push_back(t + dt);
        }
      }
      times.push_back(a.start() + 0.5 * a.effective_duration());
    }
    std::sort(times.begin(), times.end());
    std::vector<double> states(6 * times.size());
    std::vector<double> masses(times.size());
    const auto r = cw::reference::integrate_burns(c.x0, 0.0, times.data(), times.size(), c.n, c.plan,
                                                  opt, states.data(), masses.data());
    INFO(c.name << ": " << r.message);
    REQUIRE(r.ok());
    double worst = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const Vec6<double> ref = Eigen::Map<const Vec6<double>>(states.data() + 6 * i);
      const Vec6<double> closed = cw::propagate(c.x0, times[i], cw::MeanMotion(c.n), c.plan);
      const double e = std::max(block_err(closed, ref, 0), block_err(closed, ref, 3));
      INFO(c.name << " t = " << times[i] << " err " << e);
      CHECK(e <= 1e-9);
      worst = std::max(worst, e);
    }
    // Mass drop across each mass-flow arc, from the integrated mass: the propellant burnt, i.e.
    // m0 - dry_mass for an arc that burns out (so CVODE's vehicle mass at burnout is the dry mass).
    const cw::reference::BurnForcing forcing(c.plan);
    auto m_int = [&](double t) {
      if (t == 0.0) return forcing.integrated_mass(0.0);
      const auto it = std::lower_bound(times.begin(), times.end(), t);
      REQUIRE(it != times.end());
      REQUIRE(*it == t);
      return masses[static_cast<std::size_t>(it - times.begin())];
    };
    for (const auto& a : c.plan) {
      if (a.kind != cw::ArcKind::kLinearMass || a.end() > c.t_end) continue;
      const double drop = m_int(a.start()) - m_int(a.end());
      const double want = a.burns_out() ? a.linear.m0 - a.linear.dry_mass : a.propellant();
      INFO(c.name << ": mass drop over the arc starting at " << a.start());
      CHECK(std::fabs(drop - want) <= 1e-9 * a.linear.m0);
    }
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [double] burn plan vs CVODE, %-52s %.3e (%ld steps)\n",
                   c.name.c_str(), worst, r.value.steps);
    }
    worst_all = std::max(worst_all, worst);
  }
  if (std::getenv("CW_TEST_REPORT")) {
    std::fprintf(stderr, "measured [double] burn plan vs CVODE, worst %.3e\n", worst_all);
  }
}

TEST_CASE("burn plans: the integrated mass follows the closed-form mass law, burnout included",
          "[burn][cvode]") {
  // Single-vehicle plan: the integrated mass is the chief's own mass (offset 0).
  cw::BurnPlan<double> plan;
  REQUIRE(plan.add(linear(100.0, 3000.0, 780.0, 0.1, Vec3<double>(0.0, 0.5, 0.0), Thruster::kChief,
                          650.0))
              .ok());
  REQUIRE(plan.add(linear(2000.0, 500.0, 600.0, 0.1, Vec3<double>(0.5, 0.0, 0.0), Thruster::kChief))
              .ok());
  REQUIRE(plan.validate().ok());
  CHECK(plan[0].end() == 1400.0);
  std::vector<double> times = {50.0, 700.0, 1399.0, 1400.0, 1401.0, 1800.0, 2000.0, 2250.0, 3000.0};
  std::vector<double> states(6 * times.size());
  std::vector<double> masses(times.size());
  cw::reference::Options opt;
  opt.tol.rtol = 1e-12;
  Vec6<double> x0 = Vec6<double>::Zero();
  x0(0) = 1.0;
  const auto r = cw::reference::integrate_burns(x0, 0.0, times.data(), times.size(), 1.1e-3, plan,
                                                opt, states.data(), masses.data());
  REQUIRE(r.ok());
  // Between the arcs (650 kg at burnout) the integrated running mass is constant; in the second
  // arc the vehicle (m0 = 600 kg: 50 kg jettisoned) loses 0.1 kg/s.
  const double want[] = {780.0, 720.0, 650.1, 650.0, 650.0, 650.0, 600.0, 575.0, 550.0};
  for (std::size_t i = 0; i < times.size(); ++i) {
    INFO("t = " << times[i]);
    const double m = masses[i] - (i >= 6 ? 50.0 : 0.0);  // the jettisoned 50 kg
    CHECK(std::fabs(m - want[i]) <= 1e-9 * want[i]);
    CHECK(std::fabs(cw::vehicle_mass(plan, Thruster::kChief, times[i]).value - want[i]) <=
          1e-12 * want[i]);
  }
}

TEST_CASE("nonlinear two-body model tends to CW like |rho|^2 / R", "[burn][cvode][nonlinear]") {
  const double mu = 398600.4418;
  const double radius = 6378.0 + 220.0;
  const double n = std::sqrt(mu / (radius * radius * radius));
  cw::BurnPlan<double> plan;
  REQUIRE(plan.add(linear(200.0, 1500.0, 780.0, 0.05, Vec3<double>(0.2, -0.3, 0.1), Thruster::kDeputy))
              .ok());
  cw::reference::Options cwo;
  cw::reference::Options nlo;
  nlo.model = cw::reference::Model::kNonlinear;
  nlo.mu = mu;
  nlo.radius = radius;
  Vec6<double> dir;
  dir << 0.6, -0.5, 0.3, 4e-4, -2e-4, 1e-4;
  const std::vector<double> times = {1000.0, 2000.0, 3000.0};
  double prev_ratio = 0.0;
  double prev_diff = 0.0;
  // Scale the initial state and the thrust together: the CW solution scales linearly with eps,
  // the nonlinear one deviates by O(eps^2 / R).
  for (double eps : {1.0, 0.1, 0.01}) {
    cw::BurnPlan<double> scaled;
    auto a = plan[0].linear;
    a.ve *= eps;
    REQUIRE(scaled.add(a).ok());
    std::vector<double> s_cw(18), s_nl(18);
    const Vec6<double> x0 = eps * dir;
    REQUIRE(cw::reference::integrate_burns(x0, 0.0, times.data(), 3, n, scaled, cwo, s_cw.data()).ok());
    const auto rn = cw::reference::integrate_burns(x0, 0.0, times.data(), 3, n, scaled, nlo, s_nl.data());
    INFO(rn.message);
    REQUIRE(rn.ok());
    double diff = 0.0, size = 0.0;
    for (int i = 0; i < 3; ++i) {
      diff = std::max(diff, (Eigen::Map<const Vec3<double>>(s_nl.data() + 6 * i) -
                             Eigen::Map<const Vec3<double>>(s_cw.data() + 6 * i)).norm());
      size = std::max(size, Eigen::Map<const Vec3<double>>(s_cw.data() + 6 * i).norm());
    }
    const double ratio = diff / (size * size / radius);
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr,
                   "measured [double] nonlinear - CW, eps %.0e: |r| %.3e km, diff %.3e km, "
                   "diff / (|r|^2/R) %.3f\n",
                   eps, size, diff, ratio);
    }
    if (prev_diff > 0.0) {
      CHECK(diff / prev_diff == Approx(0.01).epsilon(0.05));  // quadratic in eps
      CHECK(ratio == Approx(prev_ratio).epsilon(0.05));
    }
    CHECK(ratio < 10.0);
    prev_ratio = ratio;
    prev_diff = diff;
  }
}
