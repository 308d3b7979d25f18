// Tests for cw/monte_carlo_eccentric.hpp: the eccentric-chief (Yamanaka-Ankersen) hit decision
// against a dense sampling of the same YA path, its agreement with the certified CW decision at
// e = 0 on the same draw, thread invariance, and the window rule (a mean at rest is accepted).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "cw/monte_carlo.hpp"
#include "cw/monte_carlo_eccentric.hpp"
#include "cw/orbit.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace {

/// 1 m/s pass at t = 0 (miss 30 m radial, 10 m normal), sigmas 50/100/40 m and 0.1 m/s, HBR 20 m.
template <typename Scalar>
void slow_case(cw::Vec6<Scalar>& x0, cw::Mat6<Scalar>& p) {
  x0 << Scalar(0.03), Scalar(0), Scalar(0.01), Scalar(0), Scalar(0.001), Scalar(0);
  p = cw::Mat6<Scalar>::Zero();
  p.diagonal() << Scalar(0.05 * 0.05), Scalar(0.01), Scalar(0.04 * 0.04), Scalar(1e-8), Scalar(1e-8),
      Scalar(1e-8);
}

}  // namespace

TEMPLATE_TEST_CASE("eccentric Monte Carlo at e = 0 decides as the certified CW kernel", "[monte_carlo]",
                   float, double) {
  using S = TestType;
  cw::Vec6<S> x0;
  cw::Mat6<S> p;
  slow_case(x0, p);
  const S n = S(cw::mean_motion(7000.0).value);
  const auto cw_enc = cw::monte_carlo_encounter(x0, p, S(-3000), S(3000), cw::MeanMotion<S>(n), S(0.02));
  const auto ya = cw::eccentric_monte_carlo_encounter(x0, p, S(-3000), S(3000), cw::MeanMotion<S>(n),
                                                      S(0), S(0), S(0.02));
  REQUIRE(cw_enc.ok());
  REQUIRE(ya.ok());
  int hits = 0, differ = 0;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    const cw::Vec6<S> x = cw::monte_carlo_sample(ya.value, 4, i);
    REQUIRE((x - cw::monte_carlo_sample(cw_enc.value, 4, i)).norm() == S(0));  // same draw
    const bool a = cw::monte_carlo_hit(ya.value, x), b = cw::monte_carlo_hit(cw_enc.value, x);
    hits += a ? 1 : 0;
    differ += a != b ? 1 : 0;
  }
  CHECK(hits > 100);
  CHECK(differ == 0);
  const auto one = cw::monte_carlo_count(ya.value, 4, 0, 3000, 1);
  const auto two = cw::monte_carlo_count(ya.value, 4, 0, 3000, 2);
  REQUIRE(one.ok());
  REQUIRE(two.ok());
  CHECK(one.value.hits == std::uint64_t(hits));
  CHECK(two.value.hits == one.value.hits);
}

TEMPLATE_TEST_CASE("eccentric hit decision brackets a dense sampling of the YA path", "[monte_carlo]",
                   float, double) {
  using S = TestType;
  // Chief a = 8000 km, e = 0.2, at perigee; the slow pass; window +- 1500 s.
  cw::Vec6<S> x0;
  cw::Mat6<S> p;
  slow_case(x0, p);
  const S n = S(cw::mean_motion(8000.0).value), e = S(0.2), hbr = S(0.02);
  const auto enc = cw::eccentric_monte_carlo_encounter(x0, p, S(-1500), S(1500), cw::MeanMotion<S>(n),
                                                       e, S(0), hbr);
  REQUIRE(enc.ok());
  // Dense grid of 0.5 s: the sampled minimum exceeds the exact one by at most |v| dt / 2 = 0.4 m
  // (|v| < 1.6 m/s), so a sampled minimum below hbr - 0.4 m is a hit and one above hbr + 0.4 m a
  // miss. Float: 0.02 m more for the STM's rounding at 1500 s.
  const S slack = S(4e-4) + (sizeof(S) == 4 ? S(2e-5) : S(0));
  int checked = 0;
  for (std::uint64_t i = 0; i < 60; ++i) {
    const cw::Vec6<S> x = cw::monte_carlo_sample(enc.value, 7, i);
    S least = std::numeric_limits<S>::infinity();
    for (int k = 0; k <= 6000; ++k) {
      const S t = S(-1500) + S(0.5) * S(k);
      const S r = (cw::detail::ya_stm(n, e, S(0), t) * x).template head<3>().norm();
      least = r < least ? r : least;
    }
    const bool hit = cw::monte_carlo_hit(enc.value, x);
    if (least <= hbr - slack) {
      CHECK(hit);
      ++checked;
    } else if (least > hbr + slack) {
      CHECK_FALSE(hit);
      ++checked;
    }
  }
  CHECK(checked >= 55);
}

TEMPLATE_TEST_CASE("eccentric window rule", "[monte_carlo]", float, double) {
  using S = TestType;
  cw::Vec6<S> x0;
  cw::Mat6<S> p;
  slow_case(x0, p);
  const S n = S(cw::mean_motion(7000.0).value);
  const auto late = cw::eccentric_monte_carlo_encounter(x0, p, S(100), S(200), cw::MeanMotion<S>(n),
                                                        S(0.1), S(0), S(0.02));
  REQUIRE_FALSE(late.ok());
  CHECK(std::string(late.message).rfind("window:", 0) == 0);
  // A mean at rest (zero relative state): the whole window is the encounter.
  const auto rest = cw::eccentric_monte_carlo_encounter(cw::Vec6<S>::Zero().eval(), p, S(-100), S(100),
                                                        cw::MeanMotion<S>(n), S(0.1), S(0), S(0.02));
  CHECK(rest.ok());
  const auto bad_e = cw::eccentric_monte_carlo_encounter(x0, p, S(-100), S(100), cw::MeanMotion<S>(n),
                                                         S(1), S(0), S(0.02));
  REQUIRE_FALSE(bad_e.ok());
  CHECK(std::string(bad_e.message).rfind("e:", 0) == 0);
}
