// Tests for cw/burn.hpp: burn plans propagated in closed form.
//
// Independent references (the CVODE comparison is in tests/reference/test_burn_plan_cvode.cpp):
//  - a linear arc split in two equals the composition of its halves (the second half restarted
//    with m0 - mdot d1): checks the time origin of each arc and the coast bookkeeping;
//  - an arc that burns out at its dry mass equals the same arc cut at the depletion time;
//  - a point inside an arc equals coast + the single-arc closed form (cw/linear_mass.hpp);
//  - a deputy thrusting with ve gives minus the chief's particular solution;
//  - a linear-mass arc with a tiny burnt fraction u equals a constant-acceleration arc of
//    accel = -ve mdot / m0 to O(u) (the sign conventions of both arc types agree);
//  - exponential arcs (when cw/exponential_mass.hpp exists): split composition with
//    chi' = chi e^(gamma d1).
// Error measure: normwise relative error of the position block and of the velocity block.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "cw/burn.hpp"
#include "test_support.hpp"

namespace {

using cw::Thruster;

template <typename S>
cw::LinearMassArc<S> linear(double start, double duration, double m0, double mdot,
                            const cw::Vec3<double>& ve, Thruster who, double dry = 0.0) {
  cw::LinearMassArc<S> a;
  a.start = S(start);
  a.duration = std::isinf(duration) ? std::numeric_limits<S>::infinity() : S(duration);
  a.m0 = S(m0);
  a.mdot = S(mdot);
  a.ve = ve.cast<S>();
  a.thruster = who;
  a.dry_mass = S(dry);
  return a;
}

template <typename S>
cw::ConstantAccelerationArc<S> constant(double start, double duration, const cw::Vec3<double>& acc,
                                        Thruster who) {
  cw::ConstantAccelerationArc<S> a;
  a.start = S(start);
  a.duration = S(duration);
  a.accel = acc.cast<S>();
  a.thruster = who;
  return a;
}

template <typename S>
double block_err(const cw::Vec6<S>& got, const cw::Vec6<S>& want) {
  const cw::Vec6<double> g = got.template cast<double>();
  const cw::Vec6<double> w = want.template cast<double>();
  const double ep = (g.head<3>() - w.head<3>()).norm() / w.head<3>().norm();
  const double ev = (g.tail<3>() - w.tail<3>()).norm() / w.tail<3>().norm();
  return std::max(ep, ev);
}

template <typename S>
constexpr double tol() {
  return sizeof(S) == 4 ? 2e-5 : 1e-12;
}

bool starts_with(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

const double kN = 1.1e-3;  // LEO mean motion (rad/s)

template <typename S>
cw::Vec6<S> x0_default() {
  cw::Vec6<double> x;
  x << 0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4;
  return x.cast<S>();
}

}  // namespace

TEMPLATE_TEST_CASE("empty plan is a coast", "[burn]", float, double) {
  using S = TestType;
  const cw::BurnPlan<S> plan;
  REQUIRE(plan.validate().ok());
  const cw::Vec6<S> x0 = x0_default<S>();
  for (double t : {-500.0, 0.0, 1234.5, 9000.0}) {
    CHECK(block_err(cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), plan), cw::propagate(x0, S(t), cw::MeanMotion(S(kN)))) <= 0.0);
  }
}

TEMPLATE_TEST_CASE("a split linear arc equals the composition of its halves", "[burn]", float, double) {
  using S = TestType;
  const cw::Vec3<double> ve(0.3, -1.2, 0.9);
  const double m0 = 1000.0, mdot = 0.08, d1 = 1500.0, d2 = 2500.0, start = 300.0;
  for (Thruster who : {Thruster::kChief, Thruster::kDeputy}) {
    cw::BurnPlan<S> whole, halves;
    REQUIRE(whole.add(linear<S>(start, d1 + d2, m0, mdot, ve, who)).ok());
    REQUIRE(halves.add(linear<S>(start, d1, m0, mdot, ve, who)).ok());
    REQUIRE(halves.add(linear<S>(start + d1, d2, m0 - mdot * d1, mdot, ve, who)).ok());
    REQUIRE(whole.validate().ok());
    REQUIRE(halves.validate().ok());
    const cw::Vec6<S> x0 = x0_default<S>();
    double worst = 0.0;
    for (double t : {200.0, 900.0, 1800.0, 2500.0, 4300.0, 6000.0, 12000.0}) {
      const double e = block_err(cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), halves),
                                 cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), whole));
      worst = std::max(worst, e);
    }
    cw_test::report<S>("split arc vs whole arc", worst);
    CHECK(worst <= tol<S>());
  }
}

