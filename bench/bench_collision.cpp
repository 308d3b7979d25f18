// Collision geometry: collision velocity (eqs. (32)-(34)), one Strategy II case with the exact
// continuous r_max, and the dissertation's whole Strategy II grid (73 x 37 x 361 = 975061 cases).
#include <benchmark/benchmark.h>

#include <cw/collision.hpp>
#include <cw/collision_batch.hpp>
#include <cw/targeting.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "collision_lanes_kernels.hpp"
#include "bench_common.hpp"
#include "collision_lanes.hpp"
#include "collision_map.hpp"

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
  /// The 2701 start points r0 (km, RSW), in the grid's direction order (theta major).
  std::vector<cw::Vec3<double>> directions() const {
    std::vector<cw::Vec3<double>> r0;
    for (const double t : th) {
      for (const double p : ph) r0.push_back(cw::sphere_point_rsw(g.r0, t, p));
    }
    return r0;
  }
};

// The grid engine (collision_batch.hpp): per-t_c shared factors and the pruned table scan;
// `map` is cw::collision_map or the compiled cw::simd::collision_map (the same contract). With
// tc_stride > 1, every tc_stride-th t_c only (no README counts then).
template <typename Map>
static void strategy_ii_scan(benchmark::State& state, const Map& map, std::size_t tc_stride = 1) {
  const StrategyIIGrid grid;
  std::vector<double> tc;
  for (std::size_t i = 0; i < grid.tc.size(); i += tc_stride) tc.push_back(grid.tc[i]);
  cw::CollisionGrid<double> g = grid.g;
  g.tc = tc.data(), g.n_tc = tc.size();
  const std::size_t total = g.size();
  std::vector<double> v0(3 * total), speed(total), r_max(total), t_r_max(total), y_max(total);
  std::vector<cw::StatusCode> status(total);
  const cw::CollisionMapOutput<double> out{v0.data(), speed.data(), r_max.data(), t_r_max.data(),
                                           y_max.data(), status.data()};
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const cw::Error e = map(g, out, threads);
    if (!e.ok()) state.SkipWithError(e.message);
    benchmark::DoNotOptimize(r_max.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(total));
  state.counters["cases"] = double(total);
  state.counters["threads"] = double(threads == 0 ? std::thread::hardware_concurrency() : threads);
  if (tc_stride != 1) return;
  // The README's counts (971849 with r_max <= 610 km, 975061 <= 2000 km of which 1606 with
  // V0 >= 1 km/s) check that the scan computed the right thing.
  state.counters["count_610"] = double(cw::count_within(r_max.data(), status.data(), total, 610.0));
  state.counters["count_2000"] = double(cw::count_within(r_max.data(), status.data(), total, 2000.0));
  state.counters["count_fast"] =
      double(cw::count_fast(r_max.data(), speed.data(), status.data(), total, 2000.0, 1.0));
}

static void BM_StrategyIIScan(benchmark::State& state) {
  strategy_ii_scan(state, [](const cw::CollisionGrid<double>& g, const cw::CollisionMapOutput<double>& out,
                             unsigned threads) { return cw::collision_map(g, out, threads); });
}
BENCHMARK(BM_StrategyIIScan)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Iterations(3);

// The same grid through the compiled entry point (src/simd/collision_map.hpp: blocks of W
// directions at one t_c through collision_lanes_cases, at cw::simd::active_isa(); CW_SIMD=<level>
// forces one), what cwpy.collision_map runs.
static void BM_StrategyIIScanSimd(benchmark::State& state) {
  state.SetLabel(cw::simd::isa_name(cw::simd::active_isa()));
  strategy_ii_scan(state, [](const cw::CollisionGrid<double>& g, const cw::CollisionMapOutput<double>& out,
                             unsigned threads) { return cw::simd::collision_map(g, out, threads); });
}
BENCHMARK(BM_StrategyIIScanSimd)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Iterations(3);

