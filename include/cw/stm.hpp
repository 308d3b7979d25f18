#pragma once
/// @file stm.hpp
/// Clohessy-Wiltshire state-transition matrix for a circular reference orbit.
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal).
/// State order: [x, y, z, vx, vy, vz]. Units: km, s, km/s; mean motion n in rad/s.
/// Argument order (docs/conventions.md): state, time, then the mean motion as `MeanMotion(n)`.
///
/// Equations of motion (homework eq. (1), f = 0):
///   x'' - 2 n y' - 3 n^2 x = 0,   y'' + 2 n x' = 0,   z'' + n^2 z = 0.
/// Solution (homework eq. (3) and (11); dissertation (28)-(30) in its CW1960 frame):
///   x(t) = Phi(t) x(0),  Phi = [[Phi_rr, Phi_rv], [Phi_vr, Phi_vv]].
/// Every entry is formed from 1 - cos(nt) and nt - sin(nt) computed without cancellation, so each
/// entry keeps full relative precision even for n t -> 0.
///
/// Preconditions (not checked here, see `check_mean_motion` and `check_time`): n finite and > 0,
/// t finite. Any sign of t is valid: Phi(-t) = Phi(t)^-1.

#include <cmath>
#include <limits>
#include <type_traits>

#include "cw/detail/phase_kernel.hpp"
#include "cw/detail/trig.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// The four 3x3 blocks of the CW state-transition matrix.
template <typename Scalar>
struct StmBlocks {
  Mat3<Scalar> rr;  ///< d r(t) / d r(0)
  Mat3<Scalar> rv;  ///< d r(t) / d v(0)  (s)
  Mat3<Scalar> vr;  ///< d v(t) / d r(0)  (1/s)
  Mat3<Scalar> vv;  ///< d v(t) / d v(0)
};

namespace detail {

/// Trigonometric ingredients of Phi at the exact phase x = n t.
template <typename Scalar>
struct StmTerms {
  Scalar s;    ///< sin x
  Scalar c;    ///< cos x
  Scalar omc;  ///< 1 - cos x
  Scalar xms;  ///< x - sin x
  Scalar x;    ///< the phase n t (rounded value plus its rounding error)
};

/// The phase is x = fl(n t) + dx with dx the exact rounding error; each function is corrected to
/// first order in dx (dx^2 ~ eps^2 x^2 is below the working precision for |x| < 1/sqrt(eps)).
/// Near sin x = 0 this matters: the relative error of 1 / sin x is |x cot x| eps without it.
template <typename Scalar>
StmTerms<Scalar> stm_terms_large_phase(Scalar x, Scalar dx, Scalar s, Scalar c) noexcept;

/// The first-order correction in dx is exact to rounding while dx^2 / 2 < eps, i.e. |dx| below
/// sqrt(eps); dx <= ulp(x) / 2 reaches it only for |n t| > ~1 / sqrt(eps) (~1e7 orbits in double).
template <typename Scalar>
bool phase_error_is_first_order(Scalar dx) noexcept {
  using std::abs;
  using std::sqrt;
  return abs(dx) < sqrt(std::numeric_limits<Scalar>::epsilon());
}

template <typename Scalar>
StmTerms<Scalar> stm_terms(Scalar n, Scalar t) noexcept {
  using std::cos;
  using std::sin;
  const Scalar x = n * t;
  const Scalar dx = product_error(n, t, x);
  const Scalar s = sin(x), c = cos(x);
  if (!phase_error_is_first_order(dx)) return stm_terms_large_phase(x, dx, s, c);
  const Scalar omc = one_minus_cos(x);
  return {s + dx * c, c - dx * s, omc + dx * s, x_minus_sin(x) + dx * omc, x + dx};
}

/// The terms at the exact phase x + dx by the angle-addition formulas, for the phases where dx is
/// beyond first order (|x| >= 2: x - sin x has no cancellation); s = sin x, c = cos x.
template <typename Scalar>
StmTerms<Scalar> stm_terms_large_phase(Scalar x, Scalar dx, Scalar s, Scalar c) noexcept {
  using std::cos;
  using std::sin;
  const Scalar sd = sin(dx), cd = cos(dx);
  const Scalar se = s * cd + c * sd, ce = c * cd - s * sd;
  return {se, ce, one_minus_cos_from(se, ce), (x + dx) - se, x + dx};
}


template <typename Scalar>
StmBlocks<Scalar> blocks_from_terms(const StmTerms<Scalar>& k, Scalar n) noexcept {
  const Scalar z = Scalar(0);
  StmBlocks<Scalar> b;
  // 4 - 3 cos x = 1 + 3 (1 - cos x);  6 (sin x - x) = -6 (x - sin x);  4 sin x - 3 x = x - 4 (x - sin x)
  b.rr << Scalar(1) + Scalar(3) * k.omc, z, z,  //
      -Scalar(6) * k.xms, Scalar(1), z,          //
      z, z, k.c;
  b.rv << k.s / n, Scalar(2) * k.omc / n, z,              //
      -Scalar(2) * k.omc / n, (k.x - Scalar(4) * k.xms) / n, z,  //
      z, z, k.s / n;
  b.vr << Scalar(3) * n * k.s, z, z,  //
      -Scalar(6) * n * k.omc, z, z,   //
      z, z, -n * k.s;
  // 4 cos x - 3 = 1 - 4 (1 - cos x)
  b.vv << k.c, Scalar(2) * k.s, z,                    //
      -Scalar(2) * k.s, Scalar(1) - Scalar(4) * k.omc, z,  //
      z, z, k.c;
  return b;
}

}  // namespace detail

