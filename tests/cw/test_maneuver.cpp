// Maneuver design (cw/maneuver.hpp): the burn response and its derivatives against central finite
// differences and an independent long-double quadrature of the Duhamel integral (STM by
// cw_test::cw_expm, not the closed form); the optimal direction against a brute-force Fibonacci
// sphere search; the max-min direction likewise; the minimum-propellant burn against a grid search
// over (start, duration, mdot); corners and error messages. Measured values: CW_TEST_REPORT=1.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "cw/collision.hpp"
#include "cw/maneuver.hpp"
#include "cw/targeting.hpp"
#include "test_support.hpp"

namespace {

using cw::Vec3;
using cw::Vec6;
using Mat63d = cw::Mat63<double>;
using Mat63l = Eigen::Matrix<long double, 6, 3>;

const double kN220 = std::sqrt(398600.4418 / std::pow(6378.0 + 220.0, 3));

/// The leo220 scenario (dissertation sec. 6.3): r0 = 3 km, theta 27, phi 84, t_c = 2667 s.
cw::Encounter<double> leo220() {
  cw::Encounter<double> e;
  const Vec3<double> r0 = cw::sphere_point_rsw(3.0, 27.0, 84.0);
  e.x0 << r0, cw::collision_velocity<double>(r0, 2667.0, cw::MeanMotion<double>(kN220)).value;
  e.n = kN220;
  e.tc = 2667.0;
  return e;
}

/// Marte 1M: M_V = 650 kg, M0 = 780 kg, ve = 0.5 km/s; mdot range around the printed 0.029 kg/s.
cw::ManeuverVehicle<double> marte(double lo = 0.01, double hi = 0.1) {
  return {780.0, 650.0, lo, hi, 0.5, cw::Thruster::kChief};
}

/// Gauss-Legendre 8-point nodes/weights (half), long double.
constexpr long double kX[4] = {0.183434642495649804939476142360184L, 0.525532409916328985817739049189246L,
                               0.796666477413626739591553936475830L, 0.960289856497536231683560868569473L};
constexpr long double kW[4] = {0.362683783378361982965150449277196L, 0.313706645877887287337962201986601L,
                               0.222381034453374470544355994426241L, 0.101228536290376259152531354309962L};

/// Independent reference: M = sgn int_s^{s+d} Phi(tc - t) B w(t - s) dt and its mdot derivative
/// (weight m0 / (m0 - mdot sigma)^2), composite Gauss-Legendre in long double, Phi from cw_expm.
void reference_response(long double n, long double tc, long double s, long double d, long double m0,
                        long double mdot, long double sgn, Mat63l& m, Mat63l& dmdot) {
  const int panels = 120;  // 8-point rule on <= 22 s panels: converged (same result as 400 panels)
  const long double h = d / panels;
  m.setZero();
  dmdot.setZero();
  for (int k = 0; k < panels; ++k) {
    const long double mid = (k + 0.5L) * h;
    for (int j = 0; j < 4; ++j) {
      for (int side = -1; side <= 1; side += 2) {
        const long double sigma = mid + side * 0.5L * h * kX[j];
        const long double mass = m0 - mdot * sigma;
        const auto phi = cw_test::cw_expm(n, tc - s - sigma);
        const Mat63l cols = phi.rightCols<3>();
        m += (0.5L * h * kW[j] * sgn * mdot / mass) * cols;
        dmdot += (0.5L * h * kW[j] * sgn * m0 / (mass * mass)) * cols;
      }
    }
  }
}

/// Normwise relative error in nondimensional units (rows of velocities times 1/n).
double nd_err(const Mat63d& a, const Mat63l& b, double n) {
  Mat63d x = a, y = b.cast<double>();
  x.bottomRows<3>() /= n;
  y.bottomRows<3>() /= n;
  return (x - y).norm() / y.norm();
}

struct BurnCase {
  double s, d, m0, mdot;
  cw::Thruster who;
};

// The dissertation's |r(t_c)| (MissMetric::kAtTc): these cases predate the closest-approach
// default and ask for it by name.
template <typename S>
cw::DesignOptions<S> tc_metric() {
  cw::DesignOptions<S> o;
  o.metric = cw::MissMetric::kAtTc;
  return o;
}

}  // namespace

