// Tests for cw/exponential_mass.hpp.
//
// Reference: tests/data/exponential_mass_reference.txt, written by tests/data/gen_exponential_mass.py
// (50-digit mpmath quadrature of the Duhamel integral; geometric-series cross-check on every 5th case
// with chi >= 1.5). Grid: n t in [1e-6, 60], gamma t in [1e-8, 1e3], chi in [1e-3, 1e3] (chi = 1 and
// chi = 5 included), random exhaust directions (every 7th along one RSW axis) and initial states, LEO
// and GEO mean motions. The error measure is the normwise relative error of the position block and
// of the velocity block separately, for the particular (thrust) part and for the total state. Every
// row is used for double; for float only the rows whose inputs are all floats (kind "f"). The worst
// errors are printed with CW_TEST_REPORT=1, per regime of cw/detail/exponential_mass_impl.hpp:
// (Q) quadrature with n t < 1, (Q) with n t >= 1, (G) geometric series (chi >= 4, n t >= 1), (QG)
// quadrature on [0, s2] plus the series on [s2, t] (chi < 4, gamma > n, n (t - s2) >= 1).

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "cw/constant_acceleration.hpp"
#include "cw/exponential_mass.hpp"
#include "reference_rows.hpp"
#include "test_support.hpp"

namespace {

template <typename S>
struct EmTol;
// Bounds a little above the worst case measured over the reference grid (CW_TEST_REPORT=1; gcc
// -O3, x86-64); the table is in the report of the test run and in cw/exponential_mass.hpp.
// Required: 1e-12 (double), 1e-5 (float).
template <>
struct EmTol<double> {
  static constexpr double kParticular = 4e-15;  // measured 1.7e-15
  static constexpr double kTotal = 1e-14;       // measured 4.2e-15
};
template <>
struct EmTol<float> {
  static constexpr double kParticular = 1.5e-7;  // measured 5.7e-8
  static constexpr double kTotal = 4e-6;         // measured 1.5e-6
};

struct EmRow : cw_test::ArcRow {
  double n = 0, t = 0, chi = 0, gamma = 0;
};

const std::vector<EmRow>& em_rows() {
  static const std::vector<EmRow> rows =
      cw_test::read_arc_rows<EmRow>("exponential_mass_reference.txt", [](EmRow& r, auto next) {
        r.n = next();
        r.t = next();
        r.chi = next();
        r.gamma = next();
      });
  return rows;
}

using cw_test::block_err;

int regime_of(const EmRow& r) {
  const int g = cw::detail::em_regime(r.n, r.t, r.chi, r.gamma);
  if (g >= 1) return g + 1;
  return r.n * r.t < 1.0 ? 0 : 1;
}

constexpr int kRegimes = 4;
const char* const kRegimeName[kRegimes] = {"Q (quadrature, nt<1)", "Q (quadrature, nt>=1)",
                                           "G (series, chi>=4, nt>=1)",
                                           "QG (quadrature + series tail)"};

}  // namespace

TEMPLATE_TEST_CASE("exponential-mass arc matches the 50-digit reference", "[exponential_mass]",
                   float, double) {
  using S = TestType;
  const auto& rows = em_rows();
  REQUIRE(rows.size() > 500);
  double worst_part[kRegimes] = {0, 0, 0, 0};
  double worst_total[kRegimes] = {0, 0, 0, 0};
  std::size_t used = 0;
  for (const EmRow& r : rows) {
    if (sizeof(S) == 4 && !r.is_float) continue;
    ++used;
    const cw::Vec3<S> a(S(r.a[0]), S(r.a[1]), S(r.a[2]));
    cw::Vec6<S> x0;
    for (int i = 0; i < 6; ++i) x0(i) = S(r.x0[i]);
    const cw::Vec6<S> p =
        cw::exponential_mass_particular<S>(S(r.t), cw::MeanMotion<S>(S(r.n)), S(r.chi), S(r.gamma), a);
    const cw::Vec6<S> x =
        cw::exponential_mass_propagate<S>(x0, S(r.t), cw::MeanMotion<S>(S(r.n)), S(r.chi), S(r.gamma), a);
    const double ep = std::max(block_err(p.template head<3>(), r.part),
                               block_err(p.template tail<3>(), r.part + 3));
    const double et = std::max(block_err(x.template head<3>(), r.total),
                               block_err(x.template tail<3>(), r.total + 3));
    const int g = regime_of(r);
    worst_part[g] = std::max(worst_part[g], ep);
    worst_total[g] = std::max(worst_total[g], et);
    if (!(ep <= EmTol<S>::kParticular) || !(et <= EmTol<S>::kTotal)) {
      INFO("n=" << r.n << " t=" << r.t << " chi=" << r.chi << " gamma=" << r.gamma
                << " nt=" << r.n * r.t << " gt=" << r.gamma * r.t << " A=" << r.a[0] << ","
                << r.a[1] << "," << r.a[2] << " err particular " << ep << " total " << et);
      CHECK(ep <= EmTol<S>::kParticular);
      CHECK(et <= EmTol<S>::kTotal);
    }
  }
  CHECK(used > 300);
  for (int g = 0; g < kRegimes; ++g) {
    cw_test::report<S>((std::string("exp mass particular, ") + kRegimeName[g]).c_str(),
                       worst_part[g]);
    cw_test::report<S>((std::string("exp mass total,      ") + kRegimeName[g]).c_str(),
                       worst_total[g]);
  }
}

