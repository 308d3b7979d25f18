#pragma once
/// @file monte_carlo.hpp
/// Monte Carlo probability of collision (Pc) of a CW or Schweighart-Sedwick encounter: exact per
/// sample, with no short-encounter assumption. Each sample is an initial relative state drawn from
/// N(x0, P); it is flown in closed form (CW, cw/stm.hpp, or SS; with a burn plan, cw/burn.hpp)
/// and it is a hit when its certified continuous minimum range over the window [t0, t1] is at
/// most the combined hard-body radius hbr (cw/collision.hpp). Pc = hits / samples, with its
/// Clopper-Pearson interval in cw/binomial_interval.hpp.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state order [x, y, z, vx, vy, vz]
/// at t = 0, the axis of the window. Units: km, s, km/s, rad/s; covariance km^2, km^2/s, km^2/s^2;
/// hbr km.
///
/// Random numbers. Sample i (a global index, 0 <= i < 2^64) of seed s uses the Philox4x32-10
/// blocks (cw/detail/philox.hpp) of counter (j, 0, i mod 2^32, i / 2^32), j = 0, 1, 2, under key
/// (s mod 2^32, s / 2^32); each block gives two N(0, 1) variates by Box-Muller, z = (z0..z5), and
/// the sample is x = x0 + F z with F F^T = P (detail::psd_factor: eigen decomposition of the
/// correlation matrix, so singular covariances are fine). The Box-Muller log, sin and cos are the
/// block kernel's own polynomials (detail/monte_carlo_simd.hpp: no libm, no fused multiply-add),
/// so a sample's state depends on (seed, i) alone, bit for bit, on every build and instruction-set
/// level: any split of [0, N) into chunks, threads or machines gives the same hits.
///
/// Hit decision (coast). In phase tau = n t the sample's path is the harmonic arc
/// r(tau) = p + q tau + a cos tau + b sin tau (cw/collision.hpp), |r''| <= A = sqrt(|a|^2 + |b|^2).
/// The window is cut into pieces of at most pi/16, and short enough that the mean path's A H^2 / 2
/// is at most hbr / 2 (H the half-width). Samples go through the block kernel kMcLanes at a time
/// (detail/monte_carlo_simd.hpp), three certified tests per piece, all rigorous up to an explicit
/// rounding margin (a few eps times the L1 size of the terms):
///  1. tangent bound about the centre m: |r(m + s)| >= min_{|s| <= H} |r(m) + r'(m) s| - A H^2 / 2
///     (closed form); above hbr, the piece is clear (the far pieces of nearly every sample);
///  2. otherwise one Newton step for the piece's closest point tau_n (sin, cos of tau_n - m by
///     their series): |r(tau_n)| <= hbr is a hit (a point of the path inside the sphere);
///  3. else convexity: with delta the farthest the piece reaches from tau_n, f = |r|^2 has
///     f''/2 >= mu = (|r'_n| - A delta)^2 - (|r_n| + |r'_n| delta + A delta^2 / 2) A on the piece,
///     so if mu > 0, min f >= |r_n|^2 - (r_n . r'_n)^2 / mu; above hbr^2, the piece is clear.
/// A piece some sample leaves undecided is cut into 4 sub-intervals and tested again. A sample
/// still undecided on some piece (its minimum within the bounds' slack of hbr, or a piece too
/// curved for test 3) gets the certified minimum of the collision engine on every piece
/// (detail::coast_hit: the tangent bound, then detail::range_extremum): none of 2.6e5 samples of
/// the bench's 0.5 km/s pass, 2e-4 of its 1 m/s one (double; 11 % of the fast pass in float, whose
/// margins are metres on 2000 km harmonic terms). The decision is that of the exact continuous
/// minimum (to rounding).
///
/// With burns the deviation of a sample from the mean is a coast (the CW equations are linear and
/// the thrust arcs do not depend on the state), so each sample is x0 + F z flown under the same
/// plan; its minimum comes from plan_extremum (coast pieces certified, thrust pieces sampled at
/// max_step and refined, cw/collision.hpp).
///
/// Under Schweighart-Sedwick (monte_carlo_encounter with a SchweighartSedwick model; docs/j2.md,
/// "One model argument"). The samples are the same draw (same seed, same bits: the draw does not
/// depend on the model). The coast arc is the SS two-frequency harmonic arc
/// (cw/detail/ss_collision_impl.hpp) in the phase tau = w t, w the SS in-plane frequency, and the
/// pieces are cut in that phase. The block kernel assumes one frequency, so every sample takes the
/// scalar certified decision (detail::coast_hit on the SS arc: the tangent bound with
/// A = sqrt(|a|^2 + |b|^2 + rho^4 A_z^2) >= |r''|, then the certified SS scan); with burns,
/// plan_extremum under the model. At J2 = 0 the SS arc is the CW arc to the bit, so the hit count
/// of a seed is the CW one.
///
/// Work: no heap anywhere in the per-sample path (fixed-size Eigen, the fixed-capacity plan, the
/// scan's fixed stack).

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/detail/monte_carlo_impl.hpp"
#include "cw/detail/monte_carlo_simd.hpp"
#include "cw/detail/philox.hpp"
#include "cw/parallel.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// A validated Monte Carlo encounter: everything a sample needs, computed once.
template <typename Scalar>
struct MonteCarloEncounter {
  Vec6<Scalar> x0 = Vec6<Scalar>::Zero();      ///< mean state at t = 0 (RSW, km, km/s)
  Mat6<Scalar> factor = Mat6<Scalar>::Zero();  ///< F, F F^T = covariance
  Scalar t0 = Scalar(0), t1 = Scalar(0);       ///< window (s)
  Scalar n = Scalar(0);                        ///< Keplerian mean motion (rad/s)
  /// The Schweighart-Sedwick dynamics; empty for CW of mean motion n.
  std::optional<SchweighartSedwick<Scalar>> model;
  Scalar hbr = Scalar(0);                      ///< combined hard-body radius (km)
  BurnPlan<Scalar> plan;                       ///< empty for a coast
  Scalar max_step = Scalar(1);                 ///< thrust-piece sampling step (s)
  detail::CoastPieces<Scalar> pieces;          ///< the coast window in phase (n t, or w t under SS)
};

