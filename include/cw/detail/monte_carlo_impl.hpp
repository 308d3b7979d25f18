#pragma once
/// @file detail/monte_carlo_impl.hpp
/// Internals of cw/monte_carlo.hpp: the factor of a positive semi-definite 6x6 covariance and the
/// certified hit decision on a coast arc (method in the public header's file comment).
///
/// Frame: RSW; state [x, y, z, vx, vy, vz]. Units: km, s, km/s, rad/s; covariance km^2, km^2/s,
/// km^2/s^2.

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstddef>
#include <limits>

#include "cw/collision.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {
namespace detail {

inline constexpr const char* kCovarianceNotPsd =
    "covariance: not positive semi-definite (an eigenvalue of its correlation matrix is below "
    "-1e3 eps)";

/// Relative rounding level, in units of eps, below which an eigenvalue of the correlation matrix
/// counts as zero: a symmetric 6x6 eigensolver is backward stable to a few n eps |C| (Golub and
/// Van Loan, sec. 8.3), |C| <= 6 for a correlation matrix; 1e3 eps leaves a margin of ~30.
inline constexpr double kPsdEigenTolerance = 1e3;

/// F with F F^T = P for a symmetric positive semi-definite P, from the eigen decomposition of the
/// correlation matrix C = D^-1 P D^-1 (D = diag(sqrt(P_ii))): F = D V sqrt(max(Lambda, 0)).
/// Working on C, not P, keeps the km^2 and km^2/s^2 blocks (10 orders apart) at one scale, so an
/// indefinite velocity block is not hidden by the position block's rounding. Fails (named
/// message) on a non-finite, non-symmetric (|P_ij - P_ji| > 1e3 eps sqrt(P_ii P_jj)) or indefinite
/// P, or a zero variance with non-zero covariances.
template <typename Scalar>
Result<Mat6<Scalar>> psd_factor(const Mat6<Scalar>& p) noexcept {
  using R = Result<Mat6<Scalar>>;
  using std::abs;
  using std::sqrt;
  const Scalar tol = Scalar(kPsdEigenTolerance) * std::numeric_limits<Scalar>::epsilon();
  if (!p.allFinite()) return R::failure(Status::kInvalidArgument, "covariance: must be finite");
  Vec6<Scalar> d;
  for (int i = 0; i < 6; ++i) {
    if (!(p(i, i) >= Scalar(0))) {
      return R::failure(Status::kInvalidArgument,
                        "covariance: not positive semi-definite (a negative variance)");
    }
    d(i) = sqrt(p(i, i));
  }
  Mat6<Scalar> c = Mat6<Scalar>::Zero();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Scalar scale = d(i) * d(j);
      if (abs(p(i, j) - p(j, i)) > tol * scale) {
        return R::failure(Status::kInvalidArgument, "covariance: must be symmetric");
      }
      if (scale == Scalar(0)) continue;  // p(i, j) = 0 here (checked just above)
      c(i, j) = (p(i, j) + p(j, i)) / (Scalar(2) * scale);
    }
  }
  const Eigen::SelfAdjointEigenSolver<Mat6<Scalar>> eig(c);
  if (eig.info() != Eigen::Success) return R::failure(Status::kInvalidArgument, kCovarianceNotPsd);
  const Vec6<Scalar> lambda = eig.eigenvalues();
  if (!(lambda(0) >= -tol * (lambda(5) > Scalar(1) ? lambda(5) : Scalar(1)))) {
    return R::failure(Status::kInvalidArgument, kCovarianceNotPsd);
  }
  Vec6<Scalar> root;
  for (int i = 0; i < 6; ++i) root(i) = lambda(i) > Scalar(0) ? sqrt(lambda(i)) : Scalar(0);
  return R::success(d.asDiagonal() * eig.eigenvectors() * root.asDiagonal());
}

/// Most coast pieces whose mid-point cosine and sine are tabulated (beyond: computed per piece).
inline constexpr int kMaxTabulatedPieces = 256;
/// Most pieces the window is cut into for the Taylor bound (a speed setting only).
inline constexpr double kMaxCoastPieces = 1024;