TEMPLATE_TEST_CASE("burnout equals an arc cut at depletion, then coast", "[burn]", float, double) {
  using S = TestType;
  const cw::Vec3<double> ve(-0.5, 1.1, 0.2);
  const double m0 = 780.0, dry = 650.0, mdot = 0.05;  // depletion after 2600 s
  cw::BurnPlan<S> burnout, to_depletion, cut;
  REQUIRE(burnout.add(linear<S>(100.0, 5000.0, m0, mdot, ve, Thruster::kChief, dry)).ok());
  REQUIRE(to_depletion.add(linear<S>(100.0, INFINITY, m0, mdot, ve, Thruster::kChief, dry)).ok());
  REQUIRE(cut.add(linear<S>(100.0, (m0 - dry) / mdot, m0, mdot, ve, Thruster::kChief)).ok());
  REQUIRE(burnout.validate().ok());
  REQUIRE(to_depletion.validate().ok());
  REQUIRE(cut.validate().ok());
  CHECK(burnout[0].burns_out());
  CHECK_FALSE(cut[0].burns_out());
  CHECK(std::fabs(double(burnout[0].end()) - 2700.0) <= tol<S>() * 2700.0);
  const cw::Vec6<S> x0 = x0_default<S>();
  double worst = 0.0;
  for (double t : {50.0, 1000.0, 2699.0, 2700.0, 2701.0, 4000.0, 5100.0, 8000.0}) {
    const cw::Vec6<S> want = cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), cut);
    worst = std::max({worst, block_err(cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), burnout), want),
                      block_err(cw::propagate(x0, S(t), cw::MeanMotion(S(kN)), to_depletion), want)});
  }
  CHECK(worst <= tol<S>());
  // After burnout the mass stays at the dry mass.
  CHECK(cw::vehicle_mass(burnout, Thruster::kChief, S(4000)).value == S(dry));
  CHECK(cw::vehicle_mass(burnout, Thruster::kChief, S(0)).value == S(m0));
  CHECK(std::fabs(double(cw::vehicle_mass(burnout, Thruster::kChief, S(1100)).value) - 730.0) <=
        tol<S>() * 730.0);
  CHECK_FALSE(cw::vehicle_mass(burnout, Thruster::kDeputy, S(0)).ok());
}

TEMPLATE_TEST_CASE("inside an arc: coast, then the single-arc closed form", "[burn]", float, double) {
  using S = TestType;
  const cw::Vec3<double> ve(0.0, 0.0, 1.7);
  cw::BurnPlan<S> plan;
  REQUIRE(plan.add(linear<S>(800.0, 3000.0, 900.0, 0.1, ve, Thruster::kDeputy, 500.0)).ok());
  REQUIRE(plan.validate().ok());
  const cw::Vec6<S> x0 = x0_default<S>();
  const cw::Vec6<S> at_start = cw::propagate(x0, S(800), cw::MeanMotion(S(kN)));
  for (double s : {1.0, 1000.0, 2999.0}) {
    const cw::Vec6<S> want = cw::linear_mass_propagate(at_start, S(s), cw::MeanMotion(S(kN)), S(900), S(0.1), cw::Vec3<S>(-ve.cast<S>()));
    CHECK(block_err(cw::propagate(x0, S(800.0 + s), cw::MeanMotion(S(kN)), plan), want) <= tol<S>());
  }
  // and after it: coast from the arc end
  const cw::Vec6<S> end = cw::linear_mass_propagate(at_start, S(3000), cw::MeanMotion(S(kN)), S(900), S(0.1), cw::Vec3<S>(-ve.cast<S>()));
  CHECK(block_err(cw::propagate(x0, S(9000), cw::MeanMotion(S(kN)), plan), cw::propagate(end, S(5200), cw::MeanMotion(S(kN)))) <=
        tol<S>());
}

