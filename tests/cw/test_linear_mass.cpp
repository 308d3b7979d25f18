// Tests for cw/linear_mass.hpp and cw/constant_acceleration.hpp.
//
// Reference: tests/data/linear_mass_reference.txt, written by tests/data/gen_linear_mass.py (50-digit
// mpmath quadrature of the Duhamel integral; Si/Ci cross-check on every 10th case). Grid: n t in
// [1e-6, 60], burnt fraction u = mdot t / m0 in [1e-12, 0.98], n tau = n m0 / mdot up to 1e13, random
// exhaust directions and initial states, LEO and GEO mean motions. The error measure is the normwise
// relative error of the position block and of the velocity block separately (km and km/s are not
// commensurable), for the particular (thrust) part and for the total state. Every row is used for
// double; for float only the rows whose inputs are all floats (kind "f"), so that both sides see the
// same inputs. The worst errors are printed with CW_TEST_REPORT=1, per regime of
// cw/detail/linear_mass_impl.hpp: (P-) n t < 1 with backward moment recursion (v < 1/2), (P+) n t < 1
// with forward recursion, (F-) n t >= 1 and b = n (tau - t) < 48 (auxiliary functions f, g), (F+)
// n t >= 1 and b >= 48 (differenced asymptotic series of f, g).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cw/constant_acceleration.hpp"
#include "cw/linear_mass.hpp"
#include "reference_rows.hpp"
#include "test_support.hpp"