inline constexpr const char* kWindowMissesEncounter =
    "window: the mean trajectory's closest approach over [t0, t1] is at an end of the window; "
    "widen the window so that it contains the encounter";

namespace detail {

/// The Keplerian mean motion of the model's reference orbit (rad/s): n for CW, the SS model's n
/// (the circular chief of the two-body truth, MonteCarloEncounter::n).
template <typename Scalar>
Scalar keplerian_mean_motion(MeanMotion<Scalar> n) noexcept {
  return n.value;
}
template <typename Scalar>
Scalar keplerian_mean_motion(const SchweighartSedwick<Scalar>& m) noexcept {
  return m.n;
}

/// The bound A >= |r''(tau)| (in phase) of the mean path that sizes the coast pieces.
template <typename Scalar>
Scalar coast_amplitude(const Vec6<Scalar>& x0, MeanMotion<Scalar> n) noexcept {
  using std::sqrt;
  const HarmonicArc<Scalar> h = harmonic_arc(x0, n.value);
  return sqrt(h.a.squaredNorm() + h.b.squaredNorm());
}
template <typename Scalar>
Scalar coast_amplitude(const Vec6<Scalar>& x0, const SchweighartSedwick<Scalar>& m) noexcept {
  return curvature_bound(ss_harmonic_arc(x0, m));
}

/// Stores an SS model in the encounter (a CW encounter keeps none).
template <typename Scalar>
void set_model(MonteCarloEncounter<Scalar>&, MeanMotion<Scalar>) noexcept {}
template <typename Scalar>
void set_model(MonteCarloEncounter<Scalar>& enc, const SchweighartSedwick<Scalar>& m) noexcept {
  enc.model = m;
}

}  // namespace detail

