#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "cw/collision.hpp"
#include "cw/collision_batch.hpp"

namespace {

// Independent maximum of |r| (or -|r| for the minimum): dense sampling with the STM, then a
// golden-section refinement around the best sample.
double dense_extremum(const cw::Vec6<double>& x0, double n, double t0, double t1, bool want_max,
                      int samples = 20000) {
  auto f = [&](double t) {
    const double r = cw::propagate(x0, t, cw::MeanMotion(n)).head<3>().norm();
    return want_max ? r : -r;
  };
  double best_t = t0, best = f(t0);
  const double dt = (t1 - t0) / samples;
  for (int k = 1; k <= samples; ++k) {
    const double t = t0 + k * dt;
    if (f(t) > best) best = f(t), best_t = t;
  }
  double a = std::max(t0, best_t - dt), b = std::min(t1, best_t + dt);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 80; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) > f(d)) b = d; else a = c;
  }
  return std::abs(std::max(best, f(0.5 * (a + b))));
}

std::vector<double> grid(double lo, double step, int count) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(lo + step * i);
  return v;
}

}  // namespace

TEST_CASE("r_max and closest approach against dense sampling", "[collision]") {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double n = cw::mean_motion(6378.0 + 700.0).value;
  double worst_max = 0, worst_min = 0;
  for (int trial = 0; trial < 200; ++trial) {
    cw::Vec6<double> x0;
    x0 << 100 * u(gen), 100 * u(gen), 100 * u(gen), 0.2 * u(gen), 0.2 * u(gen), 0.2 * u(gen);
    const double t1 = 500.0 + 6000.0 * (0.5 + 0.5 * u(gen));
    const auto mx = cw::max_range(x0, 0.0, t1, cw::MeanMotion(n));
    const auto mn = cw::closest_approach(x0, 0.0, t1, cw::MeanMotion(n));
    REQUIRE(mx.ok());
    REQUIRE(mn.ok());
    const double dmx = dense_extremum(x0, n, 0.0, t1, true);
    const double dmn = dense_extremum(x0, n, 0.0, t1, false);
    // never below the dense maximum (it cannot be missed), never above the truth
    worst_max = std::max(worst_max, (dmx - mx.value.value) / dmx);
    CHECK(mx.value.value >= dmx * (1 - 1e-13));
    CHECK(mx.value.value <= dmx * (1 + 1e-12));
    CHECK(mn.value.value <= dmn + 1e-12 * dmx);
    worst_min = std::max(worst_min, std::abs(mn.value.value - dmn) / dmx);
    CHECK(cw::propagate(x0, mx.value.t, cw::MeanMotion(n)).head<3>().norm() == Approx(mx.value.value).epsilon(1e-14));
  }
  CHECK(worst_min < 1e-12);
}

TEST_CASE("collision case: r_max, y_max on random sphere points", "[collision]") {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double n = cw::mean_motion(6378.0 + 220.0).value;
  for (int trial = 0; trial < 100; ++trial) {
    const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, 360 * u(gen), 180 * u(gen));
    const double tc = 1200 + 1800 * u(gen);
    const auto c = cw::collision_case(r0, tc, cw::MeanMotion(n));
    REQUIRE(c.ok());
    cw::Vec6<double> x0;
    x0 << r0, c.value.v0;
    CHECK(c.value.r_max == Approx(dense_extremum(x0, n, 0.0, tc, true)).epsilon(1e-12));
    // y_max: dense sampling of the radial coordinate never exceeds it
    double ymax = -1e300;
    for (int k = 0; k <= 20000; ++k) ymax = std::max(ymax, cw::propagate(x0, tc * k / 20000.0, cw::MeanMotion(n))(0));
    CHECK(c.value.y_max >= ymax - 1e-12);
    CHECK(c.value.y_max <= ymax + 1e-6 * std::abs(ymax) + 1e-9);
    CHECK(cw::propagate(x0, c.value.t_y_max, cw::MeanMotion(n))(0) == Approx(c.value.y_max).epsilon(1e-13).margin(1e-12));
  }
}

