// The encounter truth (cw/reference_encounter.hpp): both objects under two-body gravity with CVODE,
// object 1 flying a linear-mass burn, the closest approach from CVODE's root finding.
//
// Independent checks: the coast back-propagation against Kepler's closed form (Lagrange f and g
// coefficients in the eccentric anomaly, Kepler's equation by cw::eccentric_from_mean); the TCA of
// a pair built to be at its closest approach at t = 0; the burn against the CW closed form of the
// deviation (cw::propagate_checked), whose difference must be the linearization error, quadratic
// in the burn's size; the integrated mass against the linear mass law. Measured values:
// CW_TEST_REPORT=1. (Double only: the CVODE library is double precision.)

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include <Eigen/Geometry>

#include "cw/burn.hpp"
#include "cw/kepler.hpp"
#include "cw/reference_encounter.hpp"
#include "encounter_fixture.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
namespace ref = cw::reference;

using namespace encounter_fixture;  // kMu, report, circular

/// Kepler's closed form: the state x0 propagated by dt (elliptic orbits), with the Lagrange
/// coefficients in the eccentric-anomaly change (Vallado, 4th ed., sec. 2.3 and Algorithm 8's f, g).
Vec6<double> kepler(const Vec6<double>& x0, double dt) {
  const Vec3<double> r0 = x0.head<3>(), v0 = x0.tail<3>();
  const double rn = r0.norm();
  const double a = 1.0 / (2.0 / rn - v0.squaredNorm() / kMu);
  const double n = std::sqrt(kMu / (a * a * a));
  const double ecos = 1.0 - rn / a;
  const double esin = r0.dot(v0) / std::sqrt(kMu * a);
  const double e = std::hypot(ecos, esin);
  const double e0 = std::atan2(esin, ecos);
  const double m = e0 - esin + n * dt;
  const auto big_e = cw::eccentric_from_mean(m, e);
  REQUIRE(big_e.ok());
  const double de = big_e.value - e0;
  const double r = a * (1.0 - e * std::cos(big_e.value));
  const double f = 1.0 - a / rn * (1.0 - std::cos(de));
  const double g = dt - (de - std::sin(de)) / n;
  const double fdot = -std::sqrt(kMu * a) / (r * rn) * std::sin(de);
  const double gdot = 1.0 - a / r * (1.0 - std::cos(de));
  Vec6<double> out;
  out.head<3>() = f * r0 + g * v0;
  out.tail<3>() = fdot * r0 + gdot * v0;
  return out;
}

ref::EncounterOptions options() {
  ref::EncounterOptions o;
  o.mu = kMu;
  return o;
}

/// A pair at its closest approach at t = 0: object 2 offset from object 1 by `miss` along a
/// direction perpendicular to both objects' velocities (so rho . rho' = 0 at t = 0).
struct Pair {
  Vec6<double> x1, x2;
};

Pair crossing_pair(double miss, double crossing_angle) {
  Pair p;
  // Both at the common ascending node (argument of latitude 0) of their planes.
  p.x1 = circular(7000.0, 0.9, 0.3, 0.0);
  const Vec6<double> other = circular(7000.0, 0.9 + crossing_angle, 0.3, 0.0);
  const Vec3<double> dv = other.tail<3>() - p.x1.tail<3>();
  const Vec3<double> off = dv.cross(p.x1.tail<3>()).normalized();
  p.x2 = other;
  p.x2.head<3>() += miss * off;
  return p;
}

/// A burn `lead` s before t = 0 lasting `duration` s, exhaust along `dir` (RSW) at speed ve.
ref::EncounterBurn burn(double lead, double duration, double mdot, const Vec3<double>& ve) {
  ref::EncounterBurn b;
  b.start = -lead;
  b.duration = duration;
  b.m0 = 500.0;
  b.mdot = mdot;
  b.dry_mass = 300.0;
  b.ve = ve;
  return b;
}

}  // namespace

