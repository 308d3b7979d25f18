#include <catch2/catch.hpp>

#include <random>

#include "cw/orbit.hpp"
#include "cw/uncertainty.hpp"
#include "test_support.hpp"

TEST_CASE("homework part D: worst-case miss after one period", "[uncertainty][homework]") {
  const double n = cw::mean_motion_from_period(6000.0).value;
  const cw::Vec3<double> dr(1e-3, 1e-3, 1e-3), dv(1e-5, 1e-5, 1e-5);
  const cw::Vec3<double> miss = cw::worst_case_miss<double>(dr, dv, 6000.0, cw::MeanMotion<double>(n));
  CHECK(miss(0) == Approx(0.001).epsilon(1e-12));
  CHECK(miss(1) == Approx(0.218699).margin(5e-7));
  // exactly: 12 pi dx + dy + 6 pi dvy / n  (homework eq. (38) at n t = 2 pi)
  CHECK(miss(1) == Approx(12 * cw::kPi * 1e-3 + 1e-3 + 6 * cw::kPi * 1e-5 / n).epsilon(1e-13));
  CHECK(miss(2) == Approx(0.001).epsilon(1e-12));
}

TEMPLATE_TEST_CASE("worst case bounds every error inside the box and is attained", "[uncertainty]",
                   float, double) {
  using S = TestType;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const S n = S(1.1e-3), t = S(4321);
  const cw::Vec3<S> dr(S(1e-3), S(2e-3), S(3e-3)), dv(S(1e-5), S(2e-5), S(5e-6));
  const cw::Vec6<S> bound = cw::worst_case_deviation<S>(dr, dv, t, cw::MeanMotion<S>(n));
  const cw::Mat6<S> phi = cw::stm<S>(t, cw::MeanMotion<S>(n));
  for (int k = 0; k < 1000; ++k) {
    cw::Vec6<S> e;
    for (int i = 0; i < 3; ++i) e(i) = S(u(rng)) * dr(i), e(i + 3) = S(u(rng)) * dv(i);
    CHECK(((phi * e).cwiseAbs() - bound).maxCoeff() <= S(1e-6) * bound.maxCoeff());
  }
  // attained at the vertex with the signs of row 1
  cw::Vec6<S> vertex;
  for (int i = 0; i < 3; ++i) {
    vertex(i) = (phi(1, i) >= 0 ? S(1) : S(-1)) * dr(i);
    vertex(i + 3) = (phi(1, i + 3) >= 0 ? S(1) : S(-1)) * dv(i);
  }
  CHECK((phi * vertex)(1) == Approx(bound(1)).epsilon(sizeof(S) == 4 ? 1e-6 : 1e-14));
}

TEMPLATE_TEST_CASE("covariance propagation equals propagating a square-root factor",
                   "[uncertainty]", float, double) {
  using S = TestType;
  std::mt19937 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  const S n = S(1.1e-3);
  cw::Mat6<double> l = cw::Mat6<double>::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j <= i; ++j) l(i, j) = g(rng) * (i < 3 ? 1e-3 : 1e-6);
  const cw::Mat6<S> p0 = (l * l.transpose()).cast<S>();
  for (S t : {S(-3000), S(10), S(5000)}) {
    const cw::Mat6<S> p = cw::propagate_covariance<S>(p0, t, cw::MeanMotion<S>(n));
    cw::Mat6<double> ref = cw::Mat6<double>::Zero();
    const auto phi = cw_test::cw_expm(static_cast<long double>(n), static_cast<long double>(t)).template cast<double>().eval();
    for (int j = 0; j < 6; ++j) {
      const cw::Vec6<double> col = phi * l.col(j);
      ref += col * col.transpose();
    }
    CHECK(cw_test::rel_err(p, ref) <= (sizeof(S) == 4 ? 1e-5 : 1e-13));
    CHECK((p - p.transpose()).norm() <= S(1e-6) * p.norm());
  }
}
