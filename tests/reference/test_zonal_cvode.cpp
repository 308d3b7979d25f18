// Model::kZonal (point mass + J2, J3, J4 for both objects, "J2 truth") of the CVODE reference.
//
// Independent checks:
//  - a second integration written here: both objects in inertial space with the Cartesian zonal
//    accelerations in Vallado's form (Fundamentals of Astrodynamics, 4th ed., eqs. 8-30 to 8-32:
//    written out per component, not from the Legendre gradient the integrator uses), classical RK4
//    in long double with the deputy carried as the difference rho = R_d - R_c (long double, so that
//    the difference of the two accelerations does not cancel), and its own map to the chief's RSW
//    frame; it must reproduce the CVODE output;
//  - in that second integration, the physics: the chief's node regresses at the secular rate
//    dOmega/dt = -3/2 n J2 (R / p)^2 cos i (measured over 5 orbits, between the same phase of the
//    short-period terms), and without thrust the energy v^2/2 - mu/r [1 - J2 (R/r)^2 P2(sin lat)] and the polar angular
//    momentum h_z are conserved;
//  - with J2 = J3 = J4 = 0 the model is Model::kNonlinear (an equatorial circular chief: both frames
//    are the uniformly rotating frame).
// CW_TEST_REPORT=1 prints the measured numbers.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cw/reference_integrator.hpp"

namespace {

namespace ref = cw::reference;
using L = long double;
using V3 = Eigen::Matrix<L, 3, 1>;

constexpr double kMu = 398600.4418;
constexpr double kRe = 6378.137;
constexpr double kJ2 = 1.08262668e-3, kJ3 = -2.53265649e-6, kJ4 = -1.61962159e-6;
constexpr double kPi = 3.14159265358979323846;

bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

/// Vallado eqs. 8-30..8-32 (J2, J3, J4 in Cartesian form), long double.
V3 zonal(const V3& p, L j2, L j3, L j4) {
  const L r2 = p.squaredNorm(), r = std::sqrt(r2), z = p(2), z2 = z * z;
  const L mu = kMu, re = kRe;
  const L k2 = -1.5L * j2 * mu * re * re / (r2 * r2 * r);
  V3 a(k2 * p(0) * (1 - 5 * z2 / r2), k2 * p(1) * (1 - 5 * z2 / r2), k2 * z * (3 - 5 * z2 / r2));
  const L r7 = r2 * r2 * r2 * r;
  const L k3 = -2.5L * j3 * mu * re * re * re / r7;
  a(0) += k3 * p(0) * (3 * z - 7 * z2 * z / r2);
  a(1) += k3 * p(1) * (3 * z - 7 * z2 * z / r2);
  a(2) += k3 * (6 * z2 - 7 * z2 * z2 / r2 - 0.6L * r2);
  const L k4 = 15.0L / 8.0L * j4 * mu * re * re * re * re / r7;
  const L f = 1 - 14 * z2 / r2 + 21 * z2 * z2 / (r2 * r2);
  a(0) += k4 * p(0) * f;
  a(1) += k4 * p(1) * f;
  a(2) += k4 * z * (5 - 70.0L / 3.0L * z2 / r2 + 21 * z2 * z2 / (r2 * r2));
  return a;
}

V3 gravity(const V3& p, L j2, L j3, L j4) {
  const L r = p.norm();
  return -L(kMu) * p / (r * r * r) + zonal(p, j2, j3, j4);
}

struct Pair {
  V3 rc, vc, rho, vrho;  // chief (inertial) and deputy minus chief
};

/// One RK4 step of both objects; the deputy's acceleration difference in long double.
Pair rk4(const Pair& s, L h, L j2, L j3, L j4) {
  auto deriv = [&](const Pair& y) {
    Pair d;
    d.rc = y.vc;
    d.rho = y.vrho;
    const V3 gc = gravity(y.rc, j2, j3, j4);
    d.vc = gc;
    d.vrho = gravity(y.rc + y.rho, j2, j3, j4) - gc;
    return d;
  };
  auto axpy = [](const Pair& y, const Pair& d, L c) {
    return Pair{y.rc + c * d.rc, y.vc + c * d.vc, y.rho + c * d.rho, y.vrho + c * d.vrho};
  };
  const Pair k1 = deriv(s), k2 = deriv(axpy(s, k1, h / 2)), k3 = deriv(axpy(s, k2, h / 2)),
             k4 = deriv(axpy(s, k3, h));
  Pair o = s;
  o.rc += h / 6 * (k1.rc + 2 * k2.rc + 2 * k3.rc + k4.rc);
  o.vc += h / 6 * (k1.vc + 2 * k2.vc + 2 * k3.vc + k4.vc);
  o.rho += h / 6 * (k1.rho + 2 * k2.rho + 2 * k3.rho + k4.rho);
  o.vrho += h / 6 * (k1.vrho + 2 * k2.vrho + 2 * k3.vrho + k4.vrho);
  return o;
}

/// RSW axes (columns) of an inertial state and the frame rate omega = r x v / r^2.
Eigen::Matrix<L, 3, 3> rsw(const V3& r, const V3& v, V3& omega) {
  const V3 h = r.cross(v);
  omega = h / r.squaredNorm();
  Eigen::Matrix<L, 3, 3> c;
  c.col(0) = r.normalized();
  c.col(2) = h.normalized();
  c.col(1) = c.col(2).cross(c.col(0));
  return c;
}

struct Orbit {
  double a, inc, raan, u0;
};

Pair initial(const Orbit& o, const cw::Vec6<double>& x0) {
  const L cn = std::cos(L(o.raan)), sn = std::sin(L(o.raan)), ci = std::cos(L(o.inc)), si = std::sin(L(o.inc));
  const V3 node(cn, sn, 0), north(-ci * sn, ci * cn, si);
  const L cu = std::cos(L(o.u0)), su = std::sin(L(o.u0)), speed = std::sqrt(L(kMu) / L(o.a));
  Pair s;
  s.rc = L(o.a) * (cu * node + su * north);
  s.vc = speed * (-su * node + cu * north);
  V3 om;
  const auto c = rsw(s.rc, s.vc, om);
  s.rho = c * x0.head<3>().cast<L>();
  s.vrho = c * x0.tail<3>().cast<L>() + om.cross(s.rho);
  return s;
}

cw::Vec6<double> relative(const Pair& s) {
  V3 om;
  const auto c = rsw(s.rc, s.vc, om);
  cw::Vec6<double> out;
  out << (c.transpose() * s.rho).cast<double>(), (c.transpose() * (s.vrho - om.cross(s.rho))).cast<double>();
  return out;
}

ref::Options zonal_options(const Orbit& o, double j2, double j3, double j4) {
  ref::Options opt;
  opt.model = ref::Model::kZonal;
  opt.radius = o.a;
  opt.j2 = j2;
  opt.j3 = j3;
  opt.j4 = j4;
  opt.inclination = o.inc;
  opt.raan = o.raan;
  opt.argument_of_latitude = o.u0;
  return opt;
}

double mean_motion(double a) { return std::sqrt(kMu / a) / a; }

}  // namespace

