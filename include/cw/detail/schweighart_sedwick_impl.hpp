#pragma once
/// @file detail/schweighart_sedwick_impl.hpp
/// Internals of cw/schweighart_sedwick_burns.hpp: the thrust part of the state from the
/// dimensionless kernels of a thrust arc, at the two SS frequencies.
///
/// Frame RSW, state [x, y, z, vx, vy, vz], km, s, km/s.
///
/// The kernels K[h] = int_0^t h(f (t - s)) a(s) ds / |A| of cw/detail/linear_mass_impl.hpp (LmKernels)
/// and cw/detail/exponential_mass_impl.hpp (EmKernels) depend on the frequency f only through the
/// phase f t and f times the mass time scale: for the linear-mass arc K[h] = int_0^(f t)
/// h(th) / (b + th) dth with b = f (tau - t). So the CW kernels are the SS kernels when they are
/// evaluated once at the in-plane frequency w (for x, y) and once at the cross-track frequency q
/// (for z), with their regime logic unchanged; only the assembly below differs from CW's by the
/// coupling kappa (2 for CW) in place of the literal 2 and kappa^2 in place of 4
/// (cw/schweighart_sedwick.hpp for the entries of Phi that the kernels integrate):
///   x  = (Ax S + kappa Ay C1) / w            vx = Ax C + kappa Ay S
///   y  = (-kappa Ax C1 + Ay (T - kappa^2 X)) / w
///   vy = -kappa Ax S + Ay (L0 - kappa^2 C1)
///   z  = Az Sq / q                           vz = Az Cq
/// (S, C1, T, X, C, L0 at frequency w; Sq, Cq at q).

namespace cw::detail {

/// The thrust part of the state (see the file comment). K is LmKernels or EmKernels.
template <class K>
void ss_thrust_state(const K& k, const K& kz, double w, double q, double kappa, double ax, double ay,
                     double az, double (&out)[6]) noexcept {
  const double iw = 1.0 / w;
  const double kap2 = kappa * kappa;
  out[0] = (ax * k.s + kappa * ay * k.c1) * iw;
  out[1] = (-kappa * ax * k.c1 + ay * (k.t - kap2 * k.x)) * iw;
  out[2] = az * kz.s / q;
  out[3] = ax * k.c + kappa * ay * k.s;
  out[4] = -kappa * ax * k.s + ay * (k.l0 - kap2 * k.c1);
  out[5] = az * kz.c;
}

}  // namespace cw::detail
