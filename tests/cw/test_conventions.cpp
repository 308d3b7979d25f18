// The deprecated spellings (mean motion as a bare number, before the time) forward to the new
// (state, time, MeanMotion(n)) entry points: same results, bit for bit (docs/conventions.md).
// The swapped call that must not compile is tests/compile/swapped_mean_motion.cpp.
#include <catch2/catch.hpp>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/collision_probability.hpp"
#include "cw/inertial.hpp"
#include "cw/maneuver.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "cw/uncertainty.hpp"
#include "cw/yamanaka_ankersen.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"

TEMPLATE_TEST_CASE("old spellings forward to the (state, time, MeanMotion) order", "[conventions]",
                   float, double) {
  using S = TestType;
  const S nv = S(1.1e-3), t = S(1234.5);
  const cw::MeanMotion<S> n(nv);
  cw::Vec6<S> x0;
  x0 << S(1), S(-2), S(0.5), S(1e-3), S(-2e-3), S(5e-4);
  const cw::Vec3<S> r0 = x0.template head<3>(), rf(S(0.1), S(0.2), S(-0.3));
  const cw::Vec3<S> a(S(1e-6), S(-2e-6), S(3e-6));

  CHECK(cw::stm(nv, t) == cw::stm(t, n));
  CHECK(cw::stm_in_plane(nv, t) == cw::stm_in_plane(t, n));
  CHECK(cw::stm_out_of_plane(nv, t) == cw::stm_out_of_plane(t, n));
  CHECK(cw::propagate(x0, nv, t) == cw::propagate(x0, t, n));
  CHECK(cw::propagate_covariance(cw::Mat6<S>::Identity().eval(), nv, t) ==
        cw::propagate_covariance(cw::Mat6<S>::Identity().eval(), t, n));
  CHECK(cw::targeting_velocity(r0, rf, t, nv).value == cw::targeting_velocity(r0, rf, t, n).value);
  CHECK(cw::collision_velocity(r0, t, nv).value == cw::collision_velocity(r0, t, n).value);
  CHECK(cw::rendezvous(x0, cw::Vec6<S>::Zero().eval(), t, nv).value.depart ==
        cw::rendezvous(x0, cw::Vec6<S>::Zero().eval(), t, n).value.depart);
  CHECK(cw::null_out_of_plane(S(1), S(1e-3), nv).value.t == cw::null_out_of_plane(S(1), S(1e-3), n).value.t);
  {
    const cw::Vec3<S> home(S(0), S(-1), S(1));
    const S n_home = S(cw::kPi / 3000.0);
    const auto old_tr = cw::radial_free_transfer_time(home, S(0), cw::Vec3<S>::Zero().eval(), n_home,
                                                      S(60), S(12000));
    const auto new_tr = cw::radial_free_transfer_time(home, S(0), cw::Vec3<S>::Zero().eval(), S(60),
                                                      S(12000), cw::MeanMotion<S>(n_home));
    REQUIRE(new_tr.ok());
    CHECK(old_tr.value.t == new_tr.value.t);
    CHECK(old_tr.value.v == new_tr.value.v);
  }
  CHECK(cw::worst_case_deviation(t, nv, a, a) == cw::worst_case_deviation(a, a, t, n));
  CHECK(cw::worst_case_miss(t, nv, a, a) == cw::worst_case_miss(a, a, t, n));
  CHECK(cw::linear_mass_propagate(x0, nv, S(300), S(780), S(0.05), a) ==
        cw::linear_mass_propagate(x0, S(300), n, S(780), S(0.05), a));
  CHECK(cw::exponential_mass_propagate(x0, nv, S(300), S(5), S(1e-3), a) ==
        cw::exponential_mass_propagate(x0, S(300), n, S(5), S(1e-3), a));
  CHECK(cw::constant_acceleration_particular(nv, t, a) == cw::constant_acceleration_particular(t, n, a));
  CHECK(cw::closest_approach(x0, nv, S(0), t).value.value == cw::closest_approach(x0, S(0), t, n).value.value);
  CHECK(cw::max_range(x0, nv, S(0), t).value.t == cw::max_range(x0, S(0), t, n).value.t);
  CHECK(cw::max_radial(x0, nv, S(0), t).value.value == cw::max_radial(x0, S(0), t, n).value.value);
  CHECK(cw::collision_case(r0, t, nv).value.r_max == cw::collision_case(r0, t, n).value.r_max);
  CHECK(cw::ya_stm(nv, S(0.2), S(0.3), t).value == cw::ya_stm(t, n, S(0.2), S(0.3)).value);
  CHECK(cw::propagate_eccentric(x0, nv, S(0.2), S(0.3), t).value ==
        cw::propagate_eccentric(x0, t, n, S(0.2), S(0.3)).value);
  CHECK(cw::true_anomaly_at(nv, S(0.2), S(0.3), t).value == cw::true_anomaly_at(t, n, S(0.2), S(0.3)).value);
  CHECK(cw::burn_response(nv, t, S(0), S(300), S(780), S(0.05), cw::Thruster::kChief).m ==
        cw::burn_response(t, n, S(0), S(300), S(780), S(0.05), cw::Thruster::kChief).m);
  CHECK(cw::collision_probability_cw(x0, (cw::Mat6<S>::Identity() * S(1e-2)).eval(), nv, S(10), S(0.5)).value ==
        cw::collision_probability_cw(x0, (cw::Mat6<S>::Identity() * S(1e-2)).eval(), S(10), n, S(0.5)).value);

  cw::LinearMassArc<S> arc;
  arc.m0 = S(780);
  arc.mdot = S(0.05);
  arc.ve = a * S(1e5);
  arc.start = S(100);
  arc.duration = S(300);
  arc.dry_mass = S(650);
  cw::BurnPlan<S> plan;
  REQUIRE(plan.add(arc).ok());
  CHECK(cw::propagate(x0, nv, t, plan) == cw::propagate(x0, t, n, plan));
  const auto checked_old = cw::propagate_checked(x0, nv, t, plan);
  const auto checked_new = cw::propagate_checked(x0, t, n, plan);
  CHECK(checked_old.status == checked_new.status);
  if (checked_new.ok()) CHECK(checked_old.value == checked_new.value);

  const cw::CircularOrbit<S> orbit{S(6598), S(0.1), S(0.2), S(0.3)};
  CHECK(cw::inertial_from_relative(x0, orbit, t).value.deputy ==
        cw::inertial_from_relative(x0, t, orbit).value.deputy);
}

#pragma GCC diagnostic pop