/// Blocks of the CW state-transition matrix Phi(t) (homework eq. (3) differentiated, RSW).
template <typename Scalar>
StmBlocks<Scalar> stm_blocks(Scalar t, MeanMotion<Scalar> n) noexcept {
  return detail::blocks_from_terms(detail::stm_terms(n.value, t), n.value);
}

/// The 6x6 CW state-transition matrix Phi(t), RSW, state [r; v].
template <typename Scalar>
Mat6<Scalar> stm(Scalar t, MeanMotion<Scalar> n) noexcept {
  const auto b = stm_blocks(t, n);
  Mat6<Scalar> phi;
  phi << b.rr, b.rv, b.vr, b.vv;
  return phi;
}

/// In-plane 4x4 block for the state [x, y, vx, vy] (homework's Phi11..Phi22 layout, eq. (10)).
template <typename Scalar>
Mat4<Scalar> stm_in_plane(Scalar t, MeanMotion<Scalar> n) noexcept {
  const auto b = stm_blocks(t, n);
  Mat4<Scalar> phi;
  phi << b.rr.template topLeftCorner<2, 2>(), b.rv.template topLeftCorner<2, 2>(),
      b.vr.template topLeftCorner<2, 2>(), b.vv.template topLeftCorner<2, 2>();
  return phi;
}

/// Out-of-plane 2x2 block for the state [z, vz] (homework eq. (11)).
template <typename Scalar>
Mat2<Scalar> stm_out_of_plane(Scalar t, MeanMotion<Scalar> n) noexcept {
  const auto k = detail::stm_terms(n.value, t);
  Mat2<Scalar> phi;
  phi << k.c, k.s / n.value, -n.value * k.s, k.c;
  return phi;
}

namespace detail {

/// sin, cos, 1 - cos and x - sin x of the exact phase n t, from one sincos of fl(n t): what
/// stm_terms gives (to a few ulp, every entry with full relative precision), cheaper.
/// The same from x = fl(n t), its rounding error dx and s = sin x, c = cos x.
template <typename Scalar>
StmTerms<Scalar> stm_terms_from_sincos(Scalar x, Scalar dx, Scalar s, Scalar c) noexcept {
  using std::abs;
  const Scalar omc = one_minus_cos_from(s, c);
  const Scalar xms = abs(x) < Scalar(2) ? x * (x * x) * x_minus_sin_over_cube(x) : x - s;
  return {s + dx * c, c - dx * s, omc + dx * s, xms + dx * omc, x + dx};
}

template <typename Scalar>
StmTerms<Scalar> stm_terms_fast(Scalar n, Scalar t) noexcept {
  using std::cos;
  using std::sin;
  const Scalar x = n * t;
  const Scalar dx = product_error(n, t, x);
  if (!phase_error_is_first_order(dx)) return stm_terms_large_phase(x, dx, sin(x), cos(x));
  return stm_terms_from_sincos(x, dx, sin(x), cos(x));  // one sincos call (GCC, glibc)
}

/// sin, cos, 1 - cos of the exact phase x + dx where dx is beyond first order (stm_terms), for
/// the kernels of detail/phase_kernel.hpp, which then take a zero dx: their secular terms x + dx
/// and x - sin x lose only dx / x <= eps / 2 of relative precision that way.
inline SinCosOmc<double> phase_sincos_large(double x, double dx) noexcept {
  const StmTerms<double> k = stm_terms_large_phase(x, dx, std::sin(x), std::cos(x));
  return {k.s, k.c, k.omc};
}

/// Phi(t) x0 from the terms of stm_terms_fast (see propagate).
template <typename Scalar>
Vec6<Scalar> propagate_with_terms(const Vec6<Scalar>& x0, Scalar n,
                                  const StmTerms<Scalar>& k) noexcept {
  const Scalar x = x0(0), y = x0(1), z = x0(2), vx = x0(3), vy = x0(4), vz = x0(5);
  const Scalar two_omc = Scalar(2) * k.omc;
  const Scalar two_s = Scalar(2) * k.s;
  Vec6<Scalar> out;
  out(0) = (Scalar(1) + Scalar(3) * k.omc) * x + (k.s * vx + two_omc * vy) / n;
  out(1) = y - Scalar(6) * k.xms * x + ((k.x - Scalar(4) * k.xms) * vy - two_omc * vx) / n;
  out(2) = k.c * z + k.s * vz / n;
  out(3) = Scalar(3) * n * k.s * x + k.c * vx + two_s * vy;
  out(4) = (Scalar(1) - Scalar(4) * k.omc) * vy - two_s * vx - Scalar(6) * n * k.omc * x;
  out(5) = k.c * vz - n * k.s * z;
  return out;
}

}  // namespace detail

