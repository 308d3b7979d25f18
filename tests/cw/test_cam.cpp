// Tests for cw/cam.hpp: the least-propellant collision-avoidance burn of object 1 with a Pc
// requirement, its impulsive limit, and the input checks.
//
// Independent references: the post-burn TCA position by propagating the formal back-mapped state
// through coast, linear-mass arc (cw/linear_mass.hpp) and coast; the Pc by the 3D entry point
// collision_probability (its own encounter plane); the impulsive limit against the first impulse of
// the CW two-impulse transfer (targeting_velocity, Phi_rv^-1); the infeasible case against the
// propellant budget. Tolerances measured (CW_TEST_REPORT=1 prints the errors): double, position
// 2e-15 km relative, Pc 1e-14 relative, impulse 3e-16 relative; float results are the double
// ones rounded (the design runs in double), so the float checks are at float rounding.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "cw/cam.hpp"
#include "cw/collision_probability.hpp"
#include "cw/linear_mass.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"

#include "cam_fixture.hpp"

namespace {

using cam_fixture::options;
using cam_fixture::report;
using cam_fixture::vehicle;

/// A fast LEO conjunction (700 km, 10.8 km/s crossing, 60 m miss), sigmas 50-300 m, HBR 20 m.
template <typename Scalar>
cw::CamEncounter<Scalar> fast_encounter() {
  const double a = 6378.137 + 700.0;
  const double n = std::sqrt(398600.4418 / (a * a * a));
  return cam_fixture::encounter<Scalar>(n, n, cw::Vec3<double>(0.2, -7.5, 7.8));
}

/// r_after by coast, linear-mass arc, coast from the back-mapped state (independent of
/// burn_response's matrices).
cw::Vec3<double> propagated_after(const cw::CamEncounter<double>& e, const cw::CamPlan<double>& p,
                                  double m0, double ve) {
  cw::Vec6<double> x;
  x << e.r, e.v_rot;
  const cw::MeanMotion<double> n(e.n);
  const double lead = p.start_before_tca;
  cw::Vec6<double> xs = cw::propagate(x, -lead, n);
  xs = cw::linear_mass_propagate(xs, p.duration, n, m0, p.mdot, cw::Vec3<double>(ve * p.direction));
  return cw::propagate(xs, lead - p.duration, n).head<3>();
}

}  // namespace

TEMPLATE_TEST_CASE("design_cam: a feasible fast conjunction meets the requirement", "[cam]",
                   float, double) {
  using S = TestType;
  const auto enc = fast_encounter<S>();
  const auto opt = options<S>();
  const auto res = cw::design_cam(enc, vehicle<S>(), opt);
  REQUIRE(res.ok());
  const cw::CamPlan<S>& p = res.value;
  REQUIRE(p.feasible);
  CHECK(p.pc_before > opt.pc_max);
  CHECK(p.pc_after <= opt.pc_max);
  CHECK(p.miss_after >= enc.hbr);
  CHECK(p.duration > S(0));
  CHECK(p.start_before_tca <= opt.lead_max);
  CHECK(p.start_before_tca >= opt.lead_min);
  CHECK(p.start_before_tca - p.duration >= opt.margin);
  CHECK(p.mdot >= S(0.005));
  CHECK(p.mdot <= S(0.05));
  CHECK(p.propellant <= S(100));
  CHECK(std::abs(p.direction.norm() - S(1)) < S(8) * std::numeric_limits<S>::epsilon());
  // delta-v: the rocket equation in long double (the burnt fraction is ~2e-5: log(m0 / m1) in
  // double would lose 5 digits)
  const long double dv_ref = 2.2L * std::log(1000.0L / (1000.0L - static_cast<long double>(p.propellant)));
  CHECK(std::abs(static_cast<long double>(p.delta_v) - dv_ref) <=
        16.0L * static_cast<long double>(std::numeric_limits<S>::epsilon()) * dv_ref);
  if constexpr (std::is_same_v<S, double>) {
    const cw::Vec3<double> r_ref = propagated_after(enc, p, 1000.0, 2.2);
    const double pos_err = (r_ref - p.position_after).norm() / r_ref.norm();
    const cw::Result<double> pc_ref = cw::collision_probability<double>(r_ref, enc.v, enc.cov, enc.hbr);
    REQUIRE(pc_ref.ok());
    const double pc_err = std::abs(pc_ref.value - p.pc_after) / p.pc_after;
    if (report()) std::printf("cam: position rel err %.3g, Pc rel err %.3g, propellant %.6g kg\n",
                              pos_err, pc_err, p.propellant);
    // The formal back-mapped state is |x0| ~ |v| lead ~ 1e4 km for a 0.05 km miss: the
    // propagation's rounding is eps |x0| / |r| relative (measured 3.3e-10 against this bound
    // 1.1e-9 x 8); the Pc moves by k^2 ~ 12 times that (measured 3.9e-9).
    cw::Vec6<double> xs;
    xs << enc.r, enc.v_rot;
    const double bound = 8.0 * std::numeric_limits<double>::epsilon() *
                         cw::propagate(xs, -p.start_before_tca, cw::MeanMotion<double>(enc.n)).norm() /
                         enc.r.norm();
    if (report()) std::printf("cam: rounding bound %.3g\n", bound);
    CHECK(pos_err < bound);
    CHECK(pc_err < 20.0 * bound);
    CHECK(pc_ref.value <= opt.pc_max * (1.0 + 20.0 * bound));
  }
}

