// Eccentric chief orbits: the Yamanaka-Ankersen closed form (cw/yamanaka_ankersen.hpp) against the
// CVODE reference (Model::kEccentricLinear: the linearized equations with the chief's radius
// integrated alongside; Model::kEccentricNonlinear: two-body motion of both objects in inertial
// space, mapped to the chief's RSW frame). The acceptance: YA vs CVODE to 1e-9 relative for
// e up to 0.7. Measured values: CW_TEST_REPORT=1.
//
// Against the nonlinear truth the difference is the linearization error, C |rho| / a relative,
// with a constant C that grows steeply with e (measured over two orbits: C = 19 at e = 0.1, 178 at
// e = 0.5, 1160 at e = 0.7; the perigee radius is a (1 - e) and the along-track drift error is
// secular). The scaling test measures C over three decades of |rho|; the 1e-9 comparison with the
// nonlinear truth is then made at |rho| = 1.2e-9 km, where C |rho| / a <= 2e-10: the remaining
// difference is integration error. At practical separations the linear model is far less accurate
// than 1e-9 (e = 0.7, |rho| = 1 km: ~20% after two orbits); that is the physics it leaves out, not a defect.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "cw/burn.hpp"
#include "cw/reference_burn_plan.hpp"
#include "cw/stm.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
namespace ref = cw::reference;

constexpr double kMu = 398600.4418;
constexpr double kA = 7000.0;  // km
const double kN = std::sqrt(kMu / kA) / kA;
const double kPeriod = 2.0 * cw::kPi / kN;

void report(const char* what, double value) {
  if (std::getenv("CW_TEST_REPORT")) std::fprintf(stderr, "measured %-64s %.3e\n", what, value);
}

/// Normwise relative difference with velocities in units of n km (so both blocks count).
double scaled_rel(const Vec6<double>& a, const Vec6<double>& b) {
  Vec6<double> d = a - b, s = b;
  d.tail<3>() /= kN;
  s.tail<3>() /= kN;
  return d.norm() / s.norm();
}

ref::Options eccentric_options(ref::Model model, double e, double nu0) {
  ref::Options o;
  o.model = model;
  o.eccentricity = e;
  o.true_anomaly = nu0;
  o.mu = kMu;
  return o;
}

std::vector<double> sample_times(double span, int count) {
  std::vector<double> t;
  for (int i = 1; i <= count; ++i) t.push_back(span * i / count);
  return t;
}

/// CVODE states at `times` as Vec6 (aborts the test on failure).
std::vector<Vec6<double>> cvode_states(const Vec6<double>& x0, const std::vector<double>& times,
                                       const ref::Options& o, const ref::Forcing* f = nullptr) {
  const auto r = ref::integrate_reference(x0, 1.0, 0.0, times, kN, f, o);
  REQUIRE(r.ok());
  return r.value.states;
}

Vec6<double> some_state(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec6<double> x;
  x << u(rng), u(rng), u(rng), kN * u(rng), kN * u(rng), kN * u(rng);
  return scale * x;
}

}  // namespace

TEST_CASE("eccentric: YA vs CVODE linearized, e up to 0.7, 3 orbits", "[eccentric][reference]") {
  std::mt19937 rng(11);
  const std::vector<double> times = sample_times(3.0 * kPeriod, 24);
  // The truth at rtol 3e-14: its own global error is then ~1e-10 at e = 0.7 (measured against YA:
  // 5.4e-9 at rtol 1e-12, 2.8e-10 at 1e-13, 9.4e-11 at 3e-14: the difference is CVODE's and it
  // falls with the tolerance; YA itself solves the ODE to 1e-13, tests/cw/test_yamanaka_ankersen).
  double worst = 0.0;
  for (double e : {0.0, 0.01, 0.1, 0.3, 0.5, 0.7}) {
    double worst_e = 0.0;
    for (double nu0 : {0.0, 2.2, -0.9}) {
      const Vec6<double> x0 = some_state(rng, 1.0);
      ref::Options o = eccentric_options(ref::Model::kEccentricLinear, e, nu0);
      o.tol.rtol = 3e-14;
      const auto truth = cvode_states(x0, times, o);
      for (std::size_t i = 0; i < times.size(); ++i) {
        const Vec6<double> ya = cw::propagate_eccentric(x0, times[i], cw::MeanMotion(kN), e, nu0).value;
        worst_e = std::max(worst_e, scaled_rel(ya, truth[i]));
      }
    }
    char what[96];
    std::snprintf(what, sizeof what, "YA vs CVODE linearized, e = %.2f (normwise, scaled)", e);
    report(what, worst_e);
    worst = std::max(worst, worst_e);
  }
  CHECK(worst <= 1e-9);  // acceptance; measured 2.3e-10 (e = 0.7), 2.8e-11 (e = 0.5)
}

