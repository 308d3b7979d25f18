// Finite linear-mass burn about an eccentric chief (cw/eccentric_burn.hpp): against a long-double
// RK4 integration of the linearized elliptic equations of motion with the falling mass (the chief's
// true anomaly integrated along, dnu/dt = h / r^2: independent of the STM and of Kepler's
// equation), and against the CW closed form (cw/linear_mass.hpp) at e = 0.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cw/eccentric_burn.hpp"
#include "cw/linear_mass.hpp"
#include "cw/stm.hpp"

namespace {

using LD = long double;
using State = Eigen::Matrix<LD, 7, 1>;  // [x, y, z, vx, vy, vz, nu]

constexpr double kN = 1.1e-3;  // rad/s

/// d/dt of the relative state about a Keplerian chief (cw/yamanaka_ankersen.hpp's equations of
/// motion) plus the thrust acceleration a, and of the chief's true anomaly.
State rhs(const State& s, LD n, LD e, const Eigen::Matrix<LD, 3, 1>& a) {
  const LD ome2 = (1.0L - e) * (1.0L + e);
  const LD k2 = n / (ome2 * std::sqrt(ome2));
  const LD rho = 1.0L + e * std::cos(s(6));
  const LD w = k2 * rho * rho;
  const LD wdot = -2.0L * k2 * k2 * rho * rho * rho * e * std::sin(s(6));
  const LD q = rho / ome2;
  const LD mu_r3 = n * n * q * q * q;
  State d;
  d(0) = s(3);
  d(1) = s(4);
  d(2) = s(5);
  d(3) = (w * w + 2.0L * mu_r3) * s(0) + wdot * s(1) + 2.0L * w * s(4) + a(0);
  d(4) = -wdot * s(0) + (w * w - mu_r3) * s(1) - 2.0L * w * s(3) + a(1);
  d(5) = -mu_r3 * s(2) + a(2);
  d(6) = w;
  return d;
}

/// RK4 from tau0 to tau1 in `steps` steps; thrust ve mdot / (m0 - mdot tau) when `thrust`.
State rk4(State s, LD n, LD e, LD tau0, LD tau1, int steps, bool thrust, LD m0, LD mdot,
          const Eigen::Matrix<LD, 3, 1>& ve) {
  const LD h = (tau1 - tau0) / steps;
  auto acc = [&](LD tau) -> Eigen::Matrix<LD, 3, 1> {
    if (!thrust) return Eigen::Matrix<LD, 3, 1>::Zero();
    return ve * (mdot / (m0 - mdot * tau));
  };
  for (int i = 0; i < steps; ++i) {
    const LD t = tau0 + h * i;
    const State k1 = rhs(s, n, e, acc(t));
    const State k2 = rhs(s + 0.5L * h * k1, n, e, acc(t + 0.5L * h));
    const State k3 = rhs(s + 0.5L * h * k2, n, e, acc(t + 0.5L * h));
    const State k4 = rhs(s + h * k3, n, e, acc(t + h));
    s += h / 6.0L * (k1 + 2.0L * k2 + 2.0L * k3 + k4);
  }
  return s;
}

/// M(t) (6x3) by RK4, column by column (steps of 1e-4 rad of mean phase: the reference's own
/// error is ~5e-14, measured by halving the step, which scales it by 16 as RK4's h^4 does).
Eigen::Matrix<LD, 6, 3> rk4_response(LD n, LD e, LD nu0, LD d, LD m0, LD mdot, LD t) {
  Eigen::Matrix<LD, 6, 3> m;
  for (int c = 0; c < 3; ++c) {
    Eigen::Matrix<LD, 3, 1> ve = Eigen::Matrix<LD, 3, 1>::Zero();
    ve(c) = 1.0L;
    State s = State::Zero();
    s(6) = nu0;
    const LD burn_end = std::min(d, t);
    s = rk4(s, n, e, 0.0L, burn_end, std::max(8, int(n * burn_end / 1e-4L)), true, m0, mdot, ve);
    if (t > burn_end) {
      s = rk4(s, n, e, burn_end, t, std::max(8, int(n * (t - burn_end) / 1e-4L)), false, m0, mdot, ve);
    }
    m.col(c) = s.head<6>();
  }
  return m;
}

/// Largest entry error in scaled units (position rows times n), over the largest scaled entry.
template <typename A, typename B>
double scaled_err(const A& a, const B& b, double n) {
  Eigen::Matrix<double, 6, 3> d = a.template cast<double>() - b.template cast<double>();
  Eigen::Matrix<double, 6, 3> r = b.template cast<double>();
  d.topRows<3>() *= n;
  r.topRows<3>() *= n;
  return d.cwiseAbs().maxCoeff() / r.cwiseAbs().maxCoeff();
}

}  // namespace