TEST_CASE("maneuver: burn response and d/dmdot match a long-double quadrature", "[maneuver]") {
  const double n = kN220, tc = 2667.0;
  const BurnCase cases[] = {
      {0.0, 2667.0, 780.0, 0.029, cw::Thruster::kChief},    // the dissertation's burn
      {100.0, 600.0, 780.0, 0.1, cw::Thruster::kDeputy},    // burn then coast
      {0.0, 30.0, 780.0, 1e-4, cw::Thruster::kChief},       // tiny burnt fraction (quadrature Q)
      {500.0, 1300.0, 780.0, 0.57, cw::Thruster::kChief},   // 95 % burnt: near depletion
      {0.0, 2000.0, 780.0, 0.0039, cw::Thruster::kChief},   // burnt fraction 1e-2: switch point
  };
  double worst_m = 0.0, worst_q = 0.0;
  for (const BurnCase& c : cases) {
    const auto r = cw::burn_response<double>(tc, cw::MeanMotion<double>(n), c.s, c.d, c.m0, c.mdot, c.who);
    Mat63l m, q;
    reference_response(n, tc, c.s, c.d, c.m0, c.mdot, cw::thrust_sign<long double>(c.who), m, q);
    const double em = nd_err(r.m, m, n), eq = nd_err(r.d_mdot, q, n);
    INFO("s " << c.s << " d " << c.d << " mdot " << c.mdot << " errM " << em << " errQ " << eq);
    CHECK(em <= 1e-14);  // measured 1.6e-16
    CHECK(eq <= 5e-13);  // measured 3.6e-14
    worst_m = std::max(worst_m, em);
    worst_q = std::max(worst_q, eq);
  }
  cw_test::report<double>("burn response M vs long-double quadrature", worst_m);
  cw_test::report<double>("dM/dmdot vs long-double quadrature", worst_q);
}

TEST_CASE("maneuver: dM/ds and dM/dd match central differences", "[maneuver]") {
  const double n = kN220, tc = 2667.0;
  const BurnCase cases[] = {{1.0, 2000.0, 780.0, 0.029, cw::Thruster::kChief},
                            {300.0, 900.0, 780.0, 0.1, cw::Thruster::kDeputy},
                            {10.0, 1300.0, 780.0, 0.57, cw::Thruster::kChief}};
  double worst = 0.0;
  for (const BurnCase& c : cases) {
    const auto r = cw::burn_response<double>(tc, cw::MeanMotion<double>(n), c.s, c.d, c.m0, c.mdot, c.who);
    const double h = 1e-2;  // s
    auto at = [&](double s, double d, double q) {
      return cw::burn_response<double>(tc, cw::MeanMotion<double>(n), s, d, c.m0, q, c.who).m;
    };
    const Mat63d fd_s = (at(c.s + h, c.d, c.mdot) - at(c.s - h, c.d, c.mdot)) / (2.0 * h);
    const Mat63d fd_d = (at(c.s, c.d + h, c.mdot) - at(c.s, c.d - h, c.mdot)) / (2.0 * h);
    const double hq = 1e-6 * c.mdot;
    const Mat63d fd_q = (at(c.s, c.d, c.mdot + hq) - at(c.s, c.d, c.mdot - hq)) / (2.0 * hq);
    auto rel = [&](const Mat63d& a, const Mat63d& b) {
      Mat63d x = a, y = b;
      x.bottomRows<3>() /= n;
      y.bottomRows<3>() /= n;
      return (x - y).norm() / y.norm();
    };
    const double es = rel(r.d_start, fd_s), ed = rel(r.d_duration, fd_d), eq = rel(r.d_mdot, fd_q);
    INFO("s " << c.s << " es " << es << " ed " << ed << " eq " << eq);
    CHECK(es <= 1e-6);  // all three: measured 6.7e-9 (truncation h^2)
    CHECK(ed <= 1e-6);
    CHECK(eq <= 1e-6);
    worst = std::max({worst, es, ed, eq});
  }
  cw_test::report<double>("dM/ds, dM/dmdot vs central differences", worst);
}