/// Sets up the Monte Carlo encounter of mean state x0 (t = 0), covariance P (6x6, symmetric
/// positive semi-definite), window [t0, t1] (s), relative-dynamics model (MeanMotion(n) for CW or
/// a SchweighartSedwick, cw/relative_model.hpp), hard-body radius hbr (km) and an optional burn
/// plan. Fails (kInvalidArgument, message naming the parameter) on a bad x0, model or window (as
/// closest_approach), a covariance that is not PSD (detail::psd_factor), hbr not finite or < 0, an
/// invalid plan, or a window whose mean closest approach is at one of its ends (the window does
/// not contain the encounter). Under SS the coast pieces are in the phase w t (w the SS in-plane
/// frequency) and every sample takes the scalar certified decision (file comment, "Under
/// Schweighart-Sedwick").
template <typename Scalar, std::size_t K = 16, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<MonteCarloEncounter<Scalar>> monte_carlo_encounter(
    const Vec6<Scalar>& x0, const Mat6<Scalar>& covariance, Scalar t0, Scalar t1,
    const Model& model, Scalar hbr, const BurnPlan<Scalar, K>& plan = BurnPlan<Scalar, K>{},
    Scalar max_step = Scalar(1)) noexcept {
  static_assert(K <= 16, "the encounter stores the plan in a BurnPlan of the default capacity");
  using R = Result<MonteCarloEncounter<Scalar>>;
  if (!(std::isfinite(hbr) && hbr >= Scalar(0))) {
    return R::failure(Status::kInvalidArgument, "hbr: hard-body radius must be finite and >= 0 (km)");
  }
  if (!(t0 < t1)) {
    return R::failure(Status::kInvalidArgument, "window: must be finite with t0 < t1 (s)");
  }
  const auto mean = plan.empty() ? closest_approach(x0, t0, t1, model)
                                 : closest_approach(x0, t0, t1, model, plan, max_step);
  if (!mean) return R::failure(mean.status, mean.message);
  if (!(mean.value.t > t0 && mean.value.t < t1)) {
    return R::failure(Status::kInvalidArgument, kWindowMissesEncounter);
  }
  const auto f = detail::psd_factor(covariance);
  if (!f) return R::failure(f.status, f.message);
  MonteCarloEncounter<Scalar> enc;
  enc.x0 = x0;
  enc.factor = f.value;
  enc.t0 = t0;
  enc.t1 = t1;
  enc.n = detail::keplerian_mean_motion(model);
  detail::set_model(enc, model);
  enc.hbr = hbr;
  for (const BurnArc<Scalar>& arc : plan) {
    if (const Error e = enc.plan.add(arc); !e.ok()) return R::failure(e.status, e.message);
  }
  enc.max_step = max_step;
  const Scalar w = in_plane_frequency(model);
  enc.pieces = detail::coast_pieces(w * t0, w * t1, detail::coast_amplitude(x0, model), hbr);
  return R::success(enc);
}

namespace detail {

/// The encounter's coast in the block kernel's plain arrays (detail/monte_carlo_simd.hpp).
template <typename Scalar>
CoastKernel<Scalar> coast_kernel(const MonteCarloEncounter<Scalar>& enc, std::uint64_t seed) noexcept {
  CoastKernel<Scalar> k{};
  for (int i = 0; i < 6; ++i) {
    k.x0[i] = enc.x0(i);
    for (int j = 0; j < 6; ++j) k.factor[6 * i + j] = enc.factor(i, j);
  }
  k.n = enc.n;
  k.hbr = enc.hbr;
  k.tau0 = enc.pieces.tau0;
  k.tau1 = enc.pieces.tau1;
  k.step = enc.pieces.step;
  k.count = enc.pieces.count;
  k.cos_mid = enc.pieces.cos_mid;
  k.sin_mid = enc.pieces.sin_mid;
  k.tabulated = enc.pieces.count < kMaxTabulatedPieces ? enc.pieces.count : kMaxTabulatedPieces;
  k.k0 = std::uint32_t(seed);
  k.k1 = std::uint32_t(seed >> 32);
  return k;
}

}  // namespace detail

/// Initial state of sample `index` of `seed` (file comment, "Random numbers"): the block kernel's
/// draw on one lane, so the same bits as every block and instruction set.
template <typename Scalar>
Vec6<Scalar> monte_carlo_sample(const MonteCarloEncounter<Scalar>& enc, std::uint64_t seed,
                                std::uint64_t index) noexcept {
  const detail::CoastKernel<Scalar> k = detail::coast_kernel(enc, seed);
  Scalar x[6][1];
  detail::mc_draw_lanes<void, Scalar, 1>(k, index, x);
  Vec6<Scalar> out;
  for (int i = 0; i < 6; ++i) out(i) = x[i][0];
  return out;
}

