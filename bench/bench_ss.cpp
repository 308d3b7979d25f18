// Schweighart-Sedwick closed forms against their CW counterparts (issue 16: within 1.5x).
// The same orbit, state and burn as the rest of the suite (bench_common.hpp); the SS model is that
// orbit at an inclination of 51.6 deg with Earth's J2. Each pair of benchmarks runs the same loop.
#include <benchmark/benchmark.h>

#include <cw/linear_mass.hpp>
#include <cw/schweighart_sedwick_burns.hpp>
#include <cw/stm.hpp>

#include "bench_common.hpp"

namespace {

const cw::SchweighartSedwick<double> kModel =
    cw::make_schweighart_sedwick<double>(bench::kRadius, 51.6 * cw::kPi / 180.0, cw::kJ2Earth,
                                         cw::kEarthRadiusDissertation, bench::kMu).value;

/// 256 times spread over two orbits (phases of every size, both kernel regimes of the burns).
std::vector<double> times() {
  std::vector<double> t(256);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = bench::kT * (0.01 + 1.99 * double(i) / 255.0);
  return t;
}

void BM_propagate_cw(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  for (auto _ : state)
    for (const double ti : t) benchmark::DoNotOptimize(cw::propagate(x0, ti, cw::MeanMotion<double>(bench::kN)));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}
void BM_propagate_ss(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  for (auto _ : state)
    for (const double ti : t) benchmark::DoNotOptimize(cw::propagate(x0, ti, kModel));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}

void BM_linear_mass_cw(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  const auto ve = bench::ve();
  for (auto _ : state)
    for (const double ti : t)
      benchmark::DoNotOptimize(cw::linear_mass_propagate(x0, ti, cw::MeanMotion<double>(bench::kN),
                                                         bench::kM0, bench::kMdot, ve));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}
void BM_linear_mass_ss(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  const auto ve = bench::ve();
  for (auto _ : state)
    for (const double ti : t)
      benchmark::DoNotOptimize(cw::linear_mass_propagate(x0, ti, kModel, bench::kM0, bench::kMdot, ve));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}
/// An in-plane burn (no cross-track component): the SS cross-track kernels are skipped.
void BM_linear_mass_ss_in_plane(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  const cw::Vec3<double> ve(0.29, -0.29, 0.0);
  for (auto _ : state)
    for (const double ti : t)
      benchmark::DoNotOptimize(cw::linear_mass_propagate(x0, ti, kModel, bench::kM0, bench::kMdot, ve));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}
void BM_linear_mass_cw_in_plane(benchmark::State& state) {
  const auto t = times();
  const auto x0 = bench::x0();
  const cw::Vec3<double> ve(0.29, -0.29, 0.0);
  for (auto _ : state)
    for (const double ti : t)
      benchmark::DoNotOptimize(cw::linear_mass_propagate(x0, ti, cw::MeanMotion<double>(bench::kN),
                                                         bench::kM0, bench::kMdot, ve));
  state.SetItemsProcessed(state.iterations() * int64_t(t.size()));
}

}  // namespace

BENCHMARK(BM_propagate_cw);
BENCHMARK(BM_propagate_ss);
BENCHMARK(BM_linear_mass_cw);
BENCHMARK(BM_linear_mass_ss);
BENCHMARK(BM_linear_mass_cw_in_plane);
BENCHMARK(BM_linear_mass_ss_in_plane);