/// The window cut into equal pieces for the Taylor bound: at most pi/16 of phase (the certified
/// scan's own step), and short enough that the bound's remainder A H^2 / 2 is at most hbr / 2 for
/// the mean path's amplitude A (file comment of cw/monte_carlo.hpp). Only the speed depends on
/// the piece count; each sample's bound uses its own amplitude.
template <typename Scalar>
struct CoastPieces {
  Scalar tau0 = Scalar(0), tau1 = Scalar(0), step = Scalar(0);
  long count = 0;
  Scalar cos_mid[kMaxTabulatedPieces] = {};
  Scalar sin_mid[kMaxTabulatedPieces] = {};
};

template <typename Scalar>
CoastPieces<Scalar> coast_pieces(Scalar tau0, Scalar tau1, Scalar amplitude, Scalar hbr) noexcept {
  using std::ceil;
  using std::cos;
  using std::sin;
  using std::sqrt;
  CoastPieces<Scalar> pc;
  pc.tau0 = tau0;
  pc.tau1 = tau1;
  Scalar width = Scalar(kPi / 16);
  if (amplitude > Scalar(0) && hbr > Scalar(0)) {
    const Scalar h = Scalar(2) * sqrt(hbr / amplitude);  // A (h/2)^2 / 2 = hbr / 2
    if (h < width) width = h;
  }
  const Scalar wanted = ceil((tau1 - tau0) / width);
  const Scalar least = ceil((tau1 - tau0) / Scalar(kPi / 16));
  const Scalar capped = wanted < Scalar(kMaxCoastPieces) ? wanted : Scalar(kMaxCoastPieces);
  const Scalar pieces = capped > least ? capped : least;
  pc.count = pieces < Scalar(1) ? 1L : static_cast<long>(pieces);
  pc.step = (tau1 - tau0) / static_cast<Scalar>(pc.count);
  for (long i = 0; i < pc.count && i < kMaxTabulatedPieces; ++i) {
    const Scalar mid = tau0 + (static_cast<Scalar>(i) + Scalar(0.5)) * pc.step;
    pc.cos_mid[i] = cos(mid);
    pc.sin_mid[i] = sin(mid);
  }
  return pc;
}

/// True when the coast piece centred on phase `mid` (half-width `half`) certainly stays farther
/// than hbr from the origin. Taylor bound about the centre (cw/monte_carlo.hpp, "Hit decision"):
/// |r(mid + s)| >= min_{|s| <= half} |r + r' s| - A half^2 / 2,  A = sqrt(|a|^2 + |b|^2) >= |r''|.
template <typename Scalar>
bool piece_certainly_clear(const HarmonicArc<Scalar>& h, Scalar mid, Scalar c, Scalar s, Scalar half,
                           Scalar hbr) noexcept {
  using std::sqrt;
  const Vec3<Scalar> osc = h.a * c + h.b * s;
  const Vec3<Scalar> r = h.p + h.q * mid + osc;
  const Vec3<Scalar> dr = h.q - h.a * s + h.b * c;
  const Scalar dd = dr.squaredNorm();
  Scalar t = dd > Scalar(0) ? -r.dot(dr) / dd : Scalar(0);
  t = t > half ? half : (t < -half ? -half : t);
  const Scalar dist = (r + dr * t).norm();
  const Scalar amp = sqrt(h.a.squaredNorm() + h.b.squaredNorm());
  // Rounding of r and r' (a few operations on terms bounded by the L1 sizes below).
  const Scalar size = h.p.template lpNorm<1>() + h.q.template lpNorm<1>() * std::abs(mid) +
                      h.a.template lpNorm<1>() + h.b.template lpNorm<1>() +
                      dr.template lpNorm<1>() * half;
  const Scalar margin = Scalar(16) * std::numeric_limits<Scalar>::epsilon() * size;
  return dist - amp * half * half / Scalar(2) - margin > hbr;
}