TEST_CASE("encounter: coast back-propagation matches Kepler's closed form", "[reference][encounter]") {
  // Object 1 eccentric (e ~ 0.1), object 2 near-circular, flown back one orbit and more.
  Vec6<double> x1 = circular(7200.0, 0.5, 1.0, 0.2);
  x1.tail<3>() *= 1.05;  // e ~ 0.1
  const Vec6<double> x2 = circular(7000.0, 1.4, 2.0, 3.0);
  // Measured at the default tolerances (rtol 1e-13): position 5.8e-10, 2.0e-7, 2.7e-7 km and
  // velocity 2.2e-12, 1.7e-10, 2.5e-10 km/s (600 s, 6000 s = 1 orbit, 20000 s); the differences
  // shrink with rtol (at 1e-14: 1.3e-10, 6.1e-8, 3.4e-8 km), so they are CVODE's global error.
  struct Case {
    double back, position, velocity;
  };
  for (const Case& k : {Case{600.0, 1e-9, 1e-11}, Case{6000.0, 5e-7, 5e-10}, Case{20000.0, 5e-7, 5e-10}}) {
    const double back = k.back;
    const auto r = ref::integrate_encounter(x1, x2, nullptr, -back, 10.0, options());
    REQUIRE(r.ok());
    CHECK(r.value.start_time == -back);
    const Vec6<double> k1 = kepler(x1, -back), k2 = kepler(x2, -back);
    const double e1 = (r.value.object1_start.head<3>() - k1.head<3>()).norm();
    const double e2 = (r.value.object2_start.head<3>() - k2.head<3>()).norm();
    const double ev = std::max((r.value.object1_start.tail<3>() - k1.tail<3>()).norm(),
                               (r.value.object2_start.tail<3>() - k2.tail<3>()).norm());
    report(("Kepler vs truth, position after " + std::to_string(int(back)) + " s back (km)").c_str(),
           std::max(e1, e2));
    report(("Kepler vs truth, velocity after " + std::to_string(int(back)) + " s back (km/s)").c_str(), ev);
    CHECK(std::max(e1, e2) < k.position);
    CHECK(ev < k.velocity);
  }
}

TEST_CASE("encounter: a pair built at its closest approach has its TCA at t = 0", "[reference][encounter]") {
  for (const double miss : {0.05, 1.0, 20.0}) {
    const Pair p = crossing_pair(miss, 1.2);
    const auto r = ref::integrate_encounter(p.x1, p.x2, nullptr, -300.0, 300.0, options());
    REQUIRE(r.ok());
    const ref::EncounterApproach& c = r.value.nominal;
    report("TCA of a pair at its closest approach at t = 0 (s)", std::fabs(c.time));
    report("its miss - the built miss (km)", std::fabs(c.miss - miss));
    CHECK(c.local_minimum);
    CHECK(std::fabs(c.time) < 1e-9);
    CHECK(std::fabs(c.miss - miss) < 1e-9);
    // No burn: the burned pair is the nominal pair.
    CHECK(r.value.burned.time == c.time);
    CHECK(r.value.burned.miss == c.miss);
    // RSW of object 1: the rotation keeps the length.
    CHECK(c.relative_rsw.head<3>().norm() == Approx(c.miss).epsilon(1e-12));
  }
}

TEST_CASE("encounter: the closest approach at the window's edge is reported as such", "[reference][encounter]") {
  const Pair p = crossing_pair(1.0, 1.2);
  const auto r = ref::integrate_encounter(p.x1, p.x2, nullptr, 0.0, 100.0, options());
  REQUIRE(r.ok());
  // The range grows after t = 0, so the smallest range over [0, 100] is at t = 0 (an edge).
  CHECK(r.value.nominal.time == 0.0);
  CHECK_FALSE(r.value.nominal.local_minimum);
}