TEMPLATE_TEST_CASE("exponential-mass arc tends to constant acceleration as gamma -> 0",
                   "[exponential_mass]", float, double) {
  using S = TestType;
  // w(s) = gamma / (chi e^(gamma s) + 1) = gamma / (chi + 1) (1 + O(gamma s)): the relative
  // difference to the constant acceleration A gamma / (chi + 1) is O(gamma t) with a coefficient
  // chi / (chi + 1) times a phase-dependent factor <= 1: checked as <= gamma t + rounding.
  const double phases[] = {1e-6, 1e-3, 0.3, 0.99, 1.0, 2.5, 6.3, 40.0};
  const double gts[] = {1e-4, 1e-6, 1e-9, 1e-12};
  const double chis[] = {1e-3, 1.0, 5.0, 1e3};
  const double n = 1.1e-3;
  const cw::Vec3<S> a(S(0.8), S(-1.3), S(0.45));
  double worst_ratio = 0, worst_excess = 0;
  const double eps = std::numeric_limits<S>::epsilon();
  for (double ph : phases) {
    for (double gt : gts) {
      for (double chi : chis) {
        const double t = ph / n;
        const double gamma = gt / t;
        const cw::Vec6<S> p = cw::exponential_mass_particular<S>(S(t), cw::MeanMotion<S>(S(n)), S(chi), S(gamma), a);
        const cw::Vec3<S> ac = a * S(gamma / (chi + 1.0));
        const cw::Vec6<S> q = cw::constant_acceleration_particular<S>(S(t), cw::MeanMotion<S>(S(n)), ac);
        const double e = std::max(cw_test::rel_err(p.template head<3>(), q.template head<3>()),
                                  cw_test::rel_err(p.template tail<3>(), q.template tail<3>()));
        worst_ratio = std::max(worst_ratio, e / gt);
        worst_excess = std::max(worst_excess, (e - gt) / eps);
      }
    }
  }
  cw_test::report<S>("exp mass vs constant accel, max rel diff / (gamma t)", worst_ratio);
  cw_test::report<S>("exp mass vs constant accel, max (rel diff - gamma t) / eps", worst_excess);
  CHECK(worst_excess <= 16.0);
}

