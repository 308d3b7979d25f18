// The Strategy II lanes (src/simd/collision_lanes.hpp) against the scalar engine: on the grid of
// test_collision.cpp's shared-table test (r0 = 3 km, 19 x 13 directions, t_c from 600 s to 1.9
// orbits and the singular times) and corners (r0 = 0 and -0, 1e-9 km, 1e6 km; a tail of 3
// directions; every lane one direction; t_c just below and above the table's two orbits), float
// and double, at every level this machine has (or CW_SIMD's): collision_lanes_cases gives every
// output of detail::collision_case_at bit for bit (status included), and (double) its steps 1-2
// alone give table_samples' F, largest sample and kept intervals; and the kernel's quotient by a
// t_c's divisor (FMA at AVX2 / AVX-512, detail::lanes_quotient) is the true division's, bit for bit,
// on ~1M (a, b) pairs per type and level. Frame RSW, km, s; phases in rad.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "collision_lanes.hpp"
#include "collision_lanes_kernels.hpp"
#include "cw/collision.hpp"
#include "cw/orbit.hpp"
#include "../cw/arc_reference.hpp"
#include "simd_levels.hpp"

namespace {

// Bit equality of two values (NaN payloads included).
template <typename S>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// collision_lanes_cases at `isa` on r0 in blocks of W (the last one a tail when r0.size() % W)
// against detail::collision_case_at per direction: the number of outputs (of 8 per case, the
// status included) whose bits differ. `lanes` counts the directions the lanes' path kept (double).
template <typename S>
std::size_t cases_differ(cw::simd::Isa isa, const cw::detail::CollisionTime<S>& ct,
                         const std::vector<cw::Vec3<S>>& r0, std::size_t* lanes = nullptr) {
  constexpr std::size_t kW = std::size_t(cw::detail::kCollisionLanes<S>);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  std::size_t differ = 0;
  for (std::size_t k0 = 0; k0 < r0.size(); k0 += kW) {
    const std::size_t count = r0.size() - k0 < kW ? r0.size() - k0 : kW;
    cw::simd::CollisionLaneCases<S> got;
    bool called = false;
    if constexpr (std::is_same_v<S, double>) {
      cw::detail::CaseLanesExits exits;
      called = cw::simd::collision_lanes_cases_exits(isa, ct, r0.data() + k0, count, got, exits);
      for (std::size_t l = 0; l < count && lanes != nullptr; ++l) *lanes += (exits.all() >> l) & 1 ? 0 : 1;
    } else {
      called = cw::simd::collision_lanes_cases(isa, ct, r0.data() + k0, count, got);
    }
    if (!called) return r0.size() * 8;
    for (std::size_t l = 0; l < count; ++l) {
      const auto c = cw::detail::collision_case_at<S>(ct, r0[k0 + l], false);
      const bool ok = c.ok();
      const S want[7] = {ok ? c.value.v0(0) : nan, ok ? c.value.v0(1) : nan, ok ? c.value.v0(2) : nan,
                         ok ? c.value.speed : nan, ok ? c.value.r_max : nan, ok ? c.value.t_r_max : nan,
                         ok ? c.value.y_max : nan};
      const S have[7] = {got.v0x[l], got.v0y[l], got.v0z[l], got.speed[l], got.r_max[l], got.t_r_max[l],
                         got.y_max[l]};
      for (int i = 0; i < 7; ++i) differ += same_bits(want[i], have[i]) ? 0 : 1;
      differ += got.status[l] == static_cast<cw::StatusCode>(c.status) ? 0 : 1;
    }
  }
  return differ;
}

using cw_test::arc_f_long;

// Steps 1-2 alone on the first block of directions, at every lanes level: F at every sample, its
// largest value and first index as table_samples has them, and the kept intervals as
// table_range_max's first skip test against that largest value (the quadratic test switched off:
// an infinite margin). With it on: the kept intervals are those of the quadratic bound of
// docs/strategy-ii-simd.md ("The quadratic skip bound") written out here, B = (max(F_j, F_j+1) +
// max(0, -D) / 8) + Q < largest; on every interval F (long double, 33 points) + 3 ef stays below B
// (the proof's inequality), and on every dropped one F stays below the largest sample. Returns the
// intervals it dropped (at the last level).
int check_steps_1_2(const std::vector<cw::HarmonicArc<double>>& h,
                    const std::vector<cw::detail::TableBounds<double>>& bd,
                    const cw::detail::PhaseTable<double>& t) {
  constexpr int kW = cw::detail::kCollisionLanes<double>;
  if (h.size() < std::size_t(kW)) return 0;  // a singular t_c (e.g. a whole period: in-plane)
  cw::detail::ArcLanes<double, kW> lanes;
  cw::detail::arc_lanes<double, kW>(h.data(), bd.data(), t, lanes);
  cw::detail::ArcLanes<double, kW> linear = lanes;
  for (double& m : linear.quad) m = std::numeric_limits<double>::infinity();
  int dropped_total = 0;
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    if (isa == cw::simd::Isa::kScalar) continue;
    INFO("level " << cw::simd::isa_name(isa));
    double f[cw::detail::kPhaseTableSamples * kW], top[kW];
    int first[kW];
    std::uint64_t keep[kW];
    REQUIRE(cw::simd::collision_lanes_samples(isa, linear, t, f, top, first, keep));
    std::uint64_t keep_quadratic[kW];
    {
      double fq[cw::detail::kPhaseTableSamples * kW], tq[kW];
      int firstq[kW];
      REQUIRE(cw::simd::collision_lanes_samples(isa, lanes, t, fq, tq, firstq, keep_quadratic));
    }
    int differ = 0, unsound = 0;
    dropped_total = 0;
    double kq, tq;
    cw::detail::quadratic_factors(t, kq, tq);
    const bool first_level = isa == cw_test::simd_levels().back();
    for (int l = 0; l < kW; ++l) {
      const cw::detail::TableBounds<double>& b = bd[std::size_t(l)];
      double fs[cw::detail::kPhaseTableSlots];
      const int j = cw::detail::table_samples(h[std::size_t(l)], t, fs);
      const double slack = b.mf * (t.step * t.step / 8.0) * 1.0001 + 4.0 * b.ef;
      const double q = cw::detail::quadratic_margin(b.m2, b.eg, b.ef, kq, tq);
      std::uint64_t want = 0, want_quadratic = 0;
      for (int i = 0; i + 1 < t.count; ++i) {
        const double lin = fs[i] > fs[i + 1] ? fs[i] : fs[i + 1];
        const int m = i == 0 ? 1 : i;
        const double minus_d = 2.0 * fs[m] - (fs[m - 1] + fs[m + 1]);
        const double bound = (lin + (minus_d <= 0.0 ? 0.0 : minus_d * 0.125)) + q;
        if (!(lin + slack < fs[j])) {
          want |= std::uint64_t(1) << i;
          if (!(bound < fs[j])) want_quadratic |= std::uint64_t(1) << i;
        }
        if (f[i * kW + l] != fs[i]) ++differ;
        for (int k = 0; first_level && k <= 32; ++k) {
          const long double tau = (long double)t.tau[i] + (long double)(t.tau[i + 1] - t.tau[i]) * k / 32;
          if (!(arc_f_long(h[std::size_t(l)], tau) + 3 * (long double)b.ef < (long double)bound)) ++unsound;
        }
      }
      if (first[l] != j || top[l] != fs[j] || keep[l] != want || keep_quadratic[l] != want_quadratic) ++differ;
      if ((keep_quadratic[l] & ~want) != 0) ++unsound;
      for (std::uint64_t dropped = want & ~keep_quadratic[l]; dropped != 0; dropped &= dropped - 1) {
        const int i = __builtin_ctzll(dropped);
        ++dropped_total;
        for (int k = 0; k <= 64; ++k) {
          const long double tau = (long double)t.tau[i] + (long double)(t.tau[i + 1] - t.tau[i]) * k / 64;
          if (!(arc_f_long(h[std::size_t(l)], tau) < (long double)fs[j])) ++unsound;
        }
      }
    }
    CHECK(differ == 0);
    CHECK(unsound == 0);
  }
  return dropped_total;
}