TEST_CASE("eccentric: at e = 0 the eccentric models are the circular ones", "[eccentric][reference]") {
  const std::vector<double> times = sample_times(2.0 * kPeriod, 8);
  Vec6<double> x0;
  x0 << 0.3, -1.0, 0.2, 1e-4, -2e-4, 5e-5;
  ref::Options cw_opt;
  const auto cw_states = cvode_states(x0, times, cw_opt);
  const auto lin = cvode_states(x0, times, eccentric_options(ref::Model::kEccentricLinear, 0.0, 0.7));
  ref::Options nl_opt;
  nl_opt.model = ref::Model::kNonlinear;
  nl_opt.mu = kMu;
  const auto nl = cvode_states(x0, times, nl_opt);
  const auto enl = cvode_states(x0, times, eccentric_options(ref::Model::kEccentricNonlinear, 0.0, 0.7));
  double worst_lin = 0.0, worst_nl = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    worst_lin = std::max(worst_lin, scaled_rel(lin[i], cw_states[i]));
    worst_nl = std::max(worst_nl, scaled_rel(enl[i], nl[i]));
  }
  report("e = 0: kEccentricLinear vs kClohessyWiltshire", worst_lin);
  report("e = 0: kEccentricNonlinear vs kNonlinear", worst_nl);
  CHECK(worst_lin <= 1e-11);  // measured 1.8e-13
  CHECK(worst_nl <= 2e-10);   // measured 2.5e-11 (different formulations: inertial vs rotating)
}

TEST_CASE("eccentric: nonlinear truth, linearization error scales like |rho| / a", "[eccentric][reference]") {
  // err / |rho| = C |rho| / a: the ratio (err / |rho|) / (|rho| / a) is the same C at every scale.
  Vec6<double> unit;
  unit << 0.6, -1.0, 0.3, 0.2 * kN, -0.5 * kN, 0.1 * kN;
  const std::vector<double> times = sample_times(2.0 * kPeriod, 8);
  for (double e : {0.1, 0.5, 0.7}) {
    ref::Options o = eccentric_options(ref::Model::kEccentricNonlinear, e, 0.5);
    o.tol.rtol = 3e-14;
    o.tol.atol_position = 1e-25;  // tolerances relative to |rho| down to 1e-9 km
    o.tol.atol_velocity = 1e-28;
    std::vector<double> c;
    double err_small = 0.0;
    for (double scale : {1e-9, 1e-4, 1e-3, 1e-2, 1e-1}) {
      const Vec6<double> x0 = scale * unit;
      const auto truth = cvode_states(x0, times, o);
      double err = 0.0;
      for (std::size_t i = 0; i < times.size(); ++i) {
        err = std::max(err, scaled_rel(cw::propagate_eccentric(x0, times[i], cw::MeanMotion(kN), e, 0.5).value, truth[i]));
      }
      if (scale == 1e-9) {
        err_small = err;
      } else {
        c.push_back(err / (scale * unit.head<3>().norm() / kA));
      }
    }
    char what[96];
    std::snprintf(what, sizeof what, "YA vs nonlinear at |rho| = 1.2e-9 km, e = %.1f", e);
    report(what, err_small);
    std::snprintf(what, sizeof what, "(err/|rho|) / (|rho|/a), e = %.1f: min", e);
    report(what, *std::min_element(c.begin(), c.end()));
    std::snprintf(what, sizeof what, "(err/|rho|) / (|rho|/a), e = %.1f: max", e);
    report(what, *std::max_element(c.begin(), c.end()));
    CHECK(err_small <= 1e-9);  // acceptance; measured 4.8e-12, 4.6e-11, 4.5e-10 (e = 0.1, 0.5, 0.7)
    // the constant is scale-independent over three decades of |rho| (measured spread 1.01x)
    CHECK(*std::max_element(c.begin(), c.end()) <= 1.2 * *std::min_element(c.begin(), c.end()));
  }
}