// The fuzz finding of CI (2026-12-17): at n t_c = 1e-6 r_max was 1.4e-10 below |r0|, the harmonic
// form's cancellation ~eps |v0| / n at the start. The start is now exact; the truth for n t_c <= 0.1
// is the start itself (F decreases: the dense long-double propagate below finds its maximum there),
// so r_max is |r0| with its bits.
TEMPLATE_TEST_CASE("collision case: short collision times, n t_c << 1, the exact start", "[collision]",
                   float, double) {
  using S = TestType;
  using L = long double;
  {
    const cw::Vec3<double> r0(8.8387428441520406, 8.8387428441520406, 0.001);
    const auto c = cw::collision_case(r0, 1e-3, cw::MeanMotion(1e-3));
    REQUIRE(c.ok());
    CHECK(c.value.r_max == r0.norm());
    CHECK(c.value.t_r_max == 0.0);
    CHECK(c.value.y_max == r0(0));
  }
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S n = cw::mean_motion(S(6378 + 220)).value;
  const double eps = double(std::numeric_limits<S>::epsilon());
  double worst = 0;  // |r_max - |r0|| / |r0| in units of eps / (n t_c)
  for (const S tc : {S(1e-3), S(1e-2), S(0.1), S(1), S(10), S(86)}) {
    for (const S radius : {S(1e-3), S(3), S(1e3)}) {
      for (int trial = 0; trial < 20; ++trial) {
        const cw::Vec3<S> r0 = cw::sphere_point_rsw(radius, S(360 * u(gen)), S(180 * u(gen)));
        const auto c = cw::collision_case(r0, tc, cw::MeanMotion<S>(n));
        REQUIRE(c.ok());
        CHECK(c.value.y_max >= r0(0));
        CHECK(c.value.t_r_max == S(0));
        cw::Vec6<L> x0;
        x0 << r0.template cast<L>(), c.value.v0.template cast<L>();
        const L start = x0.template head<3>().norm();
        for (int k = 1; k <= 200; ++k) {  // the truth's maximum is the start
          const L t = L(tc) * L(k) / L(200);
          REQUIRE(cw::propagate<L>(x0, t, cw::MeanMotion<L>(L(n))).template head<3>().norm() < start);
        }
        CHECK(c.value.r_max == r0.norm());
        worst = std::max(worst, double(std::abs(L(c.value.r_max) - start) / start) / eps);
      }
    }
  }
  WARN("short collision times: worst |r_max - |r0|| / |r0| = " << worst << " eps");
  // Measured: 0.79 eps (double), 0.91 eps (float): the rounding of |r0| itself, whose bound is
  // 1.25 eps (3 u for the sum of squares, halved by the root, plus u for the root; u = eps / 2).
  // Before the exact start: 0.59 (double) and 0.88 (float) eps / (n t_c), 0.1 relative in float
  // at n t_c = 1e-6.
  CHECK(worst <= 1.25);
  // the SS collision_case's exact start, the same (max_range's value from the SS propagate and
  // max_radial's closed form were an ulp and 2e-10 relative below at 1 ms)
  const auto ss = cw::make_schweighart_sedwick<S>(S(6378 + 220), S(0.9), S(cw::kJ2Earth));
  REQUIRE(ss.ok());
  for (const S tc : {S(1e-3), S(1)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const cw::Vec3<S> r0 = cw::sphere_point_rsw(S(3), S(360 * u(gen)), S(180 * u(gen)));
      const auto c = cw::collision_case(r0, tc, ss.value);
      REQUIRE(c.ok());
      CHECK(c.value.r_max == r0.norm());
      CHECK(c.value.t_r_max == S(0));
      CHECK(c.value.y_max >= r0(0));
    }
  }
  // max_radial on the same kind of arc: its end values are the STM's, so never below them
  for (const S tc : {S(1e-3), S(1)}) {
    const cw::Vec3<S> r0(S(-2), S(1), S(0.5));
    const auto c = cw::collision_case(r0, tc, cw::MeanMotion<S>(n));
    REQUIRE(c.ok());
    cw::Vec6<S> x0;
    x0 << r0, c.value.v0;
    const S t0 = tc / S(4), t1 = tc / S(2);  // x increases from -2 toward 0 over the arc
    const auto y = cw::max_radial(x0, t0, t1, cw::MeanMotion<S>(n));
    REQUIRE(y.ok());
    CHECK(y.value.t == t1);
    CHECK(y.value.value == cw::propagate(x0, t1, cw::MeanMotion<S>(n))(0));
  }
  // y_max where x rises from r0_x < 0 to the collision: the end value x(t_c) = 0, from the
  // harmonic form, so to its cancellation ~eps |v0| / n around 0
  double worst_end = 0;  // -y_max in units of eps |v0| / n
  for (const S tc : {S(1e-3), S(1e-2), S(1), S(10)}) {
    for (int trial = 0; trial < 200; ++trial) {
      const cw::Vec3<S> r0 = cw::sphere_point_rsw(S(3), S(90 + 180 * u(gen)), S(180 * u(gen)));
      if (!(r0(0) < S(0))) continue;
      const auto c = cw::collision_case(r0, tc, cw::MeanMotion<S>(n));
      REQUIRE(c.ok());
      worst_end = std::max(worst_end, double(-c.value.y_max) / (eps * double(c.value.speed / n)));
    }
  }
  WARN("short collision times: y_max down to " << worst_end << " eps |v0| / n below x(t_c) = 0");
  // Measured: 1.40 on this set (float and double); 1.62 (float) and 2.03 (double) over 8000 such
  // cases (t_c = 1 ms to 10 s, r0 = 3 km, another seed)
  CHECK(worst_end <= 2.5);
}

