#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <cstring>
#include <random>

#include "cw/frames.hpp"
#include "cw/orbit.hpp"
#include "cw/targeting.hpp"
#include "test_support.hpp"

namespace {

// The homework's scenario (seed 001): T = 100 min, satellite 2 at (0, -1, 1) km in RSW.
constexpr double kPeriod = 6000.0;
constexpr double kPlaneOffsetDeg = 0.01;

double homework_n() { return cw::mean_motion_from_period(kPeriod).value; }
double homework_a() { return cw::semi_major_axis_from_period(kPeriod).value; }

// Dissertation (32)-(34), transcribed in its CW1960 frame (x along-track opposite to motion,
// y radial, z normal) and evaluated in long double: the independent reference.
Eigen::Matrix<long double, 3, 1> dissertation_collision_velocity(long double x0, long double y0,
                                                                 long double z0, long double w,
                                                                 long double tc) {
  const long double s = std::sin(w * tc), c = std::cos(w * tc), wt = w * tc;
  const long double xd = ((6 * y0 * (s - wt) - x0) * w * s + 2 * w * y0 * (4 - 3 * c) * (1 - c)) /
                         ((4 * s - 3 * wt) * s + 4 * (1 - c) * (1 - c));
  const long double yd = (2 * xd * (1 - c) - w * y0 * (4 - 3 * c)) / s;
  const long double zd = -z0 * w * c / s;
  return {xd, yd, zd};
}

}  // namespace

TEST_CASE("homework: out-of-plane velocity from the plane offset", "[targeting][homework]") {
  // z'(0)/n = -sqrt((a tan alpha)^2 - z0^2), homework eq. (6)
  const double a = homework_a();
  CHECK(a == Approx(7136.6).epsilon(1e-5));
  const double zmax = a * std::tan(kPlaneOffsetDeg * cw::kPi / 180.0);
  const double vz_over_n = -std::sqrt(zmax * zmax - 1.0);
  CHECK(vz_over_n == Approx(-0.742606).margin(5e-7));
}

TEST_CASE("homework: two-impulse rendezvous at a whole period", "[targeting][homework]") {
  const double n = homework_n();
  const double a = homework_a();
  const double zmax = a * std::tan(kPlaneOffsetDeg * cw::kPi / 180.0);
  cw::Vec6<double> x0;
  x0 << 0, -1, 1, 0, 0, -std::sqrt(zmax * zmax - 1.0) * n;

  SECTION("the full in-plane solve reports the singular geometry") {
    const auto dv = cw::rendezvous<double>(x0, cw::Vec6<double>::Zero(), kPeriod, cw::MeanMotion<double>(n));
    REQUIRE_FALSE(dv.ok());
    CHECK(dv.status == cw::Status::kSingularInPlane);
    CHECK(std::strstr(dv.message, "t:") == dv.message);
  }
  SECTION("no radial impulse, z left to the coast-then-burn") {
    const auto dv = cw::rendezvous<double>(x0, cw::Vec6<double>::Zero(), kPeriod, cw::MeanMotion<double>(n), /*radial_impulse=*/false, /*out_of_plane=*/false);
    REQUIRE(dv.ok());
    // Delta v_y = -/+ n / (6 pi) = -/+ 5.5556e-5 km/s (homework eq. (24), (28))
    CHECK(dv.value.depart(1) == Approx(-1.0 / 18000.0).epsilon(1e-12));
    CHECK(dv.value.arrive(1) == Approx(1.0 / 18000.0).epsilon(1e-12));
    CHECK(dv.value.depart(1) == Approx(-5.5556e-5).margin(5e-10));
    CHECK(std::abs(dv.value.depart(0)) == 0.0);
    CHECK(std::abs(dv.value.arrive(0)) <= 1e-18);
    CHECK(dv.value.depart(2) == 0.0);
    CHECK(dv.value.arrive(2) == 0.0);
  }
  SECTION("z: coast to z = 0, then cancel vz") {
    const auto null = cw::null_out_of_plane<double>(x0(2), x0(5), cw::MeanMotion<double>(n));
    REQUIRE(null.ok());
    CHECK(null.value.dvz == Approx(1.30437e-3).margin(5e-9));
    // independent: rho n with rho = z_max (homework eqs. (5), (32)-(37))
    CHECK(null.value.dvz == Approx(zmax * n).epsilon(1e-14));
    // The homework's 889.9874 s comes from a rounded phase; the exact first node:
    const double t_exact = (cw::kPi - std::atan2(1.0, x0(5) / n)) / n;
    CHECK(null.value.t == Approx(t_exact).epsilon(1e-14));
    CHECK(null.value.t == Approx(890.04).margin(0.01));
    // z(t) really is zero there
    const double z = std::cos(n * null.value.t) + x0(5) / n * std::sin(n * null.value.t);
    CHECK(std::abs(z) <= 1e-14);
  }
}

