#pragma once
// Shared helpers for the cw tests: independent references and tolerance bookkeeping.

#include <Eigen/Dense>
#include <cmath>

namespace cw_test {

/// exp(A t) for the 6x6 CW system matrix, by scaling and squaring of a Taylor series in long
/// double: a method independent of the closed-form STM. It works in the nondimensional time
/// tau = n t (velocities in units of n km), where every entry of A is O(1), then restores units.
inline Eigen::Matrix<long double, 6, 6> cw_expm(long double n, long double t) {
  using M = Eigen::Matrix<long double, 6, 6>;
  M a = M::Zero();
  a(0, 3) = a(1, 4) = a(2, 5) = 1.0L;
  a(3, 0) = 3.0L;
  a(3, 4) = 2.0L;
  a(4, 3) = -2.0L;
  a(5, 2) = -1.0L;
  M at = a * (n * t);
  int squarings = 0;
  for (long double norm = at.cwiseAbs().rowwise().sum().maxCoeff(); norm > 0.25L; norm /= 2.0L) {
    at /= 2.0L;
    ++squarings;
  }
  M term = M::Identity();
  M sum = M::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * at / static_cast<long double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  // x_dimensional = D^-1 x_nd with D = diag(1, 1, 1, 1/n, 1/n, 1/n)
  sum.topRightCorner<3, 3>() /= n;
  sum.bottomLeftCorner<3, 3>() *= n;
  return sum;
}

/// Phi in nondimensional form D Phi D^-1 (velocities in units of n km): all entries O(n t), so
/// normwise comparisons are not dominated by the 1/n of Phi_rv.
template <typename Mat>
Eigen::Matrix<double, 6, 6> nondim(const Mat& phi, double n) {
  Eigen::Matrix<double, 6, 6> p = phi.template cast<double>();
  p.template topRightCorner<3, 3>() *= n;
  p.template bottomLeftCorner<3, 3>() /= n;
  return p;
}

/// Normwise relative error |a - b| / |b| (Frobenius).
template <typename A, typename B>
double rel_err(const A& a, const B& b) {
  const auto bd = b.template cast<double>().eval();
  const auto ad = a.template cast<double>().eval();
  return (ad - bd).norm() / bd.norm();
}

}  // namespace cw_test

#include <cstdio>
#include <cstdlib>

namespace cw_test {
/// Prints a measured quantity when CW_TEST_REPORT is set: how the tolerances were chosen.
template <typename S>
void report(const char* what, double value) {
  if (std::getenv("CW_TEST_REPORT")) {
    std::fprintf(stderr, "measured [%s] %-56s %.3e\n", sizeof(S) == 4 ? "float" : "double", what,
                 value);
  }
}
}  // namespace cw_test