// The per-level quotient routine of the lanes' prologue (q[i] = a[i] / b).
template <typename S>
using QuotientsFn = void (*)(const S*, std::size_t, S, S*);

template <typename S>
QuotientsFn<S> quotients_at(cw::simd::Isa isa) {
#if defined(__x86_64__) || defined(__i386__)
  switch (isa) {
    case cw::simd::Isa::kSse2: return &cw::simd::sse2::collision_lanes_quotients;
    case cw::simd::Isa::kAvx2: return &cw::simd::avx2::collision_lanes_quotients;
    case cw::simd::Isa::kAvx512: return &cw::simd::avx512::collision_lanes_quotients;
    default: return nullptr;
  }
#else
  (void)isa;
  return nullptr;
#endif
}

// Divisors b of every kind the proof distinguishes, and for each ~16k numerators a: random
// significands and exponents over the whole range, a / b near every power of two of the range
// (a = 2^k b, then +-1..8 ulps), a around the routine's guard limits |a| = lo, hi (+-8 ulps), quotients in
// the subnormal range and around the largest finite one, +-0, +-inf, NaN.
template <typename S>
std::size_t quotients_differ(QuotientsFn<S> fn, std::size_t* pairs) {
  using Bits = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  using Limits = std::numeric_limits<S>;
  constexpr int kP = Limits::digits;
  std::mt19937_64 rng(20261217);
  const auto random_bits = [&rng](Bits mask) { return Bits(rng()) & mask; };
  const Bits significand = (Bits(1) << (kP - 1)) - 1;
  const auto make = [](int sign, int exponent, Bits frac) {  // (-1)^sign (1 + frac 2^(1-p)) 2^exponent
    return std::ldexp(S(1) + S(frac) * std::ldexp(S(1), 1 - kP), exponent) * (sign ? S(-1) : S(1));
  };
  std::vector<S> divisors = {S(1), S(-1), S(2), S(0.5), S(3), S(-7), S(1e-3), S(6.7e-4), S(1.1e-3),
                             Limits::min(), Limits::min() * S(3), Limits::max(), Limits::max() / S(3),
                             Limits::denorm_min(), Limits::min() / S(4), S(0), Limits::infinity()};
  for (int e : {-100, -20, -3, 0, 1, 5, 40, 100}) {
    divisors.push_back(make(0, e, significand));      // all-ones significand
    divisors.push_back(make(1, e, significand - 1));  // and its neighbour
    divisors.push_back(make(0, e, 1));
  }
  while (divisors.size() < 64) {
    divisors.push_back(make(int(rng() & 1), int(rng() % 61) - 30, random_bits(significand)));
  }
  std::vector<S> a, q, want;
  std::size_t differ = 0;
  for (const S b : divisors) {
    a.clear();
    const auto near = [&a](S x, int ulps) {
      S up = x, down = x;
      a.push_back(x);
      for (int k = 0; k < ulps; ++k) {
        up = std::nextafter(up, Limits::infinity()), down = std::nextafter(down, -Limits::infinity());
        a.push_back(up), a.push_back(down);
      }
    };
    for (int k = Limits::min_exponent - kP - 4; k < Limits::max_exponent + 4; k += 3) near(std::ldexp(b, k), 8);
    const cw::detail::Reciprocal<S> d = cw::detail::reciprocal(b);
    if (std::isfinite(d.lo)) near(d.lo, 8), near(-d.lo, 8), near(d.hi, 8), near(-d.hi, 8);
    near(Limits::max(), 4), near(Limits::min() * std::fabs(b), 8), near(Limits::denorm_min() * std::fabs(b), 4);
    for (const S x : {S(0), S(-0.0), Limits::infinity(), -Limits::infinity(), Limits::quiet_NaN()}) a.push_back(x);
    while (a.size() < 16384 + 5) {
      const int exponent = int(rng() % unsigned(Limits::max_exponent - Limits::min_exponent)) + Limits::min_exponent;
      a.push_back(make(int(rng() & 1), exponent, random_bits(significand)));
    }
    q.assign(a.size(), S(0)), want.resize(a.size());
    fn(a.data(), a.size(), b, q.data());
    for (std::size_t i = 0; i < a.size(); ++i) want[i] = a[i] / b;
    for (std::size_t i = 0; i < a.size(); ++i) differ += same_bits(q[i], want[i]) ? 0 : 1;
    *pairs += a.size();
  }
  return differ;
}

}  // namespace

