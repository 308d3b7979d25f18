#pragma once
/// @file collision_probability_3d.hpp
/// Pc of a slow or long encounter without the short-encounter assumption: the expected number
/// of entries of the relative position into the hard-body sphere over a window (the "3D-Nc" of
/// Hall 2021, "Expected Collision Rates for Tracked Satellites", J. Spacecraft Rockets 58(3);
/// the rate integral of Coppola 2012, "Including Velocity Uncertainty in the Probability of
/// Collision between Space Objects", AAS 12-247), evaluated for a linear relative-motion model, in
/// which the propagated relative state is exactly Gaussian. Models: Clohessy-Wiltshire
/// (MeanMotion, cw/stm.hpp), Schweighart-Sedwick (cw/schweighart_sedwick.hpp), and
/// Yamanaka-Ankersen about an eccentric chief (EccentricChief below, cw/yamanaka_ankersen.hpp).
///
/// Frame: RSW of the reference orbit (the chief's for Yamanaka-Ankersen, rotating with its true
/// anomaly); state [x, y, z, vx, vy, vz] at t = 0, the axis of the window, velocities relative to
/// the rotating frame. Units: km, s, km/s, rad/s; covariance km^2, km^2/s, km^2/s^2; hbr km.
///
/// Method. Under a linear model the relative state at t is N(mu(t), P(t)), mu = Phi(t) x0,
/// P = Phi P0 Phi^T, Phi the model's state-transition matrix. Coppola's rate of entry into the
/// sphere |r| = R is
///   dNc/dt = R^2 Int_{S^2} p_r(R u) E[max(0, -u . v) | r = R u] dOmega(u),
/// p_r the position density N(mu_r, P_rr); given r the velocity is N(m, S) with
/// m = mu_v + P_vr P_rr^-1 (r - mu_r) and S = P_vv - P_vr P_rr^-1 P_rv, so with
/// a = -u . m and s^2 = u^T S u the inner expectation is a Phi(a / s) + s phi(a / s) (the mean of
/// a normal's positive part). Hall's Nc over [t0, t1] adds the probability of starting inside:
///   Nc = P(|r(t0)| <= R) + Int_{t0}^{t1} dNc/dt dt.
/// Every sample that reaches the sphere either starts inside or enters it at least once, so the
/// Monte Carlo Pc (cw/monte_carlo.hpp) is <= Nc, with equality when no sample enters twice; Pc is
/// reported as min(Nc, 1), and Nc itself is the expected number of collisions of repeated
/// approaches (Hall 2021). The two terms are reported apart (Pc3d::initial, Pc3d::entries):
/// NASA CARA's Pc3D_Hall and its two-body Monte Carlo count the entries only (Hall's Nc is the
/// rate integral alone; the Monte Carlo drops samples inside at t0), which matters when the window
/// starts in dense probability (Alfano 2009 cases 9, 11, 12: docs/monte-carlo.md).
///
/// Quadrature: the sphere about the least-variance axis of P_rr(t), composite Gauss-Legendre in
/// cos(theta) (8 nodes per piece, pieces graded about the density's peak latitude down to
/// sigma_min / hbr: a hard-body radius many sigmas wide in one direction, as in Alfano's case 1,
/// puts all the flux in a thin belt) times the trapezoid rule in phi (128 nodes). The entry flux
/// a Phi(a / s) + s phi(a / s) has a kink where a = -u . m changes sign when the conditional
/// velocity spread s is small, so the azimuthal rule converges as h^2, not spectrally: on Alfano's
/// case 1, 32 / 64 / 128 nodes give 0.22297 / 0.21808 / 0.21673 (the Monte Carlo: 0.2167
/// [0.2157, 0.2176] at 99.9 %, 2e6 samples); the ball of the initial term adds 8 Gauss-Legendre nodes
/// in the radius; the time integral by adaptive Gauss-Kronrod 7-15
/// (cw/detail/adaptive_gk15.hpp) on a partition graded geometrically (ratio 2, down to 2^-24 of
/// the window) about the mean path's closest approach (CW and SS: the certified closest_approach
/// of cw/collision.hpp; Yamanaka-Ankersen: the least of kChiefPathSamples ranges of the mean path,
/// refined by golden section), where the rate peaks for all but the most correlated covariances.
/// The position covariance P_rr(t) must be positive definite over the window.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/detail/adaptive_gk15.hpp"
#include "cw/orbit.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace cw {

/// Result of collision_probability_3d.
template <typename Scalar>
struct Pc3d {
  Scalar pc = Scalar(0);        ///< min(nc, 1)
  Scalar nc = Scalar(0);        ///< initial + entries
  Scalar initial = Scalar(0);   ///< P(|r(t0)| <= hbr)
  Scalar entries = Scalar(0);   ///< expected number of entries over the window (CARA's "3D-Nc")
  Scalar error = Scalar(0);     ///< quadrature error estimate of the time integral
  bool converged = false;       ///< the time integral met its tolerance
};

