// Tests for cw/schweighart_sedwick_burns.hpp: thrust arcs under the SS J2 model.
//
// References (40-digit mpmath, each case checked by the generator against a Taylor-series
// integration of the SS ODE with the thrust, tests/data/gen_common.py):
//  - tests/data/ss_linear_mass_reference.txt (tests/data/gen_ss_linear_mass.py): quadrature of the
//    SS Duhamel integral, the homogeneous part by mp.expm; the regime grid of the CW linear-mass
//    test at three LEO orbits;
//  - tests/data/ss_exponential_mass_reference.txt, ss_constant_acceleration_reference.txt
//    (tests/data/gen_ss_burns.py): the exponential-mass kernels by quadrature at both frequencies;
//    the constant-acceleration state by mp.expm of the augmented system;
// the CW functions at J2 = 0; substitution of each closed form into the SS ODE (fourth-order
// central difference of the time derivative). Bounds: those of the CW functions
// (tests/cw/test_linear_mass.cpp, test_exponential_mass.cpp). CW_TEST_REPORT=1 prints the measured
// errors per regime.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cw/constant_acceleration.hpp"
#include "cw/exponential_mass.hpp"
#include "cw/linear_mass.hpp"
#include "cw/schweighart_sedwick_burns.hpp"
#include "reference_rows.hpp"
#include "test_support.hpp"