TEST_CASE("collision velocity agrees with the dissertation's (32)-(34)", "[targeting]") {
  // h = 220 km and 700 km, r0 = 3 km and 500 km on the dissertation's (36) sphere, t_c on its grid.
  double worst = 0;
  for (double h : {220.0, 700.0}) {
    const double w = cw::mean_motion(cw::kEarthRadiusDissertation + h).value;
    for (double r0 : {3.0, 500.0}) {
      for (int th = 0; th < 360; th += 15) {
        for (int ph = 5; ph < 180; ph += 15) {
          const double tr = th * cw::kPi / 180, pr = ph * cw::kPi / 180;
          const Eigen::Vector3d rd(r0 * std::sin(pr) * std::cos(tr), r0 * std::sin(pr) * std::sin(tr),
                                   r0 * std::cos(pr));
          for (double tc = 1200; tc <= 3000; tc += 35) {
            const Eigen::Vector3d r_rsw = cw::convert_vector<double>(rd, cw::Frame::kCw1960, cw::Frame::kRsw);
            const auto v = cw::collision_velocity<double>(r_rsw, tc, cw::MeanMotion<double>(w));
            REQUIRE(v.ok());
            const Eigen::Vector3d vd = cw::convert_vector<double>(v.value, cw::Frame::kRsw, cw::Frame::kCw1960);
            const auto ref = dissertation_collision_velocity(rd(0), rd(1), rd(2), w, tc);
            worst = std::max(worst, cw_test::rel_err(vd, ref));
          }
        }
      }
    }
  }
  cw_test::report<double>("collision velocity vs dissertation (32)-(34)", worst);
  CHECK(worst <= 1e-14);  // measured 1.2e-15 (the acceptance bound)
}

TEMPLATE_TEST_CASE("targeting reaches the target (forward map check)", "[targeting]", float, double) {
  using S = TestType;
  std::mt19937 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.05, 6.0);
  const S n = S(1.13e-3);
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    const cw::Vec3<S> r0(S(g(rng)), S(g(rng)), S(g(rng)));
    const cw::Vec3<S> rf(S(g(rng)), S(g(rng)), S(g(rng)));
    const S t = S(phase(rng)) / n;
    const auto v = cw::targeting_velocity<S>(r0, rf, t, cw::MeanMotion<S>(n));
    if (!v.ok()) continue;  // near sin(nt) = 0 or a whole period: checked separately
    cw::Vec6<S> x0;
    x0 << r0, v.value;
    const cw::Vec6<S> x1 = cw::propagate<S>(x0, t, cw::MeanMotion<S>(n));
    // miss relative to the size of the terms that produced it
    const double scale = double(r0.norm() + rf.norm() + (cw::stm_blocks<S>(t, cw::MeanMotion<S>(n)).rv * v.value).norm());
    worst = std::max(worst, double((x1.template head<3>() - rf).norm()) / scale);
  }
  cw_test::report<S>("targeting forward miss / scale", worst);
  CHECK(worst <= (sizeof(S) == 4 ? 5e-6 : 1e-14));  // measured 1.6e-7 / 3.1e-16
}