// The compiled grid on BM_StrategyIICases' cases (every 19th t_c: 19 x 2701 = 51319), one
// thread: its time per case less BM_StrategyIICases/<level>'s is the work around the kernel (the
// outputs into the grid's layout, the items, the t_c factors). (Not named BM_StrategyIIScan*:
// bench/format_results.py reports those per grid, this one per case like BM_StrategyIICases.)
static void BM_StrategyIICasesGrid(benchmark::State& state) {
  state.SetLabel(cw::simd::isa_name(cw::simd::active_isa()));
  strategy_ii_scan(state, [](const cw::CollisionGrid<double>& g, const cw::CollisionMapOutput<double>& out,
                             unsigned threads) { return cw::simd::collision_map(g, out, threads); }, 19);
}
BENCHMARK(BM_StrategyIICasesGrid)->Arg(1)->Unit(benchmark::kMicrosecond);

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

// --- The lanes prototype (issue 14; src/simd/collision_lanes.hpp) --------------------------------
// The README grid's directions at every 19th t_c (19 times x 2701 directions = 51319 cases: the
// per-case cost does not depend on the subset), arcs and bounds built outside the timing. Each
// benchmark reports ns per case (items/s inverted by bench/format_results.py or by hand).

struct StrategyIIArcs {
  std::vector<cw::detail::CollisionTime<double>> times;
  std::vector<std::vector<cw::HarmonicArc<double>>> h;  // per t_c, the regular directions
  std::vector<std::vector<cw::detail::TableBounds<double>>> bd;
  std::size_t cases = 0;
  StrategyIIArcs() {
    const StrategyIIGrid grid;
    const double min_rcond = cw::TargetingOptions<double>{}.min_rcond;
    for (std::size_t i = 0; i < grid.tc.size(); i += 19) {
      times.emplace_back();
      cw::detail::collision_time(times.back(), grid.tc[i], bench::kN, min_rcond);
      h.emplace_back();
      bd.emplace_back();
      for (const double th : grid.th) {
        for (const double ph : grid.ph) {
          const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, th, ph);
          const auto v = cw::detail::collision_velocity_at(times.back(), r0);
          if (!v) continue;
          cw::Vec6<double> x0;
          x0 << r0, v.value;
          h.back().push_back(cw::harmonic_arc(x0, bench::kN));
          bd.back().push_back(cw::detail::table_bounds(h.back().back(), times.back().tau1));
        }
      }
      cases += h.back().size();
    }
  }
};

const StrategyIIArcs& strategy_ii_arcs() {
  static const StrategyIIArcs arcs;
  return arcs;
}

// Steps 1-2 of the scalar engine: table_samples and table_range_max's first skip test per
// interval (the kept count stands for the work after it).
static void BM_StrategyIISamplesScalar(benchmark::State& state) {
  const StrategyIIArcs& a = strategy_ii_arcs();
  double f[cw::detail::kPhaseTableSlots];
  for (auto _ : state) {
    long kept = 0;
    for (std::size_t i = 0; i < a.times.size(); ++i) {
      const cw::detail::PhaseTable<double>& t = a.times[i].table;
      for (std::size_t k = 0; k < a.h[i].size(); ++k) {
        const int jb = cw::detail::table_samples(a.h[i][k], t, f);
        const double slack = a.bd[i][k].mf * (t.step * t.step / 8.0) * 1.0001 + 4.0 * a.bd[i][k].ef;
        for (int j = 0; j + 1 < t.count; ++j) kept += !((f[j] > f[j + 1] ? f[j] : f[j + 1]) + slack < f[jb]);
      }
    }
    benchmark::DoNotOptimize(kept);
    state.counters["kept_per_case"] = double(kept) / double(a.cases);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.cases));
}
BENCHMARK(BM_StrategyIISamplesScalar)->Unit(benchmark::kMicrosecond);