TEST_CASE("encounter: the burn's deviation against the CW closed form is the quadratic linearization error",
          "[reference][encounter]") {
  // Circular object 1 (CW about it is exact to first order), burn 1 h before TCA, 200 s long.
  const Pair p = crossing_pair(0.2, 1.2);
  const double a = 7000.0;
  const double n = std::sqrt(kMu / a) / a;
  const Vec3<double> dir = Vec3<double>(0.3, -0.9, 0.2).normalized();
  for (const double lead : {1800.0, 3600.0, 7200.0}) {
  double previous = 0.0, previous_dev = 0.0;
  for (const double ve : {0.01, 0.02, 0.04, 0.08}) {  // km/s: the deviation doubles each time
    const double duration = 200.0, mdot = 0.05;
    const ref::EncounterBurn b = burn(lead, duration, mdot, ve * dir);
    const auto r = ref::integrate_encounter(p.x1, p.x2, &b, -60.0, 60.0, options());
    REQUIRE(r.ok());
    cw::LinearMassArc<double> arc;
    arc.start = 0.0;
    arc.duration = duration;
    arc.m0 = b.m0;
    arc.mdot = mdot;
    arc.dry_mass = b.dry_mass;
    arc.ve = b.ve;
    arc.thruster = cw::Thruster::kChief;
    cw::BurnPlan<double> plan;
    REQUIRE(plan.add(arc).ok());
    // CW: deputy (the nominal object 1) minus the thrusting chief = -delta.
    const auto lin = cw::propagate_checked(Vec6<double>::Zero().eval(), lead, cw::MeanMotion<double>(n), plan);
    REQUIRE(lin.ok());
    const Vec6<double> delta_cw = -lin.value;
    const Vec6<double>& delta = r.value.deviation_rsw;
    const double dev = delta.head<3>().norm();
    const double err = (delta.head<3>() - delta_cw.head<3>()).norm();
    const double c = err * a / (dev * dev);  // error / (|delta|^2 / a)
    report(("lead " + std::to_string(int(lead)) + " s: |delta| at TCA, ve = " + std::to_string(ve) + " km/s (km)").c_str(), dev);
    report("  |delta_truth - delta_CW| (km)", err);
    report("  error / (|delta|^2 / a)", c);
    if (previous > 0.0) {
      report("  error ratio for twice the deviation", err / previous);
      // Quadratic: ratio 4 for twice the deviation (measured 3.999-4.001).
      const double ratio = dev / previous_dev;
      CHECK(err / previous == Approx(ratio * ratio).epsilon(2e-3));
    }
    // The error grows like (n T) |delta|^2 / a: error / (|delta|^2 / a) / (n T) measured 0.100,
    // 0.088, 0.080 for leads of 1800, 3600, 7200 s (n T = 1.9, 3.8, 7.6 rad), the same for
    // every burn size.
    report("  error / (|delta|^2 / a) / (n T)", c / (n * lead));
    CHECK(c / (n * lead) > 0.07);
    CHECK(c / (n * lead) < 0.12);
    previous = err;
    previous_dev = dev;
    // The integrated mass follows the linear law.
    CHECK(r.value.final_mass == Approx(b.m0 - mdot * duration).epsilon(1e-12));
  }
  }
}

TEST_CASE("encounter: a burn to burnout ends at the dry mass", "[reference][encounter]") {
  const Pair p = crossing_pair(0.2, 1.2);
  ref::EncounterBurn b = burn(1800.0, 1e9, 0.1, Vec3<double>(0.0, -2.0, 0.0));
  b.dry_mass = 450.0;  // burnout after 500 s
  b.duration = std::numeric_limits<double>::infinity();
  const auto r = ref::integrate_encounter(p.x1, p.x2, &b, -60.0, 60.0, options());
  REQUIRE(r.ok());
  report("mass at the end - dry mass (kg)", std::fabs(r.value.final_mass - 450.0));
  CHECK(r.value.final_mass == Approx(450.0).epsilon(1e-12));
  // Thrust along +S (exhaust along -S) raises the orbit: behind the nominal after 1800 s - 500 s.
  CHECK(r.value.deviation_rsw[1] < 0.0);
}

TEST_CASE("encounter: the burned closest approach moves by the deviation", "[reference][encounter]") {
  // Fast crossing (~9 km/s): the new miss vector is the old one minus delta's encounter-plane part.
  const Pair p = crossing_pair(0.2, 1.2);
  const ref::EncounterBurn b = burn(3000.0, 100.0, 0.02, Vec3<double>(-2.0, 0.0, 0.0));
  const auto r = ref::integrate_encounter(p.x1, p.x2, &b, -60.0, 60.0, options());
  REQUIRE(r.ok());
  const ref::EncounterApproach& nom = r.value.nominal;
  const ref::EncounterApproach& bur = r.value.burned;
  CHECK(bur.local_minimum);
  const Vec3<double> v = nom.relative.tail<3>().normalized();
  Vec3<double> d = Vec3<double>::Zero();
  {
    // delta at t = 0 (inertial) from its RSW form: the deviation is tiny against |r|, so the
    // rotation of the frame between nominal and burned object 1 is negligible here.
    const Vec3<double> r1 = nom.object1.head<3>(), v1 = nom.object1.tail<3>();
    const Vec3<double> rh = r1.normalized(), wh = r1.cross(v1).normalized(), sh = wh.cross(rh);
    d = r.value.deviation_rsw[0] * rh + r.value.deviation_rsw[1] * sh + r.value.deviation_rsw[2] * wh;
  }
  const Vec3<double> rho_plane = nom.relative.head<3>() - d;
  const Vec3<double> predicted = rho_plane - v * v.dot(rho_plane);
  report("burned miss - rectilinear prediction from the deviation (km)", std::fabs(bur.miss - predicted.norm()));
  report("TCA shift (s)", bur.time - nom.time);
  CHECK(bur.miss == Approx(predicted.norm()).epsilon(1e-4));
  // The TCA shift is ~ (delta . v_rel) / |v_rel|^2.
  CHECK(bur.time - nom.time == Approx(d.dot(v) / nom.relative.tail<3>().norm()).epsilon(1e-3));
}

