// Tests for cw/monte_carlo.hpp (Philox4x32-10, Box-Muller, the PSD factor, the certified hit
// decision, chunk and thread invariance) and cw/binomial_interval.hpp (Clopper-Pearson).
//
// Known answers of Philox4x32-10: the three "philox4x32 10" lines of tests/kat_vectors in the
// Random123 distribution (D. E. Shaw Research, Random123 1.14; counter 4 words, key 2 words,
// expected output 4 words):
//   philox4x32 10 00000000 00000000 00000000 00000000 00000000 00000000  6627e8d5 e169c58d bc57ac4c 9b00dbd8
//   philox4x32 10 ffffffff ffffffff ffffffff ffffffff ffffffff ffffffff  408f276d 41c83b0e a20bc7c6 6d5451fd
//   philox4x32 10 243f6a88 85a308d3 13198a2e 03707344 a4093822 299f31d0  d16cfe09 94fdcceb 5001e420 24126ea1
// Clopper-Pearson references: scipy 1.17.1, scipy.stats.beta.ppf(alpha / 2, k, N - k + 1) and
// beta.isf(alpha / 2, k + 1, N - k) at alpha = 1e-3 (Boost's ibeta_inv, ~1e-15 relative).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "cw/binomial_interval.hpp"
#include "cw/collision_probability.hpp"
#include "cw/collision_probability_3d.hpp"
#include "cw/collision.hpp"
#include "cw/monte_carlo.hpp"
#include "cw/orbit.hpp"
#include "cw/targeting.hpp"

namespace {

struct Kat {
  std::uint32_t ctr[4], key[2], out[4];
};

constexpr Kat kPhiloxKat[] = {
    {{0u, 0u, 0u, 0u}, {0u, 0u}, {0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}},
    {{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu},
     {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}},
    {{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u},
     {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}},
};

// A fast encounter: the debris at r0 = (0.4, -2, 0.3) km collides with the chief at tc = 300 s
// (collision velocity, ~7 m/s), displaced by 30 m radially; window [0, 600] s, 7000 km orbit.
template <typename Scalar>
cw::Vec6<Scalar> encounter_state() {
  const cw::MeanMotion<Scalar> n(Scalar(cw::mean_motion(7000.0).value));
  const cw::Vec3<Scalar> r0(Scalar(0.4), Scalar(-2), Scalar(0.3));
  const auto v = cw::collision_velocity(r0, Scalar(300), n);
  REQUIRE(v.ok());
  cw::Vec6<Scalar> x0;
  x0 << r0(0) + Scalar(0.03), r0(1), r0(2), v.value;
  return x0;
}

template <typename Scalar>
cw::Mat6<Scalar> encounter_covariance() {
  cw::Mat6<Scalar> p = cw::Mat6<Scalar>::Zero();
  const Scalar sr = Scalar(0.05), sv = Scalar(2e-5);
  p.diagonal() << sr * sr, Scalar(4) * sr * sr, sr * sr, sv * sv, sv * sv, sv * sv;
  p(0, 1) = p(1, 0) = Scalar(0.5) * sr * Scalar(2) * sr;  // radial / along-track correlation 0.5
  p(1, 3) = p(3, 1) = Scalar(-0.3) * Scalar(2) * sr * sv;
  return p;
}

}  // namespace

TEST_CASE("Philox4x32-10 reproduces the Random123 known-answer vectors", "[monte_carlo]") {
  for (const Kat& k : kPhiloxKat) {
    const cw::detail::PhiloxBlock c{{k.ctr[0], k.ctr[1], k.ctr[2], k.ctr[3]}};
    const cw::detail::PhiloxBlock out = cw::detail::philox4x32_10(c, k.key[0], k.key[1]);
    for (int i = 0; i < 4; ++i) CHECK(out.w[i] == k.out[i]);
  }
}

