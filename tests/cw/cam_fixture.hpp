#pragma once
// Shared set-up for the cw/cam.hpp tests (test_cam, test_cam_ss, test_cam_eccentric): one fast
// conjunction at TCA, one vehicle, the common design options. RSW frame of object 1, km, km/s,
// kg, s. The encounter is built in double and rounded to Scalar, so float and double cases see
// the same conjunction.

#include <cmath>
#include <cstdlib>

#include "cw/cam.hpp"

namespace cam_fixture {

/// True when CW_TEST_REPORT is set: the tests then print the errors their tolerances came from.
inline bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

/// The combined position covariance: sigmas 50 m (R), 300 m (S), 100 m (W), with small R-S and
/// S-W correlations (km^2).
inline cw::Mat3<double> covariance() {
  cw::Mat3<double> c;
  c << 0.05 * 0.05, 0.001, 0.0, 0.001, 0.3 * 0.3, 0.002, 0.0, 0.002, 0.1 * 0.1;
  return c;
}

/// A conjunction at TCA with relative velocity v (km/s, fast: ~10 km/s) and a 60 m miss: the
/// offset (40, 30, 35) m projected onto the encounter plane (perpendicular to v), so the pair is
/// at its closest approach. v_rot = v - (0, 0, rate) x r is the relative velocity in the RSW
/// frame turning at `rate` (rad/s: n for a circular object 1, the true-anomaly rate otherwise).
template <typename Scalar>
cw::CamEncounter<Scalar> encounter(double n, double rate, const cw::Vec3<double>& v,
                                   double hbr = 0.02) {
  const cw::Vec3<double> r0(0.04, 0.03, 0.035);
  const cw::Vec3<double> r = r0 - v * (v.dot(r0) / v.squaredNorm());
  cw::CamEncounter<Scalar> out;
  out.r = r.cast<Scalar>();
  out.v = v.cast<Scalar>();
  out.v_rot = (v - cw::Vec3<double>(0.0, 0.0, rate).cross(r)).cast<Scalar>();
  out.cov = covariance().cast<Scalar>();
  out.hbr = Scalar(hbr);
  out.n = Scalar(n);
  return out;
}

/// 1000 kg wet, `dry` kg dry, mass flow 5-50 g/s, exhaust speed 2.2 km/s, thrust on object 1.
template <typename Scalar>
cw::ManeuverVehicle<Scalar> vehicle(Scalar dry = Scalar(900)) {
  return {Scalar(1000), dry, Scalar(0.005), Scalar(0.05), Scalar(2.2), cw::Thruster::kChief};
}

/// Pc below 1e-6, burn start 600 s to `lead_max` s before TCA, ending >= 60 s before it.
template <typename Scalar>
cw::CamOptions<Scalar> options(Scalar lead_max = Scalar(5400)) {
  cw::CamOptions<Scalar> o;
  o.pc_max = Scalar(1e-6);
  o.lead_min = Scalar(600);
  o.lead_max = lead_max;
  o.margin = Scalar(60);
  return o;
}

}  // namespace cam_fixture
