// Tests for cw/schweighart_sedwick.hpp: the SS model, its STM and the cross-track solution.
//
// Independent references: exp(A t) of the SS system matrix built from the paper's coefficients
// (2 n c, (5 c^2 - 2) n^2, q^2) in long double; the ODE itself, by substituting the closed forms
// into it with a fourth-order central difference of the time derivative; cw::stm at J2 = 0; the
// exact geometry of two precessing orbit planes for the cross-track solution.
// CW_TEST_REPORT=1 prints the measured errors behind the tolerances.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cw/schweighart_sedwick.hpp"
#include "cw/stm.hpp"
#include "test_support.hpp"

namespace {

bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// (altitude km, inclination deg) of the validity table: 220-700 km, 0-98 deg.
const double kOrbits[][2] = {{220, 0}, {400, 28.5}, {400, 51.6}, {700, 98}, {700, 63.43494882}};

template <typename S>
cw::SchweighartSedwick<S> model(double alt, double inc_deg, double j2 = cw::kJ2Earth) {
  const auto r = cw::make_schweighart_sedwick<S>(S(cw::kEarthRadiusWgs84 + alt), S(inc_deg * kDeg), S(j2));
  REQUIRE(r.ok());
  return r.value;
}

/// The SS system matrix in long double from the paper's coefficients (not from kappa, w).
Eigen::Matrix<long double, 6, 6> ss_system(const cw::SchweighartSedwick<double>& m) {
  using L = long double;
  Eigen::Matrix<L, 6, 6> a = Eigen::Matrix<L, 6, 6>::Zero();
  const L n = m.n, c = L(1) + L(m.s);  // c^2 = 1 + s
  const L q = m.cross_track_frequency;
  a(0, 3) = a(1, 4) = a(2, 5) = 1;
  a(3, 0) = (5 * c - 2) * n * n;
  a(3, 4) = 2 * n * std::sqrt(c);
  a(4, 3) = -2 * n * std::sqrt(c);
  a(5, 2) = -q * q;
  return a;
}

/// The same system from the fields the double closed forms use, (w, kappa, q) with kappa^2 - 1 in
/// place of radial_gain (kappa w = 2 n c, (kappa^2 - 1) w^2 = (5 c^2 - 2) n^2): for float models,
/// whose fields are rounded separately (cw::detail::ss_in_double).
Eigen::Matrix<long double, 6, 6> ss_system_fields(const cw::SchweighartSedwick<double>& m) {
  using L = long double;
  Eigen::Matrix<L, 6, 6> a = Eigen::Matrix<L, 6, 6>::Zero();
  const L w = m.in_plane_frequency, k = m.coupling, q = m.cross_track_frequency;
  a(0, 3) = a(1, 4) = a(2, 5) = 1;
  a(3, 0) = (k * k - 1) * w * w;
  a(3, 4) = k * w;
  a(4, 3) = -k * w;
  a(5, 2) = -q * q;
  return a;
}

/// exp(A t) by scaling and squaring of a Taylor series in long double (nondimensional time n t).
Eigen::Matrix<long double, 6, 6> expm(const Eigen::Matrix<long double, 6, 6>& a, long double n,
                                      long double t) {
  using M = Eigen::Matrix<long double, 6, 6>;
  M d = M::Identity(), di = M::Identity();
  for (int k = 3; k < 6; ++k) {
    d(k, k) = 1 / n;
    di(k, k) = n;
  }
  M at = d * a * di * t;  // velocities in units of n km: every entry O(n t)
  int squarings = 0;
  for (long double norm = at.cwiseAbs().rowwise().sum().maxCoeff(); norm > 0.25L; norm /= 2) {
    at /= 2;
    ++squarings;
  }
  M term = M::Identity(), sum = M::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * at / static_cast<long double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return di * sum * d;
}

}  // namespace

TEST_CASE("make_schweighart_sedwick: the model's frequencies", "[ss]") {
  const auto m = model<double>(400, 51.6);
  const double r = cw::kEarthRadiusWgs84 + 400;
  const double j2r = cw::kJ2Earth * std::pow(cw::kEarthRadiusWgs84 / r, 2);
  const double s = 3.0 * j2r / 8.0 * (1.0 + 3.0 * std::cos(2.0 * 51.6 * kDeg));
  CHECK(m.s == Approx(s).epsilon(1e-14));
  CHECK(m.c == Approx(std::sqrt(1.0 + s)).epsilon(1e-15));
  CHECK(m.in_plane_frequency == Approx(m.n * std::sqrt(2.0 - m.c * m.c)).epsilon(1e-13));
  CHECK(m.nodal_rate == Approx(-1.5 * m.n * j2r * std::cos(51.6 * kDeg)).epsilon(1e-14));
  // ISS-like orbit: nodal regression about -5 deg/day (published value for the ISS: ~ -5.0 deg/day)
  CHECK(m.nodal_rate * 86400.0 / kDeg == Approx(-5.0).margin(0.1));
  CHECK_FALSE(cw::make_schweighart_sedwick<double>(-1.0, 0.0).ok());
  CHECK_FALSE(cw::make_schweighart_sedwick<double>(7000.0, NAN).ok());
  CHECK_FALSE(cw::make_schweighart_sedwick<double>(7000.0, 0.0, 10.0).ok());
  CHECK_FALSE(cw::make_schweighart_sedwick<double>(7000.0, 0.0, cw::kJ2Earth, -1.0).ok());
  CHECK_FALSE(cw::make_schweighart_sedwick<double>(7000.0, 0.0, cw::kJ2Earth, 6378.0, 0.0).ok());
}

