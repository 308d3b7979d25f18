// Monte Carlo Pc throughput (cw/monte_carlo.hpp): samples per second per core (CPU time, one
// thread) for a coast encounter (Philox draw, Box-Muller, x0 + F z, certified hit decision over
// the window), in the dispatched block kernel at each instruction-set level (cw::simd,
// src/simd/monte_carlo_dispatch.hpp) and in the header's build; and the draw on its own.
// Items/s = samples/s. Issue 15 target: 20 M samples/s per core.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include <cw/collision.hpp>
#include <cw/monte_carlo.hpp>
#include <cw/orbit.hpp>

#include "monte_carlo_dispatch.hpp"
#include "simd_dispatch.hpp"

namespace {

// The fast encounter of tests/python/test_monte_carlo.py: at TCA, 30 m / 10 m miss, 0.5 km/s,
// window +- 10 s; and a slow one: the same geometry at 1 m/s over +- 600 s.
template <typename Scalar>
cw::MonteCarloEncounter<Scalar> encounter(Scalar speed, Scalar half) {
  const cw::MeanMotion<Scalar> n(Scalar(cw::mean_motion(7000.0).value));
  cw::Vec6<Scalar> x0;
  x0 << Scalar(0.03), Scalar(0), Scalar(0.01), Scalar(0), speed, Scalar(0);
  cw::Mat6<Scalar> p = cw::Mat6<Scalar>::Zero();
  p.diagonal() << Scalar(0.0025), Scalar(0.01), Scalar(0.0016), Scalar(1e-12), Scalar(1e-12), Scalar(1e-12);
  p(0, 1) = p(1, 0) = Scalar(0.3 * 0.05 * 0.1);
  return cw::monte_carlo_encounter(x0, p, -half, half, n, Scalar(0.02)).value;
}

constexpr std::uint64_t kBlock = 1u << 16;

// The `what` of a case: the encounter (fast or slow), the scalar, the kernel's build.
template <typename Scalar>
std::string label(Scalar speed, const char* build) {
  const char* pass = speed > Scalar(0.01) ? "fast (0.5 km/s, +-10 s)" : "slow (1 m/s, +-600 s)";
  const char* scalar = sizeof(Scalar) == sizeof(double) ? "double" : "float";
  return std::string("Monte Carlo sample (draw + certified hit), ") + pass + ", " + scalar + ", " + build;
}

// The dispatched kernel at `isa` (skipped where this CPU or build lacks it).
template <typename Scalar>
void BM_MonteCarloSimd(benchmark::State& state, Scalar speed, Scalar half, cw::simd::Isa isa) {
  if (!cw::simd::isa_available(isa)) {
    state.SkipWithError("instruction set not available");
    return;
  }
  const cw::simd::Isa before = cw::simd::active_isa();
  cw::simd::set_isa(isa);
  const auto enc = encounter<Scalar>(speed, half);
  std::uint64_t first = 0, hits = 0;
  for (auto _ : state) {
    hits += cw::simd::monte_carlo_count(enc, 1u, first, kBlock, 1u).value.hits;
    first += kBlock;
  }
  cw::simd::set_isa(before);
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(std::int64_t(first));
  state.SetLabel(label(speed, cw::simd::isa_name(isa)));
}

// The header's cw::monte_carlo_count, at this file's flags.
template <typename Scalar>
void BM_MonteCarloHeader(benchmark::State& state, Scalar speed, Scalar half) {
  const auto enc = encounter<Scalar>(speed, half);
  std::uint64_t first = 0, hits = 0;
  for (auto _ : state) {
    hits += cw::monte_carlo_count(enc, 1u, first, kBlock, 1u).value.hits;
    first += kBlock;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(std::int64_t(first));
  state.SetLabel(label(speed, "header at the bench's flags"));
}

// The block kernel's draw alone (3 Philox blocks, Box-Muller, x0 + F z per sample), active level.
void BM_MonteCarloDrawSimd(benchmark::State& state) {
  const auto enc = encounter<double>(0.5, 10.0);
  std::vector<double> out(6 * 4096);
  std::uint64_t first = 0;
  for (auto _ : state) {
    cw::simd::monte_carlo_states(enc, 1u, first, 4096, out.data());
    first += 4096;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(std::int64_t(first));
  state.SetLabel(std::string("Monte Carlo draw alone (Philox, Box-Muller, x0 + F z), double, ") +
                 cw::simd::isa_name(cw::simd::active_isa()));
}

// One sample at a time through monte_carlo_sample (the draw on one lane, the header's build).
void BM_MonteCarloSampleOnly(benchmark::State& state) {
  const auto enc = encounter<double>(0.5, 10.0);
  std::uint64_t i = 0;
  double sink = 0;
  for (auto _ : state) sink += cw::monte_carlo_sample(enc, 1u, i++)(0);
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(std::int64_t(i));
  state.SetLabel("Monte Carlo draw of one sample (monte_carlo_sample), double");
}

using cw::simd::Isa;

}  // namespace

#define CW_BENCH_MC_LEVELS(name, speed, half)                                                      \
  BENCHMARK_CAPTURE(BM_MonteCarloSimd, name##_avx512, speed, half, Isa::kAvx512)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_MonteCarloSimd, name##_avx2, speed, half, Isa::kAvx2)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(BM_MonteCarloSimd, name##_sse2, speed, half, Isa::kSse2)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(BM_MonteCarloHeader, name, speed, half)->Unit(benchmark::kMillisecond);

CW_BENCH_MC_LEVELS(fast_double, 0.5, 10.0)
CW_BENCH_MC_LEVELS(fast_float, 0.5f, 10.0f)
CW_BENCH_MC_LEVELS(slow_double, 0.001, 600.0)
CW_BENCH_MC_LEVELS(slow_float, 0.001f, 600.0f)
BENCHMARK(BM_MonteCarloDrawSimd);
BENCHMARK(BM_MonteCarloSampleOnly);
