// Homogeneous CW core: STM construction and propagation, float and double, one state per call and
// a batch of 1e6 states (the batch is what cwpy.propagate runs per element).
#include <benchmark/benchmark.h>

#include <cw/stm.hpp>
#include <simd_dispatch.hpp>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The vectorized batch (src/simd, run-time dispatch) at each instruction-set level (arg 0: scalar
// cw::propagate per state, 1 sse2, 2 avx2, 3 avx512; a level this CPU lacks is skipped), on 1e6
// states (memory traffic included, as BM_PropagateBatch) and on 4096 (L1/L2-resident: the kernel's
// own cost).
template <typename S>
static void BM_PropagateBatchSimd(benchmark::State& state) {
  const auto isa = cw::simd::Isa(state.range(0));
  if (!cw::simd::set_isa(isa)) {
    state.SkipWithError("instruction set not available on this CPU");
    return;
  }
  const auto count = std::size_t(state.range(1));
  const S n = static_cast<S>(bench::kN);
  const std::vector<double> td = bench::spread(count, 0.0, 6000.0);
  std::vector<S> t(count), x(6 * count), out(6 * count);
  const cw::Vec6<S> base = bench::x0().cast<S>();
  for (std::size_t i = 0; i < count; ++i) {
    t[i] = static_cast<S>(td[i]);
    for (int j = 0; j < 6; ++j) x[6 * i + j] = base(j) * static_cast<S>(1.0 + 1e-3 * double(i % 1000));
  }
  for (auto _ : state) {
    cw::simd::propagate_batch(x.data(), t.data(), n, out.data(), count);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
  state.SetLabel(cw::simd::isa_name(isa));
  cw::simd::set_isa(cw::simd::best_isa());
}
BENCHMARK_TEMPLATE(BM_PropagateBatchSimd, double)
    ->ArgsProduct({{0, 1, 2, 3}, {1'000'000, 4096}})
    ->Unit(benchmark::kNanosecond);
// The kernel's compute alone: avx512 on 256 states, whose inputs and outputs (26 KiB) stay in L1.
BENCHMARK_TEMPLATE(BM_PropagateBatchSimd, double)->Args({3, 256})->Unit(benchmark::kNanosecond);
BENCHMARK_TEMPLATE(BM_PropagateBatchSimd, float)
    ->ArgsProduct({{1, 2, 3}, {1'000'000}})
    ->Unit(benchmark::kNanosecond);

// The memory floor of a 1e6-state batch: read the (N, 6) states and N times, write (N, 6) states
// (out = t x0), no trigonometry; what no propagate of that batch can beat on this machine.
static void BM_StreamBatchFloor(benchmark::State& state) {
  const std::size_t count = 1'000'000;
  std::vector<double> t = bench::spread(count, 0.0, 6000.0), x(6 * count, 1.5), out(6 * count);
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t j = 0; j < 6; ++j) out[6 * i + j] = x[6 * i + j] * t[i];
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
}
BENCHMARK(BM_StreamBatchFloor)->Unit(benchmark::kMillisecond);

#if defined(__SSE2__)
// The same floor with non-temporal stores, as cw::simd::propagate_batch writes outputs of >= 8 MiB
// (cw::simd::Stores): the output lines are not read before they are written (read 56 B, write 48 B).
static void BM_StreamBatchFloorNT(benchmark::State& state) {
  const std::size_t count = 1'000'000;
  std::vector<double> t = bench::spread(count, 0.0, 6000.0), x(6 * count, 1.5), out(6 * count);
  for (auto _ : state) {
    for (std::size_t i = 0; i < count; ++i) {
      const __m128d ti = _mm_set1_pd(t[i]);
      for (std::size_t j = 0; j < 6; j += 2) {  // (rows of 48 B: 16-aligned in a 16-aligned vector)
        _mm_stream_pd(out.data() + 6 * i + j, _mm_mul_pd(_mm_loadu_pd(x.data() + 6 * i + j), ti));
      }
    }
    _mm_sfence();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
}
BENCHMARK(BM_StreamBatchFloorNT)->Unit(benchmark::kMillisecond);

// The write half of the floor: the 1e6 states' output rows (48 B) written by non-temporal stores, as
// the kernel writes them, from a register (nothing read, nothing computed).
static void BM_StoreBatchFloorNT(benchmark::State& state) {
  const std::size_t count = 1'000'000;
  std::vector<double> out(6 * count);
  const __m128d value = _mm_set1_pd(1.5);
  for (auto _ : state) {
    for (std::size_t j = 0; j < 6 * count; j += 2) _mm_stream_pd(out.data() + j, value);
    _mm_sfence();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
  state.SetLabel("stores-only floor of a 1e6 batch: its output rows (48 B) by non-temporal stores, nothing read");
}
BENCHMARK(BM_StoreBatchFloorNT)->Unit(benchmark::kMillisecond);

// The read half of the floor: the 1e6 states' rows and times read once (56 B), OR-ed together (no
// arithmetic, no dependency chain longer than one cycle per register), nothing stored.
static void BM_LoadBatchFloor(benchmark::State& state) {
  const std::size_t count = 1'000'000;
  std::vector<double> t = bench::spread(count, 0.0, 6000.0), x(6 * count, 1.5);
  for (auto _ : state) {
    __m128d rows[3] = {_mm_setzero_pd(), _mm_setzero_pd(), _mm_setzero_pd()}, times = _mm_setzero_pd();
    for (std::size_t i = 0; i < count; i += 2) {  // (count is even)
      for (std::size_t j = 0; j < 6; ++j) rows[j % 3] = _mm_or_pd(rows[j % 3], _mm_loadu_pd(x.data() + 6 * i + 2 * j));
      times = _mm_or_pd(times, _mm_loadu_pd(t.data() + i));
    }
    benchmark::DoNotOptimize(_mm_or_pd(_mm_or_pd(rows[0], rows[1]), _mm_or_pd(rows[2], times)));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(count));
  state.SetLabel("loads-only floor of a 1e6 batch: its rows and times read (56 B), nothing computed or stored");
}
BENCHMARK(BM_LoadBatchFloor)->Unit(benchmark::kMillisecond);
#endif