TEMPLATE_TEST_CASE("targeting: singular geometry is reported, not returned as huge numbers",
                   "[targeting][corner]", float, double) {
  using S = TestType;
  const S n = S(1.1e-3);
  const S period = S(2 * cw::kPi) / n;
  const cw::Vec3<S> r0(S(1), S(2), S(3));
  SECTION("whole period: in-plane") {
    for (int k = 1; k <= 3; ++k) {
      const auto v = cw::collision_velocity<S>(r0, S(k) * period, cw::MeanMotion<S>(n));
      CHECK(v.status == cw::Status::kSingularInPlane);
      CHECK_FALSE(v.value.hasNaN());
    }
  }
  SECTION("half period: out of plane") {
    const auto v = cw::collision_velocity<S>(r0, period / S(2), cw::MeanMotion<S>(n));
    CHECK(v.status == cw::Status::kSingularOutOfPlane);
    // ...but a target that coasting already meets (z0 = 0) is fine
    const auto w = cw::collision_velocity<S>(cw::Vec3<S>(S(1), S(2), S(0)), period / S(2), cw::MeanMotion<S>(n));
    CHECK(w.ok());
    CHECK(w.value(2) == S(0));
  }
  SECTION("second in-plane root, tan(nt/2) = 3 nt / 8 at nt = 8.83874284...") {
    // root of 8 sin(u) - 6 u cos(u) (u = nt/2), computed by Newton in long double here
    long double u = 4.49L;
    for (int i = 0; i < 50; ++i) {
      const long double f = 8 * std::sin(u) - 6 * u * std::cos(u);
      const long double df = 2 * std::cos(u) + 6 * u * std::sin(u);
      u -= f / df;
    }
    const auto v = cw::collision_velocity<S>(r0, S(2 * u) / n, cw::MeanMotion<S>(n));
    CHECK(v.status == cw::Status::kSingularInPlane);
  }
  SECTION("extremely short transfers: det Phi_rv ~ t^2 would be subnormal") {
    // found by hypothesis: t = 3.2e-162 s lost 6 % of v0 to the underflow of an unscaled det
    if (sizeof(S) == 8) {
      const S nn = S(1e-5), t = S(3.2410330984688006e-162);
      const cw::Vec3<S> r(S(0), S(1), S(0));
      const auto v = cw::collision_velocity<S>(r, t, cw::MeanMotion<S>(nn));
      REQUIRE(v.ok());
      cw::Vec6<S> x0;
      x0 << r, v.value;
      CHECK(cw::propagate<S>(x0, t, cw::MeanMotion<S>(nn)).template head<3>().cwiseAbs().maxCoeff() <= S(1e-15));
    }
  }
  SECTION("short transfers are well conditioned: v0 -> -r0 / t") {
    const S t = S(1e-3);
    const auto v = cw::collision_velocity<S>(r0, t, cw::MeanMotion<S>(n));
    REQUIRE(v.ok());
    CHECK(cw_test::rel_err(v.value, cw::Vec3<S>(-r0 / t)) <= 1e-5);
  }
}

