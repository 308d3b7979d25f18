#pragma once
// Shared set-up for the thrust-arc closed forms against CVODE (test_linear_mass_cvode,
// test_exponential_mass_cvode): frame RSW, state [x y z vx vy vz] in km and km/s, double only
// (the CVODE library is double precision).

#include <cmath>

#include "cw/types.hpp"

namespace mass_arc_fixture {

/// The orbits and initial states the burn tables are built from.
struct Cases {
  double leo;                 ///< mean motion of a low orbit (rad/s)
  double n220;                ///< the dissertation scenario, h = 220 km (rad/s)
  double ve3;                 ///< equal exhaust components of v_e = 1.7 km/s (km/s)
  cw::Vec6<double> x0a, x0b;  ///< two generic relative states (km, km/s)
};

inline Cases cases() {
  const double mu = 398600.4418, re = 6378.0;
  Cases c;
  c.leo = 1.1e-3;
  c.n220 = std::sqrt(mu / std::pow(re + 220.0, 3));
  c.ve3 = 1.7 / std::sqrt(3.0);
  c.x0a << 0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4;
  c.x0b << 3.0 * std::sin(0.1), -1.0, 0.5, -3e-3, 1e-3, 2e-3;
  return c;
}

/// Relative difference of the 3-block at `off` (0: position, 3: velocity): |got - want| / |want|.
inline double block_err(const cw::Vec6<double>& got, const cw::Vec6<double>& want, int off) {
  return (got.segment<3>(off) - want.segment<3>(off)).norm() / want.segment<3>(off).norm();
}

}  // namespace mass_arc_fixture