// Steps 1-2 in lanes for one block of W directions at one t_c (collision_lanes_samples), with
// their outputs: the arcs of directions k .. k + W - 1 of t_c index i gathered into lanes, F at
// every sample (f[j * W + l]), the largest per lane, where it is first reached, the kept bits.
struct LaneBlockSamples {
  static constexpr int kW = cw::detail::kCollisionLanes<double>;
  alignas(64) double f[cw::detail::kPhaseTableSamples * kW];
  alignas(64) double top[kW];
  int first[kW];
  std::uint64_t keep[kW];
  cw::detail::ArcLanes<double, kW> lanes;

  // (linear: the quadratic skip test switched off, an infinite margin)
  void run(cw::simd::Isa isa, const StrategyIIArcs& a, std::size_t i, std::size_t k, bool linear = false) noexcept {
    const cw::detail::PhaseTable<double>& t = a.times[i].table;
    cw::detail::arc_lanes<double, kW>(a.h[i].data() + k, a.bd[i].data() + k, t, lanes);
    if (linear) {
      for (double& m : lanes.quad) m = std::numeric_limits<double>::infinity();
    }
    cw::simd::collision_lanes_samples(isa, lanes, t, f, top, first, keep);
  }
};

// The same steps in lanes (8 directions per call) at the level given as the argument (1 sse2,
// 2 avx2, 3 avx512), the arcs gathered into lanes inside the timing.
static void BM_StrategyIISamplesLanes(benchmark::State& state) {
  constexpr int kW = LaneBlockSamples::kW;
  const auto isa = static_cast<cw::simd::Isa>(state.range(0));
  if (!cw::simd::isa_available(isa)) {
    state.SkipWithError("level not available");
    return;
  }
  const StrategyIIArcs& a = strategy_ii_arcs();
  LaneBlockSamples b;
  for (auto _ : state) {
    long kept = 0;
    for (std::size_t i = 0; i < a.times.size(); ++i) {
      for (std::size_t k = 0; k + kW <= a.h[i].size(); k += kW) {  // (the tail of < 8: left out)
        b.run(isa, a, i, k);
        for (int l = 0; l < kW; ++l) kept += __builtin_popcountll(b.keep[l]);
      }
    }
    benchmark::DoNotOptimize(kept);
    state.counters["kept_per_case"] = double(kept) / double(a.cases);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.cases));
  state.SetLabel(cw::simd::isa_name(isa));
}
BENCHMARK(BM_StrategyIISamplesLanes)->DenseRange(1, 3)->Unit(benchmark::kMicrosecond);

