// The Monte Carlo block kernel compiled per instruction set (src/simd/monte_carlo_*.cpp) against
// the header's build of it (cw/monte_carlo.hpp): for a fixed seed every level must give the same
// sample states, bit for bit, and the same hit counts, at every level this machine has (or the one
// CW_SIMD names: the ctest entries simd:<level>). Frame RSW, km, km/s, s.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cw/monte_carlo.hpp"
#include "cw/orbit.hpp"
#include "monte_carlo_dispatch.hpp"
#include "simd_dispatch.hpp"

namespace {

using cw::simd::Isa;

std::vector<Isa> mc_levels() {
  std::vector<Isa> out;
  const char* env = std::getenv("CW_SIMD");
  for (Isa isa : {Isa::kScalar, Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (!cw::simd::isa_available(isa)) continue;
    if (env == nullptr || std::string(env) == cw::simd::isa_name(isa)) out.push_back(isa);
  }
  return out;
}

// The fast pass of bench/bench_monte_carlo.cpp (0.5 km/s, +- 10 s) and a slow one (1 m/s, +- 600
// s, 10 pieces, some not convex: the certified scan decides there).
template <typename S>
cw::MonteCarloEncounter<S> mc_encounter(S speed, S half) {
  const cw::MeanMotion<S> n(S(cw::mean_motion(7000.0).value));
  cw::Vec6<S> x0;
  x0 << S(0.03), S(0), S(0.01), S(0), speed, S(0);
  cw::Mat6<S> p = cw::Mat6<S>::Zero();
  p.diagonal() << S(0.0025), S(0.01), S(0.0016), S(1e-12), S(1e-12), S(1e-12);
  p(0, 1) = p(1, 0) = S(0.3 * 0.05 * 0.1);
  const auto enc = cw::monte_carlo_encounter(x0, p, -half, half, n, S(0.02));
  REQUIRE(enc.ok());
  return enc.value;
}

}  // namespace

TEMPLATE_TEST_CASE("every level draws the bits of monte_carlo_sample and counts the same hits",
                   "[simd][monte_carlo]", float, double) {
  using S = TestType;
  const Isa before = cw::simd::active_isa();
  for (const auto& enc : {mc_encounter<S>(S(0.5), S(10)), mc_encounter<S>(S(0.001), S(600))}) {
    constexpr std::size_t kStates = 1000;
    const std::uint64_t first = (std::uint64_t(1) << 32) - 500;  // across the counter's word carry
    std::vector<S> states(6 * kStates);
    const auto header = cw::monte_carlo_count(enc, 9u, 0u, 30000u, 1u);
    REQUIRE(header.ok());
    for (const Isa isa : mc_levels()) {
      INFO("level " << cw::simd::isa_name(isa));
      REQUIRE(cw::simd::set_isa(isa));
      cw::simd::monte_carlo_states(enc, 9u, first, kStates, states.data());
      int differ = 0;
      for (std::size_t i = 0; i < kStates; ++i) {
        const cw::Vec6<S> x = cw::monte_carlo_sample(enc, 9u, first + i);
        for (int k = 0; k < 6; ++k) differ += x(k) == states[6 * i + std::size_t(k)] ? 0 : 1;
      }
      CHECK(differ == 0);
      const auto one = cw::simd::monte_carlo_count(enc, 9u, 0u, 30000u, 1u);
      const auto split = cw::simd::monte_carlo_count(enc, 9u, 0u, 12345u, 2u);
      const auto rest = cw::simd::monte_carlo_count(enc, 9u, 12345u, 30000u - 12345u, 1u);
      REQUIRE((one.ok() && split.ok() && rest.ok()));
      CHECK(one.value.hits == header.value.hits);
      CHECK(split.value.hits + rest.value.hits == header.value.hits);
    }
  }
  cw::simd::set_isa(before);
}
