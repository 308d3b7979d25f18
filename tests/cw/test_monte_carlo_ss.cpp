// Tests for cw/monte_carlo.hpp under the Schweighart-Sedwick model (issue 16, "one model
// argument"): the J2 = 0 limit gives the CW samples and hit counts, each SS decision is the
// certified SS closest approach (cw/collision.hpp) against hbr, and counts do not depend on the
// thread split.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "cw/collision.hpp"
#include "cw/monte_carlo.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/targeting.hpp"

namespace {

constexpr double kRadius = 6778.0;  // 400 km, equatorial: the largest differential J2

template <typename S>
cw::SchweighartSedwick<S> ss_model(S j2) {
  const auto m = cw::make_schweighart_sedwick(S(kRadius), S(0), j2);
  REQUIRE(m.ok());
  return m.value;
}

// The CW collision course from (0.6, -1.8, 0.7) km at t_c = 2.3 orbits (SS misses it by 31 m),
// window t_c +- 900 s.
template <typename S>
struct Case {
  cw::Vec6<S> x0;
  cw::Mat6<S> p = cw::Mat6<S>::Zero();
  S t0, t1;
};

template <typename S>
Case<S> ss_case() {
  const cw::MeanMotion<S> n(ss_model<S>(S(0)).n);
  const S tc = S(2.3 * 2 * cw::kPi) / n.value;
  const cw::Vec3<S> r0(S(0.6), S(-1.8), S(0.7));
  const auto v = cw::collision_velocity(r0, tc, n);
  REQUIRE(v.ok());
  Case<S> c;
  c.x0 << r0, v.value;
  c.p.diagonal() << S(9e-4), S(2.5e-3), S(4e-4), S(4e-10), S(4e-10), S(1e-10);
  c.t0 = tc - S(900);
  c.t1 = tc + S(900);
  return c;
}

}  // namespace

TEMPLATE_TEST_CASE("SS Monte Carlo at J2 = 0 is the CW one", "[monte_carlo][ss]", float, double) {
  using S = TestType;
  const Case<S> c = ss_case<S>();
  const cw::SchweighartSedwick<S> flat = ss_model<S>(S(0));
  const auto cw_enc = cw::monte_carlo_encounter(c.x0, c.p, c.t0, c.t1, cw::MeanMotion<S>(flat.n), S(0.05));
  const auto ss_enc = cw::monte_carlo_encounter(c.x0, c.p, c.t0, c.t1, flat, S(0.05));
  REQUIRE((cw_enc.ok() && ss_enc.ok()));
  CHECK(ss_enc.value.model.has_value());
  CHECK(!cw_enc.value.model.has_value());
  for (std::uint64_t i = 0; i < 50; ++i) {
    CHECK(cw::monte_carlo_sample(ss_enc.value, 7u, i) == cw::monte_carlo_sample(cw_enc.value, 7u, i));
  }
  const auto a = cw::monte_carlo_count(cw_enc.value, 7u, 0u, 20000u, 1u);
  const auto b = cw::monte_carlo_count(ss_enc.value, 7u, 0u, 20000u, 1u);
  REQUIRE((a.ok() && b.ok()));
  CHECK(a.value.hits > 100);
  CHECK(b.value.hits == a.value.hits);
}

TEMPLATE_TEST_CASE("SS hit decisions are the certified SS minimum range against hbr",
                   "[monte_carlo][ss]", float, double) {
  using S = TestType;
  const Case<S> c = ss_case<S>();
  const cw::SchweighartSedwick<S> ss = ss_model<S>(S(cw::kJ2Earth));
  const S hbr = S(0.3);
  const auto enc = cw::monte_carlo_encounter(c.x0, c.p, c.t0, c.t1, ss, hbr);
  REQUIRE(enc.ok());
  int hits = 0, disagreements = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const cw::Vec6<S> x = cw::monte_carlo_sample(enc.value, 11u, i);
    const auto m = cw::closest_approach(x, c.t0, c.t1, ss);
    REQUIRE(m.ok());
    const bool hit = cw::monte_carlo_hit(enc.value, x);
    hits += hit ? 1 : 0;
    // Only a minimum within rounding of hbr may decide differently (none seen).
    if (hit != (m.value.value <= hbr) && std::abs(m.value.value - hbr) > S(1e-5) * hbr) ++disagreements;
  }
  CHECK(disagreements == 0);
  CHECK(hits > 10);
  CHECK(hits < 390);
}

TEMPLATE_TEST_CASE("SS hit counts do not depend on threads or chunks", "[monte_carlo][ss]", float,
                   double) {
  using S = TestType;
  const Case<S> c = ss_case<S>();
  const cw::SchweighartSedwick<S> ss = ss_model<S>(S(cw::kJ2Earth));
  const auto enc = cw::monte_carlo_encounter(c.x0, c.p, c.t0, c.t1, ss, S(0.05));
  REQUIRE(enc.ok());
  const auto one = cw::monte_carlo_count(enc.value, 3u, 0u, 20000u, 1u);
  const auto two = cw::monte_carlo_count(enc.value, 3u, 0u, 20000u, 2u);
  const auto a = cw::monte_carlo_count(enc.value, 3u, 0u, 7001u, 2u);
  const auto b = cw::monte_carlo_count(enc.value, 3u, 7001u, 20000u - 7001u, 1u);
  REQUIRE((one.ok() && two.ok() && a.ok() && b.ok()));
  CHECK(one.value.hits > 0);
  CHECK(one.value.hits == two.value.hits);
  CHECK(one.value.hits == a.value.hits + b.value.hits);
  // The J2 model decides on its own dynamics: fewer hits than CW on this course.
  const auto cw_enc = cw::monte_carlo_encounter(c.x0, c.p, c.t0, c.t1, cw::MeanMotion<S>(ss.n), S(0.05));
  REQUIRE(cw_enc.ok());
  CHECK(cw::monte_carlo_count(cw_enc.value, 3u, 0u, 20000u, 1u).value.hits > one.value.hits);
}