TEST_CASE("Tables 3 and 4: y_max and 2 y_max / R", "[collision]") {
  struct Row { double h, r0, th, ph, tc, y_printed; };
  // The printed y_max are per-second samples or truncations: agree to 2e-5 km.
  for (const Row& w : {Row{220, 3, 27, 84, 2667, 1.35451}, Row{700, 100, 50, 80, 2980, 75.44065},
                       Row{700, 300, 300, 96, 2980, 44.50896}, Row{700, 500, 108, 86, 2980, 474.36989}}) {
    const double R = 6378.0 + w.h, n = cw::mean_motion(R).value;
    const auto c = cw::collision_case(cw::sphere_point_rsw(w.r0, w.th, w.ph), w.tc, cw::MeanMotion(n));
    REQUIRE(c.ok());
    CHECK(std::abs(c.value.y_max - w.y_printed) < 2e-5);
    CHECK(cw::radial_ratio(c.value.y_max, R) < 0.135);
  }
}

TEST_CASE("singular collision times are reported per case", "[collision]") {
  const double n = cw::mean_motion(7000.0).value;
  const double half = cw::kPi / n;
  const double th[] = {0.0, 90.0}, ph[] = {0.0, 90.0}, tc[] = {half, 1000.0};
  cw::CollisionGrid<double> g{th, 2, ph, 2, tc, 2, 10.0, n};
  double sp[8], rm[8], ym[8];
  cw::StatusCode st[8];
  cw::CollisionMapOutput<double> out{nullptr, sp, rm, nullptr, ym, st};
  REQUIRE(cw::collision_map(g, out, 2).ok());
  // phi = 0: z0 = r0, singular at half a period; phi = 90 deg: cos(pi/2) ~ 6e-17, also flagged
  CHECK(st[0] == static_cast<cw::StatusCode>(cw::Status::kSingularOutOfPlane));
  CHECK(std::isnan(rm[0]));
  CHECK(st[1] == 0);
  CHECK(std::isfinite(rm[1]));
  CHECK(cw::count_within(rm, st, 8, 1e9) == std::size_t(std::count(st, st + 8, 0)));
  const auto bad = cw::collision_case<double>(cw::Vec3<double>(1, 2, 3), 0.0, cw::MeanMotion<double>(n));
  CHECK(bad.status == cw::Status::kInvalidArgument);
  CHECK(std::strncmp(bad.message, "tc:", 3) == 0);
}