TEMPLATE_TEST_CASE("Box-Muller variates have the moments of N(0, 1)", "[monte_carlo]", float, double) {
  using S = TestType;
  // 2e5 variates: the sample mean has sigma 1/sqrt(2e5) = 2.2e-3, the variance 3.2e-3, the
  // fourth moment (3) sqrt(96 / 2e5) = 2.2e-2; asserted at 5 sigma.
  constexpr std::uint32_t kBlocks = 100000;
  double s1 = 0, s2 = 0, s4 = 0, beyond3 = 0;
  for (std::uint32_t i = 0; i < kBlocks; ++i) {
    const auto b = cw::detail::philox4x32_10(cw::detail::PhiloxBlock{{i, 7u, 0u, 0u}}, 11u, 13u);
    S z[2];
    cw::detail::box_muller(b, z[0], z[1]);
    for (const S v : z) {
      const double d = double(v);
      s1 += d;
      s2 += d * d;
      s4 += d * d * d * d;
      beyond3 += std::abs(d) > 3.0 ? 1.0 : 0.0;
    }
  }
  const double m = 2.0 * kBlocks;
  CHECK(std::abs(s1 / m) < 5 * 2.24e-3);
  CHECK(std::abs(s2 / m - 1.0) < 5 * 3.17e-3);
  CHECK(std::abs(s4 / m - 3.0) < 5 * 2.2e-2);
  // P(|Z| > 3) = 2.6998e-3 (erfc(3 / sqrt 2)); binomial sigma sqrt(p / m) = 1.16e-4.
  CHECK(std::abs(beyond3 / m - 2.6998e-3) < 5 * 1.16e-4);
}

TEMPLATE_TEST_CASE("the kernel's Box-Muller polynomials match the libm formula", "[monte_carlo]",
                   float, double) {
  using S = TestType;
  // Reference: sqrt(-2 ln u1) (cos, sin)(2 pi u2) in long double (libm), on the same uniforms.
  // Measured worst |error| over 1e5 pairs: 3.1e-16 (double), 2.0e-7 (float) of the radius.
  const double tol = std::is_same<S, float>::value ? 6e-7 : 1e-15;
  double worst = 0;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    const auto b = cw::detail::philox4x32_10(cw::detail::PhiloxBlock{{i, 3u, 0u, 0u}}, 5u, 8u);
    const S u1 = cw::detail::open_uniform<S>(b.w[0], b.w[1]);
    const S u2 = cw::detail::open_uniform<S>(b.w[2], b.w[3]);
    S z0, z1;
    cw::detail::mc_box_muller<void>(u1, u2, z0, z1);
    const long double radius = std::sqrt(-2.0L * std::log(static_cast<long double>(u1)));
    const long double angle = 2.0L * 3.141592653589793238462643383279502884L * static_cast<long double>(u2);
    const double e0 = double(std::abs(static_cast<long double>(z0) - radius * std::cos(angle)) / radius);
    const double e1 = double(std::abs(static_cast<long double>(z1) - radius * std::sin(angle)) / radius);
    worst = std::max(worst, std::max(e0, e1));
  }
  CHECK(worst <= tol);
}