TEST_CASE("encounter: a burn inside the search window gives the same closest approach", "[reference][encounter]") {
  // The burn ends 100 s before TCA: with the window [-600, 600] its start and end are stops inside
  // the root search (restarts with the root functions on); with [-60, 60] they are not.
  const Pair p = crossing_pair(0.2, 1.2);
  const ref::EncounterBurn b = burn(300.0, 200.0, 0.05, Vec3<double>(0.0, 0.0, -2.0));
  const auto wide = ref::integrate_encounter(p.x1, p.x2, &b, -600.0, 600.0, options());
  const auto narrow = ref::integrate_encounter(p.x1, p.x2, &b, -60.0, 60.0, options());
  REQUIRE(wide.ok());
  REQUIRE(narrow.ok());
  CHECK(wide.value.start_time == -600.0);
  CHECK(narrow.value.start_time == -300.0);
  report("burn inside the window: TCA difference wide - narrow (s)",
         std::fabs(wide.value.burned.time - narrow.value.burned.time));
  report("burn inside the window: miss difference wide - narrow (km)",
         std::fabs(wide.value.burned.miss - narrow.value.burned.miss));
  CHECK(wide.value.burned.local_minimum);
  // Measured 4.2e-11 s and 1.8e-12 km: integration noise of two different step sequences.
  CHECK(std::fabs(wide.value.burned.time - narrow.value.burned.time) < 1e-9);
  CHECK(std::fabs(wide.value.burned.miss - narrow.value.burned.miss) < 1e-9);
  CHECK(std::fabs(wide.value.burned.miss - wide.value.nominal.miss) > 0.01);  // the burn moved it
}