TEMPLATE_TEST_CASE("targeting: bad input names the parameter", "[targeting][corner]", float, double) {
  using S = TestType;
  const cw::Vec3<S> r0(S(1), S(0), S(0));
  const S nan = std::numeric_limits<S>::quiet_NaN();
  auto starts_with = [](const char* msg, const char* prefix) {
    return std::strncmp(msg, prefix, std::strlen(prefix)) == 0;
  };
  CHECK(starts_with(cw::collision_velocity<S>(r0, S(100), cw::MeanMotion<S>(S(0))).message, "n:"));
  CHECK(starts_with(cw::collision_velocity<S>(r0, S(100), cw::MeanMotion<S>(S(-1))).message, "n:"));
  CHECK(starts_with(cw::collision_velocity<S>(r0, S(100), cw::MeanMotion<S>(nan)).message, "n:"));
  CHECK(starts_with(cw::collision_velocity<S>(r0, S(0), cw::MeanMotion<S>(S(1e-3))).message, "t:"));
  CHECK(starts_with(cw::collision_velocity<S>(r0, nan, cw::MeanMotion<S>(S(1e-3))).message, "t:"));
  CHECK(starts_with(cw::collision_velocity<S>(cw::Vec3<S>(nan, S(0), S(0)), S(100), cw::MeanMotion<S>(S(1e-3))).message, "r0:"));
  CHECK(starts_with(cw::null_out_of_plane<S>(nan, S(0), cw::MeanMotion<S>(S(1e-3))).message, "z0"));
  CHECK(starts_with(cw::mean_motion<S>(S(-1)).message, "a:"));
  CHECK(starts_with(cw::mean_motion_from_period<S>(S(0)).message, "period:"));
  // Found by the fuzzer: 2 pi / a denormal period overflows; so does a for a huge period.
  const S tiny = std::numeric_limits<S>::denorm_min(), huge = std::numeric_limits<S>::max();
  CHECK(starts_with(cw::mean_motion_from_period<S>(tiny).message, "period: too small"));
  // ... but the axis of either is representable (issue 13, class 5: no intermediate 2 pi / T,
  // no T^2): a = exp((ln mu + 2 ln(T / 2 pi)) / 3), in long double logs for the reference.
  for (const S period : {tiny, huge, S(1e30)}) {
    const auto a = cw::semi_major_axis_from_period<S>(period);
    REQUIRE(a.ok());
    const long double want = std::exp((std::log(static_cast<long double>(cw::kMuEarth)) +
                                       2.0L * std::log(static_cast<long double>(period) /
                                                       (2.0L * 3.14159265358979323846264338L))) / 3.0L);
    CHECK(static_cast<long double>(a.value) == Approx(want).epsilon(8 * std::numeric_limits<S>::epsilon()));
  }
}

TEST_CASE("rendezvous: the arrival impulse leaves the deputy on the target", "[targeting]") {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  const double n = 1.0e-3;
  for (int k = 0; k < 100; ++k) {
    cw::Vec6<double> x0, xf;
    for (int i = 0; i < 3; ++i) x0(i) = g(rng), xf(i) = g(rng);
    for (int i = 3; i < 6; ++i) x0(i) = 1e-3 * g(rng), xf(i) = 1e-3 * g(rng);
    const double t = 1000.0 + 100.0 * k;
    const auto dv = cw::rendezvous<double>(x0, xf, t, cw::MeanMotion<double>(n));
    if (!dv.ok()) continue;
    cw::Vec6<double> start = x0;
    start.tail<3>() += dv.value.depart;
    cw::Vec6<double> end = cw::propagate<double>(start, t, cw::MeanMotion<double>(n));
    end.tail<3>() += dv.value.arrive;
    CHECK(cw_test::rel_err(end, xf) <= 1e-12);
  }
}

TEMPLATE_TEST_CASE("homework eq. (16): the transfer time without a radial impulse",
                   "[targeting][homework]", float, double) {
  using S = TestType;
  const S n = S(cw::kPi / 3000.0);  // T = 6000 s
  const cw::Vec3<S> r0(S(0), S(-1), S(1));
  const auto tr = cw::radial_free_transfer_time<S>(r0, S(0), cw::Vec3<S>::Zero(), S(1), S(9000),
                                                   cw::MeanMotion<S>(n));
  REQUIRE(tr.ok());
  // Independent: eq. (16) vanishes where cos(pi t / 3000) = 1, t = 6000 s (the homework's printed
  // result, eqs. (17)-(20)); an mpmath root of the printed eq. (16) (50 digits) gives the same.
  cw_test::report<S>("eq. (16) transfer time vs 6000 s (relative)", std::abs(double(tr.value.t) / 6000.0 - 1.0));
  const double tol = sizeof(S) == 4 ? 2e-6 : 1e-14;  // measured 0 (float and double)
  CHECK(double(tr.value.t) == Approx(6000.0).epsilon(tol));
  // the along-track velocity there, -n / (6 pi) = -1 / 18000 km/s (homework eq. (24))
  CHECK(double(tr.value.v(1)) == Approx(-1.0 / 18000.0).epsilon(sizeof(S) == 4 ? 1e-5 : 1e-12));
  CHECK(tr.value.v(0) == S(0));
}