namespace {

bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

constexpr double kDeg = 3.14159265358979323846 / 180.0;

template <typename S>
struct SsTol;
// The CW bounds, which the SS arcs must meet: linear mass and constant acceleration those of
// tests/cw/test_linear_mass.cpp (LmTol: kParticular, kTotal, kConstVsExpm), exponential mass those
// of tests/cw/test_exponential_mass.cpp (EmTol). Measured worst (CW_TEST_REPORT=1, gcc 12 -O2,
// x86-64; particular / total, max over the position and velocity blocks and the regimes):
//                        SS double           SS float           CW double           CW float
//   linear mass          2.3e-15 / 1.9e-15   5.7e-8 / 1.7e-7    1.6e-15 / 1.2e-14   5.7e-8 / 3.5e-7
//   exponential mass     6.8e-16 / 7.7e-16   5.2e-8 / 2.3e-7    1.7e-15 / 4.2e-15   5.7e-8 / 1.5e-6
//   constant accel.      7.5e-16 / 8.4e-16   3.4e-7 / 3.2e-7    4.1e-16 (part.)     2.2e-7 (part.)
template <>
struct SsTol<double> {
  static constexpr double kParticular = 5e-15;
  static constexpr double kTotal = 2e-14;
  static constexpr double kConstant = 2e-15;
  static constexpr double kExpParticular = 4e-15;
  static constexpr double kExpTotal = 1e-14;
};
template <>
struct SsTol<float> {
  static constexpr double kParticular = 2e-7;
  static constexpr double kTotal = 1e-6;
  static constexpr double kConstant = 6e-7;
  static constexpr double kExpParticular = 1.5e-7;
  static constexpr double kExpTotal = 4e-6;
};

struct SsRow : cw_test::ArcRow {
  double w = 0, kappa = 0, q = 0, t = 0, m0 = 0, mdot = 0;
};

const std::vector<SsRow>& ss_rows() {
  static const std::vector<SsRow> rows =
      cw_test::read_arc_rows<SsRow>("ss_linear_mass_reference.txt", [](SsRow& r, auto next) {
        r.w = next();
        r.kappa = next();
        r.q = next();
        r.t = next();
        r.m0 = next();
        r.mdot = next();
      });
  return rows;
}

/// A row of tests/data/ss_exponential_mass_reference.txt (tests/data/gen_ss_burns.py).
struct SsExpRow : cw_test::ArcRow {
  double w = 0, kappa = 0, q = 0, t = 0, chi = 0, gamma = 0;
};

const std::vector<SsExpRow>& ss_exp_rows() {
  static const std::vector<SsExpRow> rows = cw_test::read_arc_rows<SsExpRow>(
      "ss_exponential_mass_reference.txt", [](SsExpRow& r, auto next) {
        r.w = next();
        r.kappa = next();
        r.q = next();
        r.t = next();
        r.chi = next();
        r.gamma = next();
      });
  return rows;
}

/// A row of tests/data/ss_constant_acceleration_reference.txt (tests/data/gen_ss_burns.py).
struct SsConstRow : cw_test::ArcRow {
  double w = 0, kappa = 0, q = 0, t = 0;
};

const std::vector<SsConstRow>& ss_const_rows() {
  static const std::vector<SsConstRow> rows = cw_test::read_arc_rows<SsConstRow>(
      "ss_constant_acceleration_reference.txt", [](SsConstRow& r, auto next) {
        r.w = next();
        r.kappa = next();
        r.q = next();
        r.t = next();
      });
  return rows;
}

template <typename S, class Row>
cw::Vec6<S> initial_state_of(const Row& r) {
  cw::Vec6<S> x0;
  for (int i = 0; i < 6; ++i) x0(i) = S(r.x0[i]);
  return x0;
}

/// The model with exactly the file's (w, kappa, q) (the other fields are not used by the arcs).
template <typename S, class Row>
cw::SchweighartSedwick<S> model_of(const Row& r) {
  cw::SchweighartSedwick<S> m{};
  m.in_plane_frequency = S(r.w);
  m.coupling = S(r.kappa);
  m.radial_gain = S(r.kappa * r.kappa - 1.0);
  m.cross_track_frequency = S(r.q);
  m.inv_in_plane_frequency = S(1) / m.in_plane_frequency;
  m.inv_cross_track_frequency = S(1) / m.cross_track_frequency;
  return m;
}

using cw_test::block_err;

int regime_of(const SsRow& r) { return cw_test::lm_regime(r.w, r.t, r.m0, r.mdot); }

const char* const* const kRegimeName = cw_test::kLmRegimeName;

cw::SchweighartSedwick<double> leo(double alt, double inc_deg, double j2 = cw::kJ2Earth) {
  return cw::make_schweighart_sedwick<double>(cw::kEarthRadiusWgs84 + alt, inc_deg * kDeg, j2).value;
}

/// d x / d t - (A x + B a(t)) for a particular solution x(t) from rest, relative to |A x| + |a|:
/// the residual of the SS ODE (paper coefficients 2 n c, (5 c^2 - 2) n^2, q^2).
template <class F, class G>
double ode_residual(const cw::SchweighartSedwick<double>& m, F&& x_of_t, G&& accel, double t) {
  const double h = 2e-3 * std::min(1.0 / m.n, t / 3.0);  // below every time scale of the arc
  const cw::Vec6<double> d =
      (8.0 * (x_of_t(t + h) - x_of_t(t - h)) - (x_of_t(t + 2 * h) - x_of_t(t - 2 * h))) / (12.0 * h);
  const cw::Vec6<double> x = x_of_t(t);
  const cw::Vec3<double> a = accel(t);
  const double c2 = 1.0 + m.s, n = m.n, q = m.cross_track_frequency;
  cw::Vec6<double> f;
  f << x(3), x(4), x(5), 2.0 * n * std::sqrt(c2) * x(4) + (5.0 * c2 - 2.0) * n * n * x(0) + a(0),
      -2.0 * n * std::sqrt(c2) * x(3) + a(1), -q * q * x(2) + a(2);
  const double pos = (d.head<3>() - f.head<3>()).norm() / f.head<3>().norm();
  const double vel = (d.tail<3>() - f.tail<3>()).norm() / f.tail<3>().norm();
  return std::max(pos, vel);
}

}  // namespace