/// Whether the path from initial state x (t = 0) comes within hbr of the origin over the window:
/// the certified minimum range (file comment, "Hit decision"): the block kernel's screen on one
/// lane, and the certified scan where it is undecided.
template <typename Scalar>
bool monte_carlo_hit(const MonteCarloEncounter<Scalar>& enc, const Vec6<Scalar>& x) noexcept {
  if (enc.model) {
    if (enc.plan.empty()) {
      return detail::coast_hit(detail::ss_harmonic_arc(x, *enc.model), enc.pieces, enc.hbr);
    }
    const auto m = detail::plan_extremum_in(PlanExtremumKind::kMinRange, x, *enc.model, enc.plan,
                                            enc.t0, enc.t1, enc.max_step);
    return m.ok() && m.value.value <= enc.hbr;
  }
  if (enc.plan.empty()) {
    const detail::CoastKernel<Scalar> k = detail::coast_kernel(enc, 0u);
    Scalar lanes[6][1];
    for (int i = 0; i < 6; ++i) lanes[i][0] = x(i);
    detail::McArcs<Scalar, 1> h;
    detail::mc_arcs<void, Scalar, 1>(lanes, enc.n, h);
    std::uint8_t verdict[1];
    detail::mc_screen_lanes<void, Scalar, 1>(k, h, verdict);
    if (verdict[0] != detail::kMcUndecided) return verdict[0] == detail::kMcHit;
    return detail::coast_hit(harmonic_arc(x, enc.n), enc.pieces, enc.hbr);
  }
  const auto m = detail::plan_extremum(PlanExtremumKind::kMinRange, x, enc.n, enc.plan, enc.t0,
                                       enc.t1, enc.max_step);
  return m.ok() && m.value.value <= enc.hbr;
}

/// Hits among `samples` samples.
struct MonteCarloCount {
  std::uint64_t hits = 0;
  std::uint64_t samples = 0;
};

/// Samples between two cancellation checks (~0.2 ms of coast work).
inline constexpr std::size_t kMonteCarloGrain = 4096;

namespace detail {

/// A block kernel's entry (detail::mc_screen_chunk): certain hits of samples
/// [first, first + count), count <= kMcChunk, and the offsets of the undecided ones.
template <typename Scalar>
using McScreen = std::uint64_t (*)(const CoastKernel<Scalar>&, std::uint64_t, std::size_t,
                                   std::uint16_t*, std::size_t*) noexcept;

/// monte_carlo_count with the coast screened by `screen` (the header's kernel or a dispatched
/// one, cw::simd): every sample's verdict is the same whichever kernel screens it.
template <typename Scalar>
Result<MonteCarloCount> monte_carlo_count_with(const MonteCarloEncounter<Scalar>& enc,
                                               std::uint64_t seed, std::uint64_t first,
                                               std::uint64_t count, unsigned threads,
                                               Cancellation* cancel, McScreen<Scalar> screen) {
  using R = Result<MonteCarloCount>;
  std::atomic<std::uint64_t> hits{0};
  const CoastKernel<Scalar> kernel = coast_kernel(enc, seed);
  parallel_for(std::size_t(count), threads, [&](std::size_t b, std::size_t e) {
    std::uint64_t local = 0;
    if (!enc.plan.empty() || enc.model) {  // the scalar certified decision per sample
      for (std::size_t i = b; i < e; ++i) {
        local += monte_carlo_hit(enc, monte_carlo_sample(enc, seed, first + i)) ? 1u : 0u;
      }
    } else {
      std::uint16_t undecided[kMcChunk];
      for (std::size_t c = b; c < e; c += kMcChunk) {
        const std::size_t n = e - c < kMcChunk ? e - c : kMcChunk;
        std::size_t open = 0;
        local += screen(kernel, first + c, n, undecided, &open);
        for (std::size_t j = 0; j < open; ++j) {
          const Vec6<Scalar> x = monte_carlo_sample(enc, seed, first + c + undecided[j]);
          local += coast_hit(harmonic_arc(x, enc.n), enc.pieces, enc.hbr) ? 1u : 0u;
        }
      }
    }
    hits.fetch_add(local, std::memory_order_relaxed);
    return 0;
  }, cancel, kMonteCarloGrain);
  if (cancel != nullptr && cancel->cancelled()) {
    return R::failure(Status::kCancelled, "monte_carlo_count: cancelled");
  }
  return R::success(MonteCarloCount{hits.load(), count});
}

}  // namespace detail

/// Counts the hits of samples [first, first + count) of `seed` on `threads` threads (0: all
/// cores; cw/parallel.hpp). The count does not depend on the thread count (file comment). With
/// `cancel` the run stops early once it is set and reports kCancelled. This is the header's build
/// of the block kernel; cw::simd::monte_carlo_count (src/simd) runs the same kernel compiled for
/// the CPU's widest instruction set, with the same counts.
template <typename Scalar>
Result<MonteCarloCount> monte_carlo_count(const MonteCarloEncounter<Scalar>& enc, std::uint64_t seed,
                                          std::uint64_t first, std::uint64_t count,
                                          unsigned threads = 1, Cancellation* cancel = nullptr) {
  return detail::monte_carlo_count_with(enc, seed, first, count, threads, cancel,
                                        &detail::mc_screen_chunk<void, Scalar>);
}

}  // namespace cw