TEST_CASE("batch: bit-identical for any thread count; histogram", "[collision]") {
  const auto th = grid(0, 30, 13), ph = grid(0, 30, 7), tc = grid(1200, 50, 37);
  const double n = cw::mean_motion(6378.0 + 700.0).value;
  cw::CollisionGrid<double> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), 300.0, n};
  const std::size_t N = g.size();
  std::vector<double> v1(3 * N), s1(N), r1(N), y1(N), v2(3 * N), s2(N), r2(N), y2(N);
  std::vector<cw::StatusCode> st1(N), st2(N);
  REQUIRE(cw::collision_map(g, {v1.data(), s1.data(), r1.data(), nullptr, y1.data(), st1.data()}, 1).ok());
  REQUIRE(cw::collision_map(g, {v2.data(), s2.data(), r2.data(), nullptr, y2.data(), st2.data()}, 3).ok());
  CHECK(std::memcmp(r1.data(), r2.data(), N * sizeof(double)) == 0);
  CHECK(std::memcmp(v1.data(), v2.data(), 3 * N * sizeof(double)) == 0);
  CHECK(std::memcmp(y1.data(), y2.data(), N * sizeof(double)) == 0);
  CHECK(st1 == st2);
  // layout: (i_theta, i_phi, i_tc), tc fastest
  const std::size_t k = (4 * ph.size() + 3) * tc.size() + 17;
  const auto c = cw::collision_case(cw::sphere_point_rsw(300.0, th[4], ph[3]), tc[17], cw::MeanMotion(n));
  CHECK(r1[k] == c.value.r_max);
  const double edges[] = {0.0, 0.5, 1.0, 2.0, 100.0};
  std::size_t bins[4];
  REQUIRE(cw::speed_histogram(s1.data(), r1.data(), st1.data(), N, 2000.0, edges, 5, bins).ok());
  CHECK(bins[0] + bins[1] + bins[2] + bins[3] == cw::count_within(r1.data(), st1.data(), N, 2000.0));
  CHECK(bins[2] + bins[3] == cw::count_fast(r1.data(), s1.data(), st1.data(), N, 2000.0, 1.0));
  const double bad_edges[] = {1.0, 1.0};
  CHECK_FALSE(cw::speed_histogram(s1.data(), r1.data(), st1.data(), N, 2000.0, bad_edges, 2, bins).ok());
}

// The full 975061-case grids: every count the dissertation prints (seed notes, sec. 2).
// Run in Release (about 1 s per grid); hidden by default in the Debug test run, see the report;
// the Python test (Release extension) always runs them.
TEST_CASE("Strategy II: the dissertation's printed counts", "[collision][full_grid][.]") {
  const auto th = grid(0, 5, 73), ph = grid(0, 5, 37), tc = grid(1200, 5, 361);
  struct Sc { double h, r0, limit; std::size_t within, fast; };
  for (const Sc& s : {Sc{220, 3, 610, 971849, 0}, Sc{220, 3, 2000, 975061, 1606},
                      Sc{700, 100, 2000, 943087, 21608}, Sc{700, 300, 2000, 906009, 56886},
                      Sc{700, 500, 2000, 871529, 103376}}) {
    cw::CollisionGrid<double> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(),
                                s.r0, cw::mean_motion(cw::kEarthRadiusDissertation + s.h).value};
    REQUIRE(g.size() == 975061u);
    std::vector<double> sp(g.size()), rm(g.size());
    std::vector<cw::StatusCode> st(g.size());
    const auto t0 = std::chrono::steady_clock::now();
    REQUIRE(cw::collision_map(g, {nullptr, sp.data(), rm.data(), nullptr, nullptr, st.data()}, 2).ok());
    WARN("h = " << s.h << " r0 = " << s.r0 << ": "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
    CHECK(cw::count_within(rm.data(), st.data(), rm.size(), s.limit) == s.within);
    if (s.fast) CHECK(cw::count_fast(rm.data(), sp.data(), st.data(), rm.size(), s.limit, 1.0) == s.fast);
  }
}