TEMPLATE_TEST_CASE("psd_factor reproduces the covariance and rejects indefinite ones",
                   "[monte_carlo]", float, double) {
  using S = TestType;
  const cw::Mat6<S> p = encounter_covariance<S>();
  const auto f = cw::detail::psd_factor(p);
  REQUIRE(f.ok());
  const cw::Mat6<S> back = f.value * f.value.transpose();
  // Measured: 2.4e-7 (float), 4.4e-16 (double) relative to sqrt(P_ii P_jj).
  const S tol = S(64) * std::numeric_limits<S>::epsilon();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      CHECK(std::abs(back(i, j) - p(i, j)) <= tol * std::sqrt(p(i, i) * p(j, j)));
    }
  }
  // Singular but PSD: a rank-3 covariance (position only) and a perfect correlation.
  cw::Mat6<S> singular = cw::Mat6<S>::Zero();
  singular.diagonal() << S(1e-2), S(1e-2), S(1e-2), S(0), S(0), S(0);
  singular(0, 1) = singular(1, 0) = S(1e-2);
  CHECK(cw::detail::psd_factor(singular).ok());
  // Indefinite: correlation 1.5 in the velocity block (hidden in P's own scale by 1e10).
  cw::Mat6<S> bad = p;
  bad(3, 4) = bad(4, 3) = S(1.5) * p(3, 3);
  const auto r = cw::detail::psd_factor(bad);
  CHECK(r.status == cw::Status::kInvalidArgument);
  CHECK(std::string(r.message).rfind("covariance:", 0) == 0);
  cw::Mat6<S> asym = p;
  asym(0, 2) = S(1e-4);
  CHECK(!cw::detail::psd_factor(asym).ok());
}

TEMPLATE_TEST_CASE("the hit decision is the certified minimum range against hbr", "[monte_carlo]",
                   float, double) {
  using S = TestType;
  const cw::MeanMotion<S> n(S(cw::mean_motion(7000.0).value));
  const S hbr = S(0.06);
  const auto enc = cw::monte_carlo_encounter(encounter_state<S>(), encounter_covariance<S>(), S(0),
                                             S(600), n, hbr);
  REQUIRE(enc.ok());
  int hits = 0, disagreements = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const cw::Vec6<S> x = cw::monte_carlo_sample(enc.value, 5u, i);
    const auto m = cw::closest_approach(x, S(0), S(600), n);
    REQUIRE(m.ok());
    const bool hit = cw::monte_carlo_hit(enc.value, x);
    hits += hit ? 1 : 0;
    // Only a minimum within rounding of hbr may decide differently (none seen).
    if (hit != (m.value.value <= hbr) && std::abs(m.value.value - hbr) > S(1e-5) * hbr) ++disagreements;
  }
  CHECK(disagreements == 0);
  CHECK(hits > 100);  // the case is not trivially all-miss
  // A window of 2.5 orbits (40 pieces of pi/16) gives the same decisions as the engine.
  const S t_long = S(2.5 * 2 * cw::kPi) / n.value;
  const auto wide = cw::monte_carlo_encounter(encounter_state<S>(), encounter_covariance<S>(), S(0),
                                              t_long, n, hbr);
  REQUIRE(wide.ok());
  for (std::uint64_t i = 0; i < 500; ++i) {
    const cw::Vec6<S> x = cw::monte_carlo_sample(wide.value, 5u, i);
    const auto m = cw::closest_approach(x, S(0), t_long, n);
    REQUIRE(m.ok());
    const bool hit = cw::monte_carlo_hit(wide.value, x);
    if (hit != (m.value.value <= hbr) && std::abs(m.value.value - hbr) > S(1e-5) * hbr) ++disagreements;
  }
  CHECK(disagreements == 0);
}

TEMPLATE_TEST_CASE("hit counts do not depend on threads or chunks", "[monte_carlo]", float, double) {
  using S = TestType;
  const cw::MeanMotion<S> n(S(cw::mean_motion(7000.0).value));
  const auto enc = cw::monte_carlo_encounter(encounter_state<S>(), encounter_covariance<S>(), S(0),
                                             S(600), n, S(0.02));
  REQUIRE(enc.ok());
  constexpr std::uint64_t kCount = 20000;
  const auto one = cw::monte_carlo_count(enc.value, 42u, 0u, kCount, 1u);
  const auto three = cw::monte_carlo_count(enc.value, 42u, 0u, kCount, 3u);
  const auto a = cw::monte_carlo_count(enc.value, 42u, 0u, 7001u, 2u);
  const auto b = cw::monte_carlo_count(enc.value, 42u, 7001u, kCount - 7001u, 1u);
  REQUIRE((one.ok() && three.ok() && a.ok() && b.ok()));
  CHECK(one.value.samples == kCount);
  CHECK(one.value.hits == three.value.hits);
  CHECK(one.value.hits == a.value.hits + b.value.hits);
  const auto other_seed = cw::monte_carlo_count(enc.value, 43u, 0u, kCount, 1u);
  CHECK(other_seed.value.hits != one.value.hits);  // a different stream (not a test of quality)
  // A pre-set cancellation stops the run and says so.
  cw::Cancellation cancel;
  cancel.cancel();
  CHECK(cw::monte_carlo_count(enc.value, 42u, 0u, kCount, 2u, &cancel).status == cw::Status::kCancelled);
}