TEMPLATE_TEST_CASE("SS stm: J2 = 0 is cw::stm", "[ss]", float, double) {
  using S = TestType;
  for (const auto& o : kOrbits) {
    const auto m = model<S>(o[0], o[1], 0.0);
    CHECK(m.coupling == S(2));
    CHECK(m.radial_gain == S(3));
    for (double nt : {1e-9, 1e-3, 0.7, 3.0, 40.0, -5.0}) {
      const S t = S(nt / double(m.n));
      const cw::Mat6<S> a = cw::stm(t, m);
      const cw::Mat6<S> b = cw::stm(t, cw::MeanMotion<S>(m.n));
      CHECK((a - b).cwiseAbs().maxCoeff() == S(0));  // the same operations on the same numbers
      const cw::Vec6<S> x0 = (cw::Vec6<S>() << S(1), S(-2), S(0.5), S(1e-3), S(-2e-3), S(5e-4)).finished();
      const cw::Vec6<S> pa = cw::propagate(x0, t, m);
      const cw::Vec6<S> pb = cw::propagate(x0, t, cw::MeanMotion<S>(m.n));
      CHECK(cw_test::rel_err(pa, pb) <= 4 * std::numeric_limits<S>::epsilon());  // to rounding
    }
  }
}

TEMPLATE_TEST_CASE("SS stm: against exp(A t), group property, propagate", "[ss]", float, double) {
  using S = TestType;
  // measured worst (CW_TEST_REPORT=1, gcc -O2 x86-64): double expm 8.0e-16, group 1.7e-15 (scaled
  // by |n t|, the rounding of t1 + t2), propagate 3.6e-14 (at n t = 200, scaled by |n t| / 10);
  // float 1.9e-7, 9.1e-7, 5.3e-8 (float propagate runs in double)
  const double tol_expm = std::is_same_v<S, double> ? 4e-15 : 6e-7;
  const double tol_group = std::is_same_v<S, double> ? 2e-15 : 6e-7;
  const double tol_prop = std::is_same_v<S, double> ? 5e-15 : 2e-7;
  double worst_expm = 0, worst_group = 0, worst_prop = 0;
  for (const auto& o : kOrbits) {
    const auto m = model<S>(o[0], o[1]);
    const auto md = cw::detail::ss_in_double(m);  // the model as propagate uses it
    const auto a = std::is_same_v<S, double> ? ss_system(md) : ss_system_fields(md);
    for (double nt : {1e-6, 0.3, 1.0, 2.0 * cw::kPi, 17.0, 200.0, -3.0}) {
      const double td = nt / md.n;
      const S t = S(td);
      const auto ref = expm(a, md.n, (long double)(double)t);
      const double e = cw_test::rel_err(cw_test::nondim(cw::stm(t, m), md.n), cw_test::nondim(ref, md.n));
      worst_expm = std::max(worst_expm, e);
      CHECK(e <= tol_expm);
      const S t2 = S(0.37 * td);
      const cw::Mat6<S> lhs = cw::stm(S(t + t2), m);
      const cw::Mat6<S> rhs = cw::stm(t, m) * cw::stm(t2, m);
      const double g = cw_test::rel_err(cw_test::nondim(lhs, md.n), cw_test::nondim(rhs, md.n));
      // t + t2 is rounded: part of the group error is the rounding of the sum (|dPhi/dt| eps)
      worst_group = std::max(worst_group, g);
      CHECK(g <= tol_group * std::max(1.0, std::fabs(nt)));
      const cw::Vec6<double> x0 = (cw::Vec6<double>() << 0.3, -1.0, 0.7, 2e-4, -1e-3, 4e-4).finished();
      const cw::Vec6<S> x0s = x0.cast<S>();
      const Eigen::Matrix<long double, 6, 1> want = ref * x0s.template cast<double>().template cast<long double>();
      const cw::Vec6<S> got = cw::propagate(x0s, t, m);
      const double pe = std::max(
          cw_test::rel_err(got.template head<3>(), want.head<3>()),
          cw_test::rel_err(got.template tail<3>(), want.tail<3>()));
      worst_prop = std::max(worst_prop, pe);
      CHECK(pe <= tol_prop * std::max(1.0, std::fabs(nt) / 10));
    }
  }
  if (report())
    std::printf("SS stm %s: expm %.2g group %.2g propagate %.2g\n", std::is_same_v<S, double> ? "double" : "float",
                worst_expm, worst_group, worst_prop);
}

