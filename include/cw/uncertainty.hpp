#pragma once
/// @file uncertainty.hpp
/// Propagation of initial-state errors through the CW state-transition matrix.
///
/// Frame: RSW. State [r; v]. Units: km, km/s, s; covariances in km^2, km^2/s, km^2/s^2.
/// Argument order: the error bounds (state), the time, then MeanMotion(n).
/// Linear dynamics make both results exact (no linearization beyond CW itself).

#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Worst-case deviation of the full state at t from per-axis error bounds: sum over the initial
/// components of |Phi_ij| times the bound (homework sec. 5, eq. (38)). Bounds are half-widths >= 0.
template <typename Scalar>
Vec6<Scalar> worst_case_deviation(const Vec3<Scalar>& dr, const Vec3<Scalar>& dv, Scalar t,
                                  MeanMotion<Scalar> n) noexcept {
  Vec6<Scalar> bounds;
  bounds << dr.cwiseAbs(), dv.cwiseAbs();
  return stm(t, n).cwiseAbs() * bounds;
}

/// Worst-case position miss at t (the first three rows of worst_case_deviation), km.
template <typename Scalar>
Vec3<Scalar> worst_case_miss(const Vec3<Scalar>& dr, const Vec3<Scalar>& dv, Scalar t,
                             MeanMotion<Scalar> n) noexcept {
  return worst_case_deviation(dr, dv, t, n).template head<3>();
}

// Deprecated spellings (time and mean motion first), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use worst_case_deviation(dr, dv, t, MeanMotion(n))")
Vec6<Scalar> worst_case_deviation(Scalar t, Scalar n, const Vec3<Scalar>& dr,
                                  const Vec3<Scalar>& dv) noexcept {
  return worst_case_deviation(dr, dv, t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use worst_case_miss(dr, dv, t, MeanMotion(n))")
Vec3<Scalar> worst_case_miss(Scalar t, Scalar n, const Vec3<Scalar>& dr,
                             const Vec3<Scalar>& dv) noexcept {
  return worst_case_miss(dr, dv, t, MeanMotion<Scalar>(n));
}

}  // namespace cw
