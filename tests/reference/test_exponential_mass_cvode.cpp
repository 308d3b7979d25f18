// Closed-form exponential-mass thrust arc (cw/exponential_mass.hpp) against the CVODE reference
// integrator.
//
// The forcing integrates the mass as CVODE's 7th state with the exponential flow
// m' = -m0 gamma e^(-gamma s) (so m(s) = m0 (chi + e^(-gamma s)), dissertation (39)) and applies
// a = sgn ve mass_flow / m(t), i.e. the thrust per unit mass (38), f = -ve d/dt ln M, with the
// integrated (not the analytic) mass: the comparison is independent of the closed form's algebra.
// Frame RSW, state [x y z vx vy vz] in km, km/s; mass in kg. Tolerances rtol 1e-13 (the reference's
// defaults), a maximum step of 1/(4 gamma) where the flow is fast; asserted agreement 1e-9
// (measured values printed with CW_TEST_REPORT=1).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cw/reference_integrator.hpp"
#include "cw/exponential_mass.hpp"

#include "mass_arc_fixture.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
using mass_arc_fixture::block_err;

class ExponentialMassBurn final : public cw::reference::Forcing {
 public:
  ExponentialMassBurn(const Vec3<double>& sgn_ve, double m0, double gamma)
      : a_(sgn_ve), m0_(m0), gamma_(gamma) {}
  void evaluate(double t, double mass, double accel[3], double* mass_flow) const noexcept override {
    const double flow = m0_ * gamma_ * std::exp(-gamma_ * t);
    for (int i = 0; i < 3; ++i) accel[i] = a_(i) * flow / mass;
    *mass_flow = flow;
  }
  [[nodiscard]] std::vector<double> breakpoints() const override { return {}; }

 private:
  Vec3<double> a_;
  double m0_;
  double gamma_;
};

struct Burn {
  const char* name;
  double n, m0, chi, gamma, t;
  Vec3<double> sgn_ve;
  Vec6<double> x0;
};

}  // namespace

TEST_CASE("exponential-mass closed form matches CVODE", "[exponential_mass][cvode]") {
  const auto [leo, n220, ve3, x0a, x0b] = mass_arc_fixture::cases();
  const Burn burns[] = {
      // Marte 1M-like: dry mass 650 kg, chi = 5 -> m0 = 130 kg, thrust over t_c = 2667 s
      {"h=220 km, chi = 5, gamma t = 2, t_c = 2667 s", n220, 130.0, 5.0, 2.0 / 2667.0, 2667.0,
       Vec3<double>(ve3, ve3, ve3), x0b},
      {"LEO, chi = 1, gamma t = 10, chief thrusts", leo, 500.0, 1.0, 10.0 / 2000.0, 2000.0,
       Vec3<double>(0.3, -2.2, 0.9), x0a},
      {"LEO, chi = 1e-3, gamma t = 30 (deep depletion)", leo, 500.0, 1e-3, 30.0 / 3000.0, 3000.0,
       Vec3<double>(-0.4, 0.5, 2.0), x0a},
      {"GEO, chi = 0.3, deputy thrusts, 3 periods, gamma t = 1e-4", 7.2921e-5, 2000.0, 0.3,
       1e-4 / 2.6e5, 2.6e5, -Vec3<double>(1.1, 0.2, -0.6), x0b},
      {"LEO, short burn n t = 1e-3, chi = 50", leo, 300.0, 50.0, 0.7, 1e-3 / leo,
       Vec3<double>(0.0, 0.0, 3.1), x0a},
      {"LEO, chi = 0.8, 9 periods, gamma t = 200", leo, 1200.0, 0.8, 200.0 / 51400.0, 51400.0,
       Vec3<double>(0.8, 0.8, -0.3), Vec6<double>::Zero()},
  };
  double worst = 0.0;
  for (const Burn& b : burns) {
    const ExponentialMassBurn forcing(b.sgn_ve, b.m0, b.gamma);
    std::vector<double> times;
    for (int i = 1; i <= 8; ++i) times.push_back(b.t * i / 8.0);
    cw::reference::Options opt;
    opt.max_step = std::min(b.t / 16.0, 0.25 / b.gamma);
    opt.tol.atol_mass = 1e-16 * b.m0 * b.chi;  // the mass falls to m0 chi: keep its relative error small
    const double mass0 = b.m0 * (b.chi + 1.0);
    const auto traj = cw::reference::integrate_reference(b.x0, mass0, 0.0, times, b.n, &forcing, opt);
    REQUIRE(traj.ok());
    double err = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const Vec6<double> closed =
          cw::exponential_mass_propagate(b.x0, times[i], cw::MeanMotion(b.n), b.chi, b.gamma, b.sgn_ve);
      const Vec6<double>& ref = traj.value.states[i];
      err = std::max({err, block_err(closed, ref, 0), block_err(closed, ref, 3)});
      // mass consistency: the reference's integrated mass is m0 (chi + e^(-gamma t))
      CHECK(std::fabs(traj.value.masses[i] - b.m0 * (b.chi + std::exp(-b.gamma * times[i]))) <=
            1e-9 * mass0);
    }
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [double] exp mass vs CVODE, %-56s %.3e (%ld steps)\n", b.name,
                   err, traj.value.stats.steps);
    }
    INFO(b.name << ": worst blockwise relative difference " << err);
    CHECK(err <= 1e-9);
    worst = std::max(worst, err);
  }
  if (std::getenv("CW_TEST_REPORT")) {
    std::fprintf(stderr, "measured [double] exp mass vs CVODE, worst %.3e\n", worst);
  }
}
