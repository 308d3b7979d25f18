#pragma once
/// @file collision_probability_3d.hpp
/// Pc of a slow or long CW encounter without the short-encounter assumption: the expected number
/// of entries of the relative position into the hard-body sphere over a window (the "3D-Nc" of
/// Hall 2021, "Expected Collision Rates for Tracked Satellites", J. Spacecraft Rockets 58(3);
/// the rate integral of Coppola 2012, "Including Velocity Uncertainty in the Probability of
/// Collision between Space Objects", AAS 12-247), evaluated for the CW model, in which the
/// propagated relative state is exactly Gaussian.
///
/// Frame: RSW; state [x, y, z, vx, vy, vz] at t = 0, the axis of the window. Units: km, s, km/s,
/// rad/s; covariance km^2, km^2/s, km^2/s^2; hbr km.
///
/// Method. Under CW the relative state at t is N(mu(t), P(t)), mu = Phi(t) x0, P = Phi P0 Phi^T
/// (cw/stm.hpp). Coppola's rate of entry into the sphere |r| = R is
///   dNc/dt = R^2 Int_{S^2} p_r(R u) E[max(0, -u . v) | r = R u] dOmega(u),
/// p_r the position density N(mu_r, P_rr); given r the velocity is N(m, S) with
/// m = mu_v + P_vr P_rr^-1 (r - mu_r) and S = P_vv - P_vr P_rr^-1 P_rv, so with
/// a = -u . m and s^2 = u^T S u the inner expectation is a Phi(a / s) + s phi(a / s) (the mean of
/// a normal's positive part). Hall's Nc over [t0, t1] adds the probability of starting inside:
///   Nc = P(|r(t0)| <= R) + Int_{t0}^{t1} dNc/dt dt.
/// Every sample that reaches the sphere either starts inside or enters it at least once, so the
/// Monte Carlo Pc (cw/monte_carlo.hpp) is <= Nc, with equality when no sample enters twice; Pc is
/// reported as min(Nc, 1), and Nc itself is the expected number of collisions of repeated
/// approaches (Hall 2021).
///
/// Quadrature: the sphere by Gauss-Legendre in cos(theta) (16 nodes) times the trapezoid rule in
/// phi (32 nodes, spectrally accurate for the periodic integrand); the ball of the initial term
/// adds 8 Gauss-Legendre nodes in the radius; the time integral by adaptive Gauss-Kronrod 7-15
/// (cw/detail/adaptive_gk15.hpp) on a partition graded geometrically (ratio 2, down to 2^-24 of
/// the window) about the mean path's closest approach, where the rate peaks for all but the most
/// correlated covariances. The position covariance P_rr(t) must be positive definite over the
/// window.

#include <Eigen/Cholesky>

#include <cmath>
#include <cstddef>

#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/detail/adaptive_gk15.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Result of collision_probability_3d.
template <typename Scalar>
struct Pc3d {
  Scalar pc = Scalar(0);        ///< min(nc, 1)
  Scalar nc = Scalar(0);        ///< expected number of entries (+ starting inside)
  Scalar initial = Scalar(0);   ///< P(|r(t0)| <= hbr)
  Scalar error = Scalar(0);     ///< quadrature error estimate of the time integral
  bool converged = false;       ///< the time integral met its tolerance
};