TEST_CASE("SS stm: the solution satisfies the SS ODE (substitution)", "[ss]") {
  // x(t) = Phi(t) x0; d x / d t by a 4th-order central difference must equal A x(t).
  // Measured worst relative residual 5.3e-11 (truncation (n h)^4 / 30 with n h = 2e-3 plus rounding
  // eps / (n h)).
  double worst = 0;
  for (const auto& o : kOrbits) {
    const auto m = model<double>(o[0], o[1]);
    const auto a = ss_system(m).cast<double>().eval();
    const cw::Vec6<double> x0 = (cw::Vec6<double>() << 0.3, -1.0, 0.7, 2e-4, -1e-3, 4e-4).finished();
    const double h = 2e-3 / m.n;
    for (double nt : {0.5, 3.0, 30.0}) {
      const double t = nt / m.n;
      auto f = [&](double tt) { return cw::propagate(x0, tt, m); };
      const cw::Vec6<double> d = (8.0 * (f(t + h) - f(t - h)) - (f(t + 2 * h) - f(t - 2 * h))) / (12.0 * h);
      const cw::Vec6<double> rhs = a * f(t);
      const double e = std::max(cw_test::rel_err(d.head<3>(), rhs.head<3>()),
                                cw_test::rel_err(d.tail<3>(), rhs.tail<3>()));
      worst = std::max(worst, e);
      CHECK(e <= 3e-10);
    }
  }
  if (report()) std::printf("SS stm ODE residual %.2g\n", worst);
}

TEST_CASE("ss_cross_track: satisfies the resonant cross-track ODE and the plane geometry", "[ss]") {
  double worst_ode = 0, worst_geo = 0;
  for (const auto& o : kOrbits) {
    const auto m = model<double>(o[0], o[1]);
    const double k = m.cross_track_frequency;
    const double di = 2e-6, dn = -1.5e-6, u0 = 0.4;
    const cw::Vec2<double> lphi = cw::ss_cross_track_forcing(m, di, u0);
    const double h = 2e-3 / m.n;
    for (double nt : {0.0, 2.0, 40.0, 94.0}) {
      const double t = nt / m.n;
      // (1) substitution: z'' + k^2 z = 2 l k cos(k t + phi), z'' from the difference of vz
      auto vz = [&](double tt) { return cw::ss_cross_track(tt, m, di, dn, u0)(1); };
      const double zdd = (8.0 * (vz(t + h) - vz(t - h)) - (vz(t + 2 * h) - vz(t - 2 * h))) / (12.0 * h);
      const cw::Vec2<double> zs = cw::ss_cross_track(t, m, di, dn, u0);
      const double forcing = 2.0 * lphi(0) * k * std::cos(k * t + lphi(1));
      const double scale = k * k * m.radius * (std::fabs(di) + std::fabs(dn));
      const double e = std::fabs(zdd + k * k * zs(0) - forcing) / scale;
      worst_ode = std::max(worst_ode, e);
      CHECK(e <= 1e-9);  // measured 2.2e-11
      // vz is the derivative of z (central difference of z)
      auto z = [&](double tt) { return cw::ss_cross_track(tt, m, di, dn, u0)(0); };
      const double zd = (8.0 * (z(t + h) - z(t - h)) - (z(t + 2 * h) - z(t - 2 * h))) / (12.0 * h);
      CHECK(std::fabs(zd - zs(1)) <= 1e-9 * k * m.radius * (std::fabs(di) + std::fabs(dn)));
      // (2) geometry: the reference point's distance from the deputy's precessing plane,
      // -r e_r(u) . h_d(t), exactly, with Omega_d - Omega = dn + (Omega_dot(i + di) - Omega_dot(i)) t
      const double i = m.inclination, id = i + di;
      const double rate = [&](double inc) { return -1.5 * m.n * m.j2_ratio * std::cos(inc); }(i);
      const double rate_d = -1.5 * m.n * m.j2_ratio * std::cos(id);
      const double om = rate * t, om_d = dn + rate_d * t;
      const double u = u0 + k * t;
      const double er[3] = {std::cos(om) * std::cos(u) - std::sin(om) * std::cos(i) * std::sin(u),
                            std::sin(om) * std::cos(u) + std::cos(om) * std::cos(i) * std::sin(u),
                            std::sin(i) * std::sin(u)};
      const double hd[3] = {std::sin(id) * std::sin(om_d), -std::sin(id) * std::cos(om_d), std::cos(id)};
      const double zgeo = -m.radius * (er[0] * hd[0] + er[1] * hd[1] + er[2] * hd[2]);
      const double g = std::fabs(zs(0) - zgeo) / (m.radius * (std::fabs(di) + std::fabs(dn)));
      worst_geo = std::max(worst_geo, g);
      CHECK(g <= 1e-5);  // second order in the differential elements: measured 2.9e-6
    }
  }
  if (report()) std::printf("ss_cross_track ODE %.2g geometry %.2g\n", worst_ode, worst_geo);
}