TEST_CASE("maneuver: optimal direction beats a brute-force sphere search", "[maneuver]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> g01(0.0, 1.0);
  const int kSphere = 100000;
  std::vector<Vec3<double>> sphere(kSphere);
  for (int i = 0; i < kSphere; ++i) sphere[i] = cw::detail::fibonacci_point(i, kSphere);
  double worst_gap = 0.0;
  for (int trial = 0; trial < 12; ++trial) {
    cw::Mat3<double> G;
    for (int i = 0; i < 9; ++i) G(i) = g01(rng);
    Vec3<double> c = Vec3<double>::Zero();
    if (trial % 3 == 1) c = Vec3<double>(g01(rng), g01(rng), g01(rng)) * 0.3;
    if (trial % 3 == 2) c = Vec3<double>(g01(rng), g01(rng), g01(rng)) * 5.0;
    if (trial == 3) G.col(2).setZero();  // rank deficient
    const auto best = cw::best_direction<double>(c, G, cw::DirectionMode::kFree);
    REQUIRE(best.ok());
    REQUIRE(std::abs(best.value.u.norm() - 1.0) < 1e-14);
    double brute = 0.0;
    for (const auto& u : sphere) brute = std::max(brute, (c + G * u).norm());
    // brute <= optimum, and the optimum exceeds brute by at most the sampling error
    // (spacing ~ sqrt(4 pi / N) = 0.011, second order at a smooth maximum: ~ |G| 1e-4)
    CHECK(best.value.miss >= brute * (1.0 - 1e-14));
    CHECK(best.value.miss <= brute + 2e-4 * G.norm());
    CHECK(std::abs((c + G * best.value.u).norm() - best.value.miss) <= 1e-14 * best.value.miss);
    worst_gap = std::max(worst_gap, best.value.miss / brute - 1.0);
    // single axis: the best of +-e_k
    const auto ax = cw::best_direction<double>(c, G, cw::DirectionMode::kBestAxis);
    double bax = 0.0;
    for (int k = 0; k < 3; ++k) {
      bax = std::max({bax, (c + G.col(k)).norm(), (c - G.col(k)).norm()});
    }
    CHECK(ax.value.miss == bax);
    CHECK(ax.value.miss <= best.value.miss);
  }
  cw_test::report<double>("optimal miss / brute-force (1e5 points) - 1", worst_gap);
}

TEST_CASE("maneuver: direction corner cases and errors", "[maneuver]") {
  const cw::Mat3<double> zero = cw::Mat3<double>::Zero();
  const auto r = cw::best_direction<double>(Vec3<double>(1, 2, 2), zero, cw::DirectionMode::kFree);
  REQUIRE(r.ok());
  CHECK(r.value.miss == Approx(3.0));
  const auto bad = cw::best_direction<double>(Vec3<double>::Zero(), cw::Mat3<double>::Identity(),
                                              cw::DirectionMode::kFixed, Vec3<double>::Zero());
  REQUIRE(!bad.ok());
  CHECK(std::strstr(bad.message, "fixed:") != nullptr);
  // equal components: RSW (1, -1, 1) / sqrt 3
  const Vec3<double> eq = cw::equal_components_direction<double>();
  CHECK((eq - Vec3<double>(1, -1, 1) / std::sqrt(3.0)).norm() < 1e-15);
  // c along the top singular direction, identity G: u = c / |c|, miss |c| + 1
  const auto id = cw::best_direction<double>(Vec3<double>(0, 3, 0), cw::Mat3<double>::Identity(),
                                             cw::DirectionMode::kFree);
  CHECK(id.value.miss == Approx(4.0).epsilon(1e-15));
  CHECK(id.value.u(1) == Approx(1.0).epsilon(1e-15));
  // A coast miss at rounding level (a collision trajectory propagated in floating point gives
  // |c| ~ 1e-15 km, not 0): the secular root would round onto mu_max (it returned NaN before);
  // the result must be the c = 0 answer up to |c|, with the same deterministic sign.
  const cw::Mat3<double> g = (cw::Mat3<double>() << 3, 1, 0, 1, 2, 0.5, 0, 0.5, 1).finished();
  const auto exact = cw::best_direction<double>(Vec3<double>::Zero(), g, cw::DirectionMode::kFree);
  for (double size : {1e-30, 1e-17, 1e-15, 1e-14}) {
    const Vec3<double> tiny = Vec3<double>(-1.0, 0.3, 0.7) * size;
    const auto near = cw::best_direction<double>(tiny, g, cw::DirectionMode::kFree);
    REQUIRE(near.ok());
    CHECK(std::isfinite(near.value.miss));
    CHECK(std::abs(near.value.miss - exact.value.miss) <= 2.0 * tiny.norm() + 1e-15);
  }
}