/// A >= |r''(tau)| on the Schweighart-Sedwick arc (cw/detail/ss_collision_impl.hpp): in plane
/// |a cos + b sin| <= sqrt(|a|^2 + |b|^2), and |z''| <= rho^2 A_z, A_z = sqrt(za^2 + zb^2).
template <typename Scalar>
Scalar curvature_bound(const SsHarmonicArc<Scalar>& h) noexcept {
  using std::sqrt;
  const Scalar rho2 = h.rho * h.rho;
  return sqrt(h.plane.a.squaredNorm() + h.plane.b.squaredNorm() +
              rho2 * rho2 * (h.za * h.za + h.zb * h.zb));
}

/// piece_certainly_clear on the Schweighart-Sedwick arc: the same tangent bound, with z and z'
/// at the cross-track phase rho mid and A the bound of curvature_bound. The margin adds the
/// rounding of the separately formed phase rho mid (eps |rho mid| on the phase, times z's and
/// z''s amplitudes).
template <typename Scalar>
bool piece_certainly_clear(const SsHarmonicArc<Scalar>& h, Scalar mid, Scalar c, Scalar s,
                           Scalar half, Scalar hbr) noexcept {
  using std::abs;
  using std::cos;
  using std::sin;
  const HarmonicArc<Scalar>& p = h.plane;
  const Scalar pz = h.rho * mid;
  const Scalar cz = cos(pz), sz = sin(pz);
  Vec3<Scalar> r = p.p + p.q * mid + p.a * c + p.b * s;
  Vec3<Scalar> dr = p.q - p.a * s + p.b * c;
  r(2) = h.za * cz + h.zb * sz;
  dr(2) = h.rho * (h.zb * cz - h.za * sz);
  const Scalar dd = dr.squaredNorm();
  Scalar t = dd > Scalar(0) ? -r.dot(dr) / dd : Scalar(0);
  t = t > half ? half : (t < -half ? -half : t);
  const Scalar dist = (r + dr * t).norm();
  const Scalar amp = curvature_bound(h);
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar z_size = abs(h.za) + abs(h.zb);
  const Scalar size = p.p.template lpNorm<1>() + p.q.template lpNorm<1>() * abs(mid) +
                      p.a.template lpNorm<1>() + p.b.template lpNorm<1>() + z_size +
                      dr.template lpNorm<1>() * half;
  const Scalar phase = Scalar(4) * eps * abs(pz) * z_size * (Scalar(1) + abs(h.rho) * half);
  const Scalar margin = Scalar(16) * eps * size + phase;
  return dist - amp * half * half / Scalar(2) - margin > hbr;
}

/// Hit decision on a coast arc (HarmonicArc for CW, SsHarmonicArc for Schweighart-Sedwick, in
/// the pieces' phase): does min |r| over the pieces' window reach hbr? Each piece is first tested
/// by the Taylor bound; a piece it cannot clear gets the certified minimum of cw/collision.hpp
/// (range_extremum). Stops at the first hit. No heap.
template <class Arc, typename Scalar>
bool coast_hit(const Arc& h, const CoastPieces<Scalar>& pc, Scalar hbr) noexcept {
  using std::cos;
  using std::sin;
  const Scalar half = pc.step / Scalar(2);
  // The bound's reach, widened by a few ulp: the last piece ends at tau1, not at lo + step.
  const Scalar reach = half * (Scalar(1) + Scalar(8) * std::numeric_limits<Scalar>::epsilon());
  for (long i = 0; i < pc.count; ++i) {
    const Scalar lo = pc.tau0 + static_cast<Scalar>(i) * pc.step;
    const Scalar hi = i + 1 == pc.count ? pc.tau1 : lo + pc.step;
    const Scalar mid = lo + half;
    const bool tab = i < kMaxTabulatedPieces;
    const Scalar c = tab ? pc.cos_mid[i] : cos(mid), s = tab ? pc.sin_mid[i] : sin(mid);
    if (piece_certainly_clear(h, mid, c, s, reach, hbr)) continue;
    if (range_extremum(h, lo, hi, false).f <= hbr * hbr) return true;
  }
  return false;
}

}  // namespace detail
}  // namespace cw