TEMPLATE_TEST_CASE("monte_carlo_encounter rejects bad inputs by name", "[monte_carlo]", float, double) {
  using S = TestType;
  const cw::MeanMotion<S> n(S(cw::mean_motion(7000.0).value));
  const cw::Vec6<S> x0 = encounter_state<S>();
  const cw::Mat6<S> p = encounter_covariance<S>();
  auto starts_with = [](const char* m, const char* prefix) { return std::string(m).rfind(prefix, 0) == 0; };
  CHECK(starts_with(cw::monte_carlo_encounter(x0, p, S(0), S(600), n, S(-1)).message, "hbr:"));
  // The closest approach (t ~ 300 s) is outside [0, 100] s: the window misses the encounter.
  CHECK(starts_with(cw::monte_carlo_encounter(x0, p, S(0), S(100), n, S(0.02)).message, "window:"));
  CHECK(starts_with(cw::monte_carlo_encounter(x0, p, S(10), S(10), n, S(0.02)).message, "window:"));
  cw::Mat6<S> bad = p;
  bad(0, 0) = -bad(0, 0);
  CHECK(starts_with(cw::monte_carlo_encounter(x0, bad, S(0), S(600), n, S(0.02)).message, "covariance:"));
}

TEST_CASE("Clopper-Pearson interval matches scipy.stats.beta", "[monte_carlo]") {
  struct Row {
    std::uint64_t k, n;
    double low, high;
  };
  const Row rows[] = {
      {0, 1000, 0.0, 0.007572088650311185},
      {1, 1000, 5.001249166197902e-07, 0.009953814340950811},
      {7, 100000, 1.348395349134988e-05, 0.0002065262684437033},
      {50, 1000000, 2.9948114284290726e-05, 7.781360853213707e-05},
      {123, 1000000000, 8.974625722145574e-08, 1.6394512862320403e-07},
      {999, 1000, 0.9900461856590492, 0.9999994998750834},
      {500000, 10000000000ull, 4.976765793869688e-05, 5.0233097389318376e-05},
  };
  for (const Row& r : rows) {
    const auto ci = cw::clopper_pearson(r.k, r.n, 0.999);
    REQUIRE(ci.ok());
    // Measured worst relative error 4.8e-12 (high of 123 / 1e9; mpmath's binomial-tail
    // bisection at 50 digits agrees with scipy there to 1e-17), 1e-13 elsewhere.
    CHECK(std::abs(ci.value.low - r.low) <= 1e-11 * r.low);
    CHECK(std::abs(ci.value.high - r.high) <= 1e-11 * r.high);
    CHECK(ci.value.estimate == double(r.k) / double(r.n));
  }
  CHECK(!cw::clopper_pearson(2, 1).ok());
  CHECK(!cw::clopper_pearson(0, 0).ok());
  CHECK(!cw::clopper_pearson(1, 10, 1.0).ok());
}