TEMPLATE_TEST_CASE("maneuver: minimum propellant matches a grid search", "[maneuver]", float, double) {
  using S = TestType;
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte(0.02, 0.1);
  const double required = 1.0;  // km
  cw::Encounter<S> es{e.x0.cast<S>(), S(e.n), S(e.tc)};
  cw::ManeuverVehicle<S> vs{S(v.m0), S(v.dry_mass), S(v.mdot_min), S(v.mdot_max), S(v.ve), v.thruster};
  const auto d = cw::design_min_propellant<S>(es, vs, S(required), tc_metric<S>());
  REQUIRE(d.ok());
  // Grid search: mdot on 5 values, start on 60, duration by a fine scan (first d with miss >= R).
  cw::DesignOptions<double> opt = tc_metric<double>();
  double grid_best = 1e300;
  for (double q : {0.02, 0.04, 0.06, 0.08, 0.1}) {
    for (int i = 0; i < 60; ++i) {
      const double s = e.tc * i / 60.0;
      const double dmax = std::min(e.tc - s, (v.m0 - v.dry_mass) / q);
      auto miss = [&](double dd) { return cw::evaluate_burn<double>(e, v, s, dd, q, opt).value.miss; };
      for (int k = 1; k <= 100; ++k) {  // first crossing: scan, then plain bisection
        double lo = dmax * (k - 1) / 100.0, hi = dmax * k / 100.0;
        if (miss(hi) < required) continue;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (miss(mid) >= required ? hi : lo) = mid;
        }
        grid_best = std::min(grid_best, q * hi);
        break;
      }
    }
  }
  const double tol = sizeof(S) == 4 ? 1e-4 : 1e-10;  // float: the rounded x0 (measured 2e-5)
  INFO("designed " << d.value.propellant << " kg, grid " << grid_best << " kg");
  CHECK(double(d.value.propellant) <= grid_best * (1.0 + tol));
  CHECK(double(d.value.propellant) >= 0.9 * grid_best);  // the start grid's resolution
  CHECK(d.value.mdot >= vs.mdot_min);  // the refinement in log mdot stays admissible
  CHECK(d.value.mdot <= vs.mdot_max);
  CHECK(double(d.value.miss) == Approx(required).epsilon(sizeof(S) == 4 ? 1e-5 : 1e-10));
  CHECK(std::abs(double(d.value.u.norm()) - 1.0) < tol);
  cw_test::report<S>("min propellant / grid search - 1", double(d.value.propellant) / grid_best - 1.0);
  // the derivative of the miss with respect to the duration, against a central difference
  const auto lo = cw::evaluate_burn<double>(e, v, double(d.value.start), double(d.value.duration) - 1e-3,
                                           double(d.value.mdot), opt);
  const auto hi = cw::evaluate_burn<double>(e, v, double(d.value.start), double(d.value.duration) + 1e-3,
                                           double(d.value.mdot), opt);
  CHECK(double(d.value.dmiss_dduration) ==
        Approx((hi.value.miss - lo.value.miss) / 2e-3).epsilon(sizeof(S) == 4 ? 1e-4 : 1e-6));
}

