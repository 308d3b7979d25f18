#pragma once
/// @file detail/kepler_impl.hpp
/// Internals of cw/kepler.hpp: angle reduction and the safeguarded Newton solution of Kepler's
/// equation on the reduced mean anomaly (see the public header for the method and its accuracy).

#include <cmath>
#include <limits>

#include "cw/constants.hpp"
#include "cw/detail/trig.hpp"
#include "cw/status.hpp"

namespace cw {

namespace detail {

/// x = 2 pi k + r with |r| <= pi; returns r and writes 2 pi k to `turns`.
template <typename Scalar>
Scalar reduce_angle(Scalar x, Scalar* turns) noexcept {
  const Scalar two_pi = Scalar(2 * kPi);
  const Scalar r = std::remainder(x, two_pi);
  *turns = x - r;  // k fl(2 pi): the revolutions, added back unchanged after the reduced map
  return r;
}

/// M = E - e sin E for |E| <= pi, as (1 - e) E + e (E - sin E): no cancellation as E -> 0.
template <typename Scalar>
Scalar mean_from_eccentric_reduced(Scalar ecc_anomaly, Scalar e) noexcept {
  return (Scalar(1) - e) * ecc_anomaly + e * x_minus_sin(ecc_anomaly);
}

/// Root E of E - e sin E = M for |M| <= pi, e in [0, 1) (see the file comment).
template <typename Scalar>
Scalar solve_kepler_reduced(Scalar mean_anomaly, Scalar e) noexcept {
  using std::abs;
  const Scalar m = abs(mean_anomaly);
  if (m == Scalar(0) || e == Scalar(0)) return mean_anomaly;
  const Scalar pi = Scalar(kPi);
  Scalar lo = m;
  Scalar hi = m + e < pi ? m + e : pi;
  // Starter (Danby 1987, E0 = M + 0.85 e for M in [0, pi]) clamped to the bracket.
  Scalar ecc = m + Scalar(0.85) * e;
  if (ecc > hi) ecc = hi;
  for (int iter = 0; iter < 100; ++iter) {
    const Scalar f = mean_from_eccentric_reduced(ecc, e) - m;
    if (f == Scalar(0)) break;
    if (f > Scalar(0)) {
      hi = ecc;
    } else {
      lo = ecc;
    }
    const Scalar fp = (Scalar(1) - e) + e * one_minus_cos(ecc);
    Scalar next = ecc - f / fp;
    if (!(next > lo && next < hi)) next = lo + (hi - lo) / Scalar(2);  // bisection fallback
    if (next == ecc || next == lo || next == hi) {
      ecc = next;
      break;
    }
    const Scalar step = abs(next - ecc);
    ecc = next;
    // Newton converges quadratically: once the step is at the rounding level, the next one is 0.
    if (step <= Scalar(4) * std::numeric_limits<Scalar>::epsilon() * ecc) {
      const Scalar f2 = mean_from_eccentric_reduced(ecc, e) - m;
      ecc -= f2 / ((Scalar(1) - e) + e * one_minus_cos(ecc));
      break;
    }
  }
  return mean_anomaly < Scalar(0) ? -ecc : ecc;
}

template <typename Scalar>
Scalar eccentric_from_mean(Scalar mean_anomaly, Scalar e) noexcept {
  Scalar turns;
  const Scalar r = reduce_angle(mean_anomaly, &turns);
  return turns + solve_kepler_reduced(r, e);
}

template <typename Scalar>
Scalar mean_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  Scalar turns;
  const Scalar r = reduce_angle(ecc_anomaly, &turns);
  return turns + mean_from_eccentric_reduced(r, e);
}

/// nu = 2 atan2(sqrt(1 + e) sin(E / 2), sqrt(1 - e) cos(E / 2)), same revolution as E.
template <typename Scalar>
Scalar true_from_eccentric(Scalar ecc_anomaly, Scalar e) noexcept {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  Scalar turns;
  const Scalar r = reduce_angle(ecc_anomaly, &turns);
  const Scalar h = r / Scalar(2);
  return turns + Scalar(2) * atan2(sqrt(Scalar(1) + e) * sin(h), sqrt(Scalar(1) - e) * cos(h));
}

/// E = 2 atan2(sqrt(1 - e) sin(nu / 2), sqrt(1 + e) cos(nu / 2)), same revolution as nu.
template <typename Scalar>
Scalar eccentric_from_true(Scalar true_anomaly, Scalar e) noexcept {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  Scalar turns;
  const Scalar r = reduce_angle(true_anomaly, &turns);
  const Scalar h = r / Scalar(2);
  return turns + Scalar(2) * atan2(sqrt(Scalar(1) - e) * sin(h), sqrt(Scalar(1) + e) * cos(h));
}

template <typename Scalar>
Scalar true_anomaly_at(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  const Scalar m0 = mean_from_eccentric(eccentric_from_true(nu0, e), e);
  return true_from_eccentric(eccentric_from_mean(m0 + n * t, e), e);
}

template <typename Scalar>
Error check_angle(Scalar x, const char* message) noexcept {
  if (!std::isfinite(x)) return {Status::kInvalidArgument, message};
  return {};
}

template <typename Scalar>
Result<Scalar> checked(Error e, Scalar value) noexcept {
  if (!e.ok()) return Result<Scalar>::failure(e.status, e.message);
  return Result<Scalar>::success(value);
}

}  // namespace detail

}  // namespace cw