/// Propagate a relative state by t (forward for t > 0, backward for t < 0) on a coast arc.
/// Phi(t) x0 written out entry by entry (the zero pattern of stm_blocks) instead of building Phi,
/// 1/n rounded once. Measured against Phi x0 in long double
/// (tests/cw/test_stm.cpp): 8.5e-16 normwise (the product stm(t, n) * x0: 1.2e-15).
/// float states are propagated in double and rounded once (as fast on x86-64, and a few times more
/// accurate than the float product stm(t, n) * x0: measured 5.3e-8 against 5.0e-7 normwise).
/// The arithmetic is detail/phase_kernel.hpp's (its own sin and cos, 1/n rounded once), shared
/// with the vectorized batch kernels (src/simd), which give the same bits on every instruction set.
template <typename Scalar>
Vec6<Scalar> propagate(const Vec6<Scalar>& x0, Scalar t, MeanMotion<Scalar> n) noexcept {
  if constexpr (std::is_same_v<Scalar, float>) {
    return propagate<double>(x0.template cast<double>(), double(t), MeanMotion<double>(double(n.value)))
        .template cast<float>();
  } else if constexpr (!std::is_same_v<Scalar, double>) {  // long double: libm's sin and cos
    return detail::propagate_with_terms(x0, n.value, detail::stm_terms_fast(n.value, t));
  } else {
    const double nv = n.value;
    const double x = nv * t;
    const double r[3] = {x0(0), x0(1), x0(2)}, v[3] = {x0(3), x0(4), x0(5)};
    double out[6];
    const double dx = detail::product_error(nv, t, x);
    if (detail::phase_error_is_first_order(dx)) {
      detail::propagate_state<double>(nv, 1.0 / nv, x, dx, detail::phase_sincos(x), r, v, out);
    } else {
      detail::propagate_state<double>(nv, 1.0 / nv, x, 0.0, detail::phase_sincos_large(x, dx), r, v, out);
    }
    return Eigen::Map<const Vec6<double>>(out);
  }
}

/// Covariance propagation P(t) = Phi(t) P0 Phi(t)^T (linear dynamics, exact).
template <typename Scalar>
Mat6<Scalar> propagate_covariance(const Mat6<Scalar>& P0, Scalar t, MeanMotion<Scalar> n) noexcept {
  const Mat6<Scalar> phi = stm(t, n);
  return phi * P0 * phi.transpose();
}

// Deprecated spellings (mean motion first, as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use stm_blocks(t, MeanMotion(n))") StmBlocks<Scalar> stm_blocks(Scalar n, Scalar t) noexcept {
  return stm_blocks(t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use stm(t, MeanMotion(n))") Mat6<Scalar> stm(Scalar n, Scalar t) noexcept {
  return stm(t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use stm_in_plane(t, MeanMotion(n))") Mat4<Scalar> stm_in_plane(Scalar n, Scalar t) noexcept {
  return stm_in_plane(t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use stm_out_of_plane(t, MeanMotion(n))") Mat2<Scalar> stm_out_of_plane(Scalar n,
                                                                                      Scalar t) noexcept {
  return stm_out_of_plane(t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use propagate(x0, t, MeanMotion(n))") Vec6<Scalar> propagate(const Vec6<Scalar>& x0, Scalar n,
                                                                              Scalar t) noexcept {
  return propagate(x0, t, MeanMotion<Scalar>(n));
}
template <typename Scalar>
CW_DEPRECATED("use propagate_covariance(P0, t, MeanMotion(n))") Mat6<Scalar> propagate_covariance(
    const Mat6<Scalar>& P0, Scalar n, Scalar t) noexcept {
  return propagate_covariance(P0, t, MeanMotion<Scalar>(n));
}

}  // namespace cw