TEMPLATE_TEST_CASE("who thrusts: deputy = minus chief, and linear -> constant acceleration", "[burn]",
                   float, double) {
  using S = TestType;
  const cw::Vec3<double> ve(0.7, -1.4, 0.35);
  const cw::Vec6<S> zero = cw::Vec6<S>::Zero();
  cw::BurnPlan<S> chief, deputy;
  REQUIRE(chief.add(linear<S>(10.0, 2000.0, 1000.0, 0.2, ve, Thruster::kChief)).ok());
  REQUIRE(deputy.add(linear<S>(10.0, 2000.0, 1000.0, 0.2, ve, Thruster::kDeputy)).ok());
  const cw::Vec6<S> xc = cw::propagate(zero, S(3000), cw::MeanMotion(S(kN)), chief);
  const cw::Vec6<S> xd = cw::propagate(zero, S(3000), cw::MeanMotion(S(kN)), deputy);
  CHECK(block_err(cw::Vec6<S>(-xd), xc) <= 0.0);
  // A chief thrusting with ve pushes the relative state along +ve: over a short burn (n t = 0.011)
  // the velocity gained is ve ln(m0 / m1) (Tsiolkovsky) up to O(n t) Coriolis coupling.
  {
    cw::BurnPlan<S> short_burn;
    REQUIRE(short_burn.add(linear<S>(0.0, 10.0, 1000.0, 0.2, ve, Thruster::kChief)).ok());
    const cw::Vec3<double> dv = cw::propagate(zero, S(10), cw::MeanMotion(S(kN)), short_burn)
                                    .template tail<3>()
                                    .template cast<double>();
    const cw::Vec3<double> tsiolkovsky = ve * std::log(1000.0 / 998.0);
    CHECK((dv - tsiolkovsky).norm() <= 0.02 * tsiolkovsky.norm());
  }

  // Tiny burnt fraction u = mdot d / m0 = 1e-6: linear mass = constant acceleration to O(u).
  const double m0 = 500.0, mdot = 500.0 * 1e-6 / 4000.0;
  for (Thruster who : {Thruster::kChief, Thruster::kDeputy}) {
    cw::BurnPlan<S> lin, con;
    REQUIRE(lin.add(linear<S>(0.0, 4000.0, m0, mdot, ve, who)).ok());
    REQUIRE(con.add(constant<S>(0.0, 4000.0, cw::Vec3<double>(-ve * mdot / m0), who)).ok());
    REQUIRE(con.validate().ok());
    const double e = block_err(cw::propagate(zero, S(6000), cw::MeanMotion(S(kN)), con),
                               cw::propagate(zero, S(6000), cw::MeanMotion(S(kN)), lin));
    cw_test::report<S>("linear mass (u = 1e-6) vs constant acceleration", e);
    CHECK(e <= (sizeof(S) == 4 ? 2e-5 : 2e-6));
  }
}

TEMPLATE_TEST_CASE("multi-arc plans: arcs of both vehicles and coasts between", "[burn]", float,
                   double) {
  using S = TestType;
  const cw::Vec3<double> ve(0.2, 0.5, -1.0);
  const cw::Vec3<double> acc(1e-6, -3e-6, 2e-6);
  cw::BurnPlan<S> plan;
  REQUIRE(plan.add(linear<S>(100.0, 600.0, 800.0, 0.1, ve, Thruster::kChief, 600.0)).ok());
  REQUIRE(plan.add(constant<S>(1000.0, 400.0, acc, Thruster::kDeputy)).ok());
  REQUIRE(plan.add(linear<S>(2000.0, INFINITY, 740.0, 0.1, ve, Thruster::kChief, 600.0)).ok());
  REQUIRE(plan.validate().ok());
  CHECK(std::fabs(double(plan[2].end()) - 3400.0) <= tol<S>() * 3400.0);
  // Manual composition, arc by arc.
  const S n = S(kN);
  cw::Vec6<S> x = x0_default<S>();
  x = cw::propagate(x, S(100), cw::MeanMotion(n));
  x = cw::linear_mass_propagate(x, S(600), cw::MeanMotion(n), S(800), S(0.1), cw::Vec3<S>(ve.cast<S>()));
  x = cw::propagate(x, S(300), cw::MeanMotion(n));
  x = cw::propagate(x, S(400), cw::MeanMotion(n)) +
      cw::constant_acceleration_particular(S(400), cw::MeanMotion(n), cw::Vec3<S>(acc.cast<S>()));
  x = cw::propagate(x, S(600), cw::MeanMotion(n));
  x = cw::linear_mass_propagate(x, S(1400), cw::MeanMotion(n), S(740), S(0.1), cw::Vec3<S>(ve.cast<S>()));
  x = cw::propagate(x, S(600), cw::MeanMotion(n));
  CHECK(block_err(cw::propagate(x0_default<S>(), S(4000), cw::MeanMotion(n), plan), x) <= tol<S>());
  // vehicle masses: chief 800 -> 740 (first arc), constant until 2000, 740 -> 600 (burnout)
  CHECK(std::fabs(double(cw::vehicle_mass(plan, Thruster::kChief, S(1500)).value) - 740.0) <=
        tol<S>() * 740.0);
  CHECK(cw::vehicle_mass(plan, Thruster::kChief, S(5000)).value == S(600));
  CHECK_FALSE(cw::vehicle_mass(plan, Thruster::kDeputy, S(0)).ok());  // no mass model
}

