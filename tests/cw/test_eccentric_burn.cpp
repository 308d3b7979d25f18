// Finite linear-mass burn about an eccentric chief (cw/eccentric_burn.hpp): against a long-double
// RK4 integration of the linearized elliptic equations of motion with the falling mass (the chief's
// true anomaly integrated along, dnu/dt = h / r^2: independent of the STM and of Kepler's
// equation), and against the CW closed form (cw/linear_mass.hpp) at e = 0.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cw/eccentric_burn.hpp"
#include "cw/linear_mass.hpp"
#include "cw/stm.hpp"

namespace {

using LD = long double;
constexpr double kN = 1.1e-3;  // rad/s

// The reference: d/dt of the relative state about a Keplerian chief (cw/yamanaka_ankersen.hpp's
// equations of motion) plus the thrust acceleration, and of the chief's true anomaly, nu' = h/r^2.

/// States [x, y, z, vx, vy, vz] side by side (up to three: one per thrust direction), with the
/// chief's true anomaly once (it does not depend on the state): each column's arithmetic is that
/// of its own 7-state RK4, the anomaly's terms evaluated once per stage for all of them.
using Columns = Eigen::Matrix<LD, 6, Eigen::Dynamic, 0, 6, 3>;
using Directions = Eigen::Matrix<LD, 3, Eigen::Dynamic, 0, 3, 3>;

struct Anomaly {
  LD w, wdot, mu_r3;  ///< nu' = w, its rate, mu / r^3
};

Anomaly anomaly_terms(LD nu, LD n, LD e) {
  const LD ome2 = (1.0L - e) * (1.0L + e);
  const LD k2 = n / (ome2 * std::sqrt(ome2));
  const LD rho = 1.0L + e * std::cos(nu);
  const LD w = k2 * rho * rho;
  const LD q = rho / ome2;
  return {w, -2.0L * k2 * k2 * rho * rho * rho * e * std::sin(nu), n * n * q * q * q};
}

/// d/dt of each column, with the thrust acceleration ve_c a (ve_c column c of `ve`).
Columns rhs_columns(const Columns& s, const Anomaly& k, const Directions& ve, LD a) {
  Columns d(6, s.cols());
  for (Eigen::Index c = 0; c < s.cols(); ++c) {
    d(0, c) = s(3, c);
    d(1, c) = s(4, c);
    d(2, c) = s(5, c);
    d(3, c) = (k.w * k.w + 2.0L * k.mu_r3) * s(0, c) + k.wdot * s(1, c) + 2.0L * k.w * s(4, c) +
              ve(0, c) * a;
    d(4, c) = -k.wdot * s(0, c) + (k.w * k.w - k.mu_r3) * s(1, c) - 2.0L * k.w * s(3, c) +
              ve(1, c) * a;
    d(5, c) = -k.mu_r3 * s(2, c) + ve(2, c) * a;
  }
  return d;
}

/// RK4 from tau0 to tau1 in `steps` steps of the columns and the anomaly nu; thrust acceleration
/// ve mdot / (m0 - mdot tau) when `thrust`.
void rk4(Columns& s, LD& nu, LD n, LD e, LD tau0, LD tau1, int steps, bool thrust, LD m0, LD mdot,
         const Directions& ve) {
  const LD h = (tau1 - tau0) / steps;
  auto acc = [&](LD tau) -> LD { return thrust ? mdot / (m0 - mdot * tau) : 0.0L; };
  for (int i = 0; i < steps; ++i) {
    const LD t = tau0 + h * i;
    const Anomaly a1 = anomaly_terms(nu, n, e);
    const Columns k1 = rhs_columns(s, a1, ve, acc(t));
    const Anomaly a2 = anomaly_terms(nu + 0.5L * h * a1.w, n, e);
    const Columns k2 = rhs_columns(s + 0.5L * h * k1, a2, ve, acc(t + 0.5L * h));
    const Anomaly a3 = anomaly_terms(nu + 0.5L * h * a2.w, n, e);
    const Columns k3 = rhs_columns(s + 0.5L * h * k2, a3, ve, acc(t + 0.5L * h));
    const Anomaly a4 = anomaly_terms(nu + h * a3.w, n, e);
    const Columns k4 = rhs_columns(s + h * k3, a4, ve, acc(t + h));
    s += h / 6.0L * (k1 + 2.0L * k2 + 2.0L * k3 + k4);
    nu += h / 6.0L * (a1.w + 2.0L * a2.w + 2.0L * a3.w + a4.w);
  }
}

/// M(t) (6x3, the response to a unit ve along each axis) by RK4 at t = d + coast for each coast
/// (steps of 1e-4 rad of mean phase: the reference's own error is ~5e-14, measured by halving the
/// step, which scales it by 16 as RK4's h^4 does). The burn is integrated once for all coasts.
std::vector<Columns> rk4_responses(LD n, LD e, LD nu0, LD d, LD m0, LD mdot,
                                   const std::vector<LD>& coasts) {
  const Directions axes = Eigen::Matrix<LD, 3, 3>::Identity();
  Columns burnt = Columns::Zero(6, 3);
  LD nu_end = nu0;
  rk4(burnt, nu_end, n, e, 0.0L, d, std::max(8, int(n * d / 1e-4L)), true, m0, mdot, axes);
  std::vector<Columns> out;
  for (const LD coast : coasts) {
    Columns s = burnt;
    LD nu = nu_end;
    if (coast > 0.0L) {
      rk4(s, nu, n, e, d, d + coast, std::max(8, int(n * coast / 1e-4L)), false, m0, mdot, axes);
    }
    out.push_back(s);
  }
  return out;
}

/// The cases of the Duhamel test: e in {0.05, 0.2, 0.7}, nu0 in {2, -2.5}, burn d in {120, 1500} s,
/// each seen at the burn's end and after a coast.
constexpr double kDuhamelM0 = 1000.0, kDuhamelMdot = 0.2;
const std::vector<LD> kDuhamelCoasts{0.0L, 3000.0L};

/// The RK4 references of those cases in that order (the test's set-up, most of its time), once per
/// process: for both types when one run has both (ctest runs each in its own process).
const std::vector<std::vector<Columns>>& duhamel_references() {
  static const std::vector<std::vector<Columns>> refs = [] {
    std::vector<std::vector<Columns>> r;
    for (double e : {0.05, 0.2, 0.7}) {
      for (double nu0 : {2.0, -2.5}) {
        for (double d : {120.0, 1500.0}) {
          r.push_back(rk4_responses(kN, e, nu0, d, kDuhamelM0, kDuhamelMdot, kDuhamelCoasts));
        }
      }
    }
    return r;
  }();
  return refs;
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
  const double m0 = kDuhamelM0, mdot = kDuhamelMdot;
  const std::vector<std::vector<Columns>>& refs = duhamel_references();
  double worst = 0.0;
  std::size_t k = 0;
  for (double e : {0.05, 0.2, 0.7}) {
    for (double nu0 : {2.0, -2.5}) {
      for (double d : {120.0, 1500.0}) {
        const std::vector<Columns>& ref = refs[k++];
        for (std::size_t j = 0; j < kDuhamelCoasts.size(); ++j) {
          const double t = d + double(kDuhamelCoasts[j]);
          const auto m = cw::eccentric_burn_response<S>(S(t), cw::MeanMotion<S>(S(kN)), S(e), S(nu0),
                                                        S(d), S(m0), S(mdot));
          REQUIRE(m.ok());
          worst = std::max(worst, scaled_err(m.value, ref[j], kN));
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
  Columns s = x0.cast<LD>();
  LD nu = nu0;
  const Directions dir = ve.cast<LD>();
  rk4(s, nu, kN, e, 0.0L, d, 20000, true, m0, mdot, dir);
  rk4(s, nu, kN, e, d, 2000.0L, 20000, false, m0, mdot, dir);
  const double err = (x.value - s.col(0).cast<double>()).head<3>().norm() / x.value.head<3>().norm();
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