TEMPLATE_TEST_CASE("exponential-mass arc: series, split and quadrature agree across the switches",
                   "[exponential_mass]", float, double) {
  using S = TestType;
  // Both regimes evaluated on the same inputs (chi >= 4, n t >= 1, where either applies).
  double worst = 0;
  const double n = 1.1e-3;
  for (double ph : {1.0, 2.0, 3.14159, 6.28, 20.0, 60.0}) {
    for (double gt : {1e-8, 1e-3, 0.5, 3.0, 40.0, 1e3}) {
      for (double chi : {4.0, 5.0, 30.0, 1e3}) {
        const double t = ph / n, gamma = gt / t;
        const double th = n * t, th_lo = std::fma(n, t, -th);
        const auto g = cw::detail::em_kernels_series(n, t, chi, gamma, th, th_lo);
        const auto q = cw::detail::em_kernels_quadrature(n, t, chi, gamma, th, th_lo);
        const double scale_v = std::fabs(g.l0), scale_r = std::fabs(g.t) + std::fabs(g.s);
        worst = std::max({worst, std::fabs(g.s - q.s) / scale_r, std::fabs(g.t - q.t) / scale_r,
                          std::fabs(g.x - q.x) / scale_r, std::fabs(g.c1 - q.c1) / scale_v,
                          std::fabs(g.c - q.c) / scale_v});
      }
    }
  }
  cw_test::report<S>("exp mass series vs quadrature kernels (scaled)", worst);
  CHECK(worst <= 1e-14);
  // (QG) (quadrature head + series tail) against the full quadrature, chi < 4, gamma > n.
  double worst_qg = 0;
  int used = 0;
  for (double ph : {1.0, 2.0, 3.14159, 6.28, 20.0, 60.0}) {
    for (double gt : {3.0, 40.0, 200.0, 1e3}) {
      for (double chi : {1e-3, 0.3, 1.0, 2.5, 3.99}) {
        const double t = ph / n, gamma = gt / t;
        if (cw::detail::em_regime(n, t, chi, gamma) != 2) continue;
        ++used;
        const double th = n * t, th_lo = std::fma(n, t, -th);
        const auto g = cw::detail::em_kernels(n, t, chi, gamma, th, th_lo);
        const auto q = cw::detail::em_kernels_quadrature(n, t, chi, gamma, th, th_lo);
        const double scale_v = std::fabs(g.l0), scale_r = std::fabs(g.t) + std::fabs(g.s);
        worst_qg = std::max({worst_qg, std::fabs(g.s - q.s) / scale_r, std::fabs(g.t - q.t) / scale_r,
                             std::fabs(g.x - q.x) / scale_r, std::fabs(g.c1 - q.c1) / scale_v,
                             std::fabs(g.c - q.c) / scale_v});
      }
    }
  }
  cw_test::report<S>("exp mass split (QG) vs full quadrature kernels (scaled)", worst_qg);
  CHECK(used > 20);
  CHECK(worst_qg <= 1e-14);
}

TEMPLATE_TEST_CASE("exponential-mass arc of zero length is zero", "[exponential_mass]", float,
                   double) {
  using S = TestType;
  const cw::Vec3<S> a(S(1), S(2), S(3));
  CHECK(cw::exponential_mass_particular<S>(S(0), cw::MeanMotion<S>(S(1e-3)), S(5), S(0.1), a) ==
        cw::Vec6<S>::Zero());
}

TEST_CASE("exponential-mass arc: timing", "[exponential_mass][timing]") {
  // Rough cost per call (printed with CW_TEST_REPORT=1): for each reference row the fastest of 5
  // calls (to discount preemption), then the mean and the worst over the rows, per regime.
  const auto& rows = em_rows();
  double sink = 0;
  double sum_us[kRegimes] = {0, 0, 0, 0}, worst_us[kRegimes] = {0, 0, 0, 0};
  int count[kRegimes] = {0, 0, 0, 0};
  for (const EmRow& r : rows) {
    const cw::Vec3<double> a(r.a[0], r.a[1], r.a[2]);
    double best = 1e300;
    for (int rep = 0; rep < 5; ++rep) {
      const auto c0 = std::chrono::steady_clock::now();
      const auto p = cw::exponential_mass_particular<double>(r.t, cw::MeanMotion<double>(r.n), r.chi, r.gamma, a);
      const auto c1 = std::chrono::steady_clock::now();
      sink += p(0);
      best = std::min(best, std::chrono::duration<double, std::micro>(c1 - c0).count());
    }
    const int g = regime_of(r);
    sum_us[g] += best;
    worst_us[g] = std::max(worst_us[g], best);
    ++count[g];
  }
  for (int g = 0; g < kRegimes; ++g) {
    if (count[g] == 0) continue;
    cw_test::report<double>((std::string("exp mass time per call (us), mean, ") + kRegimeName[g]).c_str(),
                            sum_us[g] / count[g]);
    cw_test::report<double>((std::string("exp mass time per call (us), worst, ") + kRegimeName[g]).c_str(),
                            worst_us[g]);
  }
  CHECK(std::isfinite(sink));
}