TEMPLATE_TEST_CASE("plan validation names the parameter", "[burn]", float, double) {
  using S = TestType;
  const cw::Vec3<double> ve(0.0, 1.0, 0.0);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  auto check_one = [](const cw::LinearMassArc<S>& a, const char* prefix) {
    cw::BurnPlan<S> p;
    REQUIRE(p.add(a).ok());
    const cw::Error e = p.validate();
    INFO(prefix << " got: " << e.message);
    CHECK(e.status == cw::Status::kInvalidArgument);
    CHECK(starts_with(e.message, prefix));
  };
  const cw::LinearMassArc<S> good = linear<S>(0.0, 100.0, 800.0, 0.1, ve, Thruster::kChief, 600.0);
  {
    cw::BurnPlan<S> p;
    REQUIRE(p.add(good).ok());
    CHECK(p.validate().ok());
  }
  auto a = good;
  a.mdot = S(0);
  check_one(a, "mdot:");
  a = good;
  a.mdot = S(-0.1);
  check_one(a, "mdot:");
  CHECK(std::strcmp([&] {
          cw::BurnPlan<S> p;
          (void)p.add(a);
          return p.validate().message;
        }(), "mdot: mass flow must be finite and > 0 (kg/s)") == 0);
  a = good;
  a.m0 = S(600);
  check_one(a, "m0:");
  a = good;
  a.m0 = nan;
  check_one(a, "m0:");
  a = good;
  a.ve = cw::Vec3<S>::Zero();
  check_one(a, "ve:");
  a = good;
  a.ve(2) = nan;
  check_one(a, "ve:");
  a = good;
  a.duration = S(-1);
  check_one(a, "duration:");
  a = good;
  a.start = S(-1);
  check_one(a, "start:");
  a = good;
  a.dry_mass = S(-1);
  check_one(a, "dry_mass:");
  a = good;
  a.thruster = cw::LinearMassArc<S>{}.thruster;  // never set
  check_one(a, "on:");
  a = good;  // no dry mass, burn through the whole mass: (108) violated
  a.dry_mass = S(0);
  a.duration = S(8000);
  check_one(a, "duration:");
  a.duration = std::numeric_limits<S>::infinity();
  check_one(a, "duration:");
  // A default-constructed arc is incomplete.
  check_one(cw::LinearMassArc<S>{}, "m0:");

  // Overlap (using the effective end, burnout included) and order.
  {
    cw::BurnPlan<S> p;
    REQUIRE(p.add(linear<S>(0.0, 1000.0, 800.0, 0.1, ve, Thruster::kChief)).ok());
    REQUIRE(p.add(constant<S>(999.0, 10.0, ve, Thruster::kDeputy)).ok());
    CHECK(starts_with(p.validate().message, "burns:"));
  }
  {
    cw::BurnPlan<S> p;  // unordered
    REQUIRE(p.add(constant<S>(500.0, 10.0, ve, Thruster::kDeputy)).ok());
    REQUIRE(p.add(constant<S>(0.0, 10.0, ve, Thruster::kDeputy)).ok());
    CHECK(starts_with(p.validate().message, "burns:"));
  }
  {
    cw::BurnPlan<S> p;  // burns out at 2000 s, so a burn at 2000 s does not overlap
    REQUIRE(p.add(linear<S>(0.0, 5000.0, 800.0, 0.1, ve, Thruster::kChief, 600.0)).ok());
    REQUIRE(p.add(constant<S>(2000.0, 10.0, ve, Thruster::kDeputy)).ok());
    CHECK(p.validate().ok());
  }
  {
    cw::BurnPlan<S> p;  // mass cannot grow between two arcs of the same vehicle
    REQUIRE(p.add(linear<S>(0.0, 100.0, 800.0, 0.1, ve, Thruster::kChief)).ok());
    REQUIRE(p.add(linear<S>(200.0, 100.0, 800.0, 0.1, ve, Thruster::kChief)).ok());
    CHECK(starts_with(p.validate().message, "m0:"));
    cw::BurnPlan<S> q;  // ...but another vehicle has its own mass
    REQUIRE(q.add(linear<S>(0.0, 100.0, 800.0, 0.1, ve, Thruster::kChief)).ok());
    REQUIRE(q.add(linear<S>(200.0, 100.0, 800.0, 0.1, ve, Thruster::kDeputy)).ok());
    CHECK(q.validate().ok());
  }
  {
    cw::BurnPlan<S, 2> p;  // fixed capacity
    REQUIRE(p.add(good).ok());
    REQUIRE(p.add(constant<S>(200.0, 10.0, ve, Thruster::kDeputy)).ok());
    CHECK(starts_with(p.add(constant<S>(300.0, 10.0, ve, Thruster::kDeputy)).message, "burns:"));
  }
  {
    cw::BurnPlan<S> p;
    auto c = constant<S>(0.0, 10.0, ve, Thruster::kChief);
    c.accel(0) = nan;
    REQUIRE(p.add(c).ok());
    CHECK(starts_with(p.validate().message, "accel:"));
  }
  // checked propagate reports the plan's message
  {
    cw::BurnPlan<S> p;
    a = good;
    a.mdot = S(0);
    REQUIRE(p.add(a).ok());
    CHECK(starts_with(cw::propagate_checked(x0_default<S>(), S(10), cw::MeanMotion(S(kN)), p).message, "mdot:"));
    CHECK(starts_with(cw::propagate_checked(x0_default<S>(), S(10), cw::MeanMotion(S(0)), p).message, "n:"));
  }
}

