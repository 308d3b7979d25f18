// Closed-form linear-mass thrust arc (cw/linear_mass.hpp) against the CVODE reference integrator.
//
// The forcing below integrates the mass as CVODE's 7th state (m' = -mdot) and applies
// a = sgn ve mdot / m(t), i.e. the dissertation's thrust per unit mass (38), f = -ve d/dt ln M, with the
// integrated (not the analytic) mass, so the comparison is independent of the closed form's
// algebra. Frame RSW, state [x y z vx vy vz] in km, km/s; mass in kg. Tolerances: the reference's
// defaults (rtol 1e-13, atol 1e-15 km / 1e-18 km/s), whose global error on these arcs is far below
// the 1e-9 asserted here (measured values printed with CW_TEST_REPORT=1).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cw/reference_integrator.hpp"
#include "cw/linear_mass.hpp"

#include "mass_arc_fixture.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
using mass_arc_fixture::block_err;

class LinearMassBurn final : public cw::reference::Forcing {
 public:
  LinearMassBurn(const Vec3<double>& sgn_ve, double mdot) : a_(sgn_ve), mdot_(mdot) {}
  void evaluate(double /*t*/, double mass, double accel[3], double* mass_flow) const noexcept override {
    for (int i = 0; i < 3; ++i) accel[i] = a_(i) * mdot_ / mass;
    *mass_flow = mdot_;
  }
  [[nodiscard]] std::vector<double> breakpoints() const override { return {}; }

 private:
  Vec3<double> a_;
  double mdot_;
};

struct Burn {
  const char* name;
  double n, m0, mdot, t;
  Vec3<double> sgn_ve;
  Vec6<double> x0;
};

}  // namespace

TEST_CASE("linear-mass closed form matches CVODE", "[linear_mass][cvode]") {
  const auto [leo, n220, ve3, x0a, x0b] = mass_arc_fixture::cases();
  const Burn burns[] = {
      // Marte 1M: M_V = 650 kg, chi = 5 -> M0 = 1.2 M_V = 780 kg, thrust over t_c = 2667 s
      {"h=220 km, Marte 1M-like, t_c = 2667 s", n220, 780.0, 0.05, 2667.0,
       Vec3<double>(ve3, ve3, ve3), x0b},
      {"LEO, 10% burnt, chief thrusts", leo, 1000.0, 0.05, 2000.0, Vec3<double>(0.3, -2.2, 0.9), x0a},
      {"LEO, ends at 98% burnt", leo, 500.0, 0.98 * 500.0 / 3000.0, 3000.0,
       Vec3<double>(-0.4, 0.5, 2.0), x0a},
      {"GEO, deputy thrusts, 1e-6 burnt, 3 periods", 7.2921e-5, 2000.0, 2000.0 * 1e-6 / 2.6e5, 2.6e5,
       -Vec3<double>(1.1, 0.2, -0.6), x0b},
      {"LEO, short burn n t = 1e-3", leo, 300.0, 1.0, 1e-3 / leo, Vec3<double>(0.0, 0.0, 3.1), x0a},
      {"LEO, 90% burnt over 9 periods", leo, 1200.0, 0.9 * 1200.0 / 51400.0, 51400.0,
       Vec3<double>(0.8, 0.8, -0.3), Vec6<double>::Zero()},
  };
  double worst = 0.0;
  for (const Burn& b : burns) {
    const LinearMassBurn forcing(b.sgn_ve, b.mdot);
    std::vector<double> times;
    for (int i = 1; i <= 8; ++i) times.push_back(b.t * i / 8.0);
    const auto traj = cw::reference::integrate_reference(b.x0, b.m0, 0.0, times, b.n, &forcing);
    REQUIRE(traj.ok());
    double err = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const Vec6<double> closed =
          cw::linear_mass_propagate(b.x0, times[i], cw::MeanMotion(b.n), b.m0, b.mdot, b.sgn_ve);
      const Vec6<double>& ref = traj.value.states[i];
      err = std::max({err, block_err(closed, ref, 0), block_err(closed, ref, 3)});
      // mass consistency: the reference's integrated mass is m0 - mdot t
      CHECK(std::fabs(traj.value.masses[i] - (b.m0 - b.mdot * times[i])) <= 1e-9 * b.m0);
    }
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [double] linear mass vs CVODE, %-44s %.3e (%ld steps)\n", b.name,
                   err, traj.value.stats.steps);
    }
    INFO(b.name << ": worst blockwise relative difference " << err);
    CHECK(err <= 1e-9);
    worst = std::max(worst, err);
  }
  if (std::getenv("CW_TEST_REPORT")) {
    std::fprintf(stderr, "measured [double] linear mass vs CVODE, worst %.3e\n", worst);
  }
}
