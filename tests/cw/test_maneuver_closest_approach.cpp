// MissMetric::kClosestApproach, the default of cw::design_min_propellant: the designed burn's
// closest approach over the encounter window reaches the requirement, checked by an independent
// dense sampling of the closed-form trajectory (cw::propagate with the burn plan).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/maneuver.hpp"
#include "cw/orbit.hpp"
#include "cw/targeting.hpp"
#include "test_support.hpp"

namespace {

double leo220_n() { return cw::mean_motion(6378.0 + 220.0).value; }

cw::BurnPlan<double> plan_of(const cw::BurnDesign<double>& d, const cw::ManeuverVehicle<double>& v) {
  cw::BurnPlan<double> plan;
  if (!(d.duration > 0.0)) return plan;
  cw::LinearMassArc<double> a;
  a.start = d.start;
  a.duration = d.duration;
  a.m0 = v.m0;
  a.mdot = d.mdot;
  a.ve = v.ve * d.u;
  a.thruster = v.thruster;
  a.dry_mass = v.dry_mass;
  REQUIRE(plan.add(a).ok());
  return plan;
}

// min |r(t)| over [t0, t1] by sampling every 0.25 s, then two rounds of 2001-point sampling
// around every local minimum of the previous round (the distance is smooth at a minimum, so the
// sampling error is ~ v^2 h^2 / (8 d): below 1e-12 km for the last step h = 2.5e-7 s).
double sampled_closest(const cw::Vec6<double>& x0, double n, const cw::BurnPlan<double>& plan,
                       double t0, double t1) {
  auto dist = [&](double t) { return cw::propagate(x0, t, cw::MeanMotion(n), plan).head<3>().norm(); };
  const int m = static_cast<int>(std::ceil((t1 - t0) / 0.25));
  std::vector<double> r(static_cast<std::size_t>(m) + 1);
  for (int i = 0; i <= m; ++i) r[std::size_t(i)] = dist(t0 + (t1 - t0) * i / m);
  const double h0 = (t1 - t0) / m;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= m; ++i) {
    const double left = i > 0 ? r[std::size_t(i - 1)] : std::numeric_limits<double>::infinity();
    const double right = i < m ? r[std::size_t(i + 1)] : std::numeric_limits<double>::infinity();
    if (!(r[std::size_t(i)] <= left && r[std::size_t(i)] <= right)) continue;
    double tc = t0 + h0 * i, h = h0;
    double local = r[std::size_t(i)];
    for (int round = 0; round < 2; ++round) {
      const double a = std::max(t0, tc - h), b = std::min(t1, tc + h);
      for (int k = 0; k <= 2000; ++k) {
        const double t = a + (b - a) * k / 2000.0;
        const double d = dist(t);
        if (d < local) {
          local = d;
          tc = t;
        }
      }
      h = (b - a) / 2000.0;
    }
    best = std::min(best, local);
  }
  return best;
}

struct Case {
  cw::Vec3<double> r0;
  double tc;
  cw::DirectionMode mode;
};

}  // namespace

TEMPLATE_TEST_CASE("maneuver: the default design meets the required closest approach",
                   "[maneuver][closest]", float, double) {
  using S = TestType;
  const double n = leo220_n();
  const cw::ManeuverVehicle<double> v{780.0, 650.0, 0.01, 0.1, 0.5, cw::Thruster::kChief};
  const cw::Vec3<double> readme(1.0, -2.0, 0.5);
  const cw::Vec3<double> leo220 = cw::sphere_point_rsw(3.0, 27.0, 84.0);
  // 2667 s: a fast encounter (2.2 km/s along the normal); 2000 s: a slow one (2.7 m/s), where the
  // encounter plane is a poor model of the closest approach (its design falls 10 % short).
  const Case cases[] = {{readme, 2667.0, cw::DirectionMode::kFree},
                        {readme, 2667.0, cw::DirectionMode::kAlongTrack},
                        {leo220, 2667.0, cw::DirectionMode::kFixed},
                        {readme, 2000.0, cw::DirectionMode::kFree},
                        {readme, 2000.0, cw::DirectionMode::kNormal},
                        {readme, 2000.0, cw::DirectionMode::kRadial},
                        {readme, 2000.0, cw::DirectionMode::kFixed},
                        {leo220, 1500.0, cw::DirectionMode::kBestAxis}};
  // float: x0, n and the design are rounded to float, and the rounded design's closest approach
  // differs from the certified one by 6.2e-8 relative (measured at 1.0055 km; at 5.5 m, a
  // difference of positions ~1e3 km, it reaches 1.8e-4). double: the certified minimum is never
  // above the samples and below them by at most 2.3e-9 relative (measured).
  const double tol = std::is_same<S, float>::value ? 2e-7 : 1e-12;
  // The samples never fall below the requirement: measured min sampled / required - 1 = 7.4e-10
  // (double), -5.9e-8 (float, the rounded design).
  const double sampled_tol = std::is_same<S, float>::value ? 2e-7 : 0.0;
  double worst = 0.0, shortest = std::numeric_limits<double>::infinity();
  int unreachable = 0;
  for (const Case& c : cases) {
    // (float: one requirement, the sampling costs more than the designs)
    for (const double required : std::is_same<S, float>::value ? std::vector<double>{1.0055}
                                                               : std::vector<double>{0.0055, 1.0055, 5.0}) {
      cw::Encounter<S> e;
      e.x0 << c.r0.cast<S>(), cw::collision_velocity<double>(c.r0, c.tc, cw::MeanMotion<double>(n)).value.cast<S>();
      e.n = S(n);
      e.tc = S(c.tc);
      const cw::ManeuverVehicle<S> vs{S(v.m0), S(v.dry_mass), S(v.mdot_min), S(v.mdot_max),
                                      S(v.ve), v.thruster};
      cw::DesignOptions<S> o;  // the default metric
      REQUIRE(o.metric == cw::MissMetric::kClosestApproach);
      o.mode = c.mode;
      o.fixed = cw::equal_components_direction<S>();
      const auto d = cw::design_min_propellant<S>(e, vs, S(required), o);
      INFO("tc " << c.tc << " mode " << int(c.mode) << " required " << required << " msg " << d.message);
      if (!d.ok()) {  // only a requirement the vehicle cannot meet may fail, and says so
        CHECK(d.status == cw::Status::kUnreachable);
        ++unreachable;
        continue;
      }
      CHECK(double(d.value.miss) >= required * (1.0 - tol));
      cw::BurnDesign<double> dd;
      dd.start = double(d.value.start);
      dd.duration = double(d.value.duration);
      dd.mdot = double(d.value.mdot);
      dd.u = d.value.u.template cast<double>();
      const double quarter = 0.5 * cw::kPi / n;
      const cw::Vec6<double> x0 = e.x0.template cast<double>();
      const double sampled = sampled_closest(x0, double(e.n), plan_of(dd, v), std::max(0.0, c.tc - quarter),
                                             c.tc + quarter);
      INFO("certified " << d.value.miss << " sampled " << sampled);
      CHECK(sampled >= required * (1.0 - sampled_tol));
      shortest = std::min(shortest, sampled / required - 1.0);
      // the certified value is the true minimum: never above the samples, and close to them
      CHECK(double(d.value.miss) <= sampled * (1.0 + tol) + 1e-12);
      worst = std::max(worst, std::abs(double(d.value.miss) / sampled - 1.0));
    }
  }
  cw_test::report<S>("closest-approach design: certified vs sampled (relative)", worst);
  cw_test::report<S>("closest-approach design: min sampled / required - 1", shortest);
  cw_test::report<S>("closest-approach design: unreachable cases", unreachable);
}