/// The chief of the Yamanaka-Ankersen model (cw/yamanaka_ankersen.hpp): mean motion n (rad/s),
/// eccentricity e in [0, 1) and true anomaly nu0 (rad) at t = 0.
template <typename Scalar>
struct EccentricChief {
  Scalar n = Scalar(0), e = Scalar(0), nu0 = Scalar(0);
};

/// The models collision_probability_3d accepts: those of cw/relative_model.hpp and EccentricChief.
template <class Model>
struct is_pc3d_model : is_relative_model<Model> {};
template <typename Scalar>
struct is_pc3d_model<EccentricChief<Scalar>> : std::true_type {};
template <class Model>
inline constexpr bool is_pc3d_model_v = is_pc3d_model<Model>::value;

/// Ranges of the mean path sampled to find its closest approach about an eccentric chief.
inline constexpr int kChiefPathSamples = 4096;

namespace detail {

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

/// Gauss-Legendre nodes per polar piece, and the azimuthal trapezoid nodes.
inline constexpr int kPolarNodes = 8;
inline constexpr int kAzimuthNodes = 128;
/// Most polar pieces (graded about the density's peak latitude).
inline constexpr int kMaxPolarPieces = 48;

/// The fixed nodes of the sphere rule: Gauss-Legendre on [-1, 1] and the azimuths.
struct SphereNodes {
  double x[kPolarNodes], w[kPolarNodes];
  double cos_phi[kAzimuthNodes], sin_phi[kAzimuthNodes];
};

inline SphereNodes sphere_nodes() noexcept {
  SphereNodes s;
  gauss_legendre(s.x, s.w);
  for (int j = 0; j < kAzimuthNodes; ++j) {
    const double phi = 2.0 * kPi * (j + 0.5) / kAzimuthNodes;
    s.cos_phi[j] = std::cos(phi);
    s.sin_phi[j] = std::sin(phi);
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
  Mat3<Scalar> axes;             ///< eigenvectors of P_rr, smallest variance first
  Scalar sigma_min = Scalar(0);  ///< sqrt of P_rr's smallest eigenvalue
  Scalar norm = Scalar(0);       ///< (2 pi)^-3/2 det(P_rr)^-1/2
  bool ok = false;
};

/// The state-transition matrix of each model at t (unchecked: the model was checked before).
template <typename Scalar>
Mat6<Scalar> model_stm(Scalar t, MeanMotion<Scalar> n) noexcept {
  return stm(t, n);
}
template <typename Scalar>
Mat6<Scalar> model_stm(Scalar t, const SchweighartSedwick<Scalar>& m) noexcept {
  return stm(t, m);
}
template <typename Scalar>
Mat6<Scalar> model_stm(Scalar t, const EccentricChief<Scalar>& c) noexcept {
  return ya_stm(c.n, c.e, c.nu0, t);
}

template <typename Scalar>
Error check_pc3d_model(const EccentricChief<Scalar>& c) noexcept {
  return check_eccentric_chief(c.n, c.e, c.nu0);
}
template <class Model>
Error check_pc3d_model(const Model& m) noexcept {
  return check_model(m);
}

/// Time of the mean path's closest approach in [t0, t1]: the certified one of cw/collision.hpp
/// (which also checks x0 and the window) for CW and SS.
template <typename Scalar, class Model>
Result<Scalar> mean_closest_time(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                 const Model& model) noexcept {
  const auto ca = closest_approach(x0, t0, t1, model);
  if (!ca) return Result<Scalar>::failure(ca.status, ca.message);
  return Result<Scalar>::success(ca.value.t);
}

/// About an eccentric chief: the least of kChiefPathSamples + 1 equally spaced ranges, refined by
/// golden section on the two samples about it (the rate's peak only steers the partition, so a
/// local minimum there is enough).
template <typename Scalar>
Result<Scalar> mean_closest_time(const Vec6<Scalar>& x0, Scalar t0, Scalar t1,
                                 const EccentricChief<Scalar>& c) noexcept {
  using R = Result<Scalar>;
  if (!x0.allFinite()) return R::failure(Status::kInvalidArgument, "x0: relative state must be finite");
  if (!(std::isfinite(t0) && std::isfinite(t1))) {
    return R::failure(Status::kInvalidArgument, "window: must be finite with t0 < t1 (s)");
  }
  const auto range = [&](Scalar t) {
    return (ya_stm(c.n, c.e, c.nu0, t) * x0).template head<3>().norm();
  };
  const Scalar step = (t1 - t0) / Scalar(kChiefPathSamples);
  int at = 0;
  Scalar least = range(t0);
  for (int k = 1; k <= kChiefPathSamples; ++k) {
    const Scalar r = range(t0 + step * Scalar(k));
    if (r < least) {
      least = r;
      at = k;
    }
  }
  Scalar a = t0 + step * Scalar(at > 0 ? at - 1 : 0);
  Scalar b = t0 + step * Scalar(at < kChiefPathSamples ? at + 1 : at);
  const Scalar golden = Scalar(0.6180339887498949);
  for (int it = 0; it < 60 && b - a > step * Scalar(1e-9); ++it) {
    const Scalar u = b - golden * (b - a), v = a + golden * (b - a);
    if (range(u) < range(v)) {
      b = v;
    } else {
      a = u;
    }
  }
  return R::success((a + b) / Scalar(2));
}

template <typename Scalar>
GaussianAt<Scalar> gaussian_at(const Mat6<Scalar>& phi, const Vec6<Scalar>& x0,
                               const Mat6<Scalar>& p0) noexcept {
  GaussianAt<Scalar> g;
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
  const Eigen::SelfAdjointEigenSolver<Mat3<Scalar>> eig(prr);
  g.axes = eig.eigenvectors();
  g.sigma_min = std::sqrt(eig.eigenvalues()(0) > Scalar(0) ? eig.eigenvalues()(0) : Scalar(0));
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

/// Calls f(u, weight) for the sphere rule adapted to g: polar axis along P_rr's least-variance
/// eigenvector e, where the position density across the sphere is narrowest (width
/// sigma_min / hbr in cos(theta), 1/10 for Alfano's case 1: 1.5 m against 15 m); the polar
/// interval [-1, 1] is cut at c +- w 2^k (c = mu_r . e / hbr clipped, w that width, k >= 0) and
/// each piece gets kPolarNodes Gauss-Legendre nodes; the azimuth the trapezoid rule.
template <typename Scalar, typename F>
void for_sphere_nodes(const GaussianAt<Scalar>& g, const SphereNodes& nodes, Scalar hbr,
                      const F& f) noexcept {
  const Vec3<Scalar> e3 = g.axes.col(0), e1 = g.axes.col(1), e2 = g.axes.col(2);
  Scalar c = g.mu_r.dot(e3) / hbr;
  c = c > Scalar(1) ? Scalar(1) : (c < Scalar(-1) ? Scalar(-1) : c);
  Scalar w = g.sigma_min / hbr;
  if (!(w < Scalar(0.5))) w = Scalar(0.5);
  if (!(w > Scalar(1e-6))) w = Scalar(1e-6);
  Scalar cuts[kMaxPolarPieces + 1];
  int count = 0;
  cuts[count++] = Scalar(-1);
  for (int k = 20; k >= 0 && count < kMaxPolarPieces / 2; --k) {
    const Scalar z = c - w * std::ldexp(Scalar(1), k);
    if (z > cuts[count - 1] && z < Scalar(1)) cuts[count++] = z;
  }
  if (c > cuts[count - 1] && c < Scalar(1)) cuts[count++] = c;
  for (int k = 0; k <= 20 && count < kMaxPolarPieces; ++k) {
    const Scalar z = c + w * std::ldexp(Scalar(1), k);
    if (z > cuts[count - 1] && z < Scalar(1)) cuts[count++] = z;
  }
  cuts[count++] = Scalar(1);
  const Scalar dphi = Scalar(2 * kPi / kAzimuthNodes);
  for (int p = 0; p + 1 < count; ++p) {
    const Scalar mid = (cuts[p] + cuts[p + 1]) / Scalar(2), half = (cuts[p + 1] - cuts[p]) / Scalar(2);
    for (int i = 0; i < kPolarNodes; ++i) {
      const Scalar z = mid + half * Scalar(nodes.x[i]);
      const Scalar rho = std::sqrt(std::fmax(Scalar(1) - z * z, Scalar(0)));
      const Scalar wz = half * Scalar(nodes.w[i]) * dphi;
      for (int j = 0; j < kAzimuthNodes; ++j) {
        const Vec3<Scalar> u = z * e3 + rho * (Scalar(nodes.cos_phi[j]) * e1 + Scalar(nodes.sin_phi[j]) * e2);
        f(u, wz);
      }
    }
  }
}

/// dNc/dt at the Gaussian g (file comment); NaN when P_rr is not positive definite.
template <typename Scalar>
Scalar entry_rate(const GaussianAt<Scalar>& g, const SphereNodes& nodes, Scalar hbr) noexcept {
  if (!g.ok) return std::numeric_limits<Scalar>::quiet_NaN();
  Scalar sum = Scalar(0);
  for_sphere_nodes(g, nodes, hbr, [&](const Vec3<Scalar>& u, Scalar weight) {
    const Vec3<Scalar> r = hbr * u;
    const Scalar dens = position_density(g, r);
    if (dens == Scalar(0)) return;
    const Vec3<Scalar> m = g.mu_v + g.gain * (r - g.mu_r);
    const Scalar var = u.dot(g.s * u);
    sum += weight * dens * positive_part_mean(-u.dot(m), var > Scalar(0) ? std::sqrt(var) : Scalar(0));
  });
  return hbr * hbr * sum;
}

/// P(|r| <= hbr) under the position density of g (the sphere rule times Gauss-Legendre in radius).
template <typename Scalar>
Scalar inside_probability(const GaussianAt<Scalar>& g, const SphereNodes& nodes, Scalar hbr) noexcept {
  double x[kBallRadial], w[kBallRadial];
  gauss_legendre(x, w);
  Scalar sum = Scalar(0);
  for (int i = 0; i < kBallRadial; ++i) {
    const Scalar rho = hbr * Scalar((x[i] + 1.0) / 2.0);
    const Scalar wr = Scalar(w[i] / 2.0) * hbr * rho * rho;
    for_sphere_nodes(g, nodes, rho, [&](const Vec3<Scalar>& u, Scalar weight) {
      sum += wr * weight * position_density(g, Vec3<Scalar>(rho * u));
    });
  }
  return sum;
}

}  // namespace detail

/// 3D Pc (Nc) of the encounter of mean state x0 (t = 0) and covariance P0 over [t0, t1] with
/// hard-body radius hbr (file comment), under `model`: MeanMotion (CW), SchweighartSedwick or
/// EccentricChief (Yamanaka-Ankersen). rtol: relative tolerance of the time integral. Fails
/// (kInvalidArgument, message naming the parameter) on a bad x0, model or window, hbr not finite
/// or <= 0, a non-finite P0, or a position covariance that is not positive definite in the window.
/// `cancel` (cw/parallel.hpp) is polled before each entry-rate evaluation (up to 512 x 15 of them,
/// ~10 ms each with a large HBR): once set the call fails with kCancelled.
template <typename Scalar, class Model, std::enable_if_t<is_pc3d_model_v<Model>, int> = 0>
Result<Pc3d<Scalar>> collision_probability_3d(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0,
                                              Scalar t0, Scalar t1, const Model& model, Scalar hbr,
                                              Scalar rtol = Scalar(1e-6),
                                              Cancellation* cancel = nullptr) noexcept {
  using R = Result<Pc3d<Scalar>>;
  if (!(std::isfinite(hbr) && hbr > Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "hbr: hard-body radius must be finite and > 0 (km)");
  }
  if (!(t0 < t1)) return R::failure(Status::kInvalidArgument, "window: must be finite with t0 < t1 (s)");
  if (!p0.allFinite()) return R::failure(Status::kInvalidArgument, "covariance: must be finite");
  if (const Error err = detail::check_pc3d_model(model); !err.ok()) {
    return R::failure(err.status, err.message);
  }
  const Result<Scalar> closest = detail::mean_closest_time(x0, t0, t1, model);
  if (!closest) return R::failure(closest.status, closest.message);
  const detail::SphereNodes rule = detail::sphere_nodes();
  const detail::GaussianAt<Scalar> g0 = detail::gaussian_at(detail::model_stm(t0, model), x0, p0);
  if (!g0.ok) {
    return R::failure(Status::kInvalidArgument,
                      "covariance: the position covariance is not positive definite at t0");
  }
  bool singular = false;
  const auto rate = [&](Scalar t) {
    if (stop_requested(cancel, true)) return Scalar(0);
    const Scalar v =
        detail::entry_rate(detail::gaussian_at(detail::model_stm(t, model), x0, p0), rule, hbr);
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
  const Scalar tc = closest.value, span = t1 - t0;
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
  if (cancel != nullptr && cancel->cancelled()) {
    return R::failure(Status::kCancelled, "cancelled: the 3D Pc integral was interrupted");
  }
  if (singular) {
    return R::failure(Status::kInvalidArgument,
                      "covariance: the position covariance is not positive definite in the window");
  }
  Pc3d<Scalar> out;
  out.initial = detail::inside_probability(g0, rule, hbr);
  out.entries = q.value;
  out.nc = out.initial + out.entries;
  out.pc = out.nc < Scalar(1) ? out.nc : Scalar(1);
  out.error = q.error;
  out.converged = q.converged;
  return R::success(out);
}

}  // namespace cw