TEST_CASE("encounter: concurrent calls give identical results", "[reference][encounter]") {
  const Pair p = crossing_pair(0.2, 1.2);
  const ref::EncounterBurn b = burn(3000.0, 100.0, 0.02, Vec3<double>(-2.0, 0.0, 0.0));
  ref::Encounter out[2];
  bool ok[2] = {false, false};
  auto run = [&](int i) {
    const auto r = ref::integrate_encounter(p.x1, p.x2, &b, -60.0, 60.0, options());
    ok[i] = r.ok();
    out[i] = r.value;
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  REQUIRE((ok[0] && ok[1]));
  CHECK(out[0].burned.time == out[1].burned.time);
  CHECK(out[0].burned.relative == out[1].burned.relative);
}

TEST_CASE("encounter: bad input gives named errors", "[reference][encounter]") {
  const Pair p = crossing_pair(0.2, 1.2);
  const ref::EncounterBurn good = burn(3000.0, 100.0, 0.02, Vec3<double>(-2.0, 0.0, 0.0));
  auto message = [&](const Vec6<double>& x1, const Vec6<double>& x2, const ref::EncounterBurn* b,
                     double lo, double hi, const ref::EncounterOptions& o) {
    const auto r = ref::integrate_encounter(x1, x2, b, lo, hi, o);
    CHECK(r.status == cw::Status::kInvalidArgument);
    return std::string(r.message == nullptr ? "" : r.message);
  };
  const ref::EncounterOptions o = options();
  Vec6<double> bad = p.x1;
  bad[0] = std::nan("");
  CHECK(message(bad, p.x2, nullptr, -1.0, 1.0, o) == "object1: state must be finite");
  CHECK(message(p.x1, bad, nullptr, -1.0, 1.0, o) == "object2: state must be finite");
  Vec6<double> radial = p.x1;
  radial.tail<3>() = radial.head<3>();
  CHECK(message(radial, p.x2, nullptr, -1.0, 1.0, o).rfind("object1: position and velocity", 0) == 0);
  CHECK(message(p.x1, p.x2, nullptr, 1.0, 2.0, o).rfind("window: must contain the epoch", 0) == 0);
  CHECK(message(p.x1, p.x2, nullptr, 0.0, 0.0, o).rfind("window: must contain the epoch", 0) == 0);
  CHECK(message(p.x1, p.x2, nullptr, -INFINITY, 1.0, o) == "window: bounds must be finite (s)");
  ref::EncounterBurn b = good;
  b.m0 = -1.0;
  CHECK(message(p.x1, p.x2, &b, -1.0, 1.0, o) == "m0: initial mass must be finite and > 0 (kg)");
  b = good;
  b.mdot = 0.0;
  CHECK(message(p.x1, p.x2, &b, -1.0, 1.0, o) == "mdot: mass flow must be finite and > 0 (kg/s)");
  b = good;
  b.ve = Vec3<double>::Zero();
  CHECK(message(p.x1, p.x2, &b, -1.0, 1.0, o) == "ve: exhaust velocity must be finite and non-zero (km/s)");
  b = good;
  b.start = INFINITY;
  CHECK(message(p.x1, p.x2, &b, -1.0, 1.0, o) == "burn.start: must be finite (s)");
  b = good;
  b.dry_mass = 600.0;
  CHECK(message(p.x1, p.x2, &b, -1.0, 1.0, o) == "m0: initial mass must exceed the dry mass (kg)");
  ref::EncounterOptions oo = o;
  oo.mu = 0.0;
  CHECK(message(p.x1, p.x2, nullptr, -1.0, 1.0, oo).rfind("mu: gravitational parameter", 0) == 0);
  oo = o;
  oo.tol.rtol = -1.0;
  CHECK(message(p.x1, p.x2, nullptr, -1.0, 1.0, oo) == "tolerances: rtol must be finite and > 0");
  oo = o;
  oo.gravity = static_cast<ref::Gravity>(7);
  CHECK(message(p.x1, p.x2, nullptr, -1.0, 1.0, oo) == "gravity: unknown or unimplemented gravity model");
}

namespace {
/// A poll that asks to stop from its `*context`-th call on (counting down).
bool stop_after(void* context) noexcept {
  int* left = static_cast<int*>(context);
  return --*left < 0;
}
}  // namespace

TEST_CASE("encounter: a cancellation stops the integration with kCancelled", "[reference][encounter]") {
  const Pair p = crossing_pair(0.2, 1.2);
  const ref::EncounterBurn b = burn(3000.0, 100.0, 0.02, Vec3<double>(-2.0, 0.0, 0.0));
  ref::EncounterOptions o = options();
  const auto plain = ref::integrate_encounter(p.x1, p.x2, &b, -300.0, 300.0, o);
  REQUIRE(plain.ok());
  // never cancelled: polled at every right-hand side, the same result bit for bit
  int never = std::numeric_limits<int>::max();
  cw::Cancellation idle(&stop_after, &never, std::chrono::steady_clock::duration::zero());
  o.cancel = &idle;
  const auto polled = ref::integrate_encounter(p.x1, p.x2, &b, -300.0, 300.0, o);
  REQUIRE(polled.ok());
  CHECK(polled.value.burned.relative == plain.value.burned.relative);
  CHECK(polled.value.stats.steps == plain.value.stats.steps);
  CHECK(never < std::numeric_limits<int>::max());  // it was polled
  // cancelled in the backward coast (the 10th poll) and in the forward run (after the coast's polls)
  for (const int polls : {10, std::numeric_limits<int>::max() - never - 10}) {
    int left = polls;
    cw::Cancellation stop(&stop_after, &left, std::chrono::steady_clock::duration::zero());
    o.cancel = &stop;
    const auto r = ref::integrate_encounter(p.x1, p.x2, &b, -300.0, 300.0, o);
    CHECK(r.status == cw::Status::kCancelled);
    CHECK(std::string(r.message).rfind("cancelled: ", 0) == 0);
    CHECK(left == -1);  // stopped at the first poll that asked
  }
}