TEMPLATE_TEST_CASE("SS linear-mass arc matches the mpmath reference", "[ss][linear_mass]", float, double) {
  using S = TestType;
  const auto& rows = ss_rows();
  REQUIRE(rows.size() > 300);
  double worst_part[4] = {0, 0, 0, 0}, worst_total[4] = {0, 0, 0, 0};
  std::size_t used = 0;
  for (const SsRow& r : rows) {
    if (sizeof(S) == 4 && !r.is_float) continue;
    ++used;
    const auto m = model_of<S>(r);
    const cw::Vec3<S> a(S(r.a[0]), S(r.a[1]), S(r.a[2]));
    cw::Vec6<S> x0;
    for (int i = 0; i < 6; ++i) x0(i) = S(r.x0[i]);
    const cw::Vec6<S> p = cw::linear_mass_particular<S>(S(r.t), m, S(r.m0), S(r.mdot), a);
    const cw::Vec6<S> x = cw::linear_mass_propagate<S>(x0, S(r.t), m, S(r.m0), S(r.mdot), a);
    const double ep = std::max(block_err(p.template head<3>(), r.part), block_err(p.template tail<3>(), r.part + 3));
    const double et = std::max(block_err(x.template head<3>(), r.total), block_err(x.template tail<3>(), r.total + 3));
    const int g = regime_of(r);
    worst_part[g] = std::max(worst_part[g], ep);
    worst_total[g] = std::max(worst_total[g], et);
    if (!(ep <= SsTol<S>::kParticular) || !(et <= SsTol<S>::kTotal)) {
      INFO("w t=" << r.w * r.t << " u=" << r.mdot * r.t / r.m0 << " err particular " << ep << " total " << et);
      CHECK(ep <= SsTol<S>::kParticular);
      CHECK(et <= SsTol<S>::kTotal);
    }
  }
  CHECK(used > 150);
  if (report()) {
    for (int g = 0; g < 4; ++g)
      std::printf("SS linear mass %s %s: particular %.2g total %.2g\n", sizeof(S) == 4 ? "float" : "double",
                  kRegimeName[g], worst_part[g], worst_total[g]);
  }
}

TEMPLATE_TEST_CASE("SS exponential-mass arc matches the mpmath reference", "[ss][exponential_mass]",
                   float, double) {
  using S = TestType;
  const auto& rows = ss_exp_rows();
  REQUIRE(rows.size() > 150);
  // per regime of cw/detail/exponential_mass_impl.hpp at the in-plane frequency: quadrature (w t < 1,
  // w t >= 1), geometric series, quadrature + series tail
  double worst_part[4] = {0, 0, 0, 0}, worst_total[4] = {0, 0, 0, 0};
  std::size_t used = 0, in_regime[4] = {0, 0, 0, 0};
  for (const SsExpRow& r : rows) {
    if (sizeof(S) == 4 && !r.is_float) continue;
    ++used;
    const auto m = model_of<S>(r);
    const cw::Vec3<S> a(S(r.a[0]), S(r.a[1]), S(r.a[2]));
    const cw::Vec6<S> p = cw::exponential_mass_particular<S>(S(r.t), m, S(r.chi), S(r.gamma), a);
    const cw::Vec6<S> x =
        cw::exponential_mass_propagate<S>(initial_state_of<S>(r), S(r.t), m, S(r.chi), S(r.gamma), a);
    const double ep = cw_test::state_err(p, r.part), et = cw_test::state_err(x, r.total);
    const int regime = cw::detail::em_regime(r.w, r.t, r.chi, r.gamma);
    const int g = regime >= 1 ? regime + 1 : (r.w * r.t < 1.0 ? 0 : 1);
    ++in_regime[g];
    worst_part[g] = std::max(worst_part[g], ep);
    worst_total[g] = std::max(worst_total[g], et);
    if (!(ep <= SsTol<S>::kExpParticular) || !(et <= SsTol<S>::kExpTotal)) {
      INFO("w t=" << r.w * r.t << " gamma t=" << r.gamma * r.t << " chi=" << r.chi << " err particular " << ep
                  << " total " << et);
      CHECK(ep <= SsTol<S>::kExpParticular);
      CHECK(et <= SsTol<S>::kExpTotal);
    }
  }
  CHECK(used > 80);
  for (int g = 0; g < 4; ++g) {
    CHECK(in_regime[g] >= 5);  // the grid reaches every regime
    if (report())
      std::printf("SS exponential mass %s regime %d (%zu cases): particular %.2g total %.2g\n",
                  sizeof(S) == 4 ? "float" : "double", g, in_regime[g], worst_part[g], worst_total[g]);
  }
}

