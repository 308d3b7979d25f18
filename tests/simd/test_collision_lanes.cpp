// The Strategy II lanes prototype (src/simd/collision_lanes.hpp) against the scalar engine
// (detail::table_range_max, the one collision_map runs): on the grid of test_collision.cpp's
// shared-table test (r0 = 3 km, 19 x 13 directions, t_c from 600 s to 1.9 orbits and the singular
// times), every level this machine has (or CW_SIMD's) must return the same (tau, F) bits per
// case. Frame RSW, km, s; phases in rad.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "collision_lanes.hpp"
#include "cw/collision.hpp"
#include "cw/orbit.hpp"
#include "simd_levels.hpp"

namespace {

// Steps 1-2 alone on the first block of directions, at every lanes level: F at every sample, its
// largest value and first index as table_samples has them, and the kept intervals as
// table_range_max's first skip test against that largest value.
void check_steps_1_2(const std::vector<cw::HarmonicArc<double>>& h,
                     const std::vector<cw::detail::TableBounds<double>>& bd,
                     const cw::detail::PhaseTable<double>& t) {
  constexpr int kW = cw::detail::kCollisionLanes<double>;
  if (h.size() < std::size_t(kW)) return;  // a singular t_c (e.g. a whole period: in-plane)
  cw::detail::ArcLanes<double, kW> lanes;
  cw::detail::arc_lanes<double, kW>(h.data(), bd.data(), t, lanes);
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    if (isa == cw::simd::Isa::kScalar) continue;
    INFO("level " << cw::simd::isa_name(isa));
    double f[cw::detail::kPhaseTableSamples * kW], top[kW];
    int first[kW];
    std::uint64_t keep[kW];
    REQUIRE(cw::simd::collision_lanes_samples(isa, lanes, t, f, top, first, keep));
    int differ = 0;
    for (int l = 0; l < kW; ++l) {
      double fs[cw::detail::kPhaseTableSlots];
      const int j = cw::detail::table_samples(h[std::size_t(l)], t, fs);
      const double slack = bd[std::size_t(l)].mf * (t.step * t.step / 8.0) * 1.0001 + 4.0 * bd[std::size_t(l)].ef;
      std::uint64_t want = 0;
      for (int i = 0; i + 1 < t.count; ++i) {
        if (!((fs[i] > fs[i + 1] ? fs[i] : fs[i + 1]) + slack < fs[j])) want |= std::uint64_t(1) << i;
        if (f[i * kW + l] != fs[i]) ++differ;
      }
      if (first[l] != j || top[l] != fs[j] || keep[l] != want) ++differ;
    }
    CHECK(differ == 0);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("collision lanes: the scalar engine's r_max samples, bit for bit",
                   "[simd][collision]", float, double) {
  using S = TestType;
  const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
  const S period = S(2 * cw::kPi) / n;
  std::vector<cw::Vec3<S>> r0;
  for (int i = 0; i <= 360; i += 20) {
    for (int j = 0; j <= 180; j += 15) r0.push_back(cw::sphere_point_rsw(S(3), S(i), S(j)));
  }
  const std::vector<S> tc = {S(600), S(1250), S(2400), S(2667), period / 2, S(4000), period,
                             S(7000), S(1.9) * period};
  const S min_rcond = cw::TargetingOptions<S>{}.min_rcond;
  std::size_t compared = 0;
  for (const S t : tc) {
    cw::detail::CollisionTime<S> ct;
    cw::detail::collision_time(ct, t, n, min_rcond);
    REQUIRE(ct.table.count > 0);
    std::vector<cw::HarmonicArc<S>> h;
    std::vector<cw::detail::TableBounds<S>> bd;
    for (const auto& r : r0) {
      const auto v = cw::detail::collision_velocity_at(ct, r);
      if (!v) continue;  // singular (sin(n t_c) = 0 with z0 != 0)
      cw::Vec6<S> x0;
      x0 << r, v.value;
      h.push_back(cw::harmonic_arc(x0, n));
      bd.push_back(cw::detail::table_bounds(h.back(), ct.tau1));
      REQUIRE(bd.back().finite);
    }
    std::vector<cw::detail::ArcSample<S>> want(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) want[k] = cw::detail::table_range_max(h[k], ct.table, bd[k]);
    if constexpr (std::is_same_v<S, double>) check_steps_1_2(h, bd, ct.table);
    for (const cw::simd::Isa isa : cw_test::simd_levels()) {
      INFO("level " << cw::simd::isa_name(isa) << ", tc " << t);
      std::vector<cw::detail::ArcSample<S>> got(h.size());
      REQUIRE(cw::simd::collision_lanes_range_max(isa, h.data(), bd.data(), ct.table, h.size(), got.data()));
      std::size_t differ = 0;
      for (std::size_t k = 0; k < h.size(); ++k) {
        if (!(got[k].f == want[k].f && got[k].tau == want[k].tau)) ++differ;
      }
      CHECK(differ == 0);
      compared += h.size();
    }
  }
  CHECK(compared > 0);
}
