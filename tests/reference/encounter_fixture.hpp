#pragma once
// Shared set-up for the encounter-truth tests (cw/reference_encounter.hpp): inertial frame (ECI),
// state [x y z vx vy vz], km and km/s, double only (the CVODE library is double precision).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>

#include "cw/types.hpp"

namespace encounter_fixture {

/// Earth's gravitational parameter (km^3/s^2, EGM-96/WGS-84 value).
constexpr double kMu = 398600.4418;

/// Prints a measured quantity when CW_TEST_REPORT is set: how the tolerances were chosen.
inline void report(const char* what, double value) {
  if (std::getenv("CW_TEST_REPORT")) std::fprintf(stderr, "measured %-64s %.3e\n", what, value);
}

/// Circular orbit of radius a (km), inclination inc (rad), ascending node raan (rad), argument of
/// latitude u (rad): the inertial state r = a (cos u N + sin u (W x N)), v = sqrt(mu / a) times
/// the derivative direction, with N the node vector and W the orbit normal.
inline cw::Vec6<double> circular(double a, double inc, double raan, double u) {
  const double v = std::sqrt(kMu / a);
  const cw::Vec3<double> node(std::cos(raan), std::sin(raan), 0.0);
  const cw::Vec3<double> w(std::sin(raan) * std::sin(inc), -std::cos(raan) * std::sin(inc),
                           std::cos(inc));
  const cw::Vec3<double> along = w.cross(node);
  cw::Vec6<double> x;
  x.head<3>() = a * (std::cos(u) * node + std::sin(u) * along);
  x.tail<3>() = v * (-std::sin(u) * node + std::cos(u) * along);
  return x;
}

}  // namespace encounter_fixture
