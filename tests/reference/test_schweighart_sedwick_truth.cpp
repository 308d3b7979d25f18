// Schweighart-Sedwick (cw/schweighart_sedwick.hpp) and CW against the J2 truth (Model::kZonal,
// CVODE, point mass + J2 for both objects in inertial space): the comparison of docs/j2_validity.md
// on one formation, as a test.
//
// Formation: tools/j2_validity.cpp's (B) at 400 km, i = 0 and 28.5 deg, d = 1 km: the chief on the
// SS reference orbit (speed a n c), the deputy at r0 = d (0.6, 0, 0.8) with the SS no-drift
// condition vy0 = -2 n c x0. The bounds are our measurements (docs/j2_validity.md, 400 km rows of
// table (B)), not the paper's: the text of Schweighart & Sedwick (2002) with its error figures was not
// available (docs/j2_validity.md, "Comparison with the paper"). The truth has the nonlinear terms
// and (at i != 0) the argument-of-latitude-dependent J2 terms that SS averages, so SS is not exact:
// at i = 0 its error is the quadratic nonlinearity (0.39 m per orbit at 1 km) against CW's linear
// J2 error (11 m); at 28.5 deg both drift and SS is ~1.7 times closer.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cw/reference_integrator.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/stm.hpp"

namespace {

struct ModelErrors {
  double cw_m[2], ss_m[2];  // position error (m) after 1 and 5 orbits
};

ModelErrors errors_against_truth(double altitude, double inclination_deg, double d) {
  const double a = cw::kEarthRadiusWgs84 + altitude, inc = inclination_deg * cw::kPi / 180.0;
  const auto model = cw::make_schweighart_sedwick<double>(a, inc).value;
  const double n = model.n, period = 2.0 * cw::kPi / n;
  cw::Vec6<double> x0;
  x0 << 0.6 * d, 0.0, 0.8 * d, 0.0, -2.0 * n * model.c * 0.6 * d, 0.0;
  const std::vector<double> times = {period, 5 * period};
  cw::reference::Options opt;
  opt.model = cw::reference::Model::kZonal;
  opt.radius = a;
  opt.inclination = inc;
  opt.chief_speed = a * n * model.c;
  opt.tol.rtol = 1e-12;
  const auto truth = cw::reference::integrate_reference(x0, 1.0, 0.0, times, n, nullptr, opt);
  REQUIRE(truth.ok());
  ModelErrors e{};
  for (std::size_t k = 0; k < times.size(); ++k) {
    const cw::Vec3<double> r = truth.value.states[k].head<3>();
    e.cw_m[k] = 1e3 * (cw::propagate(x0, times[k], cw::MeanMotion<double>(n)).head<3>() - r).norm();
    e.ss_m[k] = 1e3 * (cw::propagate(x0, times[k], model).head<3>() - r).norm();
  }
  return e;
}

}  // namespace

TEST_CASE("SS against the J2 truth: closer than CW on an SS-initialized formation", "[ss][zonal]") {
  // measured (docs/j2_validity.md (B), 400 km, 1 km): i = 0: SS 0.392 / 1.96 m, CW 11.2 / 56.1 m;
  // i = 28.5 deg: SS 9.66 / 48.3 m, CW 16.8 / 84.0 m (1 / 5 orbits)
  const ModelErrors eq = errors_against_truth(400.0, 0.0, 1.0);
  const ModelErrors inc = errors_against_truth(400.0, 28.5, 1.0);
  if (std::getenv("CW_TEST_REPORT"))
    std::printf("SS vs J2 truth, 1 km: i=0 SS %.3g/%.3g m CW %.3g/%.3g m; i=28.5 SS %.3g/%.3g m CW %.3g/%.3g m\n",
                eq.ss_m[0], eq.ss_m[1], eq.cw_m[0], eq.cw_m[1], inc.ss_m[0], inc.ss_m[1], inc.cw_m[0],
                inc.cw_m[1]);
  for (int k = 0; k < 2; ++k) {
    CHECK(eq.ss_m[k] <= 0.45 * (4 * k + 1));  // the quadratic nonlinearity, 0.39 m per orbit
    CHECK(eq.ss_m[k] <= eq.cw_m[k] / 20.0);
    CHECK(inc.ss_m[k] <= 11.0 * (4 * k + 1));
    CHECK(inc.ss_m[k] <= inc.cw_m[k] / 1.5);
  }
}