// The grid engine shares per-t_c factors and prunes its scan (collision_batch.hpp); every entry is
// checked against the per-case public engines: collision_velocity (the same bits), max_range (the
// certified scan over every interval, value from the STM) and max_radial (acos/atan2 closed form).
// t_c from 600 s to 2.3 orbits (past the shared table's two orbits: the long-arc path) and the
// singular times (half and whole periods; sin(n t_c) = 0 out of plane).
TEMPLATE_TEST_CASE("batch: the shared-table scan against the per-case engines", "[collision]",
                   float, double) {
  using S = TestType;
  const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
  const S period = S(2 * cw::kPi) / n;
  std::vector<S> th, ph;
  for (int i = 0; i <= 360; i += 20) th.push_back(S(i));
  for (int i = 0; i <= 180; i += 15) ph.push_back(S(i));
  const std::vector<S> tc = {S(600), S(1250), S(2400), S(2667), period / 2, S(4000), period,
                             S(7000), S(1.9) * period, S(2.3) * period};
  cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(3), n};
  const std::size_t N = g.size();
  std::vector<S> v0(3 * N), sp(N), rm(N), tr(N), ym(N);
  std::vector<cw::StatusCode> st(N);
  REQUIRE(cw::collision_map(g, {v0.data(), sp.data(), rm.data(), tr.data(), ym.data(), st.data()}, 2).ok());
  double worst_r = 0, worst_y = 0;
  std::size_t singular = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t pair = k / tc.size();
    const cw::Vec3<S> r0 = cw::sphere_point_rsw(S(3), th[pair / ph.size()], ph[pair % ph.size()]);
    const S t = tc[k % tc.size()];
    const auto v = cw::collision_velocity<S>(r0, t, cw::MeanMotion<S>(n));
    REQUIRE(st[k] == static_cast<cw::StatusCode>(v.status));
    if (!v) {
      ++singular;
      CHECK(std::isnan(rm[k]));
      continue;
    }
    CHECK(v0[3 * k] == v.value(0));
    CHECK(v0[3 * k + 1] == v.value(1));
    CHECK(v0[3 * k + 2] == v.value(2));
    cw::Vec6<S> x0;
    x0 << r0, v.value;
    const auto r = cw::max_range<S>(x0, S(0), t, cw::MeanMotion<S>(n));
    const auto y = cw::max_radial<S>(x0, S(0), t, cw::MeanMotion<S>(n));
    REQUIRE(r.ok());
    REQUIRE(y.ok());
    // the harmonic form's own rounding: eps (|r0| + |v0| / n) in absolute terms (collision_case)
    const double scale = double(r.value.value + r0.norm() + v.value.norm() / n);
    worst_r = std::max(worst_r, double(std::abs(rm[k] - r.value.value)) / scale);
    worst_y = std::max(worst_y, double(std::abs(ym[k] - y.value.value)) / scale);
  }
  const double eps = double(std::numeric_limits<S>::epsilon());
  WARN("shared-table scan vs max_range, max_radial: worst error " << worst_r / eps << " eps and "
       << worst_y / eps << " eps of r_max + |r0| + |v0| / n; " << singular << " singular cases");
  // Measured: r_max 19.2 eps (double) and 9.1 eps (float), the same worst case and value as the
  // per-case engine before the shared table (the harmonic form against the STM); y_max 0.55 and
  // 0.36 eps (p_x + |(a_x, b_x)| against the value at the atan2 crest).
  CHECK(singular > 0);
  CHECK(worst_r <= 24 * eps);
  CHECK(worst_y <= 2 * eps);
}

// Issue 13: the counts stop on a cancellation, and otherwise equal count_within / count_fast.
TEMPLATE_TEST_CASE("collision_counts: one pass, cancellable", "[collision]", float, double) {
  using S = TestType;
  const std::size_t N = 3 * cw::kCollisionCountGrain + 17;
  std::vector<S> rm(N), sp(N);
  std::vector<cw::StatusCode> st(N, 0);
  std::size_t within = 0, fast = 0;  // counted here directly, by index arithmetic
  for (std::size_t i = 0; i < N; ++i) {
    rm[i] = S(i % 1000);
    sp[i] = S(i % 7) / S(3);
    st[i] = i % 11 == 0 ? cw::StatusCode(4) : cw::StatusCode(0);
    if (i % 11 != 0 && i % 1000 <= 610) {
      ++within;
      if (i % 7 >= 3) ++fast;
    }
  }
  cw::CollisionCounts c;
  REQUIRE(cw::collision_counts(rm.data(), sp.data(), st.data(), N, S(610), S(1), c).ok());
  CHECK(c.within == within);
  CHECK(c.fast == fast);
  cw::Cancellation cancel;
  cancel.cancel();
  const cw::Error e = cw::collision_counts(rm.data(), sp.data(), st.data(), N, S(610), S(1), c, &cancel);
  CHECK(e.status == cw::Status::kCancelled);
}