TEST_CASE("samples_for_precision is close to the normal-theory count", "[monte_carlo]") {
  // z^2 (1 - p) / (p r^2), z = 3.2905 (two-sided 99.9 %): the exact interval is a little wider
  // for small expected counts, so the count is a little higher.
  const double z = 3.2905267314919255;
  for (const double p : {1e-3, 1e-6}) {
    for (const double rel : {0.3, 0.1}) {
      const auto nreq = cw::samples_for_precision(p, rel, 0.999);
      REQUIRE(nreq.ok());
      const double normal = z * z * (1.0 - p) / (p * rel * rel);
      CHECK(double(nreq.value) >= normal);
      CHECK(double(nreq.value) <= 1.25 * normal);
    }
  }
  CHECK(!cw::samples_for_precision(0.0, 0.1).ok());
  CHECK(!cw::samples_for_precision(1e-3, 0.0).ok());
}

// The 3D Pc (cw/collision_probability_3d.hpp) against the Monte Carlo on slow encounters, where
// the 2D value is off, and against Foster's 2D Pc on a fast one.
TEST_CASE("3D Nc agrees with the Monte Carlo on slow encounters", "[monte_carlo][pc3d]") {
  const cw::MeanMotion<double> n(cw::mean_motion(7000.0).value);
  cw::Mat6<double> p = cw::Mat6<double>::Zero();
  p.diagonal() << 0.0025, 0.01, 0.0016, 1e-8, 1e-8, 1e-8;  // 50/100/40 m, 0.1 m/s
  p(0, 1) = p(1, 0) = 0.3 * 0.05 * 0.1;
  struct Case {
    double speed, half;
  };
  for (const Case c : {Case{0.001, 3000.0}, Case{0.0002, 3000.0}}) {
    cw::Vec6<double> x0;
    x0 << 0.03, 0.0, 0.01, 0.0, c.speed, 0.0;
    const auto pc3 = cw::collision_probability_3d(x0, p, -c.half, c.half, n, 0.02);
    REQUIRE(pc3.ok());
    CHECK(pc3.value.converged);
    const auto enc = cw::monte_carlo_encounter(x0, p, -c.half, c.half, n, 0.02);
    REQUIRE(enc.ok());
    const auto count = cw::monte_carlo_count(enc.value, 1u, 0u, 200000u, 0u);
    REQUIRE(count.ok());
    const auto ci = cw::clopper_pearson(count.value.hits, count.value.samples, 0.999).value;
    CHECK(ci.low <= pc3.value.pc);
    CHECK(pc3.value.pc <= ci.high);
    // ... and the 2D value (0.07765, rectilinear at TCA) is outside the interval.
    const auto foster = cw::collision_probability<double>(x0.head<3>(), x0.tail<3>(),
                                                          p.topLeftCorner<3, 3>(), 0.02);
    CHECK(!(ci.low <= foster.value && foster.value <= ci.high));
  }
  // Fast: 0.5 km/s over +- 10 s, where the 2D assumption holds: 3D within 5e-5 of Foster
  // (measured 1.2e-5 relative).
  cw::Vec6<double> fast;
  fast << 0.03, 0.0, 0.01, 0.0, 0.5, 0.0;
  const auto pc3 = cw::collision_probability_3d(fast, p, -10.0, 10.0, n, 0.02);
  const auto foster = cw::collision_probability<double>(fast.head<3>(), fast.tail<3>(),
                                                        p.topLeftCorner<3, 3>(), 0.02);
  REQUIRE((pc3.ok() && foster.ok()));
  CHECK(std::abs(pc3.value.pc - foster.value) <= 5e-5 * foster.value);
  CHECK(std::string(cw::collision_probability_3d(fast, p, -10.0, 10.0, n, -1.0).message).rfind("hbr:", 0) == 0);
  cw::Mat6<double> flat = p;
  for (const int k : {2, 5}) {  // no out-of-plane uncertainty at all: P_rr singular throughout
    flat.row(k).setZero();
    flat.col(k).setZero();
  }
  CHECK(std::string(cw::collision_probability_3d(fast, flat, -10.0, 10.0, n, 0.02).message).rfind("covariance:", 0) == 0);
}