TEMPLATE_TEST_CASE("radial-free transfer: roots off a whole period, poles skipped",
                   "[targeting]", float, double) {
  using S = TestType;
  const S n = S(cw::kPi / 3000.0);
  const cw::Vec3<S> r0(S(0.3), S(-1), S(0));
  // Independent: bisection to 1e-50 in mpmath (50 digits) of the radial row of
  // Phi_rv^-1 (-Phi_rr r0) built from the homework's matrices (11) with a full 2x2 solve.
  struct Case {
    double t_min, t, vy;
  };
  const Case cases[] = {{1.0, 4621.990828538566753, -6.5125249960328600e-4},
                        {5000.0, 7151.314222247414059, -7.1556215677201791e-4},   // pole at 6000
                        {8000.0, 10564.15816213492664, -6.3962312993421050e-4}};  // pole at 8440.38
  double worst_t = 0, worst_v = 0;
  for (const Case& c : cases) {
    const auto tr = cw::radial_free_transfer_time<S>(r0, S(0), cw::Vec3<S>::Zero(), S(c.t_min),
                                                     S(20000), cw::MeanMotion<S>(n));
    REQUIRE(tr.ok());
    worst_t = std::max(worst_t, std::abs(double(tr.value.t) / c.t - 1.0));
    worst_v = std::max(worst_v, std::abs(double(tr.value.v(1)) / c.vy - 1.0));
    // measured: t 8.3e-8 (float), 2.2e-16 (double); vy 1.8e-7, 3.3e-16
    CHECK(double(tr.value.t) == Approx(c.t).epsilon(sizeof(S) == 4 ? 1e-6 : 1e-14));
    CHECK(double(tr.value.v(1)) == Approx(c.vy).epsilon(sizeof(S) == 4 ? 2e-6 : 5e-15));
    // the departure really reaches the origin with no radial impulse
    cw::Vec6<S> x0;
    x0 << r0, tr.value.v(0), tr.value.v(1), S(0);
    const cw::Vec6<S> x1 = cw::propagate<S>(x0, tr.value.t, cw::MeanMotion<S>(n));
    CHECK(double(x1.template head<2>().norm()) <= (sizeof(S) == 4 ? 1e-3 : 1e-11));
  }
  cw_test::report<S>("radial-free transfer time vs mpmath (relative)", worst_t);
  cw_test::report<S>("radial-free vy vs mpmath (relative)", worst_v);
}

TEMPLATE_TEST_CASE("radial-free transfer: bad input names the parameter", "[targeting][corner]",
                   float, double) {
  using S = TestType;
  const S n = S(1e-3);
  const cw::Vec3<S> r0(S(0), S(-1), S(0)), rf = cw::Vec3<S>::Zero();
  const auto starts = [](const char* msg, const char* prefix) {
    return std::strncmp(msg, prefix, std::strlen(prefix)) == 0;
  };
  CHECK(starts(cw::radial_free_transfer_time<S>(r0, S(0), rf, S(0), S(10), cw::MeanMotion<S>(n)).message, "t_min, t_max:"));
  CHECK(starts(cw::radial_free_transfer_time<S>(r0, S(0), rf, S(10), S(5), cw::MeanMotion<S>(n)).message, "t_min, t_max:"));
  CHECK(starts(cw::radial_free_transfer_time<S>(r0, S(0), rf, S(1), S(5), cw::MeanMotion<S>(S(-1))).message, "n:"));
  CHECK(starts(cw::radial_free_transfer_time<S>(r0, S(NAN), rf, S(1), S(5), cw::MeanMotion<S>(n)).message, "v0x:"));
  CHECK(starts(cw::radial_free_transfer_time<S>(r0, S(0), rf, S(1), S(1e12), cw::MeanMotion<S>(n)).message, "t_max:"));
  // no root before the first period (6283 s at n = 1e-3): unreachable, named by the interval
  const auto none = cw::radial_free_transfer_time<S>(r0, S(0), rf, S(1), S(6000), cw::MeanMotion<S>(n));
  CHECK(none.status == cw::Status::kUnreachable);
  CHECK(starts(none.message, "t_min, t_max:"));
}
