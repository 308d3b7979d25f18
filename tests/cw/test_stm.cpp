#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cw/stm.hpp"
#include "test_support.hpp"

namespace {

template <typename S>
struct StmTol;
// Bounds sit 3-6x above the worst case measured over the grids below (CW_TEST_REPORT=1 prints it).
template <>
struct StmTol<double> {
  static constexpr double kVsExpm = 5e-14;      // measured 1.7e-14: rounding of n t at |n t| = 1e3
  static constexpr double kTinyEntry = 2e-15;   // measured 4.0e-16, entrywise, n t in [1e-12, 1e-3]
  static constexpr double kGroup = 1e-15;       // measured 1.9e-16 (group), 8.7e-17 (inverse)
  static constexpr double kSymplectic = 1e-15;  // measured 1.3e-16
  static constexpr double kPropagate = 3e-15;   // measured 9.2e-16 (stm(t, cw::MeanMotion(n)) * x0: 1.2e-15)
};
template <>
struct StmTol<float> {
  static constexpr double kVsExpm = 1e-6;       // measured 2.0e-7
  static constexpr double kTinyEntry = 1e-6;    // measured 2.9e-7
  static constexpr double kGroup = 5e-7;        // measured 8.8e-8 (group), 3.3e-8 (inverse)
  static constexpr double kSymplectic = 2e-7;   // measured 3.0e-8
  static constexpr double kPropagate = 2e-7;    // measured 5.3e-8 (stm(t, cw::MeanMotion(n)) * x0: 5.0e-7)
};

// Mean motions spanning LEO to beyond GEO (rad/s).
const double kMeanMotions[] = {1.2e-3, 1.0471975511965976e-3, 7.2921e-5, 1e-6};

/// Phi(t) x0 in long double (64-bit significand), from the entries of homework eq. (3) with
/// 1 - cos x = 2 sin^2(x/2) and x - sin x by its Taylor series below |x| = 2: an independent
/// reference for propagate in both precisions.
cw::Vec6<long double> phi_x0_long_double(const cw::Vec6<double>& x0, double n, double t) {
  using L = long double;
  const L nl = n;
  const L x = nl * L(t);
  const L s = std::sin(x), c = std::cos(x);
  const L h = std::sin(x / 2);
  const L omc = 2 * h * h;
  L xms = x - s;
  if (std::fabs(x) < 2) {
    L term = x * x * x / 6, sum = term;
    for (int k = 2; k < 30; ++k) {
      term *= -x * x / L((2 * k) * (2 * k + 1));
      sum += term;
    }
    xms = sum;
  }
  const cw::Vec6<long double> v = x0.cast<long double>();
  cw::Vec6<long double> out;
  out(0) = (1 + 3 * omc) * v(0) + s / nl * v(3) + 2 * omc / nl * v(4);
  out(1) = -6 * xms * v(0) + v(1) - 2 * omc / nl * v(3) + (x - 4 * xms) / nl * v(4);
  out(2) = c * v(2) + s / nl * v(5);
  out(3) = 3 * nl * s * v(0) + c * v(3) + 2 * s * v(4);
  out(4) = -6 * nl * omc * v(0) - 2 * s * v(3) + (1 - 4 * omc) * v(4);
  out(5) = -nl * s * v(2) + c * v(5);
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("STM is the identity at t = 0", "[stm]", float, double) {
  using S = TestType;
  for (double n : kMeanMotions) {
    CHECK(cw::stm<S>(S(0), cw::MeanMotion<S>(S(n))) == cw::Mat6<S>::Identity());
  }
}

TEMPLATE_TEST_CASE("STM matches an independent matrix exponential", "[stm]", float, double) {
  using S = TestType;
  double worst = 0;
  for (double n : kMeanMotions) {
    for (double phase = -1000; phase <= 1000; phase += 4.7) {  // ~430 phases: Debug-build cheap
      const double t = phase / n;
      const auto ref = cw_test::cw_expm(static_cast<long double>(S(n)),
                                        static_cast<long double>(S(t)));
      worst = std::max(worst, cw_test::rel_err(cw_test::nondim(cw::stm<S>(S(t), cw::MeanMotion<S>(S(n))), n),
                                               cw_test::nondim(ref, n)));
    }
  }
  // The reference takes the S-rounded n and t, so only the evaluation error is measured.
  cw_test::report<S>("stm vs expm, normwise", worst);
  CHECK(worst <= StmTol<S>::kVsExpm);
}

TEMPLATE_TEST_CASE("STM keeps every entry accurate for tiny n t", "[stm][corner]", float, double) {
  using S = TestType;
  double worst = 0;
  for (double n : kMeanMotions) {
    for (double lx = -12; lx <= -3; lx += 0.25) {
      const double t = std::pow(10.0, lx) / n;
      const auto ref = cw_test::cw_expm(static_cast<long double>(S(n)),
                                        static_cast<long double>(S(t)));
      const cw::Mat6<S> phi = cw::stm<S>(S(t), cw::MeanMotion<S>(S(n)));
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
          if (ref(i, j) == 0) {
            CHECK(phi(i, j) == S(0));
          } else if (std::isnormal(static_cast<S>(ref(i, j)))) {
            worst = std::max(worst, double(std::fabs((phi(i, j) - ref(i, j)) / ref(i, j))));
          }
        }
      }
    }
  }
  cw_test::report<S>("stm tiny nt, entrywise", worst);
  CHECK(worst <= StmTol<S>::kTinyEntry);
}

