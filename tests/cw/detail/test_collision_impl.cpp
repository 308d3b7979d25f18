#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cw/collision.hpp"
#include "../arc_reference.hpp"

// The rounding hypotheses of the shared-table scan's skip tests (docs/strategy-ii-simd.md, "The
// quadratic skip bound": the linear test of table_range_max and the quadratic one of the lanes
// rest on them, and the bit-for-bit claims with them):
//   (H1) a table sample (table_samples) is within ef of F at its phase: |F_i - F(tau_i)| <= ef;
//   (H2) an F the engine computes inside [tau_j, tau_j+1] (case_sample at a phase rotated from an
//        interval end by small_sincos: refine_max_in's evaluations, and bisection midpoints, each
//        rotated from the one before, to table_range_max's depth limit) is at most F(tau) + 3 ef,
// with ef = table_bounds' rounding level of F. Measured here against F in long double from the
// arc's own coefficients (cosl, sinl: an evaluation independent of the engine's).

namespace {

// The engine's F at u.tau + off, rotated from u (refine_max_in's and the bisection's evaluation).
template <typename S>
cw::detail::ArcSample<S> rotated(const cw::HarmonicArc<S>& h, const cw::detail::ArcSample<S>& u, S off) {
  S cd, sd;
  cw::detail::small_sincos(off, cd, sd);
  return cw::detail::case_sample(h, u.tau + off, u.c * cd - u.s * sd, u.s * cd + u.c * sd);
}

struct Worst {
  double h1 = 0, h2 = 0;  // max |F_i - F| / ef and max (F - F_exact) / ef
  long cases = 0, samples = 0, evaluations = 0;
};

template <typename S>
void measure(const cw::HarmonicArc<S>& h, S tau1, Worst& worst) {
  cw::detail::PhaseTable<S> t;
  cw::detail::fill_phase_table(t, tau1);
  if (t.count < 2) return;
  const cw::detail::TableBounds<S> bd = cw::detail::table_bounds(h, tau1);
  if (!bd.finite || !(bd.ef > S(0))) return;
  const long double ef = bd.ef;
  S f[cw::detail::kPhaseTableSlots];
  cw::detail::table_samples(h, t, f);
  ++worst.cases;
  for (int i = 0; i < t.count; ++i, ++worst.samples) {
    worst.h1 = std::max(worst.h1, double(fabsl((long double)f[i] - cw_test::arc_f_long(h, t.tau[i])) / ef));
  }
  const auto h2 = [&](const cw::detail::ArcSample<S>& u, S off) {
    const cw::detail::ArcSample<S> x = rotated(h, u, off);
    // the phase the engine means: u's plus the offset, exactly (its tau is that sum rounded)
    const long double tau = (long double)u.tau + (long double)off;
    worst.h2 = std::max(worst.h2, double(((long double)x.f - cw_test::arc_f_long(h, tau)) / ef));
    ++worst.evaluations;
    return x;
  };
  for (int j = 0; j + 1 < t.count; ++j) {
    const cw::detail::ArcSample<S> u{t.tau[j], t.c[j], t.s[j], f[j], S(0), S(0)};
    const S width = t.tau[j + 1] - t.tau[j];
    for (int k = 1; k < 8; ++k) h2(u, width * S(k) / S(8));
    // table_range_max's bisection to its depth limit: each midpoint rotated from the previous
    // one (the right half's u is the midpoint), the chain whose rotation errors add up most
    cw::detail::ArcSample<S> mid = u;
    S half = width / S(2);
    for (int depth = 0; depth < 40; ++depth, half /= S(2)) mid = h2(mid, half);
    for (int k = 1; k < 4; ++k) h2(mid, half * S(k) / S(4));
  }
}

// Arcs of collision cases (the Strategy II shape) and random coast arcs, over scales of r0.
template <typename S>
Worst measure_all() {
  Worst worst;
  const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
  const S period = S(2 * cw::kPi) / n;
  for (const S r0 : {S(1e-6), S(3), S(1e3)}) {
    for (int th = 0; th < 360; th += 24) {
      for (int ph = 0; ph <= 180; ph += 20) {
        const cw::Vec3<S> r = cw::sphere_point_rsw(r0, S(th), S(ph));
        for (const S tc : {S(600), S(1250), S(2400), S(2667), S(4000), S(7000), S(1.9) * period}) {
          const auto v = cw::collision_velocity<S>(r, tc, cw::MeanMotion<S>(n));
          if (!v) continue;
          // (fixed-size halves: GCC 12 flags the comma initializer's packet load of a
          // Vec3<float> with -Warray-bounds)
          cw::Vec6<S> x0;
          x0.template head<3>() = r;
          x0.template tail<3>() = v.value;
          measure(cw::harmonic_arc(x0, n), n * tc, worst);
        }
      }
    }
  }
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), lg(-3.0, 3.0);
  for (int i = 0; i < 400; ++i) {
    cw::Vec6<S> x0;
    const double scale = std::pow(10.0, lg(rng));
    for (int k = 0; k < 3; ++k) x0(k) = S(scale * unit(rng));
    for (int k = 3; k < 6; ++k) x0(k) = S(scale * double(n) * std::pow(10.0, lg(rng) / 3) * unit(rng));
    measure(cw::harmonic_arc(x0, n), S(0.01 + 1.995 * cw::kPi * (unit(rng) + 1.0)), worst);  // < 4 pi
  }
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE("table scan: the rounding hypotheses H1 and H2 hold, measured", "[collision]", float,
                   double) {
  const Worst w = measure_all<TestType>();
  WARN("H1: max |F_i - F| = " << w.h1 << " ef over " << w.samples << " samples; H2: max F - F_exact = "
                              << w.h2 << " ef over " << w.evaluations << " rotated evaluations (" << w.cases
                              << " arcs)");
  REQUIRE(w.cases > 1000);
  CHECK(w.h1 <= 1.0);
  CHECK(w.h2 <= 3.0);
}