TEMPLATE_TEST_CASE("collision lanes: the prologue's quotients are the true division's, bit for bit",
                   "[simd][collision]", float, double) {
  using S = TestType;
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    const QuotientsFn<S> fn = quotients_at<S>(isa);
    if (fn == nullptr) continue;
    INFO("level " << cw::simd::isa_name(isa));
    std::size_t pairs = 0;
    CHECK(quotients_differ<S>(fn, &pairs) == 0);
    CHECK(pairs > 1000000);
  }
}

TEST_CASE("collision lanes: the scalar engine's samples and kept intervals, bit for bit",
          "[simd][collision]") {
  using S = double;  // (collision_lanes_samples, the micro benchmark's entry, is double only)
  const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
  const S period = S(2 * cw::kPi) / n;
  std::vector<cw::Vec3<S>> r0;
  for (int i = 0; i <= 360; i += 20) {
    for (int j = 0; j <= 180; j += 15) r0.push_back(cw::sphere_point_rsw(S(3), S(i), S(j)));
  }
  const std::vector<S> tc = {S(600), S(1250), S(2400), S(2667), period / 2, S(4000), period,
                             S(7000), S(1.9) * period};
  const S min_rcond = cw::TargetingOptions<S>{}.min_rcond;
  std::size_t compared = 0;
  int dropped = 0;
  for (const S t : tc) {
    cw::detail::CollisionTime<S> ct;
    cw::detail::collision_time(ct, t, n, min_rcond);
    REQUIRE(ct.table.count > 0);
    std::vector<cw::HarmonicArc<S>> h;
    std::vector<cw::detail::TableBounds<S>> bd;
    for (const auto& r : r0) {
      const auto v = cw::detail::collision_velocity_at(ct, r);
      if (!v) continue;  // singular (sin(n t_c) = 0 with z0 != 0)
      cw::Vec6<S> x0;
      x0 << r, v.value;
      h.push_back(cw::harmonic_arc(x0, n));
      bd.push_back(cw::detail::table_bounds(h.back(), ct.tau1));
      REQUIRE(bd.back().finite);
    }
    dropped += check_steps_1_2(h, bd, ct.table);
    compared += h.size();
  }
  CHECK(compared > 0);
  if (cw_test::simd_levels().size() > 1) CHECK(dropped > 0);  // the quadratic test does drop
}