TEST_CASE("kZonal: CVODE against an independent RK4 integration (J2, J3, J4)", "[reference][zonal]") {
  const Orbit orbits[] = {{kRe + 400.0, 51.6 * kPi / 180, 0.3, 1.0}, {kRe + 700.0, 98.0 * kPi / 180, -2.0, 4.0}};
  cw::Vec6<double> x0;
  x0 << 0.2, 1.0, -0.3, 1e-4, -4e-4, 2e-4;
  double worst_pos = 0, worst_vel = 0;
  for (const Orbit& o : orbits) {
    const double n = mean_motion(o.a), period = 2 * kPi / n;
    const std::vector<double> times = {period, 2 * period, 3 * period};
    const auto tr = ref::integrate_reference(x0, 100.0, 0.0, times, n, nullptr,
                                             zonal_options(o, kJ2, kJ3, kJ4));
    REQUIRE(tr.ok());
    Pair s = initial(o, x0);
    const int steps_per_orbit = 6000;  // h ~ 1 s: RK4 error (n h)^4 ~ 1e-12 per orbit
    const L h = L(period) / steps_per_orbit;
    for (std::size_t k = 0; k < times.size(); ++k) {
      for (int i = 0; i < steps_per_orbit; ++i) s = rk4(s, h, kJ2, kJ3, kJ4);
      const cw::Vec6<double> want = relative(s);
      const cw::Vec6<double>& got = tr.value.states[k];
      const double ep = (got.head<3>() - want.head<3>()).norm() / want.head<3>().norm();
      const double ev = (got.tail<3>() - want.tail<3>()).norm() / want.tail<3>().norm();
      worst_pos = std::max(worst_pos, ep);
      worst_vel = std::max(worst_vel, ev);
      CHECK(ep <= 2e-10);  // measured 2.2e-11 (position), 2.7e-11 (velocity)
      CHECK(ev <= 2e-10);
    }
  }
  if (report()) std::printf("kZonal vs RK4: position %.2g velocity %.2g\n", worst_pos, worst_vel);
}

