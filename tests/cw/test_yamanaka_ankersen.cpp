// Yamanaka-Ankersen STM: against cw::stm at e = 0, continuity as e -> 0, the ODE it must solve
// (long-double central differences of the closed form against A(t) Phi, with A from the Keplerian
// chief: independent of the Tschauner-Hempel algebra), group and inverse properties, det = 1.
// The CVODE comparisons (1e-9 acceptance) are in tests/reference/test_eccentric_cvode.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "cw/stm.hpp"
#include "cw/yamanaka_ankersen.hpp"
#include "test_support.hpp"

namespace {

constexpr double kN = 1.1e-3;  // rad/s (LEO-like)

/// Largest entry error of D (a - b) D^-1 (velocities in units of n km), over the largest entry of
/// D b D^-1: entrywise error relative to the matrix scale.
template <typename A, typename B>
double scaled_err(const A& a, const B& b, double n) {
  const auto na = cw_test::nondim(a, n);
  const auto nb = cw_test::nondim(b, n);
  return (na - nb).cwiseAbs().maxCoeff() / nb.cwiseAbs().maxCoeff();
}

/// System matrix of the linearized eccentric relative motion at true anomaly nu (long double).
Eigen::Matrix<long double, 6, 6> system_matrix(long double n, long double e, long double nu) {
  const long double ome2 = (1.0L - e) * (1.0L + e);
  const long double k2 = n / (ome2 * std::sqrt(ome2));
  const long double rho = 1.0L + e * std::cos(nu);
  const long double w = k2 * rho * rho;                                    // h / r^2
  const long double wdot = -2.0L * k2 * k2 * rho * rho * rho * e * std::sin(nu);  // -2 h rdot / r^3
  const long double q = rho / ome2;
  const long double mu_r3 = n * n * q * q * q;  // mu / r^3 = n^2 (a / r)^3
  Eigen::Matrix<long double, 6, 6> a = Eigen::Matrix<long double, 6, 6>::Zero();
  a(0, 3) = a(1, 4) = a(2, 5) = 1.0L;
  a(3, 0) = w * w + 2.0L * mu_r3;
  a(3, 1) = wdot;
  a(3, 4) = 2.0L * w;
  a(4, 0) = -wdot;
  a(4, 1) = w * w - mu_r3;
  a(4, 3) = -2.0L * w;
  a(5, 2) = -mu_r3;
  return a;
}

}  // namespace

TEMPLATE_TEST_CASE("ya: e = 0 is the CW matrix", "[ya]", float, double) {
  using S = TestType;
  double worst = 0.0;
  for (double nt = 0.05; nt < 40.0; nt *= 1.37) {
    for (double nu0 : {0.0, 1.0, -2.5}) {
      const auto ya = cw::ya_stm<S>(S(nt / kN), cw::MeanMotion<S>(S(kN)), S(0), S(nu0));
      REQUIRE(ya.ok());
      const auto cw_phi = cw::stm<S>(S(nt / kN), cw::MeanMotion<S>(S(kN)));
      worst = std::max(worst, scaled_err(ya.value, cw_phi, kN));
    }
  }
  cw_test::report<S>("ya(e=0) vs cw::stm, entry / max entry", worst);
  CHECK(worst <= (sizeof(S) == 4 ? 5e-6 : 1e-14));  // measured 1.2e-6 (float), 2.3e-15 (double)
}

TEST_CASE("ya: continuous as e -> 0 (difference to CW is O(e))", "[ya]") {
  double worst = 0.0;
  for (double e : {1e-12, 1e-10, 1e-8, 1e-6, 1e-4}) {
    for (double nt = 0.3; nt < 30.0; nt *= 1.9) {
      const auto ya = cw::ya_stm(nt / kN, cw::MeanMotion(kN), e, 0.7).value;
      const double d = scaled_err(ya, cw::stm(nt / kN, cw::MeanMotion(kN)), kN);
      // first-order effect of e: bounded by ~10 e (measured ratio below); plus rounding 1e-15
      worst = std::max(worst, (d - 1e-15) / e);
    }
  }
  cw_test::report<double>("ya(e) - cw: max |dPhi| / e (scaled)", worst);
  CHECK(worst <= 10.0);  // measured 2.0 (the derivative of Phi in e, times the scale)
}