TEMPLATE_TEST_CASE("design_cam: the coast already safe needs no burn", "[cam]", float, double) {
  using S = TestType;
  auto opt = options<S>();
  opt.pc_max = S(0.5);
  const auto res = cw::design_cam(fast_encounter<S>(), vehicle<S>(), opt);
  REQUIRE(res.ok());
  CHECK(res.value.feasible);
  CHECK(res.value.duration == S(0));
  CHECK(res.value.propellant == S(0));
  CHECK(res.value.pc_after == res.value.pc_before);
}

TEMPLATE_TEST_CASE("design_cam: too little propellant is infeasible, with the best Pc", "[cam]",
                   float, double) {
  using S = TestType;
  const auto opt = options<S>();
  const auto enc = fast_encounter<S>();
  const auto res = cw::design_cam(enc, vehicle<S>(S(999.9999)), opt);  // 0.1 g of propellant
  REQUIRE(res.ok());
  const cw::CamPlan<S>& p = res.value;
  CHECK_FALSE(p.feasible);
  CHECK(p.reason == cw::CamInfeasibility::kPropellant);
  CHECK(p.best_pc > opt.pc_max);
  CHECK(p.best_pc <= p.pc_before * S(1.0001));
  CHECK(p.propellant == S(0));
  // too little time: the window holds only very short burns
  auto late = opt;
  late.lead_min = S(61);
  late.lead_max = S(61.5);
  const auto r2 = cw::design_cam(enc, vehicle<S>(), late);
  REQUIRE(r2.ok());
  CHECK_FALSE(r2.value.feasible);
  CHECK(r2.value.reason == cw::CamInfeasibility::kTime);
  CHECK(r2.value.best_pc > opt.pc_max);
}

TEMPLATE_TEST_CASE("design_cam: a budget equal to the design's propellant ends at depletion",
                   "[cam]", float, double) {
  using S = TestType;
  auto opt = options<double>();
  auto veh = vehicle<double>();
  veh.mdot_min = veh.mdot_max = 0.02;
  const auto enc = fast_encounter<double>();
  const auto first = cw::design_cam(enc, veh, opt);
  REQUIRE(first.ok());
  REQUIRE(first.value.feasible);
  // The budget of exactly that propellant, starting at that lead time: the only feasible burn
  // uses it all.
  veh.dry_mass = veh.m0 - first.value.propellant * (1.0 + 1e-9);
  opt.lead_min = opt.lead_max = first.value.start_before_tca;
  cw::ManeuverVehicle<S> v2{S(veh.m0), S(veh.dry_mass), S(veh.mdot_min), S(veh.mdot_max),
                            S(veh.ve), cw::Thruster::kChief};
  cw::CamOptions<S> o2;
  o2.pc_max = S(opt.pc_max);
  o2.lead_min = o2.lead_max = S(opt.lead_min);
  o2.margin = S(opt.margin);
  const auto res = cw::design_cam(fast_encounter<S>(), v2, o2);
  REQUIRE(res.ok());
  if constexpr (std::is_same_v<S, double>) {
    REQUIRE(res.value.feasible);
    CHECK(res.value.propellant <= veh.m0 - veh.dry_mass);
    CHECK(res.value.propellant >= (veh.m0 - veh.dry_mass) * (1.0 - 1e-6));
    CHECK(res.value.pc_after <= opt.pc_max);
  }
  // At the depletion duration exactly the evaluation is finite (no log singularity at the dry mass).
  const S dmax = (v2.m0 - v2.dry_mass) / v2.mdot_max;
  const auto ev = cw::evaluate_cam_burn(fast_encounter<S>(), v2, o2.lead_min, dmax, v2.mdot_max,
                                        cw::Vec3<S>(S(0), S(1), S(0)), o2);
  REQUIRE(ev.ok());
  CHECK(std::isfinite(ev.value.pc_after));
  CHECK(std::isfinite(ev.value.miss_after));
}