TEST_CASE("maneuver: free direction needs less propellant than single axis and equal components",
          "[maneuver]") {
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte(0.029, 0.029);
  cw::DesignOptions<double> opt = tc_metric<double>();
  const auto free = cw::design_min_propellant<double>(e, v, 0.5, opt);
  opt.mode = cw::DirectionMode::kBestAxis;
  const auto axis = cw::design_min_propellant<double>(e, v, 0.5, opt);
  opt.mode = cw::DirectionMode::kFixed;
  opt.fixed = cw::equal_components_direction<double>();
  const auto eq = cw::design_min_propellant<double>(e, v, 0.5, opt);
  REQUIRE((free.ok() && axis.ok() && eq.ok()));
  CHECK(free.value.propellant <= axis.value.propellant * (1 + 1e-9));
  CHECK(free.value.propellant <= eq.value.propellant * (1 + 1e-9));
  CHECK(free.value.mdot == 0.029);
  cw_test::report<double>("equal-components / free propellant (0.5 km)", eq.value.propellant / free.value.propellant);
}

TEST_CASE("maneuver: corners (required 0, depletion, infeasible, tiny tc, bad input)", "[maneuver]") {
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte();
  // required 0: no burn
  const auto z = cw::design_min_propellant<double>(e, v, 0.0, tc_metric<double>());
  REQUIRE(z.ok());
  CHECK(z.value.duration == 0.0);
  CHECK(z.value.propellant == 0.0);
  // the largest miss a full tank gives (burn to depletion at the best start): just reachable
  cw::DesignOptions<double> opt = tc_metric<double>();
  double full = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double s = (e.tc - 1300.0) * i / 200.0;
    full = std::max(full, cw::evaluate_burn<double>(e, v, s, 1300.0, 0.1, opt).value.miss);
  }
  const auto dep = cw::design_min_propellant<double>(e, v, full * 0.999999, tc_metric<double>());
  REQUIRE(dep.ok());
  CHECK(dep.value.propellant <= 130.0 * (1 + 1e-12));
  CHECK(dep.value.propellant >= 129.0);
  const auto no = cw::design_min_propellant<double>(e, v, full * 1.01, tc_metric<double>());
  REQUIRE(!no.ok());
  CHECK(no.status == cw::Status::kUnreachable);
  CHECK(std::strstr(no.message, "required:") != nullptr);
  // tiny tc: a burn of at most 1e-3 s cannot move the debris by 1 km
  cw::Encounter<double> tiny = e;
  tiny.tc = 1e-3;
  tiny.x0 << cw::Vec3<double>(1e-3, 0, 0), cw::collision_velocity<double>(Vec3<double>(1e-3, 0, 0), 1e-3, cw::MeanMotion<double>(kN220)).value;
  CHECK(cw::design_min_propellant<double>(tiny, v, 1.0, tc_metric<double>()).status == cw::Status::kUnreachable);
  // ... but 1e-11 km (the most a 1e-3 s burn gives: a tc^2 / 2 = 3.2e-11 km)
  const auto tm = cw::design_min_propellant<double>(tiny, v, 1e-11, tc_metric<double>());
  REQUIRE(tm.ok());
  CHECK(tm.value.miss == Approx(1e-11).epsilon(1e-6));
  // bad input names the parameter
  cw::ManeuverVehicle<double> b = v;
  b.dry_mass = 0.0;
  CHECK(std::strstr(cw::design_min_propellant<double>(e, b, 1.0, tc_metric<double>()).message, "dry_mass:") != nullptr);
  b = v;
  b.mdot_max = 0.001;
  CHECK(std::strstr(cw::design_min_propellant<double>(e, b, 1.0, tc_metric<double>()).message, "mdot_max:") != nullptr);
  CHECK(std::strstr(cw::design_min_propellant<double>(e, v, -1.0, tc_metric<double>()).message, "required:") != nullptr);
  cw::Encounter<double> bn = e;
  bn.n = -1.0;
  CHECK(std::strstr(cw::design_min_propellant<double>(bn, v, 1.0, tc_metric<double>()).message, "n:") != nullptr);
  CHECK(std::strstr(cw::evaluate_burn<double>(e, v, 0.0, 2000.0, 0.1, tc_metric<double>()).message, "duration:") != nullptr);
}

