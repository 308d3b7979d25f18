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
static void BM_StrategyIIScan(benchmark::State& state) {
  std::vector<double> th, ph, tc;
  for (int i = 0; i <= 360; i += 5) th.push_back(i);
  for (int i = 0; i <= 180; i += 5) ph.push_back(i);
  for (int i = 1200; i <= 3000; i += 5) tc.push_back(i);
  cw::CollisionGrid<double> g;
  g.theta_deg = th.data();
  g.n_theta = th.size();
  g.phi_deg = ph.data();
  g.n_phi = ph.size();
  g.tc = tc.data();
  g.n_tc = tc.size();
  g.r0 = 3.0;
  g.n = bench::kN;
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
  // The README's count (971849 with r_max <= 610 km) checks that the scan computed the right thing.
  state.counters["count_610"] = double(cw::count_within(r_max.data(), status.data(), total, 610.0));
  state.counters["threads"] = double(threads == 0 ? std::thread::hardware_concurrency() : threads);
}
BENCHMARK(BM_StrategyIIScan)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Iterations(3);