namespace {

cw::BurnPlan<double> constant_arc_plan(double start, double duration, const Vec3<double>& acc) {
  cw::ConstantAccelerationArc<double> a;
  a.start = start;
  a.duration = duration;
  a.accel = acc;
  a.thruster = cw::Thruster::kDeputy;
  cw::BurnPlan<double> plan;
  REQUIRE(plan.add(a).ok());
  return plan;
}

/// x(t) = Phi(t, 0) x0 + integral over the arc of Phi(t, tau) [0; a(tau)] dtau, Phi from the YA
/// closed form and the integral by composite 16-point Gauss-Legendre: independent of CVODE.
template <typename Accel>
Vec6<double> ya_with_arc(const Vec6<double>& x0, double e, double nu0, double start,
                         double duration, const Accel& accel, double t) {
  static const double x16[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                0.9445750230732326, 0.9894009349916499};
  static const double w16[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                0.0622535239386479, 0.0271524594117541};
  Vec6<double> x = cw::propagate_eccentric(x0, t, cw::MeanMotion(kN), e, nu0).value;
  const double end = std::min(start + duration, t);
  if (end <= start) return x;
  Vec6<double> b = Vec6<double>::Zero();
  const int panels = 64;
  const double hp = (end - start) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = start + (p + 0.5) * hp;
    for (int k = 0; k < 8; ++k) {
      for (double sg : {-1.0, 1.0}) {
        const double tau = mid + sg * x16[k] * hp / 2;
        const double nu_tau = cw::detail::true_anomaly_at(kN, e, nu0, tau);
        b.tail<3>() = accel(tau);
        x += (w16[k] * hp / 2) * (cw::ya_stm(t - tau, cw::MeanMotion(kN), e, nu_tau).value * b);
      }
    }
  }
  return x;
}

}  // namespace

TEST_CASE("eccentric: constant-acceleration arc, CVODE vs YA convolution", "[eccentric][reference]") {
  Vec6<double> x0;
  // |rho| ~ 1e-9 km so that the nonlinear model's linearization error (C |rho| / a) is ~1e-10;
  // the linear model does not care about the scale
  x0 << 0.5e-9, -1e-9, 0.25e-9, 5e-14, -1e-13, 5e-14;
  const Vec3<double> acc(1e-16, -1.5e-16, 0.5e-16);  // km/s^2: a tiny arc (moves rho by ~2e-10 km)
  const double start = 0.3 * kPeriod, duration = 0.4 * kPeriod;
  const auto plan = constant_arc_plan(start, duration, acc);
  std::vector<double> times = {0.2 * kPeriod, start, 0.5 * kPeriod, start + duration, 1.0 * kPeriod,
                               1.6 * kPeriod};
  double worst_lin = 0.0, worst_nl = 0.0;
  for (double e : {0.1, 0.5, 0.7}) {
    for (ref::Model model : {ref::Model::kEccentricLinear, ref::Model::kEccentricNonlinear}) {
      ref::Options o = eccentric_options(model, e, 1.0);
      o.tol.rtol = 3e-14;
      o.tol.atol_position = 1e-25;
      o.tol.atol_velocity = 1e-28;
      std::vector<double> out(6 * times.size());
      REQUIRE(ref::integrate_burns(x0, 0.0, times.data(), times.size(), kN, plan, o, out.data()).ok());
      for (std::size_t i = 0; i < times.size(); ++i) {
        const Vec6<double> cv = Eigen::Map<const Vec6<double>>(out.data() + 6 * i);
        const auto constant_accel = [&](double) { return acc; };
        const double d = scaled_rel(cv, ya_with_arc(x0, e, 1.0, start, duration, constant_accel, times[i]));
        (model == ref::Model::kEccentricLinear ? worst_lin : worst_nl) =
            std::max(model == ref::Model::kEccentricLinear ? worst_lin : worst_nl, d);
      }
    }
  }
  report("constant arc: CVODE linearized vs YA convolution", worst_lin);
  report("constant arc: CVODE nonlinear (|rho| ~ 1e-9 km) vs YA convolution", worst_nl);
  CHECK(worst_lin <= 1e-9);  // measured 2.6e-11
  CHECK(worst_nl <= 1e-9);   // measured 1.4e-10
}

