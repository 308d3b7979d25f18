// The compiled Strategy II grid (src/simd/collision_map.hpp) against the header-only engine
// (cw::collision_map, the reference, one thread): on the grids of tests/cw/test_collision.cpp's
// collision_map tests, every output array (status included) must hold the same bytes, float and
// double, with 1 and 2 threads, at every level this machine has (or CW_SIMD's); and the argument
// errors and the cancellation must be cw::collision_map's. Frame RSW, km, s, degrees.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "collision_map.hpp"
#include "cw/collision_batch.hpp"
#include "cw/detail/collision_lanes.hpp"
#include "cw/orbit.hpp"
#include "simd_levels.hpp"

namespace {

/// Every output array of one grid, filled with a value no case produces, so that a case left
/// unwritten shows in the comparison.
template <typename S>
struct MapArrays {
  std::vector<S> v0, speed, r_max, t_r_max, y_max;
  std::vector<cw::StatusCode> status;

  explicit MapArrays(std::size_t n)
      : v0(3 * n, S(-12345)), speed(n, S(-12345)), r_max(n, S(-12345)), t_r_max(n, S(-12345)),
        y_max(n, S(-12345)), status(n, cw::StatusCode(255)) {}

  cw::CollisionMapOutput<S> all() {
    return {v0.data(), speed.data(), r_max.data(), t_r_max.data(), y_max.data(), status.data()};
  }
};

template <typename S>
bool same_bytes(const std::vector<S>& a, const std::vector<S>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(S)) == 0;
}

template <typename S>
void check_same(const MapArrays<S>& want, const MapArrays<S>& got) {
  CHECK(same_bytes(want.status, got.status));
  CHECK(same_bytes(want.v0, got.v0));
  CHECK(same_bytes(want.speed, got.speed));
  CHECK(same_bytes(want.r_max, got.r_max));
  CHECK(same_bytes(want.t_r_max, got.t_r_max));
  CHECK(same_bytes(want.y_max, got.y_max));
}

/// The grid through cw::collision_map (one thread) and through cw::simd::collision_map at every
/// level and 1 and 2 threads: the same bytes. Returns the reference's singular cases.
template <typename S>
std::size_t check_grid(const cw::CollisionGrid<S>& g) {
  MapArrays<S> want(g.size());
  REQUIRE(cw::collision_map(g, want.all(), 1).ok());
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    for (const unsigned threads : {1u, 2u}) {
      INFO("level " << cw::simd::isa_name(isa) << ", " << threads << " threads");
      MapArrays<S> got(g.size());
      REQUIRE(cw::simd::collision_map(isa, g, got.all(), threads).ok());
      check_same(want, got);
    }
  }
  std::size_t singular = 0;
  for (const cw::StatusCode s : want.status) singular += s != 0;
  return singular;
}

template <typename S>
std::vector<S> axis(S lo, S step, int count) {
  std::vector<S> v;
  for (int i = 0; i < count; ++i) v.push_back(lo + step * S(i));
  return v;
}

}  // namespace

