// The designed minimum-propellant burn (cw/maneuver.hpp) flown by the CVODE reference
// (cw/reference_burn_plan.hpp: the mass integrated as a state, burnout by the integrated mass): the miss at
// t_c that the design claims is reproduced to 1e-9 relative (measured 4.0e-10, worst at the 5.5 m
// requirement).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "cw/collision.hpp"
#include "cw/reference_burn_plan.hpp"
#include "cw/maneuver.hpp"
#include "cw/targeting.hpp"
#include "../cw/test_support.hpp"

TEST_CASE("maneuver: CVODE of the designed plan reproduces the achieved miss", "[maneuver][cvode]") {
  const double n = std::sqrt(398600.4418 / std::pow(6378.0 + 220.0, 3));
  cw::Encounter<double> e;
  const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, 27.0, 84.0);
  e.x0 << r0, cw::collision_velocity<double>(r0, 2667.0, cw::MeanMotion<double>(n)).value;
  e.n = n;
  e.tc = 2667.0;
  const cw::ManeuverVehicle<double> v{780.0, 650.0, 0.01, 0.1, 0.5, cw::Thruster::kChief};
  cw::reference::Options opt;
  // default tolerances (rtol 1e-13): the 5.5 m miss is a difference of positions ~1e3 km along the
  // arc, so CVODE at rtol 1e-12 left 6.6e-9 of relative error in it (measured; 4.0e-10 at 1e-13)
  double worst = 0.0;
  const cw::DirectionMode modes[] = {cw::DirectionMode::kFree, cw::DirectionMode::kBestAxis,
                                     cw::DirectionMode::kFixed};
  for (double required : {0.0055, 1.0, 30.0}) {
    for (cw::DirectionMode mode : modes) {
      cw::DesignOptions<double> o;
      o.metric = cw::MissMetric::kAtTc;  // the miss at t_c that CVODE checks
      o.mode = mode;
      o.fixed = cw::equal_components_direction<double>();
      const auto d = cw::design_min_propellant<double>(e, v, required, o);
      REQUIRE(d.ok());
      cw::LinearMassArc<double> a;
      a.start = d.value.start;
      a.duration = d.value.duration;
      a.m0 = v.m0;
      a.mdot = d.value.mdot;
      a.ve = v.ve * d.value.u;
      a.thruster = v.thruster;
      a.dry_mass = v.dry_mass;
      cw::BurnPlan<double> plan;
      REQUIRE(plan.add(a).ok());
      double state[6];
      const auto r = cw::reference::integrate_burns(e.x0, 0.0, &e.tc, 1, n, plan, opt, state);
      REQUIRE(r.ok());
      const double miss = std::sqrt(state[0] * state[0] + state[1] * state[1] + state[2] * state[2]);
      const double err = std::abs(miss / d.value.miss - 1.0);
      INFO("required " << required << " mode " << int(mode) << " miss " << d.value.miss << " cvode " << miss);
      CHECK(err <= 1e-9);
      CHECK(d.value.miss == Approx(required).epsilon(1e-10));
      worst = std::max(worst, err);
    }
  }
  cw_test::report<double>("designed miss vs CVODE (relative)", worst);
}
