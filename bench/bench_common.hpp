// Shared inputs of the benchmark suite: the same orbit, initial state and burns for every method
// (closed form, CVODE, Boost.Odeint; bench/bench_python.py uses the same numbers).
#pragma once

#include <cmath>
#include <vector>

#include <cw/burn.hpp>
#include <cw/types.hpp>

namespace bench {

inline constexpr double kMu = 398600.4418;        // km^3/s^2
inline constexpr double kRadius = 6378.0 + 220.0;  // km, chief orbit (dissertation)
inline const double kN = std::sqrt(kMu / (kRadius * kRadius * kRadius));  // rad/s
inline constexpr double kT = 2667.0;               // s, burn length / final time

// The README's burn: linear mass, on the chief, 2667 s (burnout at dry mass 650 kg is at 4483 s).
inline constexpr double kM0 = 780.0, kMdot = 0.029, kDry = 650.0;
// Exponential mass: propellant m0 = 130 kg, dry/propellant chi = 5, gamma = 2e-4 1/s.
inline constexpr double kChi = 5.0, kGamma = 2e-4, kEm0 = 130.0;

inline cw::Vec6<double> x0() {
  cw::Vec6<double> x;
  x << 1.0, -2.0, 0.5, 0.0, 1e-3, 0.0;
  return x;
}
inline cw::Vec3<double> ve() { return {0.29, -0.29, 0.29}; }

inline cw::BurnPlan<double> linear_plan() {
  cw::LinearMassArc<double> a;
  a.start = 0.0;
  a.duration = kT;
  a.m0 = kM0;
  a.mdot = kMdot;
  a.ve = ve();
  a.thruster = cw::Thruster::kChief;
  a.dry_mass = kDry;
  cw::BurnPlan<double> p;
  (void)p.add(a);
  return p;
}

inline cw::BurnPlan<double> exponential_plan() {
  cw::ExponentialMassArc<double> a;
  a.start = 0.0;
  a.duration = kT;
  a.chi = kChi;
  a.gamma = kGamma;
  a.ve = ve();
  a.thruster = cw::Thruster::kChief;
  a.m0 = kEm0;
  cw::BurnPlan<double> p;
  (void)p.add(a);
  return p;
}

/// Normwise relative error of a state against a reference: max(|dr| / |r|, |dv| / |v|).
inline double state_error(const cw::Vec6<double>& x, const cw::Vec6<double>& ref) {
  const double er = (x.head<3>() - ref.head<3>()).norm() / ref.head<3>().norm();
  const double ev = (x.tail<3>() - ref.tail<3>()).norm() / ref.tail<3>().norm();
  return er > ev ? er : ev;
}

/// Evenly spread sample times in [lo, hi] (deterministic, no RNG).
inline std::vector<double> spread(std::size_t count, double lo, double hi) {
  std::vector<double> t(count);
  const double phi = 0.6180339887498949;
  double u = 0.5;
  for (std::size_t i = 0; i < count; ++i) {
    u += phi;
    u -= std::floor(u);
    t[i] = lo + (hi - lo) * u;
  }
  return t;
}

}  // namespace bench