TEMPLATE_TEST_CASE("simd collision_map: cw::collision_map's bytes on its test grids", "[simd][collision]",
                   float, double) {
  using S = TestType;
  constexpr std::size_t kW = std::size_t(cw::detail::kCollisionLanes<S>);
  SECTION("singular collision times (test_collision.cpp)") {
    const S n = cw::mean_motion(S(7000)).value;
    const S th[] = {S(0), S(90)}, ph[] = {S(0), S(90)}, tc[] = {S(cw::kPi) / n, S(1000)};
    const cw::CollisionGrid<S> g{th, 2, ph, 2, tc, 2, S(10), n};
    CHECK(check_grid(g) > 0);
  }
  SECTION("13 x 7 directions (not a whole number of blocks) x 37 t_c (test_collision.cpp)") {
    const auto th = axis(S(0), S(30), 13), ph = axis(S(0), S(30), 7), tc = axis(S(1200), S(50), 37);
    const S n = cw::mean_motion(S(6378 + 700)).value;
    const cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(300), n};
    REQUIRE(th.size() * ph.size() % kW != 0);
    check_grid(g);
  }
  SECTION("3 x 3 directions x 301 t_c: the two threads split inside a block's run of t_c") {
    const auto th = axis(S(0), S(120), 3), ph = axis(S(30), S(60), 3), tc = axis(S(600), S(10), 301);
    const S n = cw::mean_motion(S(6378 + 700)).value;
    const cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(300), n};
    check_grid(g);
  }
  SECTION("the shared-table grid: singular times and arcs past the table (2.3 orbits)") {
    const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
    const S period = S(2 * cw::kPi) / n;
    const auto th = axis(S(0), S(20), 19), ph = axis(S(0), S(15), 13);
    const std::vector<S> tc = {S(600), S(1250), S(2400), S(2667), period / 2, S(4000), period,
                               S(7000), S(1.9) * period, S(2.3) * period};
    const cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(3), n};
    REQUIRE(th.size() * ph.size() % kW != 0);
    CHECK(check_grid(g) > 0);
  }
  SECTION("r0 = 0, and t_c <= 0 (invalid per case)") {
    const S n = cw::mean_motion(S(7000)).value;
    const auto th = axis(S(0), S(90), 4), ph = axis(S(0), S(45), 5);
    const std::vector<S> tc = {S(-10), S(0), S(600), S(cw::kPi) / n};
    const cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(0), n};
    CHECK(check_grid(g) > 0);
  }
  SECTION("null outputs are skipped; the active level's entry point") {
    const auto th = axis(S(0), S(45), 9), ph = axis(S(0), S(60), 4), tc = axis(S(1500), S(40), 11);
    const S n = cw::mean_motion(S(6378 + 700)).value;
    const cw::CollisionGrid<S> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), S(50), n};
    MapArrays<S> want(g.size()), got(g.size());
    const auto some = [](MapArrays<S>& a) {
      return cw::CollisionMapOutput<S>{nullptr, nullptr, a.r_max.data(), nullptr, a.y_max.data(), a.status.data()};
    };
    REQUIRE(cw::collision_map(g, some(want), 1).ok());
    REQUIRE(cw::simd::collision_map(g, some(got), 2).ok());
    check_same(want, got);  // (the skipped arrays still hold their fill value in both)
  }
}

TEMPLATE_TEST_CASE("simd collision_map: cw::collision_map's errors and cancellation", "[simd][collision]",
                   float, double) {
  using S = TestType;
  const S n = cw::mean_motion(S(7000)).value;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S th[] = {S(0), S(90)}, ph[] = {S(45)}, tc[] = {S(600), S(1200)};
  S r_max[4];
  cw::StatusCode status[4];
  const cw::CollisionMapOutput<S> out{nullptr, nullptr, r_max, nullptr, nullptr, status};
  const cw::CollisionMapOutput<S> no_status{nullptr, nullptr, r_max, nullptr, nullptr, nullptr};
  struct Call {
    cw::CollisionGrid<S> g;
    cw::CollisionMapOutput<S> out;
  };
  const Call calls[] = {
      {{th, 2, ph, 1, tc, 2, S(3), S(0)}, out},          // n
      {{th, 2, ph, 1, tc, 2, S(3), nan}, out},           // n
      {{th, 2, ph, 1, tc, 2, S(-1), n}, out},            // r0
      {{th, 2, ph, 1, tc, 2, nan, n}, out},              // r0
      {{th, 2, ph, 1, tc, 2, S(3), n}, no_status},       // status
      {{nullptr, 2, ph, 1, tc, 2, S(3), n}, out},        // theta
      {{th, 2, ph, 1, nullptr, 2, S(3), n}, out},        // tc
      {{nullptr, 0, nullptr, 1, nullptr, 2, S(3), n}, out},  // empty: ok
  };
  for (const Call& c : calls) {
    const cw::Error want = cw::collision_map(c.g, c.out, 1);
    for (const cw::simd::Isa isa : cw_test::simd_levels()) {
      INFO("level " << cw::simd::isa_name(isa) << ": " << want.message);
      const cw::Error got = cw::simd::collision_map(isa, c.g, c.out, 2);
      CHECK(got.status == want.status);
      CHECK(std::strcmp(got.message, want.message) == 0);
    }
  }
  cw::Cancellation cancelled;
  cancelled.cancel();
  const cw::CollisionGrid<S> g{th, 2, ph, 1, tc, 2, S(3), n};
  const cw::Error want = cw::collision_map(g, out, 2, &cancelled);
  REQUIRE(want.status == cw::Status::kCancelled);
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    INFO("level " << cw::simd::isa_name(isa));
    const cw::Error got = cw::simd::collision_map(isa, g, out, 2, &cancelled);
    CHECK(got.status == want.status);
    CHECK(std::strcmp(got.message, want.message) == 0);
  }
}