TEST_CASE("kZonal physics: secular nodal regression, energy and h_z (RK4 of the same equations)",
          "[reference][zonal]") {
  const Orbit o{kRe + 400.0, 51.6 * kPi / 180, 0.3, 0.0};
  const double n = mean_motion(o.a), period = 2 * kPi / n;
  cw::Vec6<double> x0;
  x0 << 0.0, 0.5, 0.0, 0.0, 0.0, 0.0;
  Pair s = initial(o, x0);
  auto node = [](const Pair& p) {
    const V3 hc = p.rc.cross(p.vc);
    return std::atan2(double(hc(0)), double(-hc(1)));
  };
  auto energy = [](const V3& r, const V3& v) {
    const L rn = r.norm(), u = r(2) / rn;
    // potential V = mu / r [1 - J2 (R/r)^2 P2(u)], energy v^2/2 - V
    const L v_j2 = L(kMu) / rn * L(kJ2) * (L(kRe) / rn) * (L(kRe) / rn) * (3 * u * u - 1) / 2;
    return double(v.squaredNorm() / 2 - L(kMu) / rn + v_j2);
  };
  const double e0 = energy(s.rc, s.vc), hz0 = double(s.rc.cross(s.vc)(2));
  const double node0 = node(s);
  const int orbits = 5, steps = 6000;
  for (int i = 0; i < orbits * steps; ++i) s = rk4(s, L(period) / steps, kJ2, 0, 0);
  const double rate = (node(s) - node0) / (orbits * period);
  const double p = o.a;  // circular: the semi-latus rectum is the radius (to O(J2))
  const double secular = -1.5 * n * kJ2 * (kRe / p) * (kRe / p) * std::cos(o.inc);
  const double e1 = energy(s.rc, s.vc), hz1 = double(s.rc.cross(s.vc)(2));
  const V3 rd = s.rc + s.rho, vd = s.vc + s.vrho;
  if (report())
    std::printf("nodal rate %.6g rad/s, secular formula %.6g (ratio - 1 = %.2g); energy drift %.2g, "
                "h_z drift %.2g\n", rate, secular, rate / secular - 1, std::fabs(e1 / e0 - 1),
                std::fabs(hz1 / hz0 - 1));
  // The osculating node carries short-period terms of relative size ~J2 and the secular formula is
  // first order in J2 with the mean elements: agreement to a few 1e-3 (measured 2.2e-3; energy and
  // h_z drifts 1e-15 and 6e-16: RK4 in long double at h ~ 1 s).
  CHECK(rate / secular - 1 == Approx(0).margin(5e-3));
  CHECK(std::fabs(e1 / e0 - 1) <= 1e-12);
  CHECK(std::fabs(hz1 / hz0 - 1) <= 1e-12);
  CHECK(std::isfinite(energy(rd, vd)));
}

TEST_CASE("kZonal with J2 = J3 = J4 = 0 is the two-body kNonlinear model", "[reference][zonal]") {
  const Orbit o{kRe + 500.0, 0.0, 0.0, 0.0};
  const double n = mean_motion(o.a), period = 2 * kPi / n;
  cw::Vec6<double> x0;
  x0 << 0.4, -1.2, 0.3, 2e-4, -1e-4, -3e-4;
  const std::vector<double> times = {0.5 * period, 2 * period};
  const auto zt = ref::integrate_reference(x0, 100.0, 0.0, times, n, nullptr, zonal_options(o, 0, 0, 0));
  ref::Options nl;
  nl.model = ref::Model::kNonlinear;
  const auto nt = ref::integrate_reference(x0, 100.0, 0.0, times, n, nullptr, nl);
  REQUIRE(zt.ok());
  REQUIRE(nt.ok());
  double worst = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double e = (zt.value.states[k] - nt.value.states[k]).head<3>().norm() / nt.value.states[k].head<3>().norm();
    worst = std::max(worst, e);
    CHECK(e <= 1e-9);
  }
  if (report()) std::printf("kZonal(J=0) vs kNonlinear: %.2g\n", worst);
  ref::Options bad = zonal_options(o, NAN, 0, 0);
  const auto r = ref::integrate_reference(x0, 100.0, 0.0, times, n, nullptr, bad);
  CHECK(!r.ok());
  CHECK(std::string(r.message).find("j2") != std::string::npos);
}