TEST_CASE("eccentric: linear-mass arc on an eccentric orbit, CVODE (integrated mass) vs YA convolution", "[eccentric][reference]") {
  // The deputy burns: the relative state is pushed along -ve with |a| = ve mdot / (m0 - mdot s);
  // the convolution uses that closed-form mass law, CVODE integrates the mass.
  Vec6<double> x0;
  x0 << 0.2, -0.5, 0.1, 1e-4, -2e-4, 5e-5;
  cw::LinearMassArc<double> arc;
  arc.start = 0.2 * kPeriod;
  arc.duration = 0.3 * kPeriod;
  arc.m0 = 780.0;
  arc.mdot = 0.05;
  arc.ve = Vec3<double>(-1.0, 2.0, 0.5);
  arc.thruster = cw::Thruster::kDeputy;
  cw::BurnPlan<double> plan;
  REQUIRE(plan.add(arc).ok());
  const auto accel = [&](double tau) -> Vec3<double> {
    return -arc.ve * arc.mdot / (arc.m0 - arc.mdot * (tau - arc.start));
  };
  const std::vector<double> times = {0.1 * kPeriod, 0.35 * kPeriod, 0.5 * kPeriod, 1.5 * kPeriod};
  double worst = 0.0;
  for (double e : {0.3, 0.7}) {
    ref::Options o = eccentric_options(ref::Model::kEccentricLinear, e, -0.4);
    o.tol.rtol = 3e-14;
    std::vector<double> out(6 * times.size());
    REQUIRE(ref::integrate_burns(x0, 0.0, times.data(), times.size(), kN, plan, o, out.data()).ok());
    for (std::size_t i = 0; i < times.size(); ++i) {
      const Vec6<double> cv = Eigen::Map<const Vec6<double>>(out.data() + 6 * i);
      worst = std::max(worst, scaled_rel(cv, ya_with_arc(x0, e, -0.4, arc.start, arc.duration, accel, times[i])));
    }
  }
  report("linear-mass arc: CVODE linearized vs YA convolution", worst);
  CHECK(worst <= 1e-9);  // measured 2.4e-12
}

TEST_CASE("eccentric: at e = 0, burns through kEccentricLinear match the circular closed forms", "[eccentric][reference]") {
  Vec6<double> x0;
  x0 << 0.5, -1.0, 0.2, 1e-4, 2e-4, -1e-4;
  cw::BurnPlan<double> plan;
  cw::LinearMassArc<double> lin;
  lin.start = 300.0;
  lin.duration = 900.0;
  lin.m0 = 780.0;
  lin.mdot = 0.05;
  lin.ve = Vec3<double>(1.0, -2.0, 0.5);
  lin.thruster = cw::Thruster::kDeputy;
  REQUIRE(plan.add(lin).ok());
  cw::ConstantAccelerationArc<double> ca;
  ca.start = 2000.0;
  ca.duration = 500.0;
  ca.accel = Vec3<double>(1e-6, 2e-6, -1e-6);
  ca.thruster = cw::Thruster::kChief;
  REQUIRE(plan.add(ca).ok());
  const std::vector<double> times = {200.0, 300.0, 800.0, 1200.0, 2200.0, 2500.0, 6000.0};
  std::vector<double> out(6 * times.size());
  const ref::Options o = eccentric_options(ref::Model::kEccentricLinear, 0.0, 0.4);
  REQUIRE(ref::integrate_burns(x0, 0.0, times.data(), times.size(), kN, plan, o, out.data()).ok());
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Vec6<double> cv = Eigen::Map<const Vec6<double>>(out.data() + 6 * i);
    const auto closed = cw::propagate_checked(x0, times[i], cw::MeanMotion(kN), plan);
    REQUIRE(closed.ok());
    worst = std::max(worst, scaled_rel(cv, closed.value));
  }
  report("e = 0 burns: kEccentricLinear vs closed-form circular", worst);
  CHECK(worst <= 1e-9);  // measured 1.3e-13
}