namespace detail {

inline constexpr int kSpherePolar = 16;
inline constexpr int kSphereAzimuth = 32;
inline constexpr int kBallRadial = 8;
inline constexpr std::size_t kPc3dIntervals = 512;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_N from Chebyshev guesses).
template <int N>
void gauss_legendre(double (&x)[N], double (&w)[N]) noexcept {
  for (int i = 0; i < N; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (N + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= N; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = N * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

/// The sphere rule: unit directions and weights (summing to 4 pi).
template <typename Scalar>
struct SphereRule {
  Vec3<Scalar> u[kSpherePolar * kSphereAzimuth];
  Scalar w[kSpherePolar * kSphereAzimuth];
};

template <typename Scalar>
SphereRule<Scalar> sphere_rule() noexcept {
  double z[kSpherePolar], wz[kSpherePolar];
  gauss_legendre(z, wz);
  SphereRule<Scalar> s;
  for (int i = 0; i < kSpherePolar; ++i) {
    const double rho = std::sqrt(1.0 - z[i] * z[i]);
    for (int j = 0; j < kSphereAzimuth; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / kSphereAzimuth;
      const int k = i * kSphereAzimuth + j;
      s.u[k] = Vec3<Scalar>(Scalar(rho * std::cos(phi)), Scalar(rho * std::sin(phi)), Scalar(z[i]));
      s.w[k] = Scalar(wz[i] * 2.0 * kPi / kSphereAzimuth);
    }
  }
  return s;
}

/// The Gaussian relative state at one time: position density factors and the conditional velocity.
template <typename Scalar>
struct GaussianAt {
  Vec3<Scalar> mu_r, mu_v;
  Eigen::LLT<Mat3<Scalar>> llt;  ///< of P_rr
  Mat3<Scalar> gain;             ///< P_vr P_rr^-1
  Mat3<Scalar> s;                ///< P_vv - P_vr P_rr^-1 P_rv
  Scalar norm = Scalar(0);       ///< (2 pi)^-3/2 det(P_rr)^-1/2
  bool ok = false;
};

template <typename Scalar>
GaussianAt<Scalar> gaussian_at(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0, Scalar t,
                               Scalar n) noexcept {
  GaussianAt<Scalar> g;
  const Mat6<Scalar> phi = stm(t, MeanMotion<Scalar>(n));
  const Vec6<Scalar> mu = phi * x0;
  const Mat6<Scalar> p = phi * p0 * phi.transpose();
  g.mu_r = mu.template head<3>();
  g.mu_v = mu.template tail<3>();
  const Mat3<Scalar> prr = p.template topLeftCorner<3, 3>();
  g.llt.compute(prr);
  if (g.llt.info() != Eigen::Success) return g;
  const Mat3<Scalar> l = g.llt.matrixL();
  const Scalar det_root = l(0, 0) * l(1, 1) * l(2, 2);
  if (!(det_root > Scalar(0))) return g;
  const Mat3<Scalar> pvr = p.template bottomLeftCorner<3, 3>();
  g.gain = g.llt.solve(pvr.transpose()).transpose();
  g.s = p.template bottomRightCorner<3, 3>() - g.gain * pvr.transpose();
  g.norm = Scalar(1) / (Scalar(std::pow(2.0 * kPi, 1.5)) * det_root);
  g.ok = true;
  return g;
}

template <typename Scalar>
Scalar position_density(const GaussianAt<Scalar>& g, const Vec3<Scalar>& r) noexcept {
  const Vec3<Scalar> d = r - g.mu_r;
  const Vec3<Scalar> y = g.llt.matrixL().solve(d);
  return g.norm * std::exp(-y.squaredNorm() / Scalar(2));
}

/// E[max(0, a + s Z)], Z ~ N(0, 1).
template <typename Scalar>
Scalar positive_part_mean(Scalar a, Scalar s) noexcept {
  if (!(s > Scalar(0))) return a > Scalar(0) ? a : Scalar(0);
  const Scalar z = a / s;
  const Scalar cdf = Scalar(0.5) * std::erfc(-z / std::sqrt(Scalar(2)));
  const Scalar pdf = std::exp(-z * z / Scalar(2)) / Scalar(std::sqrt(2.0 * kPi));
  return a * cdf + s * pdf;
}

/// dNc/dt at the Gaussian g (file comment); NaN when P_rr is not positive definite.
template <typename Scalar>
Scalar entry_rate(const GaussianAt<Scalar>& g, const SphereRule<Scalar>& rule, Scalar hbr) noexcept {
  if (!g.ok) return std::numeric_limits<Scalar>::quiet_NaN();
  Scalar sum = Scalar(0);
  for (int k = 0; k < kSpherePolar * kSphereAzimuth; ++k) {
    const Vec3<Scalar>& u = rule.u[k];
    const Vec3<Scalar> r = hbr * u;
    const Scalar dens = position_density(g, r);
    if (dens == Scalar(0)) continue;
    const Vec3<Scalar> m = g.mu_v + g.gain * (r - g.mu_r);
    const Scalar var = u.dot(g.s * u);
    sum += rule.w[k] * dens * positive_part_mean(-u.dot(m), var > Scalar(0) ? std::sqrt(var) : Scalar(0));
  }
  return hbr * hbr * sum;
}

/// P(|r| <= hbr) under the position density of g (ball quadrature).
template <typename Scalar>
Scalar inside_probability(const GaussianAt<Scalar>& g, const SphereRule<Scalar>& rule, Scalar hbr) noexcept {
  double x[kBallRadial], w[kBallRadial];
  gauss_legendre(x, w);
  Scalar sum = Scalar(0);
  for (int i = 0; i < kBallRadial; ++i) {
    const Scalar rho = hbr * Scalar((x[i] + 1.0) / 2.0);
    const Scalar wr = Scalar(w[i] / 2.0) * hbr * rho * rho;
    for (int k = 0; k < kSpherePolar * kSphereAzimuth; ++k) {
      sum += wr * rule.w[k] * position_density(g, Vec3<Scalar>(rho * rule.u[k]));
    }
  }
  return sum;
}

}  // namespace detail

/// 3D Pc (Nc) of the CW encounter of mean state x0 (t = 0) and covariance P0 over [t0, t1] with
/// hard-body radius hbr (file comment). rtol: relative tolerance of the time integral. Fails
/// (kInvalidArgument, message naming the parameter) on a bad x0, n or window, hbr not finite or
/// <= 0, a non-finite P0, or a position covariance that is not positive definite in the window.
template <typename Scalar>
Result<Pc3d<Scalar>> collision_probability_3d(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0,
                                              Scalar t0, Scalar t1, MeanMotion<Scalar> n, Scalar hbr,
                                              Scalar rtol = Scalar(1e-6)) noexcept {
  using R = Result<Pc3d<Scalar>>;
  if (!(std::isfinite(hbr) && hbr > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "hbr: hard-body radius must be finite and > 0 (km)");
  }
  if (!(t0 < t1)) return R::failure(Status::kInvalidArgument, "window: must be finite with t0 < t1 (s)");
  if (!p0.allFinite()) return R::failure(Status::kInvalidArgument, "covariance: must be finite");
  const auto ca = closest_approach(x0, t0, t1, n);
  if (!ca) return R::failure(ca.status, ca.message);
  const detail::SphereRule<Scalar> rule = detail::sphere_rule<Scalar>();
  const Scalar nv = n.value;
  const detail::GaussianAt<Scalar> g0 = detail::gaussian_at(x0, p0, t0, nv);
  if (!g0.ok) {
    return R::failure(Status::kInvalidArgument,
                      "covariance: the position covariance is not positive definite at t0");
  }
  bool singular = false;
  const auto rate = [&](Scalar t) {
    const Scalar v = detail::entry_rate(detail::gaussian_at(x0, p0, t, nv), rule, hbr);
    if (!std::isfinite(v)) {
      singular = true;
      return Scalar(0);
    }
    return v;
  };
  // Partition: geometric about the mean closest approach tc (ratio 2, from 2^-24 of the window),
  // clipped to the window.
  constexpr int kGrades = 24;
  Scalar points[2 * kGrades + 4];
  std::size_t count = 0;
  const Scalar tc = ca.value.t, span = t1 - t0;
  points[count++] = t0;
  for (int k = 0; k <= kGrades; ++k) {
    const Scalar t = tc - span * std::ldexp(Scalar(1), -k);
    if (t > points[count - 1] && t < t1) points[count++] = t;
  }
  if (tc > points[count - 1] && tc < t1) points[count++] = tc;
  for (int k = kGrades; k >= 0; --k) {
    const Scalar t = tc + span * std::ldexp(Scalar(1), -k);
    if (t > points[count - 1] && t < t1) points[count++] = t;
  }
  points[count++] = t1;
  const detail::Quadrature<Scalar> q =
      detail::integrate_adaptive<detail::kPc3dIntervals>(rate, points, count, rtol);
  if (singular) {
    return R::failure(Status::kInvalidArgument,
                      "covariance: the position covariance is not positive definite in the window");
  }
  Pc3d<Scalar> out;
  out.initial = detail::inside_probability(g0, rule, hbr);
  out.nc = out.initial + q.value;
  out.pc = out.nc < Scalar(1) ? out.nc : Scalar(1);
  out.error = q.error;
  out.converged = q.converged;
  return R::success(out);
}

}  // namespace cw
