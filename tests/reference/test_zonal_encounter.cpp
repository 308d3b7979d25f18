// The encounter truth under the zonal field (cw/reference_encounter.hpp, Gravity::kZonal, issue 16).
//
// Independent checks: at J2 = J3 = J4 = 0 the zonal truth is the point-mass truth (the same
// equations: every zonal term is zero, so the results are equal bit for bit); object 1's node
// regresses at the secular J2 rate -3/2 n J2 (R/a)^2 cos i (first-order theory, as
// tests/reference/test_zonal_cvode.cpp checks for the reference integrator); the zonal field's
// bad coefficients are refused naming them. Measured values: CW_TEST_REPORT=1.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "cw/reference_encounter.hpp"
#include "encounter_fixture.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
namespace ref = cw::reference;

using namespace encounter_fixture;  // kMu, report, circular
constexpr double kRe = 6378.137;
constexpr double kJ2 = 1.08262668e-3;
constexpr double kPi = 3.14159265358979323846;

ref::EncounterOptions zonal(double j2, double j3 = 0.0, double j4 = 0.0) {
  ref::EncounterOptions o;
  o.mu = kMu;
  o.gravity = ref::Gravity::kZonal;
  o.j2 = j2;
  o.j3 = j3;
  o.j4 = j4;
  o.body_radius = kRe;
  return o;
}

double node_of(const Vec6<double>& x) {
  const Vec3<double> h = x.head<3>().cross(x.tail<3>());
  return std::atan2(h(0), -h(1));
}

}  // namespace

TEST_CASE("zonal encounter: J2 = J3 = J4 = 0 is the point-mass truth", "[reference][encounter][zonal]") {
  const Vec6<double> x1 = circular(kRe + 550.0, 0.9, 0.3, 0.2);
  Vec6<double> x2 = circular(kRe + 550.0, 2.0, 0.3, 0.2);
  x2(0) += 0.2;
  ref::EncounterBurn b;
  b.start = -3000.0;
  b.duration = 150.0;
  b.m0 = 500.0;
  b.mdot = 0.05;
  b.dry_mass = 300.0;
  b.ve = Vec3<double>(0.5, -2.0, 0.3);
  ref::EncounterOptions point;
  point.mu = kMu;
  const auto a = ref::integrate_encounter(x1, x2, &b, -60.0, 60.0, point);
  const auto z = ref::integrate_encounter(x1, x2, &b, -60.0, 60.0, zonal(0.0));
  REQUIRE(a.ok());
  REQUIRE(z.ok());
  CHECK(z.value.burned.time == a.value.burned.time);
  CHECK(z.value.burned.relative == a.value.burned.relative);
  CHECK(z.value.nominal.relative == a.value.nominal.relative);
  CHECK(z.value.deviation_rsw == a.value.deviation_rsw);
  CHECK(z.value.object1_start == a.value.object1_start);
  // With J2 the truth moves: the deviation differs by O(J2 (R/r)^2 (n t)^2) of itself, 1e-3 to
  // 1e-2 over half an orbit (measured 3.2e-3).
  const auto j = ref::integrate_encounter(x1, x2, &b, -60.0, 60.0, zonal(kJ2));
  REQUIRE(j.ok());
  const double change = (j.value.deviation_rsw.head<3>() - a.value.deviation_rsw.head<3>()).norm() /
                        a.value.deviation_rsw.head<3>().norm();
  report("J2 vs point mass: relative change of the burn's deviation at TCA", change);
  CHECK(change > 1e-3);
  CHECK(change < 1e-2);
}

TEST_CASE("zonal encounter: object 1's node regresses at the secular J2 rate", "[reference][encounter][zonal]") {
  const double a = kRe + 400.0, inc = 51.6 * kPi / 180.0;
  const double n = std::sqrt(kMu / a) / a, period = 2.0 * kPi / n;
  const Vec6<double> x1 = circular(a, inc, 0.3, 0.0);
  Vec6<double> x2 = x1;
  x2(2) += 1.0;  // any object 2: the node is object 1's
  const int orbits = 5;
  const auto r = ref::integrate_encounter(x1, x2, nullptr, -orbits * period, 10.0, zonal(kJ2));
  REQUIRE(r.ok());
  // Flown back: the node at the start is ahead of the node at t = 0 by |rate| orbits period.
  const double rate = (node_of(x1) - node_of(r.value.object1_start)) / (orbits * period);
  const double secular = -1.5 * n * kJ2 * (kRe / a) * (kRe / a) * std::cos(inc);
  report("nodal rate / secular J2 rate - 1 (5 orbits back, 400 km, 51.6 deg)", rate / secular - 1.0);
  // The osculating node carries short-period terms of relative size ~J2 and the theory is first
  // order in J2 with mean elements: agreement to a few 1e-3, as for the reference integrator.
  CHECK(rate / secular - 1.0 == Approx(0.0).margin(5e-3));
  // J3 and J4 change the rate by O(J4 / J2, J2^2) (measured below the 5e-3 above).
  const auto r4 = ref::integrate_encounter(x1, x2, nullptr, -orbits * period, 10.0,
                                           zonal(kJ2, -2.53265649e-6, -1.61962159e-6));
  REQUIRE(r4.ok());
  const double rate4 = (node_of(x1) - node_of(r4.value.object1_start)) / (orbits * period);
  report("nodal rate with J2-J4 / secular J2 rate - 1", rate4 / secular - 1.0);
  CHECK(rate4 / secular - 1.0 == Approx(0.0).margin(5e-3));
  CHECK(rate4 != rate);
}

TEST_CASE("zonal encounter: bad zonal coefficients are named", "[reference][encounter][zonal]") {
  const Vec6<double> x1 = circular(kRe + 550.0, 0.9, 0.3, 0.2);
  Vec6<double> x2 = x1;
  x2(0) += 1.0;
  auto starts = [](const char* msg, const char* name) {
    return std::strncmp(msg, name, std::strlen(name)) == 0;
  };
  auto o = zonal(std::nan(""));
  auto r = ref::integrate_encounter(x1, x2, nullptr, -10.0, 10.0, o);
  CHECK(r.status == cw::Status::kInvalidArgument);
  CHECK(starts(r.message, "j2"));
  o = zonal(kJ2);
  o.body_radius = -1.0;
  r = ref::integrate_encounter(x1, x2, nullptr, -10.0, 10.0, o);
  CHECK(starts(r.message, "body_radius"));
  o = zonal(kJ2);
  o.gravity = static_cast<ref::Gravity>(7);
  r = ref::integrate_encounter(x1, x2, nullptr, -10.0, 10.0, o);
  CHECK(starts(r.message, "gravity"));
}
