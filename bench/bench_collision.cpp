// Collision geometry: collision velocity (eqs. (32)-(34)), one Strategy II case with the exact
// continuous r_max, and the dissertation's whole Strategy II grid (73 x 37 x 361 = 975061 cases).
#include <benchmark/benchmark.h>

#include <cw/collision.hpp>
#include <cw/collision_batch.hpp>
#include <cw/targeting.hpp>
#include <thread>
#include <vector>

#include "bench_common.hpp"

static void BM_CollisionVelocity(benchmark::State& state) {
  const cw::Vec3<double> r0(1.0, -2.0, 0.5);
  const std::vector<double> tc = bench::spread(4096, 1200.0, 3000.0);
  for (auto _ : state) {
    for (const double t : tc) benchmark::DoNotOptimize(cw::collision_velocity<double>(r0, t, cw::MeanMotion<double>(bench::kN)));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(tc.size()));
}
BENCHMARK(BM_CollisionVelocity);

static void BM_CollisionCase(benchmark::State& state) {
  const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, 35.0, 60.0);
  const std::vector<double> tc = bench::spread(4096, 1200.0, 3000.0);
  for (auto _ : state) {
    for (const double t : tc) benchmark::DoNotOptimize(cw::collision_case<double>(r0, t, cw::MeanMotion<double>(bench::kN)));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(tc.size()));
}
BENCHMARK(BM_CollisionCase);

// The README's grid: r0 = 3 km, theta 0:5:360, phi 0:5:180, tc 1200:5:3000 s.
struct StrategyIIGrid {
  std::vector<double> th, ph, tc;
  cw::CollisionGrid<double> g;
  StrategyIIGrid() {
    for (int i = 0; i <= 360; i += 5) th.push_back(i);
    for (int i = 0; i <= 180; i += 5) ph.push_back(i);
    for (int i = 1200; i <= 3000; i += 5) tc.push_back(i);
    g = {th.data(), th.size(), ph.data(), ph.size(), tc.data(), tc.size(), 3.0, bench::kN};
  }
};

// The grid engine (collision_batch.hpp): per-t_c shared factors and the pruned table scan.
static void BM_StrategyIIScan(benchmark::State& state) {
  const StrategyIIGrid grid;
  const cw::CollisionGrid<double>& g = grid.g;
  const std::size_t total = g.size();
  std::vector<double> v0(3 * total), speed(total), r_max(total), t_r_max(total), y_max(total);
  std::vector<cw::StatusCode> status(total);
  const cw::CollisionMapOutput<double> out{v0.data(), speed.data(), r_max.data(), t_r_max.data(),
                                           y_max.data(), status.data()};
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const cw::Error e = cw::collision_map(g, out, threads);
    if (!e.ok()) state.SkipWithError(e.message);
    benchmark::DoNotOptimize(r_max.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(total));
  state.counters["cases"] = double(total);
  // The README's counts (971849 with r_max <= 610 km, 975061 <= 2000 km of which 1606 with
  // V0 >= 1 km/s) check that the scan computed the right thing.
  state.counters["count_610"] = double(cw::count_within(r_max.data(), status.data(), total, 610.0));
  state.counters["count_2000"] = double(cw::count_within(r_max.data(), status.data(), total, 2000.0));
  state.counters["count_fast"] =
      double(cw::count_fast(r_max.data(), speed.data(), status.data(), total, 2000.0, 1.0));
  state.counters["threads"] = double(threads == 0 ? std::thread::hardware_concurrency() : threads);
}
BENCHMARK(BM_StrategyIIScan)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Iterations(3);

// The same outputs from the per-case public engines (collision_velocity, then max_range and
// max_radial on the whole arc: the engine of collision_map before the shared table), one thread,
// on every 10th t_c (the cost per case does not depend on the subset's mix: tc spans the grid).
static void BM_StrategyIIPerCase(benchmark::State& state) {
  const StrategyIIGrid grid;
  const cw::MeanMotion<double> n(bench::kN);
  std::vector<double> r_max;
  std::size_t cases = 0;
  for (auto _ : state) {
    r_max.clear();
    for (const double th : grid.th) {
      for (const double ph : grid.ph) {
        const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, th, ph);
        for (std::size_t i = 0; i < grid.tc.size(); i += 10) {
          const double tc = grid.tc[i];
          const auto v = cw::collision_velocity<double>(r0, tc, n);
          if (!v) continue;
          cw::Vec6<double> x0;
          x0 << r0, v.value;
          const auto r = cw::max_range<double>(x0, 0.0, tc, n);
          const auto y = cw::max_radial<double>(x0, 0.0, tc, n);
          benchmark::DoNotOptimize(y);
          r_max.push_back(r.value.value);
        }
      }
    }
    cases = r_max.size();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(cases));
  state.counters["cases"] = double(cases);
}
BENCHMARK(BM_StrategyIIPerCase)->Unit(benchmark::kMillisecond)->Iterations(2);