TEST_CASE("maneuver: max-min direction over a window beats a brute-force sphere search", "[maneuver]") {
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte();
  const double s = 0.0, d = 300.0, q = 0.05;
  const double quarter = 0.5 * cw::kPi / kN220;
  const double ta = e.tc - quarter, tb = e.tc + quarter;
  const auto mm = cw::max_min_direction<double>(e, v, s, d, q, ta, tb);
  REQUIRE(mm.ok());
  // brute force: Fibonacci sphere, exact closest approach of each direction's coast arc
  const auto p = cw::burn_response<double>(d, cw::MeanMotion<double>(kN220), s, d, v.m0, q, v.thruster).m;  // state at burn end
  const Vec6<double> xe0 = cw::propagate(e.x0, d, cw::MeanMotion(kN220));
  const int kSphere = 20000;
  double brute = 0.0;
  for (int i = 0; i < kSphere; ++i) {
    const Vec3<double> u = cw::detail::fibonacci_point(i, kSphere);
    const Vec6<double> xe = xe0 + v.ve * p * u;
    brute = std::max(brute, cw::closest_approach<double>(xe, ta - d, tb - d, cw::MeanMotion<double>(kN220)).value.value);
  }
  INFO("max-min " << mm.value.distance << " brute " << brute);
  CHECK(mm.value.distance >= brute * (1.0 - 1e-12));
  CHECK(mm.value.distance <= brute * 1.01);  // sampling error of the brute force
  CHECK(mm.value.t >= ta);
  CHECK(mm.value.t <= tb);
  // the max-min distance never exceeds the best miss at t_c (t_c is in the window)
  const cw::Mat3<double> g = v.ve * cw::burn_response<double>(e.tc, cw::MeanMotion<double>(kN220), s, d, v.m0, q, v.thruster).m.topRows<3>();
  const auto at_tc = cw::best_direction<double>(cw::propagate(e.x0, e.tc, cw::MeanMotion(kN220)).head<3>(), g, cw::DirectionMode::kFree);
  CHECK(mm.value.distance <= at_tc.value.miss * (1 + 1e-12));
  cw_test::report<double>("max-min / brute-force (2e4 points) - 1", mm.value.distance / brute - 1.0);
  const auto bad = cw::max_min_direction<double>(e, v, s, d, q, 10.0, tb);
  CHECK(std::strstr(bad.message, "t_a, t_b:") != nullptr);
}

TEST_CASE("maneuver: normal-axis burn has an interior optimal start (grid search, stationarity)",
          "[maneuver]") {
  // Out of plane the response is sin(n (tc - t)) / n: best a quarter period before tc, so the
  // optimal start is interior and d miss / d start must vanish there (at fixed duration).
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte(0.05, 0.05);
  cw::DesignOptions<double> opt = tc_metric<double>();
  opt.mode = cw::DirectionMode::kNormal;
  const auto d = cw::design_min_propellant<double>(e, v, 1.0, opt);
  REQUIRE(d.ok());
  CHECK(d.value.start > 0.0);
  CHECK(d.value.start + d.value.duration < e.tc);
  CHECK(std::abs(d.value.u(2)) == 1.0);
  // stationarity: |dmiss/ds| small against the miss's other sensitivity (measured 8.9e-10)
  CHECK(std::abs(d.value.dmiss_dstart) <= 1e-6 * d.value.dmiss_dduration);
  double grid_best = 1e300;
  for (int i = 0; i < 200; ++i) {
    const double s = e.tc * i / 200.0;
    const double dmax = std::min(e.tc - s, (v.m0 - v.dry_mass) / 0.05);
    auto miss = [&](double dd) { return cw::evaluate_burn<double>(e, v, s, dd, 0.05, opt).value.miss; };
    if (miss(dmax) < 1.0) continue;
    double lo = 0.0, hi = dmax;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (miss(mid) >= 1.0 ? hi : lo) = mid;
    }
    grid_best = std::min(grid_best, 0.05 * hi);
  }
  CHECK(d.value.propellant <= grid_best * (1.0 + 1e-10));
  CHECK(d.value.propellant >= grid_best * (1.0 - 1e-3));  // 13 s start grid, flat optimum
  cw_test::report<double>("normal axis: |dmiss/ds| / dmiss/dd at the optimum",
                          std::abs(d.value.dmiss_dstart) / d.value.dmiss_dduration);
  cw_test::report<double>("normal axis: min propellant / grid (200 starts) - 1",
                          d.value.propellant / grid_best - 1.0);
}

