// Numerical integrators on the same forced ODE as the closed forms (bench_burns.cpp): the CVODE
// reference (cw::reference, Adams, mass as a 7th state) at rtol 1e-10 and 1e-12, and Boost.Odeint
// (runge_kutta_dopri5, runge_kutta_fehlberg78: the C++ user's usual alternative). One benchmark
// iteration = one trajectory from the burn start to its end (t = 2667 s), final state only. Each
// reports `err`: max(|dr|/|r|, |dv|/|v|) of that final state against the closed form, which is
// itself verified to ~1e-15 against mpmath (tests/cw/test_linear_mass.cpp, bench_python.py).
// Argument: k, the tolerance is rtol = 10^-k.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cw/exponential_mass.hpp>
#include <cw/linear_mass.hpp>

#include "bench_common.hpp"

#if CW_BENCH_HAS_CVODE
#include <cw/reference_burn_plan.hpp>
#endif
#if CW_BENCH_HAS_ODEINT
#include <boost/numeric/odeint.hpp>
#endif

namespace {

cw::Vec6<double> closed_linear() {
  return cw::linear_mass_propagate<double>(bench::x0(), bench::kT, cw::MeanMotion<double>(bench::kN), bench::kM0, bench::kMdot, bench::ve());
}
cw::Vec6<double> closed_exponential() {
  return cw::exponential_mass_propagate<double>(bench::x0(), bench::kT, cw::MeanMotion<double>(bench::kN), bench::kChi, bench::kGamma, bench::ve());
}

double rtol_of(const benchmark::State& state) { return std::pow(10.0, -double(state.range(0))); }

}  // namespace

#if CW_BENCH_HAS_CVODE
static void cvode_case(benchmark::State& state, const cw::BurnPlan<double>& plan,
                       const cw::Vec6<double>& ref) {
  cw::reference::Options opt;
  const double rtol = rtol_of(state);
  // Absolute tolerances at the scale of the problem (|r| ~ 1-100 km, |v| ~ 1e-3 km/s, m ~ 1e2 kg).
  opt.tol.rtol = rtol;
  opt.tol.atol_position = rtol * 1e-3;
  opt.tol.atol_velocity = rtol * 1e-6;
  opt.tol.atol_mass = rtol * 1e-1;
  const cw::Vec6<double> x0 = bench::x0();
  const double tf = bench::kT;
  cw::Vec6<double> out = cw::Vec6<double>::Zero();
  long steps = 0;
  for (auto _ : state) {
    const auto r = cw::reference::integrate_burns(x0, 0.0, &tf, 1, bench::kN, plan, opt, out.data());
    if (!r) {
      state.SkipWithError(r.message);
      break;
    }
    steps = r.value.steps;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["err"] = bench::state_error(out, ref);
  state.counters["steps"] = double(steps);
}
static void BM_CvodeLinear(benchmark::State& state) {
  cvode_case(state, bench::linear_plan(), closed_linear());
}
static void BM_CvodeExponential(benchmark::State& state) {
  cvode_case(state, bench::exponential_plan(), closed_exponential());
}
BENCHMARK(BM_CvodeLinear)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CvodeExponential)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
#endif

#if CW_BENCH_HAS_ODEINT
namespace {

using State7 = std::array<double, 7>;  // [x y z vx vy vz m]

// The same forced CW ODE as CVODE's: mass integrated, thrust sgn ve mdot / m (linear) or
// sgn ve gamma (m - chi m0) / m (exponential), chief thrusting (sgn = +1).
struct ForcedCw {
  bool exponential = false;
  void operator()(const State7& s, State7& d, double /*t*/) const {
    const double n = bench::kN;
    double flow = 0.0, k = 0.0;
    if (exponential) {
      flow = bench::kGamma * (s[6] - bench::kChi * bench::kEm0);
      k = flow / s[6];
    } else {
      flow = bench::kMdot;
      k = bench::kMdot / s[6];
    }
    d[0] = s[3];
    d[1] = s[4];
    d[2] = s[5];
    d[3] = 3.0 * n * n * s[0] + 2.0 * n * s[4] + k * 0.29;
    d[4] = -2.0 * n * s[3] + k * -0.29;
    d[5] = -n * n * s[2] + k * 0.29;
    d[6] = -flow;
  }
};

template <typename Stepper>
void odeint_case(benchmark::State& state, bool exponential) {
  namespace ode = boost::numeric::odeint;
  const double rtol = rtol_of(state);
  const cw::Vec6<double> ref = exponential ? closed_exponential() : closed_linear();
  const cw::Vec6<double> x0 = bench::x0();
  const double m0 = exponential ? bench::kEm0 * (bench::kChi + 1.0) : bench::kM0;
  State7 s{};
  std::size_t steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < 6; ++i) s[std::size_t(i)] = x0(i);
    s[6] = m0;
    // One absolute tolerance for all components (odeint's interface): at the velocity scale.
    steps = ode::integrate_adaptive(ode::make_controlled(rtol * 1e-6, rtol, Stepper()),
                                    ForcedCw{exponential}, s, 0.0, bench::kT, 10.0);
    benchmark::DoNotOptimize(s.data());
    benchmark::ClobberMemory();
  }
  cw::Vec6<double> out;
  for (int i = 0; i < 6; ++i) out(i) = s[std::size_t(i)];
  state.SetItemsProcessed(state.iterations());
  state.counters["err"] = bench::state_error(out, ref);
  state.counters["steps"] = double(steps);
}

}  // namespace

using Dopri5 = boost::numeric::odeint::runge_kutta_dopri5<State7>;
using Fehlberg78 = boost::numeric::odeint::runge_kutta_fehlberg78<State7>;
static void BM_OdeintDopri5Linear(benchmark::State& s) { odeint_case<Dopri5>(s, false); }
static void BM_OdeintFehlberg78Linear(benchmark::State& s) { odeint_case<Fehlberg78>(s, false); }
static void BM_OdeintDopri5Exponential(benchmark::State& s) { odeint_case<Dopri5>(s, true); }
static void BM_OdeintFehlberg78Exponential(benchmark::State& s) { odeint_case<Fehlberg78>(s, true); }
BENCHMARK(BM_OdeintDopri5Linear)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OdeintFehlberg78Linear)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OdeintDopri5Exponential)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OdeintFehlberg78Exponential)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
#endif
