// Thrust arcs in closed form: linear-mass and exponential-mass burn propagation (one state per
// call at times spread over the burn), and through a BurnPlan (what cwpy.propagate(burns=) runs).
#include <benchmark/benchmark.h>

#include <cw/burn.hpp>
#include <cw/exponential_mass.hpp>
#include <cw/linear_mass.hpp>
#include <vector>

#include "bench_common.hpp"

template <typename S>
static void BM_LinearMassPropagate(benchmark::State& state) {
  const std::vector<double> td = bench::spread(4096, 1.0, bench::kT);
  std::vector<S> t(td.begin(), td.end());
  const cw::Vec6<S> x0 = bench::x0().cast<S>();
  const cw::Vec3<S> ve = bench::ve().cast<S>();
  const S n = static_cast<S>(bench::kN), m0 = S(bench::kM0), mdot = S(bench::kMdot);
  for (auto _ : state) {
    for (const S ti : t) benchmark::DoNotOptimize(cw::linear_mass_propagate<S>(x0, ti, cw::MeanMotion<S>(n), m0, mdot, ve));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(t.size()));
}
BENCHMARK_TEMPLATE(BM_LinearMassPropagate, float);
BENCHMARK_TEMPLATE(BM_LinearMassPropagate, double);

// The final state of the standard burn only: the closed-form peer of one CVODE / odeint trajectory.
static void BM_LinearMassFinal(benchmark::State& state) {
  cw::Vec6<double> x0 = bench::x0();
  const cw::Vec3<double> ve = bench::ve();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x0);
    benchmark::DoNotOptimize(
        cw::linear_mass_propagate<double>(x0, bench::kT, cw::MeanMotion<double>(bench::kN), bench::kM0, bench::kMdot, ve));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinearMassFinal);

static void BM_ExponentialMassPropagate(benchmark::State& state) {
  const std::vector<double> t = bench::spread(1024, 1.0, bench::kT);
  const cw::Vec6<double> x0 = bench::x0();
  const cw::Vec3<double> ve = bench::ve();
  for (auto _ : state) {
    for (const double ti : t) {
      benchmark::DoNotOptimize(
          cw::exponential_mass_propagate<double>(x0, ti, cw::MeanMotion<double>(bench::kN), bench::kChi, bench::kGamma, ve));
    }
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(t.size()));
}
BENCHMARK(BM_ExponentialMassPropagate);

static void BM_ExponentialMassFinal(benchmark::State& state) {
  cw::Vec6<double> x0 = bench::x0();
  const cw::Vec3<double> ve = bench::ve();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x0);
    benchmark::DoNotOptimize(cw::exponential_mass_propagate<double>(x0, bench::kT, cw::MeanMotion<double>(bench::kN), bench::kChi, bench::kGamma, ve));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExponentialMassFinal);

// Through the plan machinery (arc lookup, sign, burnout bookkeeping), times over the burn and the
// coast after it.
static void BM_PlanPropagate(benchmark::State& state) {
  const cw::BurnPlan<double> plan = bench::linear_plan();
  const std::vector<double> t = bench::spread(4096, 1.0, 2.0 * bench::kT);
  const cw::Vec6<double> x0 = bench::x0();
  for (auto _ : state) {
    for (const double ti : t) benchmark::DoNotOptimize(cw::propagate<double>(x0, ti, cw::MeanMotion<double>(bench::kN), plan));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(t.size()));
}
BENCHMARK(BM_PlanPropagate);

// The same states and times through the batch call (cw::simd::linear_mass_propagate_batch: Phi x0
// and f, g vectorized across states at the active level).
#include "simd_dispatch.hpp"

static void BM_LinearMassPropagateBatch(benchmark::State& state) {
  const std::vector<double> t = bench::spread(4096, 1.0, bench::kT);
  std::vector<double> x0(6 * t.size()), out(6 * t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int c = 0; c < 6; ++c) x0[6 * i + c] = bench::x0()(c);
  const cw::Vec3<double> ve = bench::ve();
  const double ad[3] = {ve(0), ve(1), ve(2)};
  for (auto _ : state) {
    cw::simd::linear_mass_propagate_batch(x0.data(), t.data(), bench::kN, bench::kM0, bench::kMdot, ad,
                                          out.data(), t.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(t.size()));
  state.SetLabel(cw::simd::isa_name(cw::simd::active_isa()));
}
BENCHMARK(BM_LinearMassPropagateBatch);