// The shape of the work left for step 3 (counters only, one pass at the best level): the share of
// lanes whose kept intervals are at most the two next to the largest sample (what a lanes
// refinement would take without falling back to scalar code), of lanes with 0-1, 2, 3 or more
// kept intervals, the kept intervals with the linear skip test alone (kept_linear_per_case) and the slots step 3 runs
// per register of 4 lanes (AVX2) and 8 lanes (AVX-512): the most kept intervals of its lanes.
static void BM_StrategyIIKeptShape(benchmark::State& state) {
  constexpr int kW = LaneBlockSamples::kW;
  const cw::simd::Isa isa = cw::simd::best_isa();
  if (isa == cw::simd::Isa::kScalar) {
    state.SkipWithError("no lanes level in this build");
    return;
  }
  const StrategyIIArcs& a = strategy_ii_arcs();
  LaneBlockSamples b;
  for (auto _ : state) {
  }
  double near = 0, lanes_seen = 0, by_count[4] = {0, 0, 0, 0}, kept = 0, kept_linear = 0;
  double slots4 = 0, slots8 = 0, slots4_linear = 0, slots8_linear = 0;
  const auto slots = [&b](int from, int lanes) {
    int most = 0;
    for (int l = from; l < from + lanes; ++l) most = std::max(most, __builtin_popcountll(b.keep[l]));
    return double(most);
  };
  for (std::size_t i = 0; i < a.times.size(); ++i) {
    for (std::size_t k = 0; k + kW <= a.h[i].size(); k += kW) {
      b.run(isa, a, i, k, true);
      for (int l = 0; l < kW; ++l) kept_linear += __builtin_popcountll(b.keep[l]);
      slots8_linear += slots(0, 8), slots4_linear += slots(0, 4) + slots(4, 4);
      b.run(isa, a, i, k);
      slots8 += slots(0, 8), slots4 += slots(0, 4) + slots(4, 4);
      for (int l = 0; l < kW; ++l) {
        const int jb = b.first[l];
        const std::uint64_t around = jb > 0 ? std::uint64_t(3) << (jb - 1) : std::uint64_t(1);
        near += (b.keep[l] & ~around) == 0 ? 1 : 0;
        const int c = __builtin_popcountll(b.keep[l]);
        kept += c;
        by_count[c <= 1 ? 0 : (c > 3 ? 3 : c - 1)] += 1;
        lanes_seen += 1;
      }
    }
  }
  state.counters["near_max_share"] = near / lanes_seen;
  state.counters["kept_per_case"] = kept / lanes_seen;
  state.counters["kept_linear_per_case"] = kept_linear / lanes_seen;
  state.counters["slots_per_4_lanes"] = slots4 / (lanes_seen / 4);
  state.counters["slots_per_8_lanes"] = slots8 / (lanes_seen / 8);
  state.counters["slots_per_4_lanes_linear"] = slots4_linear / (lanes_seen / 4);
  state.counters["slots_per_8_lanes_linear"] = slots8_linear / (lanes_seen / 8);
  state.counters["kept0or1_share"] = by_count[0] / lanes_seen;
  state.counters["kept2_share"] = by_count[1] / lanes_seen;
  state.counters["kept3_share"] = by_count[2] / lanes_seen;
  state.counters["kept4plus_share"] = by_count[3] / lanes_seen;
}
BENCHMARK(BM_StrategyIIKeptShape)->Iterations(1);