TEMPLATE_TEST_CASE("STM group property and inverse", "[stm]", float, double) {
  using S = TestType;
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> phase(-20.0, 20.0);
  double worst_group = 0, worst_inverse = 0;
  for (double n : kMeanMotions) {
    for (int k = 0; k < 200; ++k) {
      const S a = S(phase(rng) / n), b = S(phase(rng) / n);
      const S nn = S(n);
      const auto pa = cw_test::nondim(cw::stm<S>(a, cw::MeanMotion<S>(nn)), n);
      const auto pb = cw_test::nondim(cw::stm<S>(b, cw::MeanMotion<S>(nn)), n);
      const auto pab = cw_test::nondim(cw::stm<S>(a + b, cw::MeanMotion<S>(nn)), n);
      const auto pma = cw_test::nondim(cw::stm<S>(-a, cw::MeanMotion<S>(nn)), n);
      // Products of matrices with entries O(|nt|) carry errors ~ eps |A| |B|: normalise by that.
      worst_group = std::max(worst_group, (pa * pb - pab).norm() / (pa.norm() * pb.norm()));
      worst_inverse = std::max(worst_inverse, (pa * pma - cw::Mat6<double>::Identity()).norm() /
                                                  (pa.norm() * pma.norm()));
    }
  }
  cw_test::report<S>("stm group property", worst_group);
  cw_test::report<S>("stm inverse", worst_inverse);
  CHECK(worst_group <= StmTol<S>::kGroup);
  CHECK(worst_inverse <= StmTol<S>::kGroup);
}

TEMPLATE_TEST_CASE("STM preserves the symplectic form of the rotating frame", "[stm]", float,
                   double) {
  // CW is Hamiltonian in (r, p), p = v + omega x r. Nondimensionalised (velocities in units of
  // n km, so n = 1), the canonical STM M Phi M^-1 with M = [[I, 0], [W, I]], W = [z x], must
  // satisfy Psi^T J Psi = J; and det Phi = 1.
  using S = TestType;
  cw::Mat6<double> m = cw::Mat6<double>::Identity();
  m(3, 1) = -1.0;  // p_x = v_x - y
  m(4, 0) = 1.0;   // p_y = v_y + x
  cw::Mat6<double> j = cw::Mat6<double>::Zero();
  j.topRightCorner<3, 3>().setIdentity();
  j.bottomLeftCorner<3, 3>() = -cw::Mat3<double>::Identity();
  double worst = 0;
  for (double n : kMeanMotions) {
    cw::Mat6<double> d = cw::Mat6<double>::Identity();
    d.bottomRightCorner<3, 3>() *= 1.0 / n;
    for (double phase : {1e-6, 0.3, 1.0, 3.14159, 6.0, 50.0}) {
      const cw::Mat6<double> phi = cw::stm<S>(S(phase / n), cw::MeanMotion<S>(S(n))).template cast<double>();
      const cw::Mat6<double> psi = m * (d * phi * d.inverse()) * m.inverse();
      worst = std::max(worst, (psi.transpose() * j * psi - j).norm() / psi.squaredNorm());
      CHECK(std::fabs(phi.determinant() - 1.0) <= StmTol<S>::kSymplectic * psi.squaredNorm());
    }
  }
  cw_test::report<S>("stm symplectic form", worst);
  CHECK(worst <= StmTol<S>::kSymplectic);
}

