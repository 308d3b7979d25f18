#pragma once
/// @file monte_carlo_eccentric.hpp
/// Monte Carlo probability of collision about an eccentric chief: the samples of cw/monte_carlo.hpp
/// (same Philox keying, same x0 + F z draw: a seed gives the same initial states in both) flown
/// with the Yamanaka-Ankersen state-transition matrix (cw/yamanaka_ankersen.hpp) instead of CW, and
/// a hit when the minimum range over the window is at most the hard-body radius.
///
/// Frame: RSW of the chief (x radial, y along-track, z orbit normal), rotating with its true anomaly;
/// state [x, y, z, vx, vy, vz] at t = 0 (velocity relative to the rotating frame), where the chief's
/// true anomaly is nu0. Units: km, s, km/s, rad/s; covariance km^2, km^2/s, km^2/s^2; hbr km.
/// Chief: mean motion n (rad/s), eccentricity e in [0, 1), true anomaly nu0 (rad).
///
/// Hit decision (branch and bound, certified except at the resolution floor). The window is cut
/// into pieces of at most kEccentricPiecePhase of mean anomaly; the STM at each piece's centre is
/// tabulated once. On a piece [m - H, m + H] with state (p, v) at m, the relative acceleration
/// (the linearized equations of cw/yamanaka_ankersen.hpp)
///   a = -2 omega x v - omega' x p - omega x (omega x p) + (mu / r^3) diag(2, -1, -1) p
/// is bounded by |a| <= K1 |p| + K2 |v|, K1 = omega^2 + 2 mu / r^3 + |omega'|, K2 = 2 omega, with
/// omega, mu / r^3 and |omega'| <= 2 omega |r'| / r at their largest over the piece (at its point
/// nearest perigee: both ends, or perigee itself when the piece contains it). Gronwall on the
/// scaled state Y = (p, v / omega) gives |Y(m + s)| <= |Y(m)| exp(L |s|), L = omega + K1 / omega +
/// K2, so |a| <= A = sqrt(2) max(K1, K2 omega) |Y(m)| exp(L H) on the piece, and Taylor's theorem
///   |p(m + s)| >= min_{|s| <= H} |p + v s| - A H^2 / 2.
/// A piece whose bound (less a rounding margin) is above hbr is cleared; a centre with |p| <= hbr
/// is a hit (a point of the path); otherwise the piece is halved (the STM at the new centres
/// computed directly), down to a half-width of kEccentricMinHalfWidth: there the decision is the
/// linear segment's minimum against hbr (error at most A H^2 / 2, below 1e-12 km for the
/// encounters here). So the decision is the exact continuous minimum's except for paths whose
/// minimum is within that floor of hbr.
///
/// Window rule: the mean path's range sampled at kEccentricWindowSamples points must not be least
/// at an end of the window, unless it varies by at most hbr over the window (a mean at rest
/// relative to the other object: the whole window is the encounter, Alfano 2009 cases 11 and 12).
///
/// Work: the per-sample path allocates nothing (the tables are built once, with the encounter).

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "cw/kepler.hpp"
#include "cw/monte_carlo.hpp"
#include "cw/parallel.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace cw {

/// Largest mean-anomaly span of a first-level piece (rad).
inline constexpr double kEccentricPiecePhase = 0.05;
/// Most first-level pieces (a window of more than 2^14 x 0.05 rad = 130 orbits is refused).
inline constexpr long kEccentricMaxPieces = 1L << 14;
/// Half-width (s) at which the bisection stops and decides by the linear segment.
inline constexpr double kEccentricMinHalfWidth = 1e-4;
/// Points of the mean path's sampled range in the window rule.
inline constexpr int kEccentricWindowSamples = 4096;

