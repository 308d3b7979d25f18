#pragma once
/// @file linear_mass.hpp
/// Exact closed-form Clohessy-Wiltshire state after a thrust arc with linearly decreasing mass.
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal), circular reference orbit
/// of mean motion n (rad/s). State order: [x, y, z, vx, vy, vz]. Units: km, s, kg, km/s.
///
/// Physics (dissertation sec. 4.4, eqs. (38), (53), (64), in the RSW frame): the thrusting vehicle's
/// mass is M(s) = m0 - mdot s (m0 > 0 its total mass at the arc start, mdot > 0 kg/s), the exhaust
/// velocity ve (km/s) is fixed in the rotating frame, and the thrust acceleration on the relative
/// state (deputy minus chief) is a(s) = -sgn ve d/ds ln M(s) = sgn ve mdot / M(s) = A / (tau - s),
/// A = sgn ve, tau = m0 / mdot, sgn = +1 when the chief thrusts (the relative state is pushed along
/// +ve) and -1 when the deputy thrusts. The state after an arc of length t is
///   x(t) = Phi(t) x0 + x_p(t),   x_p(t) = int_0^t Phi(t - s) B a(s) ds,   B = [0; I].
/// With th = n (t - s), b = n (tau - t) and the dimensionless kernels K[h] = int_0^(n t) h(th)/(b + th)
/// dth of cw/detail/linear_mass_impl.hpp (L0, T, S, C1, X, C for h = 1, th, sin, 1 - cos, th - sin,
/// cos), the entries of Phi (cw/stm.hpp) integrate to
///   x  = (Ax S + 2 Ay C1) / n          vx = Ax C + 2 Ay S
///   y  = (-2 Ax C1 + Ay (T - 4 X)) / n vy = -2 Ax S + Ay (L0 - 4 C1)
///   z  = Az S / n                      vz = Az C
/// (L0 = -ln(1 - mdot t / m0) is the Tsiolkovsky factor: the velocity gained with n -> 0 is A L0.)
/// This supersedes the dissertation's series solutions (65) (y), (106) (x) and (107) (z), which are
/// this same closed form written with the power series (69)-(70) of Si and Ci (with the errata listed
/// in docs/errata.md, sec. 1); see the implementation file for the stable evaluation in each regime.
///
/// Accuracy (measured against a 50-digit mpmath quadrature of the Duhamel integral,
/// tests/data/linear_mass_reference.txt, over n t in [1e-6, 60], burnt fraction mdot t / m0 in
/// [1e-12, 0.98], n m0 / mdot up to 1e13, random exhaust directions and initial states): see
/// tests/cw/test_linear_mass.cpp): worst normwise relative error of the position and velocity
/// blocks 1.6e-15 in double for the thrust part (1.2e-14 for the total state, which adds the
/// rounding of Phi(t) x0, amplified where the state is much smaller than |Phi| |x0|), 5.7e-8 in float
/// (3.5e-7 total); the closed form agrees with a CVODE integration of the
/// variable-mass ODE to 4e-12 (tests/reference/test_linear_mass_cvode.cpp). The thrust part is
/// computed in double for both float and double (float results are the double results rounded),
/// like cw/sici.hpp; so is the homogeneous part Phi(t) x0 (cw::propagate).

#include <cmath>
#include <type_traits>

#include "cw/detail/linear_mass_impl.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

/// cw::linear_mass_particular below; `sincos_th` is {sin th, cos th} of th = fl(n t) in double
/// when the caller has them (linear_mass_propagate), else null.
template <typename Scalar>
Vec6<Scalar> linear_mass_particular_impl(Scalar n, Scalar t, Scalar m0, Scalar mdot,
                                         const Vec3<Scalar>& accel_dir_ve,
                                         const double* sincos_th) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::linear_mass_particular: Scalar must be float or double");
  const double nd = static_cast<double>(n);
  const double td = static_cast<double>(t);
  const double m0d = static_cast<double>(m0);
  const double mdd = static_cast<double>(mdot);
  if (!(td != 0.0)) return Vec6<Scalar>::Zero();
  const double th = nd * td;                  // phase n t
  const double th_lo = product_error(nd, td, th);  // th + th_lo = n t exactly
  const double rem = minus_product(m0d, mdd, td);  // mass left, m0 - mdot t
  const double v = (mdd * td) / rem;          // u / (1 - u), burnt over remaining mass
  const double b = nd * (rem / mdd);          // n (tau - t)
  const LmKernels k = lm_kernels(th, th_lo, b, v, sincos_th);
  const double ax = static_cast<double>(accel_dir_ve(0));
  const double ay = static_cast<double>(accel_dir_ve(1));
  const double az = static_cast<double>(accel_dir_ve(2));
  const double in = 1.0 / nd;
  Vec6<Scalar> x;
  x << static_cast<Scalar>((ax * k.s + 2.0 * ay * k.c1) * in),
      static_cast<Scalar>((-2.0 * ax * k.c1 + ay * (k.t - 4.0 * k.x)) * in),
      static_cast<Scalar>(az * k.s * in),  //
      static_cast<Scalar>(ax * k.c + 2.0 * ay * k.s),
      static_cast<Scalar>(-2.0 * ax * k.s + ay * (k.l0 - 4.0 * k.c1)),
      static_cast<Scalar>(az * k.c);
  return x;
}

}  // namespace detail

