// Tests for cw/schweighart_sedwick_burns.hpp: thrust arcs under the SS J2 model.
//
// References: tests/data/ss_linear_mass_reference.txt, written by tests/data/gen_ss_linear_mass.py
// (40-digit mpmath quadrature of the SS Duhamel integral, the homogeneous part by mp.expm, and an
// mpmath Taylor-method integration of the SS ODE on every 10th case); the CW functions at J2 = 0;
// substitution of each closed form into the SS ODE (fourth-order central difference of the time
// derivative). Bounds: those of the CW functions (tests/cw/test_linear_mass.cpp). CW_TEST_REPORT=1
// prints the measured errors per regime of cw/detail/linear_mass_impl.hpp.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cw/constant_acceleration.hpp"
#include "cw/exponential_mass.hpp"
#include "cw/linear_mass.hpp"
#include "cw/schweighart_sedwick_burns.hpp"
#include "test_support.hpp"

namespace {

bool report() { return std::getenv("CW_TEST_REPORT") != nullptr; }

constexpr double kDeg = 3.14159265358979323846 / 180.0;

template <typename S>
struct SsTol;
// The CW bounds of tests/cw/test_linear_mass.cpp (LmTol), which the SS arc must meet.
template <>
struct SsTol<double> {
  static constexpr double kParticular = 5e-15;
  static constexpr double kTotal = 2e-14;
};
template <>
struct SsTol<float> {
  static constexpr double kParticular = 2e-7;
  static constexpr double kTotal = 1e-6;
};

struct SsRow {
  bool is_float = false;
  double w = 0, kappa = 0, q = 0, t = 0, m0 = 0, mdot = 0;
  double a[3] = {0, 0, 0};
  double x0[6] = {0, 0, 0, 0, 0, 0};
  long double part[6] = {0, 0, 0, 0, 0, 0};
  long double total[6] = {0, 0, 0, 0, 0, 0};
};

const std::vector<SsRow>& ss_rows() {
  static const std::vector<SsRow> rows = [] {
    std::vector<SsRow> out;
    std::ifstream in(std::string(CW_TEST_DATA_DIR) + "/ss_linear_mass_reference.txt");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string kind, tok;
      ls >> kind;
      SsRow r;
      r.is_float = kind == "f";
      auto next_d = [&ls, &tok]() {
        ls >> tok;
        return std::strtod(tok.c_str(), nullptr);
      };
      auto next_ld = [&ls, &tok]() {
        ls >> tok;
        return std::strtold(tok.c_str(), nullptr);
      };
      r.w = next_d();
      r.kappa = next_d();
      r.q = next_d();
      r.t = next_d();
      r.m0 = next_d();
      r.mdot = next_d();
      for (double& v : r.a) v = next_d();
      for (double& v : r.x0) v = next_d();
      for (long double& v : r.part) v = next_ld();
      for (long double& v : r.total) v = next_ld();
      if (ls) out.push_back(r);
    }
    return out;
  }();
  return rows;
}

/// The model with exactly the file's (w, kappa, q) (the other fields are not used by the arcs).
template <typename S>
cw::SchweighartSedwick<S> model_of(const SsRow& r) {
  cw::SchweighartSedwick<S> m{};
  m.in_plane_frequency = S(r.w);
  m.coupling = S(r.kappa);
  m.radial_gain = S(r.kappa * r.kappa - 1.0);
  m.cross_track_frequency = S(r.q);
  m.inv_in_plane_frequency = S(1) / m.in_plane_frequency;
  m.inv_cross_track_frequency = S(1) / m.cross_track_frequency;
  return m;
}

template <typename V>
double block_err(const V& got, const long double* ref) {
  long double num = 0, den = 0;
  for (int i = 0; i < 3; ++i) {
    const long double d = static_cast<long double>(got(i)) - ref[i];
    num += d * d;
    den += ref[i] * ref[i];
  }
  return static_cast<double>(std::sqrt(num / den));
}

int regime_of(const SsRow& r) {
  const double th = r.w * r.t;
  const double v = r.mdot * r.t / (r.m0 - r.mdot * r.t);
  const double b = r.w * ((r.m0 - r.mdot * r.t) / r.mdot);
  if (th >= cw::detail::kLmSmallPhase) return b >= cw::detail::kLmAsymptotic ? 3 : 2;
  return v >= cw::detail::kLmForwardMoments ? 1 : 0;
}

const char* const kRegimeName[4] = {"P-", "P+", "F-", "F+"};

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
  if (rows.empty()) {  // the generator's output is not committed yet (see the report of issue 16)
    WARN("tests/data/ss_linear_mass_reference.txt missing: run tests/data/gen_ss_linear_mass.py");
    return;
  }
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