/// Bounds of the chief's motion over one piece (file comment, "Hit decision").
template <typename Scalar>
struct EccentricPieceBound {
  Scalar omega = Scalar(0);  ///< largest angular rate of the chief (rad/s)
  Scalar k1 = Scalar(0);     ///< bound on the position coefficient of |a| (1/s^2)
  Scalar k2 = Scalar(0);     ///< bound on the velocity coefficient of |a| (1/s)
  Scalar lipschitz = Scalar(0);  ///< L of the scaled state (1/s)
};

/// A validated eccentric-chief Monte Carlo encounter.
template <typename Scalar>
struct EccentricMonteCarloEncounter {
  /// The draw: x0 and the covariance factor in the fields monte_carlo_sample reads (the coast
  /// fields are unused).
  MonteCarloEncounter<Scalar> draw;
  Scalar t0 = Scalar(0), t1 = Scalar(0);  ///< window (s)
  Scalar n = Scalar(0), e = Scalar(0), nu0 = Scalar(0);  ///< chief
  Scalar hbr = Scalar(0);
  Scalar half = Scalar(0);  ///< first-level half-width (s)
  std::vector<Mat6<Scalar>> phi;  ///< STM at each piece's centre
  std::vector<EccentricPieceBound<Scalar>> bound;
};

namespace detail {

/// The chief's bounds over [ta, tb] (file comment). Scaled forms: with q = 1 - e^2 and
/// rho = 1 + e cos nu, omega = n rho^2 / q^1.5, mu / r^3 = n^2 rho^3 / q^3, |r' / r| <= e n rho / q^1.5.
template <typename Scalar>
EccentricPieceBound<Scalar> eccentric_piece_bound(Scalar n, Scalar e, Scalar nu0, Scalar m0,
                                                  Scalar ta, Scalar tb) noexcept {
  using std::ceil;
  using std::cos;
  using std::floor;
  using std::sqrt;
  const Scalar two_pi = Scalar(2 * kPi);
  const Scalar ma = m0 + n * ta, mb = m0 + n * tb;
  Scalar rho;
  if (floor(mb / two_pi) >= ceil(ma / two_pi)) {
    rho = Scalar(1) + e;  // perigee inside the piece
  } else {
    const Scalar ra = Scalar(1) + e * cos(true_anomaly_at(n, e, nu0, ta));
    const Scalar rb = Scalar(1) + e * cos(true_anomaly_at(n, e, nu0, tb));
    rho = ra > rb ? ra : rb;
  }
  const Scalar q = (Scalar(1) - e) * (Scalar(1) + e);
  const Scalar q15 = q * sqrt(q);
  EccentricPieceBound<Scalar> b;
  b.omega = n * rho * rho / q15;
  const Scalar mu_r3 = n * n * rho * rho * rho / (q15 * q15);
  const Scalar omega_dot = Scalar(2) * b.omega * e * n * rho / q15;
  b.k1 = b.omega * b.omega + Scalar(2) * mu_r3 + omega_dot;
  b.k2 = Scalar(2) * b.omega;
  b.lipschitz = b.omega + b.k1 / b.omega + b.k2;
  return b;
}

/// min over |s| <= h of |p + v s|.
template <typename Scalar>
Scalar segment_min(const Vec3<Scalar>& p, const Vec3<Scalar>& v, Scalar h) noexcept {
  const Scalar vv = v.squaredNorm();
  Scalar s = vv > Scalar(0) ? -p.dot(v) / vv : Scalar(0);
  if (s > h) s = h;
  if (s < -h) s = -h;
  return (p + v * s).norm();
}

/// Whether the path of initial state x reaches hbr on the piece of centre m, half-width h, whose
/// centre state is y (file comment). Depth-first bisection on a fixed stack.
template <typename Scalar>
bool eccentric_piece_hit(const EccentricMonteCarloEncounter<Scalar>& enc,
                         const EccentricPieceBound<Scalar>& b, const Vec6<Scalar>& x, Scalar m,
                         Scalar h, const Vec6<Scalar>& y) noexcept {
  using std::exp;
  using std::sqrt;
  struct Node {
    Scalar m, h;
    Vec6<Scalar> y;
  };
  constexpr int kDepth = 64;
  Node stack[kDepth];
  int top = 0;
  stack[top++] = Node{m, h, y};
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar growth = Scalar(std::sqrt(2.0)) * (b.k1 > b.k2 * b.omega ? b.k1 : b.k2 * b.omega);
  while (top > 0) {
    const Node node = stack[--top];
    const Vec3<Scalar> p = node.y.template head<3>(), v = node.y.template tail<3>();
    const Scalar range = p.norm();
    if (range <= enc.hbr) return true;
    const Scalar scaled = sqrt(p.squaredNorm() + v.squaredNorm() / (b.omega * b.omega));
    const Scalar accel = growth * scaled * exp(b.lipschitz * node.h);
    const Scalar seg = segment_min(p, v, node.h);
    const Scalar margin = Scalar(64) * eps * (range + v.norm() * node.h);
    if (seg - accel * node.h * node.h / Scalar(2) - margin > enc.hbr) continue;
    if (node.h <= Scalar(kEccentricMinHalfWidth) || top + 2 > kDepth) {
      if (seg <= enc.hbr) return true;
      continue;
    }
    const Scalar hh = node.h / Scalar(2);
    for (const Scalar c : {node.m + hh, node.m - hh}) {
      stack[top++] = Node{c, hh, ya_stm(enc.n, enc.e, enc.nu0, c) * x};
    }
  }
  return false;
}

}  // namespace detail