TEMPLATE_TEST_CASE("collision lanes: every output of collision_case_at, bit for bit",
                   "[simd][collision]", float, double) {
  using S = TestType;
  const S n = cw::mean_motion(S(cw::kEarthRadiusDissertation + 220)).value;
  const S period = S(2 * cw::kPi) / n;
  const S two_orbits = S(4 * cw::kPi) / n;  // the table's limit (n t_c <= 4 pi)
  const auto sphere = [](S r) {
    std::vector<cw::Vec3<S>> r0;
    for (int i = 0; i <= 360; i += 20) {
      for (int j = 0; j <= 180; j += 15) r0.push_back(cw::sphere_point_rsw(r, S(i), S(j)));
    }
    return r0;
  };
  const std::vector<cw::Vec3<S>> grid = sphere(S(3));  // 247 directions: 15 (30) blocks and a tail
  // (1e-3 s and 1 s: n t_c << 1, where collision_case_at's exact start decides r_max)
  const std::vector<S> tc = {S(1e-3), S(1), S(600), S(1250), S(2400), S(2667), period / 2, S(4000), period,
                             S(7000), S(1.9) * period, two_orbits * S(0.9999), two_orbits * S(1.0001)};
  const S min_rcond = cw::TargetingOptions<S>{}.min_rcond;
  std::vector<cw::Vec3<S>> corners = {cw::Vec3<S>::Zero(), cw::Vec3<S>(S(0), S(-0.0), S(0))};
  for (const S r : {S(1e-9), S(1e6)}) {
    const auto more = sphere(r);
    corners.insert(corners.end(), more.begin(), more.begin() + 40);
  }
  for (const cw::simd::Isa isa : cw_test::simd_levels()) {
    std::size_t lanes = 0, cases = 0;
    for (const S t : tc) {
      INFO("level " << cw::simd::isa_name(isa) << ", tc " << t);
      cw::detail::CollisionTime<S> ct;
      cw::detail::collision_time(ct, t, n, min_rcond);
      CHECK(cases_differ(isa, ct, grid, &lanes) == 0);
      CHECK(cases_differ(isa, ct, corners) == 0);
      const std::vector<cw::Vec3<S>> tail(grid.begin(), grid.begin() + 3);  // count < W
      CHECK(cases_differ(isa, ct, tail) == 0);
      const std::vector<cw::Vec3<S>> same(grid.size() / 4, grid[5]);  // every lane one direction
      CHECK(cases_differ(isa, ct, same) == 0);
      cases += grid.size();
    }
    // The lanes' path is the common one (not every lane redone by the scalar code).
    if (std::is_same_v<S, double> && isa != cw::simd::Isa::kScalar) CHECK(lanes > cases / 2);
  }
}
