#pragma once
/// @file detail/maneuver_direction_impl.hpp
/// Internals of cw/maneuver.hpp: the thrust direction that maximizes the miss |c + G u| at t_c
/// (the free direction by the secular equation, the best signed axis, a fixed direction) and the
/// check of the direction mode.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle. Units: km, s, kg, km/s, rad/s. Everything in double (the float API
/// rounds the double results, cw/maneuver.hpp).
///
/// Not self-contained: cw/maneuver.hpp (through detail/maneuver_impl.hpp) includes it after
/// defining DirectionMode and DirectionChoice.
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

#include "cw/detail/roots.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

/// Deterministic sign for a direction defined up to sign: its largest component positive.
template <typename Scalar = double>
Vec3<double> canonical_sign(const Vec3<double>& u) noexcept {
  Eigen::Index k = 0;
  u.cwiseAbs().maxCoeff(&k);
  return u(k) < 0.0 ? Vec3<double>(-u) : u;
}

/// max |c + G u| over |u| = 1 (file comment). The stationarity condition of the Lagrangian is
/// (lambda I - H) u = g with H = G^T G, g = G^T c, and the global maximum is the solution with
/// lambda >= mu_max, the largest eigenvalue of H (the maximization counterpart of the
/// trust-region subproblem, More and Sorensen 1983). With H = V diag(mu) V^T and beta = V^T g,
/// u = V w, w_i = beta_i / (lambda - mu_i), and lambda solves the secular equation
/// sum beta_i^2 / (lambda - mu_i)^2 = 1 on (mu_max, inf), where the left side decreases
/// monotonically from +inf; the root lies in (mu_max, mu_max + |beta|]. In the "hard case"
/// (beta_max = 0, e.g. c = 0 on an exact collision trajectory) lambda = mu_max and the remaining
/// length of u goes along the top eigenvector.
template <typename Scalar = double>
DirectionChoice<double> free_direction(const Vec3<double>& c, const Mat3<double>& g) noexcept {
  const Mat3<double> h = g.transpose() * g;
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es(h);
  const Vec3<double> mu = es.eigenvalues();  // ascending
  const Mat3<double> v = es.eigenvectors();
  const Vec3<double> beta = v.transpose() * (g.transpose() * c);
  const double bn = beta.norm();
  const double scale = mu(2) > 0.0 ? mu(2) : 1.0;
  const double eps = std::numeric_limits<double>::epsilon();
  Vec3<double> w;
  auto phi = [&](double lam) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += (beta(i) / (lam - mu(i))) * (beta(i) / (lam - mu(i)));
    return sum;
  };
  // The top eigenspace (eigenvalues within rounding of mu_max): the hard case is decided on the
  // part of beta there, and inside it u has no preferred axis.
  const double cluster = 64.0 * eps * scale;
  double beta_top2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (mu(2) - mu(i) <= cluster) beta_top2 += beta(i) * beta(i);
  }
  const double beta_top = std::sqrt(beta_top2);
  // c negligible against G (|beta| within rounding of the eigenvalues, e.g. the coast miss of a
  // collision trajectory, 0 up to rounding): the secular root mu_max + O(|beta|) is not
  // resolvable from mu_max (lambda - mu_max would round to 0), and the answer is the hard case's.
  const bool c_negligible = bn <= cluster;
  if (c_negligible || beta_top <= 64.0 * eps * bn) {
    double rest = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double gap = mu(2) - mu(i);
      w(i) = gap > cluster ? beta(i) / gap : 0.0;
      rest += w(i) * w(i);
    }
    if (rest <= 1.0) {
      w(2) = std::sqrt(1.0 - rest);
      Vec3<double> u = v * w;
      u.normalize();
      if (c_negligible) u = canonical_sign(u);  // no preferred sign: make it deterministic
      return {u, (c + g * u).norm()};
    }
  }
  // psi(lambda) = 1 / sqrt(phi(lambda)) - 1 is increasing and nearly linear in lambda, -1 at
  // mu_max (phi -> inf there, beta_top > 0) and >= 0 at mu_max + |beta|.
  const double lo = mu(2);
  const double hi = mu(2) + bn > lo ? mu(2) + bn : lo;
  auto psi = [&](double lam) { return lam == lo ? -1.0 : 1.0 / std::sqrt(phi(lam)) - 1.0; };
  const RootResult<double> root = brent_root(psi, lo, hi, -1.0, psi(hi), 0.0);
  const double lam = root.x;
  for (int i = 0; i < 3; ++i) w(i) = beta(i) / (lam - mu(i));
  Vec3<double> u = v * w;
  u.normalize();
  if (!u.allFinite()) {  // lambda within rounding of mu_max (|c| at rounding level): the hard case
    u = canonical_sign(Vec3<double>(v.col(2)));
  }
  return {u, (c + g * u).norm()};
}

template <typename Scalar = double>
DirectionChoice<double> axis_direction(const Vec3<double>& c, const Mat3<double>& g,
                                       int first, int last) noexcept {
  DirectionChoice<double> best{Vec3<double>::Unit(first), -1.0};
  for (int k = first; k <= last; ++k) {
    for (int sgn = 1; sgn >= -1; sgn -= 2) {
      const Vec3<double> u = static_cast<double>(sgn) * Vec3<double>::Unit(k);
      const double m = (c + g * u).norm();
      if (m > best.miss) best = {u, m};
    }
  }
  return best;
}

template <typename Scalar = double>
DirectionChoice<double> choose_direction(DirectionMode mode, const Vec3<double>& fixed,
                                         const Vec3<double>& c,
                                         const Mat3<double>& g) noexcept {
  switch (mode) {
    case DirectionMode::kFree: return free_direction(c, g);
    case DirectionMode::kRadial: return axis_direction(c, g, 0, 0);
    case DirectionMode::kAlongTrack: return axis_direction(c, g, 1, 1);
    case DirectionMode::kNormal: return axis_direction(c, g, 2, 2);
    case DirectionMode::kBestAxis: return axis_direction(c, g, 0, 2);
    case DirectionMode::kFixed: break;
  }
  return {fixed, (c + g * fixed).norm()};
}

template <typename Scalar = double>
Error check_mode(DirectionMode mode, const Vec3<double>& fixed) noexcept {
  const int k = static_cast<int>(mode);
  if (k < 0 || k > 5) return {Status::kInvalidArgument, "mode: unknown direction mode"};
  if (mode == DirectionMode::kFixed && !(fixed.allFinite() && fixed.norm() > 0.0)) {
    return {Status::kInvalidArgument, "fixed: the fixed direction must be finite and non-zero"};
  }
  return {};
}

}  // namespace detail

}  // namespace cw