inline constexpr const char* kEccentricWindowMissesEncounter =
    "window: the mean trajectory's closest approach over [t0, t1] (Yamanaka-Ankersen) is at an end "
    "of the window; widen the window so that it contains the encounter";

/// Sets up the eccentric-chief encounter: mean state x0 (t = 0, chief true anomaly nu0),
/// covariance (6x6 symmetric PSD), window [t0, t1] (s), chief (n, e, nu0), hbr (km). Fails
/// (kInvalidArgument, message naming the parameter) on a bad chief, x0, window or covariance, hbr
/// not finite or < 0, a window of more than kEccentricMaxPieces pieces, or one that does not contain
/// the mean encounter (file comment, "Window rule").
template <typename Scalar>
Result<EccentricMonteCarloEncounter<Scalar>> eccentric_monte_carlo_encounter(
    const Vec6<Scalar>& x0, const Mat6<Scalar>& covariance, Scalar t0, Scalar t1,
    MeanMotion<Scalar> n, Scalar e, Scalar nu0, Scalar hbr) {
  using R = Result<EccentricMonteCarloEncounter<Scalar>>;
  using std::ceil;
  if (const Error err = check_eccentric_chief(n.value, e, nu0); !err.ok()) {
    return R::failure(err.status, err.message);
  }
  if (!x0.allFinite()) return R::failure(Status::kInvalidArgument, "x0: relative state must be finite");
  if (!(std::isfinite(hbr) && hbr >= Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "hbr: hard-body radius must be finite and >= 0 (km)");
  }
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 < t1)) {
    return R::failure(Status::kInvalidArgument, "window: must be finite with t0 < t1 (s)");
  }
  const Scalar pieces_real = ceil(n.value * (t1 - t0) / Scalar(kEccentricPiecePhase));
  if (!(pieces_real <= Scalar(kEccentricMaxPieces))) {
    return R::failure(Status::kInvalidArgument,
                      "window: longer than 2^14 x 0.05 rad of mean anomaly (130 orbits)");
  }
  const auto f = detail::psd_factor(covariance);
  if (!f) return R::failure(f.status, f.message);

  // Window rule on the mean path.
  Scalar least = Scalar(0), most = Scalar(0);
  int at = 0;
  for (int k = 0; k <= kEccentricWindowSamples; ++k) {
    const Scalar t = t0 + (t1 - t0) * Scalar(k) / Scalar(kEccentricWindowSamples);
    const Scalar r = (detail::ya_stm(n.value, e, nu0, t) * x0).template head<3>().norm();
    if (k == 0 || r < least) {
      least = r;
      at = k;
    }
    if (k == 0 || r > most) most = r;
  }
  if ((at == 0 || at == kEccentricWindowSamples) && !(most - least <= hbr)) {
    return R::failure(Status::kInvalidArgument, kEccentricWindowMissesEncounter);
  }

  EccentricMonteCarloEncounter<Scalar> enc;
  enc.draw.x0 = x0;
  enc.draw.factor = f.value;
  enc.t0 = t0;
  enc.t1 = t1;
  enc.n = n.value;
  enc.e = e;
  enc.nu0 = nu0;
  enc.hbr = hbr;
  const long count = pieces_real < Scalar(1) ? 1L : long(pieces_real);
  enc.half = (t1 - t0) / Scalar(2 * count);
  const Scalar m0 = detail::mean_from_eccentric(detail::eccentric_from_true(nu0, e), e);
  enc.phi.resize(std::size_t(count));
  enc.bound.resize(std::size_t(count));
  for (long k = 0; k < count; ++k) {
    const Scalar mid = t0 + enc.half * Scalar(2 * k + 1);
    enc.phi[std::size_t(k)] = detail::ya_stm(n.value, e, nu0, mid);
    enc.bound[std::size_t(k)] =
        detail::eccentric_piece_bound(n.value, e, nu0, m0, mid - enc.half, mid + enc.half);
  }
  return R::success(enc);
}