TEMPLATE_TEST_CASE("propagate matches Phi x0, forward and backward", "[stm]", float, double) {
  using S = TestType;
  double worst = 0, worst_product = 0;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double n : kMeanMotions) {
    for (int k = 0; k < 50; ++k) {
      cw::Vec6<S> x0;
      for (int i = 0; i < 3; ++i) x0(i) = S(10 * g(rng));
      for (int i = 3; i < 6; ++i) x0(i) = S(10 * n * g(rng));
      const S t = S(5 * g(rng) / n);
      const cw::Vec6<S> x1 = cw::propagate<S>(x0, t, cw::MeanMotion<S>(S(n)));
      // propagate does not build Phi: compare it with Phi x0 in long double from the same
      // (rounded) inputs, not with the product stm(t, cw::MeanMotion(n)) * x0 in the same precision, whose own
      // error is larger (reported below).
      const cw::Vec6<long double> ref = phi_x0_long_double(x0.template cast<double>(), S(n), t);
      const double err = cw_test::rel_err(x1, ref);
      worst = std::max(worst, err);
      worst_product = std::max(worst_product, cw_test::rel_err(cw::Vec6<S>(cw::stm<S>(t, cw::MeanMotion<S>(S(n))) * x0), ref));
      CHECK(err <= StmTol<S>::kPropagate);
      const cw::Vec6<S> back = cw::propagate<S>(x1, -t, cw::MeanMotion<S>(S(n)));
      CHECK(cw_test::rel_err(back, x0) <= 1e3 * StmTol<S>::kGroup);  // |Phi| |Phi^-1| ~ (3 n t)^2
    }
  }
  cw_test::report<S>("propagate vs Phi x0 (long double)", worst);
  cw_test::report<S>("stm(t, cw::MeanMotion(n)) * x0 vs Phi x0 (long double)", worst_product);
}

TEMPLATE_TEST_CASE("in-plane and out-of-plane blocks are the 6x6 STM's", "[stm]", float, double) {
  using S = TestType;
  const S n = S(1.1e-3), t = S(1234.5);
  const cw::Mat6<S> phi = cw::stm<S>(t, cw::MeanMotion<S>(n));
  const cw::Mat4<S> ip = cw::stm_in_plane<S>(t, cw::MeanMotion<S>(n));
  const int idx[4] = {0, 1, 3, 4};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) CHECK(ip(i, j) == phi(idx[i], idx[j]));
  const cw::Mat2<S> op = cw::stm_out_of_plane<S>(t, cw::MeanMotion<S>(n));
  CHECK(op(0, 0) == phi(2, 2));
  CHECK(op(0, 1) == phi(2, 5));
  CHECK(op(1, 0) == phi(5, 2));
  CHECK(op(1, 1) == phi(5, 5));
}

TEST_CASE("STM at huge phase stays finite and bounded", "[stm][corner]") {
  // n t = 1e9: the secular terms grow like 3 n t; periodic terms stay bounded.
  const double n = 1e-3, t = 1e12;
  const cw::Mat6<double> phi = cw::stm<double>(t, cw::MeanMotion<double>(n));
  CHECK(phi.allFinite());
  CHECK(std::fabs(phi(1, 4) * n + 3e9) <= 5.0);  // (4 sin x - 3x)/n
  CHECK(std::fabs(phi(0, 0)) <= 4.0 + 1e-12);
}
