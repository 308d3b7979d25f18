// Tests for the model argument (cw/relative_model.hpp): the burn-plan propagate and the coast /
// burn-plan extrema of cw/collision.hpp under the Schweighart-Sedwick model.
//
// Independent references: the CW functions (SS at J2 = 0 is CW); dense sampling of the SS
// propagate, which brackets the certified extrema from the side the certificate guarantees (the
// certified minimum is never above a sample, and within the sampling error of the best one).
// CW_TEST_REPORT=1 prints the measured errors behind the tolerances.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/schweighart_sedwick.hpp"

namespace {

bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

constexpr double kDeg = 3.14159265358979323846 / 180.0;

template <typename S>
cw::SchweighartSedwick<S> ss_model(double j2) {
  const auto r = cw::make_schweighart_sedwick<S>(S(cw::kEarthRadiusWgs84 + 400.0), S(51.6 * kDeg), S(j2));
  REQUIRE(r.ok());
  return r.value;
}

template <typename S>
cw::BurnPlan<S> mixed_plan() {
  cw::BurnPlan<S> p;
  cw::LinearMassArc<S> a;
  a.start = S(300);
  a.duration = S(900);
  a.m0 = S(780);
  a.mdot = S(0.05);
  a.ve = cw::Vec3<S>(S(0.3), S(-1.0), S(0.9));
  a.thruster = cw::Thruster::kChief;
  REQUIRE(p.add(a).ok());
  cw::ExponentialMassArc<S> e;
  e.start = S(2500);
  e.duration = S(800);
  e.chi = S(5);
  e.gamma = S(1e-3);
  e.ve = cw::Vec3<S>(S(-0.5), S(0.2), S(1.0));
  e.thruster = cw::Thruster::kDeputy;
  REQUIRE(p.add(e).ok());
  return p;
}

template <typename S>
cw::Vec6<S> state() {
  cw::Vec6<S> x;
  // closest approach, maximum range and maximum radial coordinate all interior to 3 orbits
  x << S(0.6), S(-1.8), S(0.7), S(5.73062947696232e-4), S(-1.4884319968891753e-3),
      S(2.761052757866412e-4);
  return x;
}

}  // namespace

TEMPLATE_TEST_CASE("SS burn-plan propagate at J2 = 0 is the CW one", "[relative_model]", float, double) {
  using S = TestType;
  const auto m = ss_model<S>(0.0);
  const cw::BurnPlan<S> plan = mixed_plan<S>();
  const cw::Vec6<S> x0 = state<S>();
  double worst = 0.0;
  for (double t : {-500.0, 0.0, 700.0, 1200.0, 3000.0, 6000.0}) {
    const cw::Vec6<S> a = cw::propagate(x0, S(t), m, plan);
    const cw::Vec6<S> b = cw::propagate(x0, S(t), cw::MeanMotion<S>(m.n), plan);
    worst = std::max(worst, double((a - b).norm() / b.norm()));
  }
  if (report()) std::printf("SS(J2=0) plan vs CW (%s): %.2e\n", sizeof(S) == 4 ? "float" : "double", worst);
  // measured 1.6e-16 (double), 1.2e-7 (float): both round the same double result once
  CHECK(worst < 8 * std::numeric_limits<S>::epsilon());
  const auto checked = cw::propagate_checked(x0, S(700), m, plan);
  REQUIRE(checked.ok());
  cw::SchweighartSedwick<S> bad = m;
  bad.in_plane_frequency = S(0);
  CHECK_FALSE(cw::propagate_checked(x0, S(700), bad, plan).ok());
}

TEMPLATE_TEST_CASE("SS closest approach brackets dense sampling", "[relative_model]", float, double) {
  using S = TestType;
  const auto m = ss_model<S>(cw::kJ2Earth);
  const cw::Vec6<S> x0 = state<S>();
  const S t1 = S(3 * 5554.0);
  const auto ca = cw::closest_approach(x0, S(0), t1, m);
  const auto mr = cw::max_range(x0, S(0), t1, m);
  const auto my = cw::max_radial(x0, S(0), t1, m);
  REQUIRE(ca.ok());
  REQUIRE(mr.ok());
  REQUIRE(my.ok());
  CHECK(ca.value.t > S(0));
  CHECK(ca.value.t < t1);
  CHECK(mr.value.t < t1);
  CHECK(my.value.t < t1);
  // Dense samples of the SS propagate in double (the float model widened as the kernels do).
  const cw::SchweighartSedwick<double> md = cw::detail::ss_in_double(m);
  const cw::Vec6<double> xd = x0.template cast<double>();
  const int count = 200000;
  double dmin = 1e300, dmax = 0.0, xmax = -1e300;
  for (int k = 0; k <= count; ++k) {
    const double t = double(t1) * k / count;
    const cw::Vec6<double> x = cw::propagate(xd, t, md);
    dmin = std::min(dmin, x.head<3>().norm());
    dmax = std::max(dmax, x.head<3>().norm());
    xmax = std::max(xmax, x(0));
  }
  const double tol = std::is_same<S, float>::value ? 2e-6 : 1e-14;
  if (report()) {
    std::printf("SS extrema vs dense (%s): min %.3e, max %.3e, radial %.3e\n", sizeof(S) == 4 ? "float" : "double",
                (dmin - double(ca.value.value)) / dmin, (double(mr.value.value) - dmax) / dmax,
                (double(my.value.value) - xmax) / xmax);
  }
  // certified side (to the rounding of the value), and within the sampling error (measured
  // below 1e-9 relative: a step of 0.08 s at the extremum)
  CHECK(double(ca.value.value) <= dmin * (1 + tol));
  CHECK(dmin - double(ca.value.value) < 1e-7 * dmin + tol * dmin);
  CHECK(double(mr.value.value) >= dmax * (1 - tol));
  CHECK(double(mr.value.value) - dmax < 1e-7 * dmax + tol * dmax);
  CHECK(double(my.value.value) >= xmax * (1 - tol));
  CHECK(double(my.value.value) - xmax < 1e-7 * xmax + tol * xmax);
}

TEMPLATE_TEST_CASE("SS extrema at J2 = 0 are the CW ones", "[relative_model]", float, double) {
  using S = TestType;
  const auto m = ss_model<S>(0.0);
  const cw::MeanMotion<S> n(m.n);
  const cw::Vec6<S> x0 = state<S>();
  const cw::BurnPlan<S> plan = mixed_plan<S>();
  const S eps = std::numeric_limits<S>::epsilon();
  for (double t1 : {700.0, 20000.0}) {
    const auto a = cw::closest_approach(x0, S(0), S(t1), m);
    const auto b = cw::closest_approach(x0, S(0), S(t1), n);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(std::abs(a.value.value - b.value.value) <= 16 * eps * b.value.value);
    const auto pa = cw::closest_approach(x0, S(0), S(t1), m, plan);
    const auto pb = cw::closest_approach(x0, S(0), S(t1), n, plan);
    REQUIRE(pa.ok());
    REQUIRE(pb.ok());
    CHECK(std::abs(pa.value.value - pb.value.value) <= 64 * eps * pb.value.value);
    const auto ya = cw::max_radial(x0, S(0), S(t1), m, plan);
    const auto yb = cw::max_radial(x0, S(0), S(t1), n, plan);
    REQUIRE(ya.ok());
    REQUIRE(yb.ok());
    CHECK(std::abs(ya.value.value - yb.value.value) <= 64 * eps * std::abs(yb.value.value));
  }
}