/// Initial state of sample `index` of `seed`: the same as cw::monte_carlo_sample of a CW encounter
/// with the same x0 and covariance.
template <typename Scalar>
Vec6<Scalar> monte_carlo_sample(const EccentricMonteCarloEncounter<Scalar>& enc, std::uint64_t seed,
                                std::uint64_t index) noexcept {
  return monte_carlo_sample(enc.draw, seed, index);
}

/// Whether the Yamanaka-Ankersen path from initial state x (t = 0) comes within hbr of the origin
/// over the window (file comment, "Hit decision").
template <typename Scalar>
bool monte_carlo_hit(const EccentricMonteCarloEncounter<Scalar>& enc, const Vec6<Scalar>& x) noexcept {
  for (std::size_t k = 0; k < enc.phi.size(); ++k) {
    const Scalar mid = enc.t0 + enc.half * Scalar(2 * k + 1);
    if (detail::eccentric_piece_hit(enc, enc.bound[k], x, mid, enc.half, Vec6<Scalar>(enc.phi[k] * x))) {
      return true;
    }
  }
  return false;
}

/// Hits among samples [first, first + count) of `seed` on `threads` threads (0: all cores); the
/// count does not depend on the split. kCancelled when `cancel` is set during the run.
template <typename Scalar>
Result<MonteCarloCount> monte_carlo_count(const EccentricMonteCarloEncounter<Scalar>& enc,
                                          std::uint64_t seed, std::uint64_t first,
                                          std::uint64_t count, unsigned threads = 1,
                                          Cancellation* cancel = nullptr) {
  using R = Result<MonteCarloCount>;
  std::atomic<std::uint64_t> hits{0};
  parallel_for(std::size_t(count), threads, [&](std::size_t b, std::size_t e) {
    std::uint64_t local = 0;
    for (std::size_t i = b; i < e; ++i) {
      local += monte_carlo_hit(enc, monte_carlo_sample(enc, seed, first + i)) ? 1u : 0u;
    }
    hits.fetch_add(local, std::memory_order_relaxed);
    return 0;
  }, cancel, 256);
  if (cancel != nullptr && cancel->cancelled()) {
    return R::failure(Status::kCancelled, "monte_carlo_count: cancelled");
  }
  return R::success(MonteCarloCount{hits.load(), count});
}

}  // namespace cw