TEMPLATE_TEST_CASE("a split exponential arc equals the composition of its halves", "[burn]", float,
                   double) {
  using S = TestType;
  // M(s) = m0 (chi + e^(-gamma s)); after d1 the second half is chi' = chi e^(gamma d1),
  // m0' = m0 e^(-gamma d1).
  const double chi = 5.0, gamma = 4e-4, d1 = 1200.0, d2 = 1800.0;
  auto arc = [](double start, double dur, double c, double m0) {
    cw::ExponentialMassArc<S> e;
    e.start = S(start);
    e.duration = S(dur);
    e.chi = S(c);
    e.gamma = S(4e-4);
    e.ve = cw::Vec3<S>(S(0.4), S(-0.9), S(0.6));
    e.thruster = Thruster::kChief;
    e.m0 = S(m0);
    return e;
  };
  cw::BurnPlan<S> whole, halves;
  REQUIRE(whole.add(arc(50.0, d1 + d2, chi, 100.0)).ok());
  REQUIRE(halves.add(arc(50.0, d1, chi, 100.0)).ok());
  REQUIRE(halves.add(arc(50.0 + d1, d2, chi * std::exp(gamma * d1), 100.0 * std::exp(-gamma * d1)))
              .ok());
  REQUIRE(whole.validate().ok());
  REQUIRE(halves.validate().ok());
  double worst = 0.0;
  for (double t : {500.0, 1250.0, 2000.0, 3050.0, 7000.0}) {
    worst = std::max(worst, block_err(cw::propagate(x0_default<S>(), S(t), cw::MeanMotion(S(kN)), halves),
                                      cw::propagate(x0_default<S>(), S(t), cw::MeanMotion(S(kN)), whole)));
  }
  cw_test::report<S>("split exponential arc vs whole arc", worst);
  CHECK(worst <= (sizeof(S) == 4 ? 5e-5 : 1e-11));
}