TEST_CASE("ya: closed form solves the eccentric linearized ODE (long double)", "[ya]") {
  using L = long double;
  double worst = 0.0;
  for (double e : {0.0, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9}) {
    for (double frac = 0.05; frac < 4.0; frac += 0.37) {
      const L n = kN, nu0 = 0.4L, t = L(frac * 2 * cw::kPi / kN);
      // step 1e-4 of the local angular rate w = k^2 rho^2 (43 n at periapsis for e = 0.9)
      const L nu_t = cw::detail::true_anomaly_at<L>(n, L(e), nu0, t);
      const L ome2 = (1.0L - L(e)) * (1.0L + L(e));
      const L rate = n / (ome2 * std::sqrt(ome2)) * std::pow(1.0L + L(e) * std::cos(nu_t), 2.0L);
      const L h = 1e-4L / rate;
      auto phi = [&](L tt) { return cw::detail::ya_stm<L>(n, L(e), nu0, tt); };
      // 4th-order central difference: error O((w h)^4) ~ 1e-14 relative, rounding 1e-19 / 1e-4 (halving h
      // drops the residual 16x: it is truncation, not a defect of the closed form)
      const Eigen::Matrix<L, 6, 6> dphi =
          (L(8) * (phi(t + h) - phi(t - h)) - (phi(t + 2 * h) - phi(t - 2 * h))) / (L(12) * h);
      const L nu = cw::detail::true_anomaly_at<L>(n, L(e), nu0, t);
      const Eigen::Matrix<L, 6, 6> rhs = system_matrix(n, L(e), nu) * phi(t);
      // compare in scaled units (time in 1/n): dPhi/d(nt)
      worst = std::max(worst, scaled_err((dphi / n).eval(), (rhs / n).eval(), kN));
    }
  }
  cw_test::report<long double>("ya dPhi/dt vs A(t) Phi (long double)", worst);
  CHECK(worst <= 1e-12);  // measured 1.1e-13 (finite-difference truncation at e = 0.9)
}

TEMPLATE_TEST_CASE("ya: group, inverse and det = 1", "[ya]", float, double) {
  using S = TestType;
  double worst_group = 0.0, worst_inverse = 0.0, worst_det = 0.0;
  for (double e : {0.0, 1e-8, 0.01, 0.1, 0.3, 0.5, 0.7}) {
    for (double nu0 : {0.0, 2.0, -1.3}) {
      for (double f1 : {0.17, 1.3, 4.6}) {
        const double t1 = f1 * 2 * cw::kPi / kN, t2 = t1 + 0.61 * 2 * cw::kPi / kN;
        const S nu1 = cw::detail::true_anomaly_at<S>(S(kN), S(e), S(nu0), S(t1));
        const auto p1 = cw::ya_stm<S>(S(t1), cw::MeanMotion<S>(S(kN)), S(e), S(nu0)).value;
        const auto p21 = cw::ya_stm<S>(S(t2 - t1), cw::MeanMotion<S>(S(kN)), S(e), nu1).value;
        const auto p2 = cw::ya_stm<S>(S(t2), cw::MeanMotion<S>(S(kN)), S(e), S(nu0)).value;
        worst_group = std::max(worst_group, scaled_err((p21 * p1).eval(), p2, kN));
        const auto back = cw::ya_stm<S>(S(-t1), cw::MeanMotion<S>(S(kN)), S(e), nu1).value;
        // |back| |p1| sets the rounding scale of the product (entries grow like 6 J)
        const double scale = cw_test::nondim(back, kN).cwiseAbs().maxCoeff() *
                             cw_test::nondim(p1, kN).cwiseAbs().maxCoeff();
        worst_inverse = std::max(
            worst_inverse, scaled_err((back * p1).eval(), cw::Mat6<S>::Identity().eval(), kN) / scale);
        worst_det = std::max(worst_det, std::fabs(double(cw_test::nondim(p1, kN).determinant()) - 1.0));
      }
    }
  }
  cw_test::report<S>("ya group property (scaled)", worst_group);
  cw_test::report<S>("ya inverse (scaled)", worst_inverse);
  cw_test::report<S>("ya |det - 1|", worst_det);
  const bool f = sizeof(S) == 4;
  CHECK(worst_group <= (f ? 1e-4 : 2e-13));    // measured 1.2e-5 (float), 2.2e-14 (double)
  CHECK(worst_inverse <= (f ? 5e-6 : 3e-14));  // measured 5.9e-7 (float), 3.1e-15 (double)
  CHECK(worst_det <= (f ? 2e-3 : 4e-12));      // measured 4.4e-4 (float), 8.5e-13 (double)
}

TEST_CASE("ya: many orbits stay consistent (group property over 100 revolutions)", "[ya]") {
  double worst = 0.0;
  for (double e : {0.0, 0.1, 0.7}) {
    const double period = 2 * cw::kPi / kN;
    const double t1 = 99.3 * period, t2 = 100.1 * period;
    const double nu1 = cw::detail::true_anomaly_at(kN, e, 0.2, t1);
    const auto p = (cw::ya_stm(t2 - t1, cw::MeanMotion(kN), e, nu1).value * cw::ya_stm(t1, cw::MeanMotion(kN), e, 0.2).value).eval();
    worst = std::max(worst, scaled_err(p, cw::ya_stm(t2, cw::MeanMotion(kN), e, 0.2).value, kN));
  }
  cw_test::report<double>("ya group property at 100 revolutions", worst);
  CHECK(worst <= 1e-11);  // measured 1.1e-12 (the along-track drift grows like J)
}