TEMPLATE_TEST_CASE("impulsive_cam: the impulse is the first of the CW two-impulse transfer",
                   "[cam]", float, double) {
  using S = TestType;
  const auto enc = fast_encounter<double>();
  const auto opt = options<double>();
  for (double lead : {700.0, 1500.0, 2900.0, 5400.0}) {
    const auto res = cw::impulsive_cam(enc, vehicle<double>(), lead, opt);
    REQUIRE(res.ok());
    const cw::CamImpulse<double>& i = res.value;
    REQUIRE(i.feasible);
    CHECK(i.pc_after <= opt.pc_max);
    CHECK(i.pc_after >= opt.pc_max * (1.0 - 1e-6));  // the constraint is active at the optimum
    // The deviation delta of object 1 goes from 0 at the impulse to r - r_after at TCA: the
    // first impulse of the two-impulse transfer is Phi_rv^-1 (r - r_after).
    const cw::Vec3<double> target = enc.r - i.miss_vector_after;
    const auto tv = cw::targeting_velocity<double>(cw::Vec3<double>::Zero(), target, lead,
                                                   cw::MeanMotion<double>(enc.n));
    REQUIRE(tv.ok());
    const double err = (tv.value - i.delta_v_vector).norm() / i.delta_v;
    if (report()) std::printf("impulsive lead %g: dv %.6g m/s, two-impulse rel err %.3g\n", lead,
                              1e3 * i.delta_v, err);
    CHECK(err < 1e-10);
  }
  // float: the double result rounded
  const auto f = cw::impulsive_cam(fast_encounter<S>(), vehicle<S>(), S(1500), options<S>());
  REQUIRE(f.ok());
  const auto d = cw::impulsive_cam(enc, vehicle<double>(), 1500.0, opt);
  CHECK(std::abs(double(f.value.delta_v) - d.value.delta_v) <= 1e-5 * d.value.delta_v);
}

TEMPLATE_TEST_CASE("impulsive_cam: the minimum |dv| over the sphere of directions", "[cam]",
                   float, double) {
  using S = TestType;
  if constexpr (std::is_same_v<S, double>) {
    // Brute force: for each direction u on a Fibonacci sphere the smallest |dv| along u meeting
    // the requirement (bisection on the exact Pc); the secular-equation impulse must not be
    // beaten by more than the sphere's resolution.
    const auto enc = fast_encounter<double>();
    const auto opt = options<double>();
    const double lead = 2000.0;
    const auto res = cw::impulsive_cam(enc, vehicle<double>(), lead, opt);
    REQUIRE(res.ok());
    const cw::Mat3<double> g = -cw::stm_blocks(lead, cw::MeanMotion<double>(enc.n)).rv;
    double best = 1e300;
    const int count = 4000;
    for (int k = 0; k < count; ++k) {
      const cw::Vec3<double> u = cw::detail::fibonacci_point(k, count);
      auto ok = [&](double dv) {
        const cw::Vec3<double> ra = enc.r + g * (dv * u);
        const auto pc = cw::collision_probability<double>(ra, enc.v, enc.cov, enc.hbr);
        const cw::Vec3<double> e3 = enc.v.normalized();
        return pc.value <= opt.pc_max && (ra - e3 * e3.dot(ra)).norm() >= enc.hbr;
      };
      double lo = 0.0, hi = 4.0 * res.value.delta_v;
      if (!ok(hi)) continue;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? hi : lo) = mid;
      }
      best = std::min(best, hi);
    }
    if (report()) std::printf("impulsive: secular %.9g, sphere best %.9g m/s\n",
                              1e3 * res.value.delta_v, 1e3 * best);
    // 4000 points: spacing ~ 0.056 rad, |dv| error ~ (spacing/2)^2 / 2 ~ 4e-4 relative.
    CHECK(res.value.delta_v <= best * (1.0 + 1e-9));
    CHECK(res.value.delta_v >= best * (1.0 - 1e-3));
  }
}

TEMPLATE_TEST_CASE("design_cam: bad input gets a message naming the parameter", "[cam]", float,
                   double) {
  using S = TestType;
  const auto enc = fast_encounter<S>();
  auto starts = [](const char* msg, const char* name) {
    return std::strncmp(msg, name, std::strlen(name)) == 0;
  };
  auto o = options<S>();
  o.pc_max = S(-1e-4);
  auto r = cw::design_cam(enc, vehicle<S>(), o);
  CHECK(r.status == cw::Status::kInvalidArgument);
  CHECK(starts(r.message, "pc_max"));
  o.pc_max = S(1);
  r = cw::design_cam(enc, vehicle<S>(), o);
  CHECK(starts(r.message, "pc_max"));
  o = options<S>();
  o.margin = S(-1);
  r = cw::design_cam(enc, vehicle<S>(), o);
  CHECK(starts(r.message, "margin"));
  o = options<S>();
  o.lead_min = S(50);  // ends after TCA - margin
  r = cw::design_cam(enc, vehicle<S>(), o);
  CHECK(starts(r.message, "lead_time"));
  r = cw::design_cam(enc, vehicle<S>(S(1000)), options<S>());
  CHECK(starts(r.message, "dry_mass"));
  auto e2 = enc;
  e2.hbr = S(0);
  r = cw::design_cam(e2, vehicle<S>(), options<S>());
  CHECK(starts(r.message, "hbr"));
}
