#pragma once
/// @file exponential_mass.hpp
/// Exact Clohessy-Wiltshire state after a thrust arc with exponentially decaying propellant mass
/// (the model of Jesus et al. 2012, dissertation sec. 4.4).
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal), circular reference orbit
/// of mean motion n (rad/s). State order: [x, y, z, vx, vy, vz]. Units: km, s, km/s (masses cancel).
///
/// Physics (dissertation eqs. (38)-(39), in the RSW frame): the thrusting vehicle's mass is
/// M(s) = m0 (chi + e^(-gamma s)) for s in [0, t] from the arc start (m0 > 0 the propellant scale,
/// chi > 0 the ratio dry mass / m0, gamma > 0 in 1/s); the exhaust velocity ve (km/s) is fixed in
/// the rotating frame, and the thrust acceleration on the relative state (deputy minus chief) is
///   a(s) = -sgn ve d/ds ln M(s) = A w(s),   w(s) = gamma / (chi e^(gamma s) + 1),   A = sgn ve,
/// sgn = +1 when the chief thrusts, -1 when the deputy thrusts (m0 cancels). The state after the arc:
///   x(t) = Phi(t) x0 + x_p(t),   x_p(t) = int_0^t Phi(t - s) B a(s) ds,   B = [0; I].
/// With th = n (t - s) and the kernels K[h] = int_0^t h(th) w(s) ds of
/// cw/detail/exponential_mass_impl.hpp (L0, T, S, C1, X, C for h = 1, th, sin, 1 - cos, th - sin, cos),
///   x  = (Ax S + 2 Ay C1) / n          vx = Ax C + 2 Ay S
///   y  = (-2 Ax C1 + Ay (T - 4 X)) / n vy = -2 Ax S + Ay (L0 - 4 C1)
///   z  = Az S / n                      vz = Az C
/// with L0 = ln((chi + 1) / (chi + e^(-gamma t))) the Tsiolkovsky factor.
///
/// This supersedes the dissertation's solution (40)-(52) (in its CW1960 frame, x_d = -y, y_d = x,
/// z_d = z; RSW A = (v_ey, -v_ex, v_ez)), which is this closed form with w expanded in powers of
/// e^(-gamma s)/chi: it converges only for chi > 1, slowly near chi = 1, and its terms (written as
/// e^(-n gamma t) coefficients plus the constants A, B, D, E, G, H, I) cancel catastrophically for
/// small n t and small gamma t. Here the series is used only where it converges fast (chi >= 4 and
/// n t >= 1, or on the tail of the arc where chi e^(gamma s) >= 4) with cancellation-free term
/// integrals, and a Gauss-Legendre quadrature of the analytic integrand with a derived error bound
/// elsewhere (see the implementation file).
///
/// Errata of (40)-(52) (summation index n, mean motion omega, L = ln((chi + 1)/chi), q_n =
/// 1/(1 + (n gamma/omega)^2); forcing f = +v_e w as in (38)). Verified: the corrected series reproduces
/// the initial state and the 50-digit Duhamel reference (`python3 tests/data/gen_exponential_mass.py
/// --errata`); the printed one reproduces neither. (43) A and (45) E are correct.
///   (44) B: inside the sum, (2 n gamma v_ex/omega^2 - v_ey/omega), not + v_ey/omega.
///   (46) F_n = (-1)^(n+1)/(n chi^n) [v_ex/(n gamma) - (4 v_ex/(n gamma) + 2 v_ey/omega) q_n]: the
///        printed F_n has the opposite sign and its v_ex/(n gamma) lacks the factor (-1)^(n+1)/(n chi^n).
///   (47) G: the sum is + sum (-1)^(n+1) 3 v_ex / (n^2 chi^n gamma) (printed: minus, and omega for gamma).
///   (48) C_n = -(-1)^(n+1)/(n chi^n) (2 v_ex/omega + n gamma v_ey/omega^2) q_n (printed: v_ex for
///        2 v_ex/omega, which is dimensionally wrong, and the opposite sign).
///   (49) D: 2 x0'/omega, not 2 x0/omega (dimensionally wrong; D = 2 E / (3 omega) must hold).
///   (50) H = z0 - sum (-1)^(n+1) gamma v_ez q_n / (chi^n omega^2) (printed: plus).
///   (51) I = z0'/omega + (v_ez/omega) L - sum (-1)^(n+1) v_ez q_n / (n chi^n omega) (printed: both
///        signs flipped and n^2 chi^2 for n chi^n).
///   (52) J_n = -(-1)^(n+1) gamma v_ez q_n / (chi^n omega^2) (printed: 1/(n omega) for gamma/omega^2,
///        and the opposite sign).
/// (The printed signs of the e^(-n gamma t) coefficients (46), (48), (52), of the sums in (47) and
/// (50) and of (51) fit f = -v_e w; those of (43)-(45), (49) and of the L terms of (44), (47) fit
/// f = +v_e w: the printed set is consistent with neither.)
///
/// Accuracy (measured against the 50-digit mpmath quadrature of the Duhamel integral,
/// tests/data/exponential_mass_reference.txt: 1404 cases over n t in [1e-6, 60], gamma t in
/// [1e-8, 1e3], chi in [1e-3, 1e3] with chi = 1 and 5 exactly and chi near the depletion point,
/// random exhaust directions, every 7th along one RSW axis, random initial states; see
/// tests/cw/test_exponential_mass.cpp): worst normwise relative error of the position and velocity
/// blocks 1.7e-15 in double for the thrust part (4.2e-15 for the total state, which adds the STM's
/// rounding), 5.7e-8 in float (1.5e-6 total). The closed form agrees with a CVODE integration of
/// the variable-mass ODE to 2e-11, the integrator's own error (tests/reference/
/// test_exponential_mass_cvode.cpp). Cost: ~1 us (series), 2-10 us typical, <= ~40 us worst
/// (gamma t ~ 1e3 with n t < 1: ~26 quadrature panels). The thrust part is computed in double for
/// both float and double (float results are the double results rounded), like cw/linear_mass.hpp;
/// the homogeneous part Phi(t) x0 in Scalar.