TEST_CASE("ya: bad input names the parameter", "[ya]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::strcmp(cw::ya_stm(1.0, cw::MeanMotion(-1.0), 0.1, 0.0).message, "n: mean motion must be finite and > 0 (rad/s)") == 0);
  CHECK(std::strcmp(cw::ya_stm(1.0, cw::MeanMotion(1e-3), 1.0, 0.0).message, "e: eccentricity must be finite and in [0, 1)") == 0);
  CHECK(std::strcmp(cw::ya_stm(1.0, cw::MeanMotion(1e-3), 0.1, nan).message, "nu0: true anomaly must be finite (rad)") == 0);
  CHECK(std::strcmp(cw::ya_stm(nan, cw::MeanMotion(1e-3), 0.1, 0.0).message, "t: time must be finite (s)") == 0);
  cw::Vec6<double> x = cw::Vec6<double>::Zero();
  x[3] = nan;
  CHECK(std::strcmp(cw::propagate_eccentric(x, 1.0, cw::MeanMotion(1e-3), 0.1, 0.0).message,
                    "x0: relative state must be finite") == 0);
  CHECK(cw::propagate_eccentric(cw::Vec6<double>::Ones().eval(), 0.0, cw::MeanMotion(1e-3), 0.1, 0.0).value.isApprox(
      cw::Vec6<double>::Ones()));
}

TEST_CASE("ya: float against double, e up to 0.7", "[ya]") {
  double worst = 0.0;
  for (double e : {0.0, 0.1, 0.5, 0.7}) {
    for (double nt = 0.1; nt < 20.0; nt *= 2.3) {
      const auto pf = cw::ya_stm<float>(float(nt / kN), cw::MeanMotion<float>(float(kN)), float(e), 0.6f).value;
      const auto pd = cw::ya_stm<double>(double(float(nt / kN)), cw::MeanMotion<double>(double(float(kN))), double(float(e)), double(0.6f)).value;
      worst = std::max(worst, scaled_err(pf, pd, kN));
    }
  }
  cw_test::report<float>("ya float vs double (same rounded inputs)", worst);
  CHECK(worst <= 2e-5);  // measured 3.0e-6
}

TEST_CASE("ya: tiny n t, small entries lose relative precision, states do not", "[ya]") {
  // Documented limit (file comment): Phi_rv ~ t is a difference of O(1) terms. Entrywise relative
  // error against cw::stm at e = 0 grows like eps / (n t); the propagated state stays at eps.
  double worst_entry = 0.0, worst_state = 0.0;
  cw::Vec6<double> x0;
  x0 << 1.0, -2.0, 0.5, 1e-3, -2e-3, 5e-4;
  for (double nt = 1e-8; nt < 1e-2; nt *= 10.0) {
    const auto ya = cw::ya_stm(nt / kN, cw::MeanMotion(kN), 0.0, 0.3).value;
    const auto cw_phi = cw::stm(nt / kN, cw::MeanMotion(kN));
    worst_entry = std::max(worst_entry, std::fabs(ya(0, 3) - cw_phi(0, 3)) / std::fabs(cw_phi(0, 3)) * nt);
    worst_state = std::max(worst_state, (ya * x0 - cw_phi * x0).norm() / (cw_phi * x0).norm());
  }
  cw_test::report<double>("ya tiny nt: |dPhi_rv| / |Phi_rv| * n t", worst_entry);
  cw_test::report<double>("ya tiny nt: state relative error", worst_state);
  CHECK(worst_entry <= 5e-16);  // measured 6.6e-17: relative error ~ 7e-17 / (n t)
  CHECK(worst_state <= 2e-15);  // measured 1.9e-16
}

TEST_CASE("ya: the initial true anomaly counts modulo 2 pi", "[ya]") {
  double worst = 0.0;
  for (double e : {0.1, 0.7}) {
    for (double t : {-5000.0, 300.0, 40000.0}) {
      const auto p = cw::ya_stm(t, cw::MeanMotion(kN), e, 1.1).value;
      const auto q = cw::ya_stm(t, cw::MeanMotion(kN), e, 1.1 + 2 * cw::kPi).value;
      const auto r = cw::ya_stm(t, cw::MeanMotion(kN), e, 1.1 - 6 * cw::kPi).value;
      worst = std::max({worst, scaled_err(q, p, kN), scaled_err(r, p, kN)});
    }
  }
  cw_test::report<double>("ya nu0 + 2 pi k", worst);
  CHECK(worst <= 1e-13);  // measured 1.9e-14 (nu0 rounding: 6 pi carries ulp(19) = 4e-15)
}
