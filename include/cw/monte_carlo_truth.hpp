#pragma once
/// @file monte_carlo_truth.hpp
/// Nonlinear truth of a Monte Carlo subsample: the samples of a linearized Monte Carlo
/// (cw/monte_carlo.hpp; any encounter type with monte_carlo_sample and monte_carlo_hit) flown again
/// through the two-body CVODE model of cw/reference_encounter.hpp, to count how many hit decisions
/// the linearization flips.
///
/// Frame: a sample is the relative state of object 2 in object 1's RSW (x radial, y along-track,
/// z orbit normal) at t = 0 with the velocity relative to the rotating frame, [x, y, z, vx, vy, vz]
/// (km, km/s): the CW / Yamanaka-Ankersen state. Object 1 ("the chief") is given by its inertial
/// state at t = 0 (km, km/s, any inertial frame centred on the attracting body). Time: s, t = 0 at
/// the states' epoch; the window must contain t = 0 (integrate_encounter's rule).
///
/// Map to the truth (the inverse of the CDM -> CW map of cwpy.monte_carlo.conjunction_cw_state):
///   r2 = r1 + Q rho,   v2 = v1 + Q (rho' + omega x rho),   omega = (0, 0, |r1 x v1| / |r1|^2),
/// Q = [R S W] of the chief. Object 1 stays at its mean: the truth isolates the error of the
/// relative-motion model (the part of a two-body Monte Carlo that samples object 1 as well enters
/// at second order, |delta r1| / |r1|).
///
/// Retry. CVODE at the default tolerances occasionally stops on one sample ("CVODE call failed"; a
/// 1-ulp change of the state can trigger or avoid it, Alfano case 7, 1 sample in 1000): such a
/// sample is flown again with BDF, then with Adams at 10x the relative tolerance, and counted in
/// TruthSample::retried; only a sample failing all three fails the call.
///
/// Decision. The truth hit is the two-body minimum range over the window (CVODE's range-rate
/// roots, and the window's ends) <= hbr; the linear hit is the encounter's own decision. Each sample
/// is independent of the others: results are bit-identical for any thread count.
///
/// Compiled: needs target cw::reference (SUNDIALS). No function throws.

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "cw/monte_carlo.hpp"
#include "cw/parallel.hpp"
#include "cw/reference_encounter.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw::reference {

/// Object 2's inertial state from the chief's inertial state and the RSW relative state `rel`
/// (rotating-frame velocity), by the map of the file comment.
inline Vec6<double> deputy_inertial(const Vec6<double>& chief, const Vec6<double>& rel) noexcept {
  const Vec3<double> r = chief.head<3>(), v = chief.tail<3>();
  const Vec3<double> h = r.cross(v);
  const Vec3<double> e_r = r.normalized(), e_w = h.normalized();
  const Vec3<double> e_s = e_w.cross(e_r);
  Mat3<double> q;
  q.col(0) = e_r;
  q.col(1) = e_s;
  q.col(2) = e_w;
  const double omega = h.norm() / r.squaredNorm();
  const Vec3<double> rho = rel.head<3>();
  const Vec3<double> rho_dot = rel.tail<3>() + Vec3<double>(-omega * rho.y(), omega * rho.x(), 0.0);
  Vec6<double> out;
  out << r + q * rho, v + q * rho_dot;
  return out;
}

/// One sample of the subsample: the linear decision and the truth's minimum range.
struct TruthSample {
  bool linear_hit = false;
  double truth_miss = 0.0;  ///< two-body minimum range over the window (km)
  double truth_time = 0.0;  ///< where it is reached (s)
  bool retried = false;     ///< flown with the fallback options (file comment, "Retry")
};

/// The truth of one sample with the retries of the file comment.
inline Result<Encounter> fly_truth(const Vec6<double>& chief, const Vec6<double>& deputy, double t0,
                                   double t1, const EncounterOptions& options,
                                   bool& retried) noexcept {
  retried = false;
  Result<Encounter> r = integrate_encounter(chief, deputy, nullptr, t0, t1, options);
  if (r || r.status != Status::kIntegratorFailure) return r;
  retried = true;
  EncounterOptions bdf = options;
  bdf.method = Method::kBdf;
  r = integrate_encounter(chief, deputy, nullptr, t0, t1, bdf);
  if (r || r.status != Status::kIntegratorFailure) return r;
  EncounterOptions loose = options;
  loose.tol.rtol = options.tol.rtol * 10.0;
  return integrate_encounter(chief, deputy, nullptr, t0, t1, loose);
}

/// Samples [first, first + count) of `seed` of `enc`, each flown in the truth from `chief` over the
/// window [t0, t1] (must contain 0) into out[0 .. count). `threads` as cw::parallel_for. Fails with
/// the first failing sample's message (kInvalidArgument from integrate_encounter, or
/// kIntegratorFailure), or kCancelled.
template <typename MonteCarloEncounterT>
Error monte_carlo_truth(const MonteCarloEncounterT& enc, const Vec6<double>& chief, double t0,
                        double t1, std::uint64_t seed, std::uint64_t first, std::size_t count,
                        TruthSample* out, unsigned threads = 1,
                        const EncounterOptions& options = EncounterOptions{},
                        Cancellation* cancel = nullptr) {
  if (!(t0 <= 0.0 && 0.0 <= t1)) {
    return {Status::kInvalidArgument, "window: the truth subsample needs a window containing t = 0 "
                                      "(the epoch of the states)"};
  }
  // The first failure in index order (deterministic whatever the thread split).
  std::atomic<std::size_t> failed{count};
  const int flags = parallel_for(count, threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const Vec6<double> x = monte_carlo_sample(enc, seed, first + i);
      out[i].linear_hit = monte_carlo_hit(enc, x);
      const Result<Encounter> r = fly_truth(chief, deputy_inertial(chief, x), t0, t1, options,
                                            out[i].retried);
      if (!r) {
        std::size_t seen = failed.load();
        while (i < seen && !failed.compare_exchange_weak(seen, i)) {
        }
        return 1;
      }
      out[i].truth_miss = r.value.nominal.miss;
      out[i].truth_time = r.value.nominal.time;
    }
    return 0;
  }, cancel, 1);
  if (cancel != nullptr && cancel->cancelled()) {
    return {Status::kCancelled, "monte_carlo_truth: cancelled"};
  }
  if (flags != 0) {
    const std::size_t i = failed.load();
    bool retried = false;
    const Result<Encounter> r = fly_truth(
        chief, deputy_inertial(chief, monte_carlo_sample(enc, seed, first + i)), t0, t1, options,
        retried);
    return {r.status, r.message};
  }
  return {};
}

}  // namespace cw::reference