// The whole case (collision_case_at's every output) on the same 51319 cases: collision_case_at
// per direction (level 0) or collision_lanes_cases in blocks of W directions at a level. Counters:
// the share of the lanes the scalar code redid, by reason (detail::CaseLanesExits).
static void BM_StrategyIICases(benchmark::State& state) {
  const auto isa = static_cast<cw::simd::Isa>(state.range(0));
  if (!cw::simd::isa_available(isa)) {
    state.SkipWithError("level not available");
    return;
  }
  const StrategyIIArcs& a = strategy_ii_arcs();
  const std::vector<cw::Vec3<double>> r0 = StrategyIIGrid{}.directions();
  constexpr std::size_t kW = std::size_t(cw::detail::kCollisionLanes<double>);
  cw::simd::CollisionLaneCases<double> out;
  double redo[5] = {0, 0, 0, 0, 0};  // time, prologue, window, bisect, refines
  for (auto _ : state) {
    for (const auto& ct : a.times) {
      for (std::size_t k0 = 0; k0 < r0.size(); k0 += kW) {
        const std::size_t count = std::min(kW, r0.size() - k0);
        if (isa == cw::simd::Isa::kScalar) {
          for (std::size_t l = 0; l < count; ++l) {
            const auto c = cw::detail::collision_case_at<double>(ct, r0[k0 + l], false);
            out.r_max[l] = c.value.r_max;
          }
        } else {
          cw::simd::collision_lanes_cases(isa, ct, r0.data() + k0, count, out);
        }
        benchmark::DoNotOptimize(out.r_max);
      }
    }
  }
  std::size_t cases = 0;
  for (const auto& ct : a.times) {  // the counters, untimed
    for (std::size_t k0 = 0; k0 < r0.size(); k0 += kW, cases += std::min(kW, r0.size() - k0)) {
      cw::detail::CaseLanesExits e;
      const std::size_t count = std::min(kW, r0.size() - k0);
      cw::simd::collision_lanes_cases_exits(isa, ct, r0.data() + k0, count, out, e);
      const std::uint64_t m[5] = {e.time, e.prologue, e.window, e.bisect, e.refines};
      for (int i = 0; i < 5; ++i) redo[i] += double(__builtin_popcountll(m[i]));
    }
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(cases));
  state.SetLabel(cw::simd::isa_name(isa));
  const char* names[5] = {"redo_time", "redo_prologue", "redo_window", "redo_bisect", "redo_refines"};
  for (int i = 0; i < 5; ++i) state.counters[names[i]] = redo[i] / double(cases);
}
BENCHMARK(BM_StrategyIICases)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// The floors of this method (docs/strategy-ii-simd.md, "The floors"): the level's kernel called
// directly (no dispatcher, no scalar redo) on the t_c the lanes take: mode 0, without step 3 (the
// prologue, steps 1-2 and the output stores, what any certified exact scan of the table pays);
// mode 1, the whole kernel; mode 2, one refinement per lane (the interval next to its largest
// sample, refined as the engine does) without any certificate, second interval or bisection: the
// least a refined maximum costs with this method. Arguments: level (2 avx2, 3 avx512), mode.
// ns per case = CPU time / the cases counter.
static void BM_StrategyIICasesFloor(benchmark::State& state) {
  const auto isa = static_cast<cw::simd::Isa>(state.range(0));
  const int mode = int(state.range(1));
  if (!cw::simd::isa_available(isa) || isa == cw::simd::Isa::kScalar || isa == cw::simd::Isa::kSse2) {
    state.SkipWithError("level not available");
    return;
  }
  using Kernel = cw::simd::LanesKernel<double>;
  const bool avx2 = isa == cw::simd::Isa::kAvx2;
  const Kernel kernels[3] = {
      avx2 ? Kernel(&cw::simd::avx2::collision_lanes_floor) : Kernel(&cw::simd::avx512::collision_lanes_floor),
      avx2 ? Kernel(&cw::simd::avx2::collision_lanes_cases) : Kernel(&cw::simd::avx512::collision_lanes_cases),
      avx2 ? Kernel(&cw::simd::avx2::collision_lanes_floor_refine)
           : Kernel(&cw::simd::avx512::collision_lanes_floor_refine)};
  const Kernel kernel = kernels[mode];
  const StrategyIIArcs& a = strategy_ii_arcs();
  const std::vector<cw::Vec3<double>> r0 = StrategyIIGrid{}.directions();
  constexpr std::size_t kW = std::size_t(cw::detail::kCollisionLanes<double>);
  std::vector<cw::detail::CaseTime<double>> times;  // the t_c the lanes take (the dispatcher's test)
  for (const auto& ct : a.times) {
    if (const cw::simd::LaneTime<double> lt = cw::simd::lane_time(ct); lt.lanes) times.push_back(lt.kernel);
  }
  static cw::simd::LaneBlock<double> io;
  double cases = 0;
  for (auto _ : state) {
    cases = 0;
    for (const auto& ct : times) {
      for (std::size_t k0 = 0; k0 + kW <= r0.size(); k0 += kW) {  // (the tail of < 8: left out)
        cw::simd::load_directions(r0.data() + k0, kW, io);
        benchmark::DoNotOptimize(kernel(ct, io));
        benchmark::DoNotOptimize(io.r_max[0]);
        cases += double(kW);
      }
    }
  }
  state.counters["cases"] = cases;
  state.SetItemsProcessed(state.iterations() * std::int64_t(cases));
  const char* labels[3] = {" floor: no step 3", " whole kernel", " floor: one refinement, no certificate"};
  state.SetLabel(std::string(cw::simd::isa_name(isa)) + labels[mode]);
}
BENCHMARK(BM_StrategyIICasesFloor)->ArgsProduct({{2, 3}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