#include <cmath>
#include <type_traits>

#include "cw/detail/exponential_mass_impl.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Thrust contribution x_p(t) to the relative state after an exponential-mass thrust arc.
///
/// @param t             arc length (s), finite and >= 0
/// @param n             mean motion (rad/s), finite and > 0
/// @param chi           dry mass / propellant scale m0 (dimensionless), finite and > 0
/// @param gamma         mass decay rate (1/s), finite and > 0
/// @param accel_dir_ve  A = sgn ve (km/s, RSW): the exhaust-velocity vector, sign +1 if the chief
///                      thrusts, -1 if the deputy thrusts
/// @return [r; v] (km, km/s) reached from a zero initial relative state. Preconditions are not
///         checked (noexcept, no status): outside them the result is unspecified.
template <typename Scalar>
Vec6<Scalar> exponential_mass_particular(Scalar t, MeanMotion<Scalar> n, Scalar chi, Scalar gamma,
                                         const Vec3<Scalar>& accel_dir_ve) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::exponential_mass_particular: Scalar must be float or double");
  const double nd = static_cast<double>(n.value);
  const double td = static_cast<double>(t);
  if (!(td != 0.0)) return Vec6<Scalar>::Zero();
  const double th = nd * td;
  const double th_lo = std::fma(nd, td, -th);
  const detail::EmKernels k = detail::em_kernels(nd, td, static_cast<double>(chi),
                                                 static_cast<double>(gamma), th, th_lo);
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

/// State after an exponential-mass thrust arc: propagate(x0, t, n) + exponential_mass_particular.
/// Same parameters and preconditions; x0 is the relative state at the arc start (km, km/s, RSW).
template <typename Scalar>
Vec6<Scalar> exponential_mass_propagate(const Vec6<Scalar>& x0, Scalar t, MeanMotion<Scalar> n,
                                        Scalar chi, Scalar gamma,
                                        const Vec3<Scalar>& accel_dir_ve) noexcept {
  const StmBlocks<Scalar> bl = stm_blocks(t, n);
  const Vec3<Scalar> r0 = x0.template head<3>();
  const Vec3<Scalar> v0 = x0.template tail<3>();
  Vec6<Scalar> x = exponential_mass_particular(t, n, chi, gamma, accel_dir_ve);
  for (int i = 0; i < 3; ++i) {
    x(i) += bl.rr.row(i).dot(r0) + bl.rv.row(i).dot(v0);
    x(i + 3) += bl.vr.row(i).dot(r0) + bl.vv.row(i).dot(v0);
  }
  return x;
}

// Deprecated spellings (mean motion first, as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use exponential_mass_particular(t, MeanMotion(n), chi, gamma, accel_dir_ve)")
Vec6<Scalar> exponential_mass_particular(Scalar n, Scalar t, Scalar chi, Scalar gamma,
                                         const Vec3<Scalar>& accel_dir_ve) noexcept {
  return exponential_mass_particular(t, MeanMotion<Scalar>(n), chi, gamma, accel_dir_ve);
}
template <typename Scalar>
CW_DEPRECATED("use exponential_mass_propagate(x0, t, MeanMotion(n), chi, gamma, accel_dir_ve)")
Vec6<Scalar> exponential_mass_propagate(const Vec6<Scalar>& x0, Scalar n, Scalar t, Scalar chi,
                                        Scalar gamma, const Vec3<Scalar>& accel_dir_ve) noexcept {
  return exponential_mass_propagate(x0, t, MeanMotion<Scalar>(n), chi, gamma, accel_dir_ve);
}

}  // namespace cw
