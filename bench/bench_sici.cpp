// Si/Ci (cw/sici.hpp) over 1024 arguments log-spaced in [1e-3, 1e3] (every branch of the
// implementation), and the auxiliary f, g.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cw/sici.hpp>
#include <vector>

static std::vector<double> sici_args() {
  std::vector<double> x(1024);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::pow(10.0, -3.0 + 6.0 * double(i) / 1023.0);
  return x;
}

template <typename S>
static void BM_Sici(benchmark::State& state) {
  const std::vector<double> xd = sici_args();
  std::vector<S> x(xd.begin(), xd.end());
  for (auto _ : state) {
    for (const S v : x) benchmark::DoNotOptimize(cw::sici<S>(v));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(x.size()));
}
BENCHMARK_TEMPLATE(BM_Sici, float);
BENCHMARK_TEMPLATE(BM_Sici, double);

static void BM_SiciAux(benchmark::State& state) {
  const std::vector<double> x = sici_args();
  for (auto _ : state) {
    for (const double v : x) benchmark::DoNotOptimize(cw::sici_aux<double>(v));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(x.size()));
}
BENCHMARK(BM_SiciAux);

// The batch call (cw::simd::sici_batch: vectorized across arguments at the active level) on the
// same 1024 arguments, and on them shuffled (batches mixing ranges).
#include <algorithm>
#include <random>

#include "simd_dispatch.hpp"

static void sici_batch_bench(benchmark::State& state, std::vector<double> x) {
  std::vector<double> si(x.size()), ci(x.size());
  for (auto _ : state) {
    cw::simd::sici_batch(x.data(), si.data(), ci.data(), x.size());
    benchmark::DoNotOptimize(si.data());
    benchmark::DoNotOptimize(ci.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(x.size()));
  state.SetLabel(cw::simd::isa_name(cw::simd::active_isa()));
}

static void BM_SiciBatch(benchmark::State& state) { sici_batch_bench(state, sici_args()); }
BENCHMARK(BM_SiciBatch);

static void BM_SiciBatchShuffled(benchmark::State& state) {
  std::vector<double> x = sici_args();
  std::shuffle(x.begin(), x.end(), std::mt19937(3));
  sici_batch_bench(state, x);
}
BENCHMARK(BM_SiciBatchShuffled);