TEST_CASE("maneuver: encounter-plane metric (closest approach of a fast encounter)", "[maneuver]") {
  // leo220's relative velocity at t_c is along the orbit normal (2.17 km/s): a normal-axis burn
  // shifts the debris along its own track, so |r(t_c)| grows but the closest approach does not.
  const cw::Encounter<double> e = leo220();
  const cw::ManeuverVehicle<double> v = marte(0.01, 0.1);
  cw::DesignOptions<double> opt = tc_metric<double>();
  opt.mode = cw::DirectionMode::kNormal;
  const auto at_tc = cw::design_min_propellant<double>(e, v, 1.0, opt);
  REQUIRE(at_tc.ok());
  auto closest = [&](const cw::BurnDesign<double>& d) {
    const auto m = cw::burn_response<double>(d.start + d.duration, cw::MeanMotion<double>(e.n), d.start, d.duration, v.m0, d.mdot, v.thruster).m;
    const Vec6<double> xe = cw::propagate(e.x0, d.start + d.duration, cw::MeanMotion(e.n)) + v.ve * m * d.u;
    const double te = d.start + d.duration;
    return cw::closest_approach<double>(xe, e.tc - 1300.0 - te, e.tc + 1300.0 - te, cw::MeanMotion<double>(e.n)).value.value;
  };
  CHECK(closest(at_tc.value) < 0.01);  // measured 8e-4 km
  opt.metric = cw::MissMetric::kEncounterPlane;
  CHECK(cw::design_min_propellant<double>(e, v, 1.0, opt).status == cw::Status::kUnreachable);
  opt.mode = cw::DirectionMode::kFree;
  const auto ep = cw::design_min_propellant<double>(e, v, 1.0, opt);
  REQUIRE(ep.ok());
  CHECK(ep.value.miss == Approx(1.0).epsilon(1e-10));
  CHECK(ep.value.miss_tc >= ep.value.miss);
  CHECK(closest(ep.value) == Approx(1.0).epsilon(1e-4));  // measured 1e-7
  // gradient of the projected miss against central differences
  const double s = 200.0, d = 60.0, q = 0.05, h = 1e-3;
  auto miss = [&](double ss, double dd, double qq) {
    return cw::evaluate_burn<double>(e, v, ss, dd, qq, opt).value.miss;
  };
  const auto g = cw::evaluate_burn<double>(e, v, s, d, q, opt);
  REQUIRE(g.ok());
  CHECK(g.value.dmiss_dstart == Approx((miss(s + h, d, q) - miss(s - h, d, q)) / (2 * h)).epsilon(1e-6));
  CHECK(g.value.dmiss_dduration == Approx((miss(s, d + h, q) - miss(s, d - h, q)) / (2 * h)).epsilon(1e-6));
  CHECK(g.value.dmiss_dmdot == Approx((miss(s, d, q + 1e-6) - miss(s, d, q - 1e-6)) / 2e-6).epsilon(1e-6));
}