/// Thrust contribution x_p(t) to the relative state after a linear-mass thrust arc of length t.
///
/// @param t             arc length (s), 0 <= t < m0 / mdot (the burn must end before the mass is
///                      exhausted; the result diverges like ln(1 / (m0 - mdot t)) at depletion)
/// @param n             mean motion (rad/s), finite and > 0
/// @param m0            mass at the arc start (kg), finite and > 0
/// @param mdot          mass flow (kg/s), finite and > 0 (for mdot = 0 use
///                      constant_acceleration_particular with a = 0: no thrust)
/// @param accel_dir_ve  A = sgn ve (km/s, RSW): the exhaust-velocity vector, sign +1 if the chief
///                      thrusts, -1 if the deputy thrusts
/// @return [r; v] (km, km/s) reached from a zero initial relative state. Preconditions are not
///         checked (noexcept, no status): outside them the result is unspecified (NaN or inf).
template <typename Scalar>
Vec6<Scalar> linear_mass_particular(Scalar t, MeanMotion<Scalar> n, Scalar m0, Scalar mdot,
                                    const Vec3<Scalar>& accel_dir_ve) noexcept {
  return detail::linear_mass_particular_impl(n.value, t, m0, mdot, accel_dir_ve, nullptr);
}

/// State after a linear-mass thrust arc: propagate(x0, t, n) + linear_mass_particular(...)
/// (homogeneous part Phi(t) x0 of cw/stm.hpp plus the thrust part).
/// Same parameters and preconditions as linear_mass_particular; x0 is the relative state at the arc
/// start (km, km/s, RSW).
template <typename Scalar>
Vec6<Scalar> linear_mass_propagate(const Vec6<Scalar>& x0, Scalar t, MeanMotion<Scalar> mean_n,
                                   Scalar m0, Scalar mdot, const Vec3<Scalar>& accel_dir_ve) noexcept {
  const Scalar n = mean_n.value;
  // The phase's sine and cosine serve both parts: cw::propagate computes Phi(t) x0 in double
  // from the same th = fl(n t) (for float too), so the result is that of propagate + particular.
  const double nd = static_cast<double>(n);
  const double td = static_cast<double>(t);
  const double th = nd * td;
  const detail::SinCosOmc<double> k = detail::phase_sincos(th);
  const double sincos_th[2] = {k.s, k.c};
  const double r[3] = {double(x0(0)), double(x0(1)), double(x0(2))};
  const double v[3] = {double(x0(3)), double(x0(4)), double(x0(5))};
  double out[6];
  detail::propagate_state<double>(nd, 1.0 / nd, th, detail::product_error(nd, td, th), k, r, v, out);
  const Vec6<Scalar> homogeneous = Eigen::Map<const Vec6<double>>(out).template cast<Scalar>();
  return homogeneous + detail::linear_mass_particular_impl(n, t, m0, mdot, accel_dir_ve, sincos_th);
}

// Deprecated spellings (mean motion first, as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use linear_mass_particular(t, MeanMotion(n), m0, mdot, accel_dir_ve)")
Vec6<Scalar> linear_mass_particular(Scalar n, Scalar t, Scalar m0, Scalar mdot,
                                    const Vec3<Scalar>& accel_dir_ve) noexcept {
  return linear_mass_particular(t, MeanMotion<Scalar>(n), m0, mdot, accel_dir_ve);
}
template <typename Scalar>
CW_DEPRECATED("use linear_mass_propagate(x0, t, MeanMotion(n), m0, mdot, accel_dir_ve)")
Vec6<Scalar> linear_mass_propagate(const Vec6<Scalar>& x0, Scalar n, Scalar t, Scalar m0,
                                   Scalar mdot, const Vec3<Scalar>& accel_dir_ve) noexcept {
  return linear_mass_propagate(x0, t, MeanMotion<Scalar>(n), m0, mdot, accel_dir_ve);
}

}  // namespace cw