TEMPLATE_TEST_CASE("eccentric burn: the Duhamel integral against the integrated ODE", "[eccentric_burn]",
                   float, double) {
  using S = TestType;
  const double m0 = 1000.0, mdot = 0.2;
  double worst = 0.0;
  for (double e : {0.05, 0.2, 0.7}) {
    for (double nu0 : {2.0, -2.5}) {
      for (double d : {120.0, 1500.0}) {
        for (double coast : {0.0, 3000.0}) {
          const double t = d + coast;
          const auto m = cw::eccentric_burn_response<S>(S(t), cw::MeanMotion<S>(S(kN)), S(e), S(nu0),
                                                        S(d), S(m0), S(mdot));
          REQUIRE(m.ok());
          const auto ref = rk4_response(kN, e, nu0, d, m0, mdot, t);
          worst = std::max(worst, scaled_err(m.value, ref, kN));
        }
      }
    }
  }
  std::printf("eccentric burn vs RK4 (%s): %.3g\n", sizeof(S) == 8 ? "double" : "float", worst);
  // measured: 5.3e-14 in double (the RK4 reference's own error at 1e-4 rad steps is below it),
  // 1.2e-7 in float (the double result rounded)
  CHECK(worst < (sizeof(S) == 8 ? 2e-13 : 3e-7));
}

TEMPLATE_TEST_CASE("eccentric burn: e = 0 is the CW closed form", "[eccentric_burn]", float, double) {
  using S = TestType;
  double worst = 0.0;
  for (double d : {10.0, 300.0, 2000.0}) {
    for (double coast : {0.0, 800.0, 5000.0}) {
      for (double mdot : {0.01, 0.3}) {
        const double m0 = 900.0, t = d + coast;
        const auto m = cw::eccentric_burn_response<S>(S(t), cw::MeanMotion<S>(S(kN)), S(0), S(0.7),
                                                      S(d), S(m0), S(mdot));
        REQUIRE(m.ok());
        Eigen::Matrix<double, 6, 3> ref;
        for (int c = 0; c < 3; ++c) {
          const cw::Vec3<double> ve = cw::Vec3<double>::Unit(c);
          const cw::Vec6<double> xp = cw::linear_mass_propagate<double>(
              cw::Vec6<double>::Zero(), d, cw::MeanMotion<double>(kN), m0, mdot, ve);
          ref.col(c) = cw::propagate<double>(xp, coast, cw::MeanMotion<double>(kN));
        }
        worst = std::max(worst, scaled_err(m.value, ref, kN));
      }
    }
  }
  std::printf("eccentric burn at e = 0 vs CW closed form (%s): %.3g\n",
              sizeof(S) == 8 ? "double" : "float", worst);
  // measured: 6.1e-16 in double, 9.5e-8 in float
  CHECK(worst < (sizeof(S) == 8 ? 3e-15 : 3e-7));
}

TEST_CASE("eccentric burn: mid-burn evaluation and the propagated state", "[eccentric_burn]") {
  const double e = 0.3, nu0 = 1.0, d = 800.0, m0 = 500.0, mdot = 0.3, t = 400.0;
  const auto m = cw::eccentric_burn_response<double>(t, cw::MeanMotion<double>(kN), e, nu0, d, m0, mdot);
  REQUIRE(m.ok());
  const auto cut = cw::eccentric_burn_response<double>(t, cw::MeanMotion<double>(kN), e, nu0, t, m0, mdot);
  REQUIRE(cut.ok());
  CHECK(scaled_err(m.value, cut.value, kN) == 0.0);  // the burn is cut at t: the same integral
  const cw::Vec6<double> x0 = (cw::Vec6<double>() << 0.3, -1.0, 0.2, 1e-4, 2e-4, -3e-4).finished();
  const cw::Vec3<double> ve(0.5, -1.5, 1.0);
  const auto x = cw::eccentric_linear_mass_propagate<double>(x0, 2000.0, cw::MeanMotion<double>(kN), e,
                                                           nu0, d, m0, mdot, ve);
  REQUIRE(x.ok());
  // Reference: RK4 of the same ODE with the initial state.
  State s = State::Zero();
  s.head<6>() = x0.cast<LD>();
  s(6) = nu0;
  s = rk4(s, kN, e, 0.0L, d, 20000, true, m0, mdot, ve.cast<LD>());
  s = rk4(s, kN, e, d, 2000.0L, 20000, false, m0, mdot, ve.cast<LD>());
  const double err = (x.value - s.head<6>().cast<double>()).head<3>().norm() / x.value.head<3>().norm();
  std::printf("eccentric propagate vs RK4: %.3g\n", err);
  CHECK(err < 1e-14);  // measured 3.6e-16
}

TEST_CASE("eccentric burn: bad input names the parameter", "[eccentric_burn]") {
  const cw::MeanMotion<double> n(kN);
  CHECK(std::string(cw::eccentric_burn_response<double>(-1.0, n, 0.1, 0.0, 10.0, 100.0, 1.0).message).rfind("t:", 0) == 0);
  CHECK(std::string(cw::eccentric_burn_response<double>(10.0, n, 1.0, 0.0, 10.0, 100.0, 1.0).message).rfind("e:", 0) == 0);
  CHECK(std::string(cw::eccentric_burn_response<double>(10.0, n, 0.1, 0.0, -1.0, 100.0, 1.0).message).rfind("duration:", 0) == 0);
  CHECK(std::string(cw::eccentric_burn_response<double>(10.0, n, 0.1, 0.0, 100.0, 100.0, 1.0).message).rfind("mdot:", 0) == 0);
  CHECK(std::string(cw::eccentric_burn_response<double>(10.0, n, 0.1, 0.0, 10.0, 0.0, 1.0).message).rfind("m0:", 0) == 0);
}