TEST_CASE("maneuver: |r(t_c)| by name still reproduces the dissertation's unsafe design",
          "[maneuver][closest]") {
  // The case: a normal-axis burn for |r(t_c)| = 1 km moves the debris along its own
  // track (the relative velocity at t_c is along the normal): the closest approach stays 0.38 m.
  const double n = leo220_n();
  const cw::Vec3<double> r0(1.0, -2.0, 0.5);
  cw::Encounter<double> e;
  e.x0 << r0, cw::collision_velocity<double>(r0, 2667.0, cw::MeanMotion<double>(n)).value;
  e.n = n;
  e.tc = 2667.0;
  const cw::ManeuverVehicle<double> v{780.0, 650.0, 0.01, 0.1, 0.5, cw::Thruster::kChief};
  cw::DesignOptions<double> o;
  o.mode = cw::DirectionMode::kNormal;
  o.metric = cw::MissMetric::kAtTc;
  const auto at_tc = cw::design_min_propellant<double>(e, v, 1.0, o);
  REQUIRE(at_tc.ok());
  CHECK(at_tc.value.miss == Approx(1.0).epsilon(1e-10));
  const double quarter = 0.5 * cw::kPi / n;
  const double sampled = sampled_closest(e.x0, n, plan_of(at_tc.value, v), 2667.0 - quarter,
                                         2667.0 + quarter);
  CHECK(sampled < 1e-3);  // 3.8e-4 km
  // The safe default refuses: no normal-only burn within the propellant moves the closest approach.
  o.metric = cw::MissMetric::kClosestApproach;
  const auto safe = cw::design_min_propellant<double>(e, v, 1.0, o);
  CHECK(safe.status == cw::Status::kUnreachable);
}

TEST_CASE("maneuver: closest-approach metric, window and evaluation", "[maneuver][closest]") {
  const double n = leo220_n();
  const cw::Vec3<double> r0(1.0, -2.0, 0.5);
  cw::Encounter<double> e;
  e.x0 << r0, cw::collision_velocity<double>(r0, 2000.0, cw::MeanMotion<double>(n)).value;
  e.n = n;
  e.tc = 2000.0;
  const cw::ManeuverVehicle<double> v{780.0, 650.0, 0.01, 0.1, 0.5, cw::Thruster::kChief};
  cw::DesignOptions<double> o;
  // The coast collides: its closest approach is 0 (rounding), a zero requirement needs no burn.
  const auto none = cw::design_min_propellant<double>(e, v, 0.0, o);
  REQUIRE(none.ok());
  CHECK(none.value.duration == 0.0);
  CHECK(none.value.coast_miss < 1e-9);
  // evaluate_burn reports the certified closest approach of the given burn.
  const auto d = cw::design_min_propellant<double>(e, v, 1.0, o);
  REQUIRE(d.ok());
  const auto ev = cw::evaluate_burn<double>(e, v, d.value.start, d.value.duration, d.value.mdot, o);
  REQUIRE(ev.ok());
  CHECK(ev.value.miss == Approx(d.value.miss).epsilon(1e-12));
  // A window given explicitly; a bad window names the parameter.
  o.window_start = 1900.0;
  o.window_end = 2100.0;
  REQUIRE(cw::design_min_propellant<double>(e, v, 1.0, o).ok());
  o.window_start = 2200.0;
  const auto bad = cw::design_min_propellant<double>(e, v, 1.0, o);
  CHECK(bad.status == cw::Status::kInvalidArgument);
  CHECK(std::string(bad.message).rfind("window:", 0) == 0);
}