TEMPLATE_TEST_CASE("SS constant-acceleration arc matches the augmented mpmath expm", "[ss][constant_acceleration]",
                   float, double) {
  using S = TestType;
  const auto& rows = ss_const_rows();
  REQUIRE(rows.size() > 50);
  double worst_part = 0, worst_total = 0;
  for (const SsConstRow& r : rows) {
    if (sizeof(S) == 4 && !r.is_float) continue;
    const auto m = model_of<S>(r);
    const cw::Vec3<S> a(S(r.a[0]), S(r.a[1]), S(r.a[2]));
    const cw::Vec6<S> p = cw::constant_acceleration_particular<S>(S(r.t), m, a);
    const cw::Vec6<S> x = cw::propagate<S>(initial_state_of<S>(r), S(r.t), m) + p;
    const double ep = cw_test::state_err(p, r.part), et = cw_test::state_err(x, r.total);
    worst_part = std::max(worst_part, ep);
    worst_total = std::max(worst_total, et);
    if (!(ep <= SsTol<S>::kConstant) || !(et <= SsTol<S>::kTotal)) {
      INFO("w t=" << r.w * r.t << " err particular " << ep << " total " << et);
      CHECK(ep <= SsTol<S>::kConstant);
      CHECK(et <= SsTol<S>::kTotal);
    }
  }
  if (report())
    std::printf("SS constant acceleration %s: particular %.2g total %.2g\n", sizeof(S) == 4 ? "float" : "double",
                worst_part, worst_total);
}

TEMPLATE_TEST_CASE("SS burns at J2 = 0 are the CW burns", "[ss]", float, double) {
  using S = TestType;
  const auto md = leo(400, 51.6, 0.0);
  const auto m = cw::make_schweighart_sedwick<S>(S(md.radius), S(md.inclination), S(0)).value;
  const cw::MeanMotion<S> n(m.n);
  const cw::Vec3<S> a(S(0.4), S(-1.3), S(2.1));
  const cw::Vec6<S> x0 = (cw::Vec6<S>() << S(1), S(-2), S(0.5), S(1e-3), S(-2e-3), S(5e-4)).finished();
  const double eps = double(std::numeric_limits<S>::epsilon());
  for (double nt : {1e-5, 0.4, 3.0, 25.0}) {
    const S t = S(nt / double(m.n));
    const cw::Vec3<S> acc = a * S(1e-6);
    CHECK(cw_test::rel_err(cw::constant_acceleration_particular(t, m, acc),
                           cw::constant_acceleration_particular(t, n, acc)) <= 4 * eps);
    const S m0 = S(800), mdot = S(0.3 * 800 / (double(t)));  // burns 30 %
    CHECK(cw_test::rel_err(cw::linear_mass_particular(t, m, m0, mdot, a),
                           cw::linear_mass_particular(t, n, m0, mdot, a)) <= 4 * eps);
    CHECK(cw_test::rel_err(cw::linear_mass_propagate(x0, t, m, m0, mdot, a),
                           cw::linear_mass_propagate(x0, t, n, m0, mdot, a)) <= 8 * eps);
    const S chi = S(0.7), gamma = S(2.0 / double(t));
    CHECK(cw_test::rel_err(cw::exponential_mass_particular(t, m, chi, gamma, a),
                           cw::exponential_mass_particular(t, n, chi, gamma, a)) <= 4 * eps);
  }
}

TEST_CASE("SS burns satisfy the SS ODE (substitution)", "[ss]") {
  // measured worst residual 2.9e-12 (fourth-order difference, step 2e-3 of the shortest time scale)
  double worst = 0;
  for (const auto& o : {std::pair<double, double>{220, 0}, {400, 51.6}, {700, 98}}) {
    const auto m = leo(o.first, o.second);
    const cw::Vec3<double> dir(0.3, -0.8, 0.52);
    for (double nt : {0.3, 4.0, 30.0}) {
      const double t = nt / m.n;
      const cw::Vec3<double> acc = dir * 1e-7;
      worst = std::max(worst, ode_residual(m, [&](double s) { return cw::constant_acceleration_particular(s, m, acc); },
                                           [&](double) { return acc; }, t));
      const double m0 = 500.0, mdot = 0.6 * m0 / (1.1 * t);  // tau = 1.83 t
      const cw::Vec3<double> ve = dir * 3.0;
      worst = std::max(worst, ode_residual(m, [&](double s) { return cw::linear_mass_particular(s, m, m0, mdot, ve); },
                                           [&](double s) { return cw::Vec3<double>(ve * (mdot / (m0 - mdot * s))); }, t));
      const double chi = 0.4, gamma = 3.0 / t;
      worst = std::max(worst, ode_residual(m, [&](double s) { return cw::exponential_mass_particular(s, m, chi, gamma, ve); },
                                           [&](double s) { return cw::Vec3<double>(ve * (gamma / (chi * std::exp(gamma * s) + 1.0))); }, t));
    }
  }
  CHECK(worst <= 3e-11);
  if (report()) std::printf("SS burns ODE residual %.2g\n", worst);
}
