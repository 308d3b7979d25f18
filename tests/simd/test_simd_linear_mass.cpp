// cw::simd::linear_mass_propagate_batch (src/simd/linear_mass_batch.cpp) against the scalar
// cw::linear_mass_propagate<double>, at every instruction-set level (CW_SIMD forces one: the ctest
// entries simd:<level>). Frame RSW, state [x, y, z, vx, vy, vz], km, km/s, s; kg, kg/s.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "cw/linear_mass.hpp"
#include "simd_dispatch.hpp"
#include "simd_levels.hpp"

namespace {

using cw::simd::Isa;

struct Burn {
  double n, m0, mdot;
};

/// Times over the whole burn: 0, tiny ones (regime (P), v << 1), a spread up to 1 - 1e-9 of the
/// burn-out time (regime (F), b from n tau down to ~1e-9 n tau: f, g below 1/2 on the scalar lanes),
/// n t near multiples of pi; an odd count.
std::vector<double> burn_times(const Burn& b) {
  const double tau = b.m0 / b.mdot;
  std::vector<double> t = {0.0};
  for (double l = -9; l <= 0; l += 0.25) t.push_back(std::pow(10.0, l) / b.n);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 700; ++i) t.push_back(tau * u(rng));
  for (double l = -9; l < -1; l += 0.5) t.push_back(tau * (1.0 - std::pow(10.0, l)));
  for (int k = 1; k < 30 && k * 3.141592653589793 / b.n < tau; ++k) t.push_back(k * 3.141592653589793 / b.n);
  return t;
}

}  // namespace

TEST_CASE("linear_mass_propagate_batch gives cw::linear_mass_propagate's results, at every level", "[simd]") {
  // The bench burn (LEO, 780 kg, 0.029 kg/s: n tau = 31.5, b < 48), a long one (n tau ~ 1e3: the
  // asymptotic regime b >= 48) and a short one (n tau ~ 2).
  const Burn burns[] = {{1.1675e-3, 780.0, 0.029}, {1.1675e-3, 780.0, 9.0e-4}, {7.2921e-5, 100.0, 3.6e-3}};
  const double ve[3] = {0.29, -0.29, 0.29};
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    const char* name = cw::simd::isa_name(isa);
    double worst = 0.0;
    std::size_t differ = 0, total = 0;
    for (const Burn& b : burns) {
      const std::vector<double> t = burn_times(b);
      std::vector<double> x0(6 * t.size()), out(6 * t.size());
      for (std::size_t i = 0; i < t.size(); ++i) {
        for (int c = 0; c < 3; ++c) x0[6 * i + c] = 10 * g(rng);
        for (int c = 3; c < 6; ++c) x0[6 * i + c] = 10 * b.n * g(rng);
      }
      cw::simd::linear_mass_propagate_batch(x0.data(), t.data(), b.n, b.m0, b.mdot, ve, out.data(), t.size());
      for (std::size_t i = 0; i < t.size(); ++i) {
        const cw::Vec6<double> xi = Eigen::Map<const cw::Vec6<double>>(x0.data() + 6 * i);
        const cw::Vec6<double> got = Eigen::Map<const cw::Vec6<double>>(out.data() + 6 * i);
        const cw::Vec6<double> scalar = cw::linear_mass_propagate<double>(
            xi, t[i], cw::MeanMotion<double>(b.n), b.m0, b.mdot, cw::Vec3<double>(ve[0], ve[1], ve[2]));
        ++total;
        if (!(got == scalar)) ++differ;
        worst = std::max(worst, (got - scalar).norm() / scalar.norm());
      }
    }
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [%s] linear_mass_propagate_batch: %zu of %zu states differ from the scalar, worst rel %.3e\n",
                   name, differ, total, worst);
    }
    INFO(name);
    CHECK(differ == 0);  // the same operations: f, g of sici_aux_batch are sici_aux's bits
  }
  cw::simd::set_isa(cw::simd::best_isa());
}
