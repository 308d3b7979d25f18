// Tests for cw/collision_probability_3d.hpp under its three models: Yamanaka-Ankersen at e = 0 and
// Schweighart-Sedwick at J2 = 0 reduce to CW (the entry rate to rounding, the integral to its
// quadrature error), and about an eccentric chief the Yamanaka-Ankersen 3D Pc lies in the
// interval of the Yamanaka-Ankersen Monte Carlo (cw/monte_carlo_eccentric.hpp), a different method
// (samples, branch and bound on the paths) on the same model.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "cw/binomial_interval.hpp"
#include "cw/collision_probability_3d.hpp"
#include "cw/monte_carlo_eccentric.hpp"
#include "cw/orbit.hpp"
#include "cw/schweighart_sedwick.hpp"

namespace {

// A slow pass (1 m/s) whose 2D Pc is off (tests/cw/test_monte_carlo.cpp): 50/100/40 m, 0.1 m/s.
template <typename S>
cw::Mat6<S> slow_covariance() {
  cw::Mat6<S> p = cw::Mat6<S>::Zero();
  p.diagonal() << S(0.0025), S(0.01), S(0.0016), S(1e-8), S(1e-8), S(1e-8);
  p(0, 1) = p(1, 0) = S(0.3 * 0.05 * 0.1);
  return p;
}

template <typename S>
cw::Vec6<S> slow_state() {
  cw::Vec6<S> x0;
  x0 << S(0.03), S(0), S(0.01), S(0), S(0.001), S(0);
  return x0;
}

// Tolerance of the time integral: 1e-4 is far inside what the checks resolve (their quadrature
// error estimates, a Monte Carlo interval of +- 4 %) and keeps the sanitizer leg short.
template <typename S>
S rtol_of() {
  return S(1e-4);
}

}  // namespace

TEMPLATE_TEST_CASE("3D Pc: Yamanaka-Ankersen at e = 0 and Schweighart-Sedwick at J2 = 0 are CW",
                   "[pc3d]", float, double) {
  using S = TestType;
  const auto ss = cw::make_schweighart_sedwick(S(7000), S(0.9), S(0));
  REQUIRE(ss.ok());
  const cw::MeanMotion<S> n(ss.value.n);
  const cw::EccentricChief<S> circle{n.value, S(0), S(0.4)};
  const cw::Vec6<S> x0 = slow_state<S>();
  const cw::Mat6<S> p = slow_covariance<S>();
  const S hbr = S(0.02), t0 = S(-1500), t1 = S(1500);

  // The integrand: the entry rate of the propagated Gaussian, at times across the window.
  const cw::detail::SphereNodes rule = cw::detail::sphere_nodes();
  for (const S t : {S(-1500), S(-400), S(-3), S(0.5), S(60), S(1200)}) {
    const S rate_cw = cw::detail::entry_rate(
        cw::detail::gaussian_at(cw::detail::model_stm(t, n), x0, p), rule, hbr);
    const S rate_ya = cw::detail::entry_rate(
        cw::detail::gaussian_at(cw::detail::model_stm(t, circle), x0, p), rule, hbr);
    const S rate_ss = cw::detail::entry_rate(
        cw::detail::gaussian_at(cw::detail::model_stm(t, ss.value), x0, p), rule, hbr);
    INFO("t = " << t << ": CW " << rate_cw << ", YA " << rate_ya << ", SS " << rate_ss);
    const S tol = std::is_same_v<S, float> ? S(2e-4) : S(1e-9);
    CHECK(std::abs(rate_ya - rate_cw) <= tol * rate_cw);
    CHECK(std::abs(rate_ss - rate_cw) <= tol * rate_cw);
  }

  const auto pc_cw = cw::collision_probability_3d(x0, p, t0, t1, n, hbr, rtol_of<S>());
  const auto pc_ya = cw::collision_probability_3d(x0, p, t0, t1, circle, hbr, rtol_of<S>());
  const auto pc_ss = cw::collision_probability_3d(x0, p, t0, t1, ss.value, hbr, rtol_of<S>());
  REQUIRE(pc_cw.ok());
  REQUIRE(pc_ya.ok());
  REQUIRE(pc_ss.ok());
  INFO("nc: CW " << pc_cw.value.nc << " (error " << pc_cw.value.error << "), YA " << pc_ya.value.nc
                 << ", SS " << pc_ss.value.nc);
  CHECK(pc_cw.value.converged);
  CHECK(pc_ya.value.converged);
  CHECK(pc_ss.value.converged);
  // Different partitions (the YA closest approach is sampled, not certified): the integrals agree
  // to their quadrature error estimates.
  const S err = pc_cw.value.error + pc_ya.value.error;
  CHECK(std::abs(pc_ya.value.entries - pc_cw.value.entries) <= err);
  CHECK(std::abs(pc_ss.value.entries - pc_cw.value.entries) <= pc_cw.value.error + pc_ss.value.error);
  CHECK(pc_ya.value.initial == Approx(pc_cw.value.initial).epsilon(rtol_of<S>()));
  CHECK(pc_cw.value.nc == pc_cw.value.initial + pc_cw.value.entries);
}

