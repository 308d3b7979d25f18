// cw/cam.hpp about an eccentric object 1 (the Yamanaka-Ankersen deviation model) and
// cw/cam_trade.hpp. Independent references: the post-burn TCA position by the YA coast STM and
// cw::eccentric_linear_mass_propagate (the same Duhamel integral, reached from the back-mapped
// state instead of the design's response matrix), the Pc by the 3D entry point; the trade against
// design_cam called per lead time; the budget-limited impulse against the propellant budget.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "cw/cam.hpp"
#include "cw/cam_trade.hpp"
#include "cw/collision_probability.hpp"
#include "cw/eccentric_burn.hpp"
#include "cw/yamanaka_ankersen.hpp"

#include "cam_fixture.hpp"

namespace {

using cam_fixture::vehicle;

/// A fast conjunction at 7200 km semi-major axis, object 1 at e = 0.2, nu = 1 rad at TCA.
template <typename Scalar>
cw::CamEncounter<Scalar> eccentric_encounter(double hbr = 0.02) {
  const double a = 7200.0;
  const double n = std::sqrt(398600.4418 / (a * a * a));
  const double e = 0.2, nu = 1.0;
  // the RSW frame turns at the true-anomaly rate n (1 + e cos nu)^2 / (1 - e^2)^(3/2)
  const double omega = n * std::pow(1.0 + e * std::cos(nu), 2) / std::pow(1.0 - e * e, 1.5);
  auto out = cam_fixture::encounter<Scalar>(n, omega, cw::Vec3<double>(0.3, -6.9, 7.4), hbr);
  out.e = Scalar(e);
  out.nu = Scalar(nu);
  return out;
}

template <typename Scalar>
cw::CamOptions<Scalar> options() {
  cw::CamOptions<Scalar> o = cam_fixture::options<Scalar>(Scalar(4000));
  o.start_samples = 16;
  o.duration_samples = 12;
  return o;
}

}  // namespace

TEMPLATE_TEST_CASE("design_cam: an eccentric object 1 uses Yamanaka-Ankersen", "[cam]", float, double) {
  using S = TestType;
  const auto enc = eccentric_encounter<S>();
  const auto opt = options<S>();
  const auto res = cw::design_cam(enc, vehicle<S>(), opt);
  REQUIRE(res.ok());
  const cw::CamPlan<S>& p = res.value;
  CHECK(p.model == cw::CamModel::kYamanakaAnkersen);
  REQUIRE(p.feasible);
  REQUIRE(p.duration > S(0));
  // reference: map [r, v_rot] back to the burn start by the YA STM (anomaly at TCA - lead), fly
  // the burn and the coast with eccentric_linear_mass_propagate
  const double n = double(enc.n), e = double(enc.e), nu = double(enc.nu);
  const double lead = double(p.start_before_tca);
  const double nu_start = cw::detail::true_anomaly_at(n, e, nu, -lead);
  cw::Vec6<double> x;
  x << enc.r.template cast<double>(), enc.v_rot.template cast<double>();
  const cw::Vec6<double> xs = cw::detail::ya_stm(n, e, nu, -lead) * x;
  const auto xt = cw::eccentric_linear_mass_propagate<double>(
      xs, lead, cw::MeanMotion<double>(n), e, nu_start, double(p.duration), 1000.0, double(p.mdot),
      cw::Vec3<double>(2.2 * p.direction.template cast<double>()));
  REQUIRE(xt.ok());
  const cw::Vec3<double> r_ref = xt.value.head<3>();
  const double err = (r_ref - p.position_after.template cast<double>()).norm() / r_ref.norm();
  const auto pc3 = cw::collision_probability<double>(r_ref, enc.v.template cast<double>(),
                                                     enc.cov.template cast<double>(), double(enc.hbr));
  REQUIRE(pc3.ok());
  std::printf("YA design (%s): position error %.3g, pc %.6e vs %.6e\n",
              sizeof(S) == 8 ? "double" : "float", err, double(p.pc_after), pc3.value);
  // measured: 2.1e-10 in double (the back-map by the YA STM and the re-propagation round at the
  // scale of the window's states, hundreds of km, while the miss is tens of m), 6.7e-8 in float
  CHECK(err < (sizeof(S) == 8 ? 1e-9 : 5e-7));
  CHECK(double(p.pc_after) == Approx(pc3.value).epsilon(sizeof(S) == 8 ? 1e-7 : 1e-4));
  CHECK(double(p.pc_after) <= double(opt.pc_max) * (1.0 + 1e-9));
}

TEMPLATE_TEST_CASE("design_cam: e below the bound keeps CW", "[cam]", float, double) {
  using S = TestType;
  auto enc = eccentric_encounter<S>();
  enc.e = S(0.005);
  const auto res = cw::design_cam(enc, vehicle<S>(), options<S>());
  REQUIRE(res.ok());
  CHECK(res.value.model == cw::CamModel::kCw);
}

TEMPLATE_TEST_CASE("cam_trade: each entry is design_cam at that lead time", "[cam]", float, double) {
  using S = TestType;
  const auto enc = eccentric_encounter<S>();
  const auto opt = options<S>();
  const S leads[3] = {S(700), S(1800), S(3500)};
  cw::CamPlan<S> plans[3];
  const cw::Error err = cw::cam_trade(enc, vehicle<S>(), leads, 3, plans, opt);
  REQUIRE(err.ok());
  for (int i = 0; i < 3; ++i) {
    auto o = opt;
    o.lead_min = o.lead_max = leads[i];
    const auto one = cw::design_cam(enc, vehicle<S>(), o);
    REQUIRE(one.ok());
    CHECK(plans[i].propellant == one.value.propellant);
    CHECK(plans[i].start_before_tca == one.value.start_before_tca);
  }
  CHECK(plans[2].propellant < plans[0].propellant);  // earlier is cheaper
  const S bad[1] = {S(30)};
  const cw::Error e2 = cw::cam_trade(enc, vehicle<S>(), bad, 1, plans, opt);
  CHECK(std::string(e2.message).rfind("lead_times:", 0) == 0);
}

TEMPLATE_TEST_CASE("impulsive limit: an HBR beyond reach gives the budget-limited impulse", "[cam]",
                   float, double) {
  using S = TestType;
  for (double hbr : {1e4, 1e300}) {  // 10^4 km: beyond the ~1e3 km the budget reaches
    const auto enc = eccentric_encounter<S>(sizeof(S) == 4 && hbr > 1e30 ? 1e30 : hbr);
    const auto res = cw::design_cam(enc, vehicle<S>(), options<S>());
    REQUIRE(res.ok());
    const cw::CamImpulse<S>& i = res.value.impulsive;
    CHECK_FALSE(res.value.feasible);
    CHECK_FALSE(i.feasible);
    const double dv_max = 2.2 * std::log(1000.0 / 900.0);
    CHECK(double(i.delta_v) == Approx(dv_max).epsilon(1e-6));
    CHECK(std::isfinite(double(i.miss_after)));
    CHECK(std::isfinite(double(i.pc_after)));
    CHECK(double(i.propellant) == Approx(100.0).epsilon(1e-6));
  }
}