namespace {

template <typename S>
struct LmTol;
// Bounds a little above the worst case measured over the reference grid (CW_TEST_REPORT=1; gcc 12
// -O3, x86-64). Measured worst normwise relative error, max over the position and velocity blocks,
// per regime of cw/detail/linear_mass_impl.hpp:
//                      P-        P+        F-        F+
//   double particular  4.4e-16   4.7e-16   1.6e-15   1.3e-15
//   double total       4.3e-16   5.4e-16   1.6e-15   1.2e-14   (total includes the STM's rounding)
//   float  particular  5.7e-8    5.4e-8    4.7e-8    5.2e-8
//   float  total       1.1e-7    9.2e-8    7.5e-8    3.5e-7    (float propagate runs in double)
// Required: 1e-12 (double), 1e-5 (float).
template <>
struct LmTol<double> {
  static constexpr double kParticular = 5e-15;  // measured 1.6e-15
  static constexpr double kTotal = 2e-14;       // measured 1.2e-14 (8.4e-15 with Phi built)
  static constexpr double kConstVsExpm = 2e-15; // measured 4.1e-16
};
template <>
struct LmTol<float> {
  static constexpr double kParticular = 2e-7;   // measured 5.7e-8
  static constexpr double kTotal = 1e-6;        // measured 3.5e-7
  static constexpr double kConstVsExpm = 6e-7;  // measured 2.2e-7
};

struct LmRow : cw_test::ArcRow {
  double n = 0, t = 0, m0 = 0, mdot = 0;
};

const std::vector<LmRow>& lm_rows() {
  static const std::vector<LmRow> rows =
      cw_test::read_arc_rows<LmRow>("linear_mass_reference.txt", [](LmRow& r, auto next) {
        r.n = next();
        r.t = next();
        r.m0 = next();
        r.mdot = next();
      });
  return rows;
}

using cw_test::block_err;

int regime_of(const LmRow& r) { return cw_test::lm_regime(r.n, r.t, r.m0, r.mdot); }

const char* const* const kRegimeName = cw_test::kLmRegimeName;

/// exp of the 9x9 augmented system [r; v; a] (a' = 0) in long double, nondimensional (time n t,
/// velocity in n km, acceleration in n^2 km): an independent check of the constant-acceleration
/// closed form. Returns the particular state [r; v] (km, km/s).
Eigen::Matrix<long double, 6, 1> const_accel_expm(long double n, long double t,
                                                  const Eigen::Matrix<long double, 3, 1>& a) {
  using M = Eigen::Matrix<long double, 9, 9>;
  M g = M::Zero();
  g(0, 3) = g(1, 4) = g(2, 5) = 1.0L;
  g(3, 0) = 3.0L;
  g(3, 4) = 2.0L;
  g(4, 3) = -2.0L;
  g(5, 2) = -1.0L;
  g(3, 6) = g(4, 7) = g(5, 8) = 1.0L;
  M gt = g * (n * t);
  int squarings = 0;
  for (long double norm = gt.cwiseAbs().rowwise().sum().maxCoeff(); norm > 0.25L; norm /= 2.0L) {
    gt /= 2.0L;
    ++squarings;
  }
  M term = M::Identity();
  M sum = M::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * gt / static_cast<long double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  Eigen::Matrix<long double, 9, 1> z = Eigen::Matrix<long double, 9, 1>::Zero();
  z.tail<3>() = a / (n * n);
  const Eigen::Matrix<long double, 9, 1> y = sum * z;
  Eigen::Matrix<long double, 6, 1> out;
  out << y.head<3>(), y.segment<3>(3) * n;
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("linear-mass arc matches the 50-digit reference", "[linear_mass]", float,
                   double) {
  using S = TestType;
  const auto& rows = lm_rows();
  REQUIRE(rows.size() > 500);
  double worst_part[4] = {0, 0, 0, 0};
  double worst_total[4] = {0, 0, 0, 0};
  std::size_t used = 0;
  for (const LmRow& r : rows) {
    if (sizeof(S) == 4 && !r.is_float) continue;
    ++used;
    const cw::Vec3<S> a(S(r.a[0]), S(r.a[1]), S(r.a[2]));
    cw::Vec6<S> x0;
    for (int i = 0; i < 6; ++i) x0(i) = S(r.x0[i]);
    const cw::Vec6<S> p = cw::linear_mass_particular<S>(S(r.t), cw::MeanMotion<S>(S(r.n)), S(r.m0), S(r.mdot), a);
    const cw::Vec6<S> x = cw::linear_mass_propagate<S>(x0, S(r.t), cw::MeanMotion<S>(S(r.n)), S(r.m0), S(r.mdot), a);
    const double ep = std::max(block_err(p.template head<3>(), r.part),
                               block_err(p.template tail<3>(), r.part + 3));
    const double et = std::max(block_err(x.template head<3>(), r.total),
                               block_err(x.template tail<3>(), r.total + 3));
    const int g = regime_of(r);
    worst_part[g] = std::max(worst_part[g], ep);
    worst_total[g] = std::max(worst_total[g], et);
    if (!(ep <= LmTol<S>::kParticular) || !(et <= LmTol<S>::kTotal)) {
      INFO("n=" << r.n << " t=" << r.t << " m0=" << r.m0 << " mdot=" << r.mdot << " nt=" << r.n * r.t
                << " u=" << r.mdot * r.t / r.m0 << " err particular " << ep << " total " << et);
      CHECK(ep <= LmTol<S>::kParticular);
      CHECK(et <= LmTol<S>::kTotal);
    }
  }
  CHECK(used > 300);
  for (int g = 0; g < 4; ++g) {
    cw_test::report<S>((std::string("linear mass particular, ") + kRegimeName[g]).c_str(),
                       worst_part[g]);
    cw_test::report<S>((std::string("linear mass total,      ") + kRegimeName[g]).c_str(),
                       worst_total[g]);
  }
}

TEMPLATE_TEST_CASE("linear-mass arc tends to constant acceleration as mdot -> 0", "[linear_mass]",
                   float, double) {
  using S = TestType;
  // a(s) = A / (tau - s) = (A / tau) (1 + s / (tau - s)): the relative difference to the constant
  // acceleration A / tau = A mdot / m0 is O(u), u = mdot t / m0 (burnt fraction): measured
  // max |difference| / u = 0.53 over the phases below, so the two must agree to 0.6 u + rounding
  // (the rounding part is what is left for u ~ 1e-13).
  const double phases[] = {1e-6, 1e-3, 0.3, 0.99, 1.0, 2.5, 6.3, 40.0};
  const double fracs[] = {1e-3, 1e-5, 1e-8, 1e-11, 1e-13};
  const double n = 1.1e-3, m0 = 812.5;
  const cw::Vec3<S> a(S(0.8), S(-1.3), S(0.45));
  double worst_ratio = 0, worst_excess = 0;
  const double eps = std::numeric_limits<S>::epsilon();
  for (double ph : phases) {
    for (double u : fracs) {
      const double t = ph / n;
      const double mdot = u * m0 / t;
      if (ph / u > 1e14) continue;
      const cw::Vec6<S> p = cw::linear_mass_particular<S>(S(t), cw::MeanMotion<S>(S(n)), S(m0), S(mdot), a);
      const cw::Vec3<S> ac = a * S(mdot / m0);
      const cw::Vec6<S> q = cw::constant_acceleration_particular<S>(S(t), cw::MeanMotion<S>(S(n)), ac);
      const double e = std::max(cw_test::rel_err(p.template head<3>(), q.template head<3>()),
                                cw_test::rel_err(p.template tail<3>(), q.template tail<3>()));
      worst_ratio = std::max(worst_ratio, e / u);
      worst_excess = std::max(worst_excess, (e - 0.6 * u) / eps);
    }
  }
  cw_test::report<S>("linear mass vs constant accel, max rel diff / u", worst_ratio);
  cw_test::report<S>("linear mass vs constant accel, max (rel diff - 0.6 u) / eps", worst_excess);
  CHECK(worst_excess <= 8.0);
}

TEMPLATE_TEST_CASE("constant acceleration matches an augmented matrix exponential",
                   "[linear_mass][constant_acceleration]", float, double) {
  using S = TestType;
  // Mean motions that are powers of two (LEO-like 9.8e-4 and GEO-like 6.1e-5 rad/s), so that the
  // phase n t is exact in the closed form too: otherwise its rounding (relative eps) makes the
  // comparison ill-conditioned near zeros of sin(n t) for axis-aligned accelerations.
  const double mean_motions[] = {0x1p-10, 0x1p-14};
  // Generic directions only: for an axis-aligned acceleration a block can nearly vanish (e.g. z ~
  // 1 - cos(n t) at n t ~ 8 pi), where the long-double scaling-and-squaring reference itself has
  // only an absolute accuracy of ~1e-19 of the block's envelope.
  const double dirs[][3] = {{0.3, -0.7, 0.5}, {-2e-3, 1e-3, 4e-3}, {0.9, 0.1, -0.4}};
  double worst = 0;
  for (double n : mean_motions) {
    for (double lx = -8; lx <= 1.8; lx += 0.2) {
      const double t = std::pow(10.0, lx) / n;
      for (const auto& d : dirs) {
        const cw::Vec3<S> a(S(d[0] * 1e-5), S(d[1] * 1e-5), S(d[2] * 1e-5));
        const cw::Vec6<S> p = cw::constant_acceleration_particular<S>(S(t), cw::MeanMotion<S>(S(n)), a);
        const auto ref = const_accel_expm(static_cast<long double>(S(n)),
                                          static_cast<long double>(S(t)),
                                          a.template cast<long double>());
        worst = std::max(worst, cw_test::rel_err(p.template head<3>(), ref.template head<3>()));
        worst = std::max(worst, cw_test::rel_err(p.template tail<3>(), ref.template tail<3>()));
      }
    }
  }
  cw_test::report<S>("constant acceleration vs 9x9 expm, blockwise", worst);
  CHECK(worst <= LmTol<S>::kConstVsExpm);
}

TEMPLATE_TEST_CASE("linear-mass arc of zero length is zero", "[linear_mass]", float, double) {
  using S = TestType;
  const cw::Vec3<S> a(S(1), S(2), S(3));
  CHECK(cw::linear_mass_particular<S>(S(0), cw::MeanMotion<S>(S(1e-3)), S(100), S(0.1), a) == cw::Vec6<S>::Zero());
  CHECK(cw::constant_acceleration_particular<S>(S(0), cw::MeanMotion<S>(S(1e-3)), a) == cw::Vec6<S>::Zero());
}
