// Kepler's equation: residuals evaluated in long double (an independent evaluation of
// E - e sin E - M), round trips, revolutions, the e -> 1 / M -> 0 corner and input checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "cw/kepler.hpp"
#include "test_support.hpp"

namespace {

/// Error of E in units of ulp(E): |E - e sin E - M| / (1 - e cos E), all in long double, the
/// residual as (1 - e) E + e (E - sin E) - M (the plain form cancels for e -> 1, E -> 0).
template <typename S>
double kepler_error_ulps(S ecc, S e, S m) {
  const long double el = ecc, ee = e, ml = m;
  const long double f = (1.0L - ee) * el + ee * cw::detail::x_minus_sin(el) - ml;
  const long double fp = 1.0L - ee * std::cos(el);
  const long double err = std::fabs(f / fp);
  const long double ulp = std::numeric_limits<S>::epsilon() * std::max(std::fabs(el), 1e-300L);
  return static_cast<double>(err / ulp);
}

}  // namespace

TEMPLATE_TEST_CASE("kepler: solver error in ulps over e and M", "[kepler]", float, double) {
  using S = TestType;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> um(-20.0, 20.0);
  double worst = 0.0;
  for (double e : {0.0, 1e-8, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999999}) {
    for (int i = 0; i < 2000; ++i) {
      const S m = S(um(rng));
      const S reduced = std::remainder(m, S(2 * cw::kPi));
      const auto r = cw::eccentric_from_mean(reduced, S(e));
      REQUIRE(r.ok());
      worst = std::max(worst, kepler_error_ulps<S>(r.value, S(e), reduced));
      // revolutions are added back: E(M) - E(M_reduced) = M - M_reduced to rounding
      const S full = cw::eccentric_from_mean(m, S(e)).value;
      CHECK(std::fabs((full - r.value) - (m - reduced)) <= 4 * std::numeric_limits<S>::epsilon() * std::fabs(m));
    }
  }
  cw_test::report<S>("kepler |dE| / ulp(E), random M", worst);
  CHECK(worst <= 4.0);  // measured 1.3 (double), 1.1 (float)
}

TEMPLATE_TEST_CASE("kepler: tiny M near e = 1 keeps relative precision", "[kepler]", float, double) {
  using S = TestType;
  double worst = 0.0;
  for (double e : {0.5, 0.9, 0.999, 0.999999}) {
    for (double m = 1e-30; m < 1.0; m *= 7.3) {
      if (S(m) == S(0)) continue;
      const auto r = cw::eccentric_from_mean(S(m), S(e));
      REQUIRE(r.ok());
      worst = std::max(worst, kepler_error_ulps<S>(r.value, S(e), S(m)));
      const auto neg = cw::eccentric_from_mean(S(-m), S(e));
      CHECK(neg.value == -r.value);  // odd symmetry is exact
    }
  }
  cw_test::report<S>("kepler |dE| / ulp(E), tiny M", worst);
  CHECK(worst <= 4.0);  // measured 0.86 (double), 0.56 (float)
}

TEMPLATE_TEST_CASE("kepler: round trips and revolutions", "[kepler]", float, double) {
  using S = TestType;
  const double tol = sizeof(S) == 4 ? 2e-5 : 4e-14;
  double worst = 0.0;
  for (double e : {0.0, 0.1, 0.5, 0.7, 0.95}) {
    for (double nu = -25.0; nu <= 25.0; nu += 0.37) {
      const S m = cw::mean_from_true(S(nu), S(e)).value;
      const S back = cw::true_from_mean(m, S(e)).value;
      worst = std::max(worst, std::fabs(double(back) - nu) / std::max(1.0, std::fabs(nu)));
      // nu and M agree on revolutions and periapsis/apoapsis: same k with |x - 2 pi k| <= pi
      CHECK(std::remainder(double(m), 2 * cw::kPi) * std::remainder(nu, 2 * cw::kPi) >= -1e-6);
    }
  }
  cw_test::report<S>("kepler nu -> M -> nu round trip", worst);
  CHECK(worst <= tol);  // measured 1.2e-14 (double), 8.9e-6 (float): conditioning dnu/dM ~ 125 at e = 0.95
  // monotone along the orbit, through periapsis and apoapsis
  S prev = cw::true_anomaly_at(S(0), cw::MeanMotion(S(1e-3)), S(0.7), S(-3)).value;
  for (int i = 1; i <= 400; ++i) {
    const S nu = cw::true_anomaly_at(S(i * 50), cw::MeanMotion(S(1e-3)), S(0.7), S(-3)).value;
    CHECK(nu > prev);
    prev = nu;
  }
}

TEMPLATE_TEST_CASE("kepler: true anomaly at time t against known values", "[kepler]", float, double) {
  using S = TestType;
  const double tol = sizeof(S) == 4 ? 1e-5 : 1e-13;
  // Half a period from periapsis is apoapsis; a full period adds exactly 2 pi.
  const S n = S(1.1e-3);
  const S half = S(cw::kPi) / n;
  CHECK(std::fabs(double(cw::true_anomaly_at(half, cw::MeanMotion(n), S(0.6), S(0)).value) - cw::kPi) <= tol * 4);
  const S nu0 = S(1.2);
  CHECK(std::fabs(double(cw::true_anomaly_at(S(2) * half, cw::MeanMotion(n), S(0.6), nu0).value) - (1.2 + 2 * cw::kPi)) <=
        tol * 8);
  // Vallado example 2-1: M = 235.4 deg, e = 0.4 -> E = 220.512074767522 deg
  const double deg = cw::kPi / 180.0;
  const S ecc = cw::eccentric_from_mean(S(235.4 * deg - 2 * cw::kPi), S(0.4)).value;
  CHECK(std::fabs(double(ecc) + 2 * cw::kPi - 220.512074767522 * deg) <= tol * 10);
}

TEST_CASE("kepler: bad input names the parameter", "[kepler]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::strcmp(cw::eccentric_from_mean(1.0, 1.0).message,
                    "e: eccentricity must be finite and in [0, 1)") == 0);
  CHECK(!cw::eccentric_from_mean(1.0, -0.1).ok());
  CHECK(!cw::eccentric_from_mean(1.0, nan).ok());
  CHECK(std::strcmp(cw::eccentric_from_mean(nan, 0.1).message, "M: mean anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::true_from_mean(std::numeric_limits<double>::infinity(), 0.1).message, "M: mean anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::mean_from_true(nan, 0.1).message, "nu: true anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::true_from_eccentric(nan, 0.1).message, "E: eccentric anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::true_anomaly_at(1.0, cw::MeanMotion(0.0), 0.1, 0.0).message,
                    "n: mean motion must be finite and > 0 (rad/s)") == 0);
  CHECK(std::strcmp(cw::true_anomaly_at(1.0, cw::MeanMotion(1e-3), 0.1, nan).message,
                    "nu0: true anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::true_anomaly_at(nan, cw::MeanMotion(1e-3), 0.1, 0.0).message, "t: time must be finite (s)") == 0);
}
