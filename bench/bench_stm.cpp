// Homogeneous CW core: STM construction and single-state propagation, float and double.
// Peer comparisons (numpy, CVODE, Boost.Odeint) belong to the benchmark suite proper (bench/run).
#include <benchmark/benchmark.h>

#include <cw/stm.hpp>
#include <vector>

template <typename S>
static void BM_Stm(benchmark::State& state) {
  const S n = S(1.1e-3);
  S t = S(100);
  for (auto _ : state) {
    benchmark::DoNotOptimize(cw::stm<S>(n, t));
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
    benchmark::DoNotOptimize(cw::propagate<S>(x, n, t));
    t += S(0.5);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_TEMPLATE(BM_Propagate, float);
BENCHMARK_TEMPLATE(BM_Propagate, double);
