// Homogeneous CW core: STM construction and propagation, float and double, one state per call and
// a batch of 1e6 states (the batch is what cwpy.propagate runs per element).
#include <benchmark/benchmark.h>

#include <cw/stm.hpp>
#include <vector>

#include "bench_common.hpp"

template <typename S>
static void BM_Stm(benchmark::State& state) {
  const S n = S(1.1e-3);
  S t = S(100);
  for (auto _ : state) {
    benchmark::DoNotOptimize(cw::stm<S>(t, cw::MeanMotion<S>(n)));
    t += S(0.5);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_TEMPLATE(BM_Stm, float);
BENCHMARK_TEMPLATE(BM_Stm, double);

template <typename S>
static void BM_Propagate(benchmark::State& state) {
  const S n = S(1.1e-3);
  cw::Vec6<S> x;
  x << S(1), S(2), S(3), S(1e-3), S(-2e-3), S(5e-4);
  S t = S(100);
  for (auto _ : state) {
    benchmark::DoNotOptimize(cw::propagate<S>(x, t, cw::MeanMotion<S>(n)));
    t += S(0.5);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_TEMPLATE(BM_Propagate, float);
BENCHMARK_TEMPLATE(BM_Propagate, double);

// 1e6 different (x0, t) pairs, results stored: includes the memory traffic of a real batch.
template <typename S>
static void BM_PropagateBatch(benchmark::State& state) {
  const std::size_t count = 1'000'000;
  const S n = static_cast<S>(bench::kN);
  const std::vector<double> td = bench::spread(count, 0.0, 6000.0);
  std::vector<S> t(count);
  std::vector<cw::Vec6<S>> x(count), out(count);
  const cw::Vec6<S> base = bench::x0().cast<S>();
  for (std::size_t i = 0; i < count; ++i) {
    t[i] = static_cast<S>(td[i]);
    x[i] = base * static_cast<S>(1.0 + 1e-3 * double(i % 1000));
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) out[i] = cw::propagate<S>(x[i], t[i], cw::MeanMotion<S>(n));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
}
BENCHMARK_TEMPLATE(BM_PropagateBatch, float)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_PropagateBatch, double)->Unit(benchmark::kMillisecond);