TEST_CASE("eccentric: bad options name the parameter", "[eccentric][reference]") {
  const Vec6<double> x0 = Vec6<double>::Ones();
  const std::vector<double> times = {10.0};
  auto msg = [&](const ref::Options& o) { return std::string(ref::integrate_reference(x0, 1.0, 0.0, times, kN, nullptr, o).message); };
  CHECK(msg(eccentric_options(ref::Model::kEccentricLinear, 1.0, 0.0)) == "e: eccentricity must be finite and in [0, 1)");
  CHECK(msg(eccentric_options(ref::Model::kEccentricNonlinear, -0.1, 0.0)) == "e: eccentricity must be finite and in [0, 1)");
  CHECK(msg(eccentric_options(ref::Model::kEccentricLinear, 0.1, NAN)) == "nu0: true anomaly must be finite (rad)");
  ref::Options o = eccentric_options(ref::Model::kEccentricLinear, 0.1, 0.0);
  o.radius = 8000.0;
  CHECK(msg(o) == "a: semi-major axis inconsistent with n and mu (n^2 a^3 = mu required to 1e-9)");
}

TEST_CASE("eccentric: backward in time, YA vs CVODE linearized", "[eccentric][reference]") {
  Vec6<double> x0;
  x0 << -0.3, 0.8, 0.1, -2e-4, 1e-4, 3e-4;
  const std::vector<double> times = {-0.3 * kPeriod, -1.1 * kPeriod, -2.5 * kPeriod};
  double worst = 0.0;
  for (double e : {0.2, 0.6}) {
    ref::Options o = eccentric_options(ref::Model::kEccentricLinear, e, 4.0);
    o.tol.rtol = 3e-14;
    const auto truth = cvode_states(x0, times, o);
    for (std::size_t i = 0; i < times.size(); ++i) {
      worst = std::max(worst, scaled_rel(cw::propagate_eccentric(x0, times[i], cw::MeanMotion(kN), e, 4.0).value, truth[i]));
    }
  }
  report("YA vs CVODE linearized, backward", worst);
  CHECK(worst <= 1e-9);  // measured 7.4e-11
}

TEST_CASE("eccentric: e = 0, thrusting chief and deputy, kEccentricNonlinear vs kNonlinear", "[eccentric][reference]") {
  // Both models describe deputy minus chief in the frame of the unperturbed reference orbit; the
  // circular one integrates in that rotating frame, the eccentric one in inertial space.
  Vec6<double> x0;
  x0 << 0.3, -1.0, 0.2, 1e-4, -2e-4, 5e-5;
  cw::BurnPlan<double> plan;
  cw::ConstantAccelerationArc<double> chief;
  chief.start = 500.0;
  chief.duration = 1500.0;
  chief.accel = Vec3<double>(2e-6, -1e-6, 1.5e-6);
  chief.thruster = cw::Thruster::kChief;
  REQUIRE(plan.add(chief).ok());
  cw::LinearMassArc<double> dep;
  dep.start = 2500.0;
  dep.duration = 600.0;
  dep.m0 = 500.0;
  dep.mdot = 0.02;
  dep.ve = Vec3<double>(0.5, 1.0, -2.0);
  dep.thruster = cw::Thruster::kDeputy;
  REQUIRE(plan.add(dep).ok());
  const std::vector<double> times = {400.0, 1000.0, 2000.0, 2800.0, 3100.0, 8000.0};
  ref::Options circ;
  circ.model = ref::Model::kNonlinear;
  circ.mu = kMu;
  const ref::Options ecc = eccentric_options(ref::Model::kEccentricNonlinear, 0.0, 0.0);
  std::vector<double> a(6 * times.size()), b(6 * times.size());
  REQUIRE(ref::integrate_burns(x0, 0.0, times.data(), times.size(), kN, plan, circ, a.data()).ok());
  REQUIRE(ref::integrate_burns(x0, 0.0, times.data(), times.size(), kN, plan, ecc, b.data()).ok());
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    worst = std::max(worst, scaled_rel(Eigen::Map<const Vec6<double>>(b.data() + 6 * i),
                                       Eigen::Map<const Vec6<double>>(a.data() + 6 * i)));
  }
  report("e = 0 burns on both objects: kEccentricNonlinear vs kNonlinear", worst);
  CHECK(worst <= 1e-10);  // measured 6.3e-12
}