// The five 975061-case grids of the dissertation through the compiled entry point at every level
// (or CW_SIMD's): the nine printed counts. Hidden from the plain run (about 0.05-0.1 s per grid
// and level, 2 threads, -O2): ctest runs it per level as simd:counts:<level>
// (tests/CMakeLists.txt); tests/python/test_study.py checks the same counts through
// cwpy.collision_map, i.e. this entry point at the best level.
TEST_CASE("simd collision_map: the dissertation's printed counts", "[simd][collision][full_grid][.]") {
  const auto th = axis(0.0, 5.0, 73), ph = axis(0.0, 5.0, 37), tc = axis(1200.0, 5.0, 361);
  struct Sc { double h, r0, limit; std::size_t within, fast; };
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    for (const Sc& s : {Sc{220, 3, 610, 971849, 0}, Sc{220, 3, 2000, 975061, 1606},
                        Sc{700, 100, 2000, 943087, 21608}, Sc{700, 300, 2000, 906009, 56886},
                        Sc{700, 500, 2000, 871529, 103376}}) {
      INFO("level " << cw::simd::isa_name(isa) << ", h = " << s.h << ", r0 = " << s.r0);
      const cw::CollisionGrid<double> g{th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(),
                                        s.r0, cw::mean_motion(cw::kEarthRadiusDissertation + s.h).value};
      REQUIRE(g.size() == 975061u);
      std::vector<double> sp(g.size()), rm(g.size());
      std::vector<cw::StatusCode> st(g.size());
      const auto t0 = std::chrono::steady_clock::now();
      REQUIRE(cw::simd::collision_map(isa, g, {nullptr, sp.data(), rm.data(), nullptr, nullptr, st.data()}, 2).ok());
      WARN(cw::simd::isa_name(isa) << ", h = " << s.h << " r0 = " << s.r0 << ": "
           << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
      CHECK(cw::count_within(rm.data(), st.data(), rm.size(), s.limit) == s.within);
      if (s.fast) CHECK(cw::count_fast(rm.data(), sp.data(), st.data(), rm.size(), s.limit, 1.0) == s.fast);
    }
  }
}

// The paths beyond the shared budgets: more collision times than kCollisionTimeBudget holds (their
// factors built per block) and more directions than kCollisionMapPointBudget holds (their sphere
// points built per block). Hidden (~1-2 s: the grids must be that large); run by name.
TEST_CASE("simd collision_map: over the shared budgets", "[simd][collision][budget][.]") {
  const double n = cw::mean_motion(cw::kEarthRadiusDissertation + 220).value;
  const std::size_t many_tc = cw::detail::kCollisionTimeBudget / sizeof(cw::detail::CollisionTime<double>) + 3;
  const auto tc = axis(1200.0, 1800.0 / double(many_tc), int(many_tc));
  const double th1[] = {35.0}, ph1[] = {60.0};
  check_grid(cw::CollisionGrid<double>{th1, 1, ph1, 1, tc.data(), tc.size(), 3.0, n});
  const std::size_t many_dirs = cw::simd::kCollisionMapPointBudget / sizeof(cw::Vec3<double>) + 5;
  const auto th = axis(0.0, 360.0 / 2000.0, 2000);
  const auto ph = axis(0.0, 180.0 / double(many_dirs / 2000 + 1), int(many_dirs / 2000 + 1));
  const double tc1[] = {2667.0};
  check_grid(cw::CollisionGrid<double>{th.data(), th.size(), ph.data(), ph.size(), tc1, 1, 3.0, n});
}