TEMPLATE_TEST_CASE("3D Pc about an eccentric chief lies in the Yamanaka-Ankersen Monte Carlo interval",
                   "[pc3d]", float, double) {
  using S = TestType;
  // Chief: a = 25000 km, e = 0.7, at perigee (7500 km, angular rate 7.9 n); the slow pass above.
  // Measured (double): YA 3D 0.06665, YA Monte Carlo 0.06715 [0.06457, 0.06979], CW 3D 0.07466.
  const cw::MeanMotion<S> n(cw::mean_motion(S(25000)).value);
  const S e = S(0.7), nu0 = S(0);
  const cw::Vec6<S> x0 = slow_state<S>();
  const cw::Mat6<S> p = slow_covariance<S>();
  const S hbr = S(0.02), t0 = S(-1500), t1 = S(1500);
  const auto pc3 = cw::collision_probability_3d(x0, p, t0, t1, cw::EccentricChief<S>{n.value, e, nu0},
                                                hbr, rtol_of<S>());
  REQUIRE(pc3.ok());
  CHECK(pc3.value.converged);
  const auto enc = cw::eccentric_monte_carlo_encounter(x0, p, t0, t1, n, e, nu0, hbr);
  REQUIRE(enc.ok());
  const auto count = cw::monte_carlo_count(enc.value, 7u, 0u, 100000u, 0u);
  REQUIRE(count.ok());
  const auto ci = cw::clopper_pearson(count.value.hits, count.value.samples, 0.999).value;
  const auto pc_cw = cw::collision_probability_3d(x0, p, t0, t1, n, hbr, rtol_of<S>());
  REQUIRE(pc_cw.ok());
  INFO("3D " << pc3.value.pc << " (CW " << pc_cw.value.pc << "), Monte Carlo " << count.value.hits << " / " << count.value.samples
             << " [" << ci.low << ", " << ci.high << "]");
  CHECK(S(ci.low) <= pc3.value.pc);
  CHECK(pc3.value.pc <= S(ci.high));
  // ... and CW about a circle of the same mean motion is a different encounter.
  CHECK(!(S(ci.low) <= pc_cw.value.pc && pc_cw.value.pc <= S(ci.high)));
}

TEMPLATE_TEST_CASE("3D Pc: bad eccentric chiefs are refused with the parameter named", "[pc3d]",
                   float, double) {
  using S = TestType;
  const cw::Vec6<S> x0 = slow_state<S>();
  const cw::Mat6<S> p = slow_covariance<S>();
  const S n = cw::mean_motion(S(7000)).value;
  const auto bad_e = cw::collision_probability_3d(x0, p, S(-10), S(10),
                                                  cw::EccentricChief<S>{n, S(1), S(0)}, S(0.02));
  REQUIRE(!bad_e.ok());
  CHECK(std::string(bad_e.message).rfind("e:", 0) == 0);
  const auto bad_n = cw::collision_probability_3d(x0, p, S(-10), S(10),
                                                  cw::EccentricChief<S>{S(-1), S(0.1), S(0)}, S(0.02));
  REQUIRE(!bad_n.ok());
  CHECK(std::string(bad_n.message).rfind("n:", 0) == 0);
  cw::Vec6<S> nan_x = x0;
  nan_x(1) = std::numeric_limits<S>::quiet_NaN();
  const auto bad_x = cw::collision_probability_3d(nan_x, p, S(-10), S(10),
                                                  cw::EccentricChief<S>{n, S(0.1), S(0)}, S(0.02));
  REQUIRE(!bad_x.ok());
  CHECK(std::string(bad_x.message).rfind("x0:", 0) == 0);
}
