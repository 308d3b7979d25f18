#pragma once
/// @file pc_dilution.hpp
/// The maximum short-encounter Pc over a scaling of the covariance ("dilution", Alfano 2005).
///
/// Frame: any Cartesian frame shared by the inputs (as collision_probability.hpp). Relative state
/// of the secondary with respect to the primary. Units: km, km/s, km^2 (covariance), km (hard-body
/// radius); any consistent length unit works for the 2D function.
///
/// An operator who does not trust the covariance asks for the worst case over its size. With the
/// encounter-plane covariance scaled, C2 -> k C2 (k > 0, the sigmas by sqrt k), Pc(k) of (F) in
/// collision_probability.hpp tends to 0 for k -> infinity (the density spreads out) and, when the
/// miss lies outside the hard-body disk, also for k -> 0 (the density concentrates on the miss).
/// Between lies the maximum (S. Alfano, "Relating position uncertainty to maximum conjunction
/// probability", J. Astronaut. Sci. 53(2), 2005). Writing q(p)^2 = p^T C2^-1 p,
///     d ln Pc / dk = (<q^2>_k / (2k) - 1) / k,                                            (D)
/// <q^2>_k the mean of q^2 over the disk weighted by the scaled density, so the maximum k* is a
/// root of <q^2>_k = 2k and lies in [q_lo^2 / 2, q_hi^2 / 2], q_lo, q_hi the least and largest
/// Mahalanobis distance of the disk: q_lo >= d - R / s_y, q_hi <= d + R / s_y (triangle inequality,
/// d = q(m), s_y the minor sigma). For R small against the sigmas this is the classic
///     k* = d^2 / 2,   Pc_max = R^2 / (e d^2 sqrt(det C2)).                                 (A)
/// The bracket in ln k is sampled (33 points) and the best sample's neighbourhood refined by
/// Brent's minimizer of -ln Pc (detail/minimize.hpp); the maximum is flat, so its value is as
/// accurate as (F) itself. The nominal covariance is "diluted" when k* < 1: shrinking it (more
/// confidence in the orbits) would raise the Pc, so a small nominal Pc then says little. A miss
/// inside the disk (|m| <= R) has Pc -> 1 as k -> 0: pc_max = 1, scale = 0, diluted.

#include <cmath>
#include <limits>

#include "cw/collision_probability.hpp"
#include "cw/detail/minimize.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// The dilution maximum: the largest Pc over covariance scalings, the scale factor k* on the
/// covariance (variances; sigmas scale by sqrt k*) that attains it, and whether k* < 1.
template <typename Scalar>
struct PcDilution {
  Scalar pc_max = Scalar(0);
  Scalar scale = Scalar(0);
  bool diluted = false;
};

/// Maximum over k > 0 of the 2D Pc (F) with the covariance k cov: miss and 2x2 covariance in any
/// orthonormal basis of the encounter plane, hard-body radius hbr > 0, Foster's or Chan's Pc.
template <typename Scalar>
Result<PcDilution<Scalar>> pc_dilution_2d(const Vec2<Scalar>& miss, const Mat2<Scalar>& cov,
                                          Scalar hbr, PcMethod method = PcMethod::kFoster) noexcept {
  using R = Result<PcDilution<Scalar>>;
  const Error e = detail::check_2d(miss, cov, hbr);
  if (!e.ok()) return R::failure(e.status, e.message);
  const detail::PrincipalMiss<Scalar> p = detail::principal_miss(miss, cov);
  if (!(p.sy > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "cov: encounter-plane covariance must be positive definite");
  }
  PcDilution<Scalar> out;
  if (miss.norm() <= hbr) {
    out.pc_max = Scalar(1);
    out.diluted = true;
    return R::success(out);
  }
  const auto pc_at = [&](Scalar ln_k) noexcept {
    const Scalar k = std::exp(ln_k);
    return collision_probability_2d<Scalar>(miss, Mat2<Scalar>(k * cov), hbr, method).value;
  };
  const Scalar d = std::hypot(p.xm / p.sx, p.ym / p.sy);
  const Scalar reach = hbr / p.sy;
  const Scalar k_hi = (d + reach) * (d + reach) / Scalar(2);
  const Scalar ln_hi = std::log(k_hi) + Scalar(1);
  // q_lo may be 0 (a disk reaching the minor axis); 40 e-folds below k_hi the density on the
  // disk is already negligible against its value at k_hi.
  const Scalar q_lo = d - reach;
  const Scalar ln_lo = q_lo > Scalar(0)
                           ? std::max(std::log(q_lo * q_lo / Scalar(2)) - Scalar(1), ln_hi - Scalar(40))
                           : ln_hi - Scalar(40);
  constexpr int kSamples = 33;
  const Scalar step = (ln_hi - ln_lo) / Scalar(kSamples - 1);
  int best = 0;
  Scalar best_pc = Scalar(-1);
  for (int i = 0; i < kSamples; ++i) {
    const Scalar pc = pc_at(ln_lo + step * Scalar(i));
    if (pc > best_pc) {
      best_pc = pc;
      best = i;
    }
  }
  if (!(best_pc > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "miss: Pc underflows at every covariance scale (miss too large)");
  }
  const Scalar a = ln_lo + step * Scalar(best > 0 ? best - 1 : 0);
  const Scalar b = ln_lo + step * Scalar(best < kSamples - 1 ? best + 1 : kSamples - 1);
  const auto neg_log_pc = [&](Scalar u) noexcept {
    const Scalar pc = pc_at(u);
    return pc > Scalar(0) ? -std::log(pc) : std::numeric_limits<Scalar>::infinity();
  };
  const detail::MinimizeResult<Scalar> m = detail::brent_minimize(neg_log_pc, a, b, Scalar(0));
  const Scalar ln_k = m.fx <= -std::log(best_pc) ? m.x : ln_lo + step * Scalar(best);
  out.scale = std::exp(ln_k);
  out.pc_max = std::max(best_pc, pc_at(ln_k));
  out.diluted = out.scale < Scalar(1);
  return R::success(out);
}

/// Dilution maximum of a short encounter: relative position r (km) and velocity v (km/s) at TCA,
/// combined 3x3 position covariance cov (km^2), combined hard-body radius hbr (km).
template <typename Scalar>
Result<PcDilution<Scalar>> pc_dilution(const Vec3<Scalar>& r, const Vec3<Scalar>& v,
                                       const Mat3<Scalar>& cov, Scalar hbr,
                                       PcMethod method = PcMethod::kFoster) noexcept {
  const Result<EncounterPlane<Scalar>> ep = encounter_plane(r, v, cov);
  if (!ep.ok()) return Result<PcDilution<Scalar>>::failure(ep.status, ep.message);
  return pc_dilution_2d(ep.value.miss, ep.value.cov, hbr, method);
}

}  // namespace cw
