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

#include <cmath>

#include "cw/detail/linear_mass_impl.hpp"
#include "cw/sici.hpp"

namespace cw::detail {

/// Largest |h| / x and |h| for which aux_fg_shift is used (else sici_aux is called): with
/// |h| / x <= 2^-7 its 9 terms leave (|h| / x)^9 < 1e-19 of f and g, and with |h| <= 1/2 the
/// forward recurrence's rounding (below) stays under eps of max(f, g).
inline constexpr double kAuxShiftRatio = 0x1p-7;
inline constexpr double kAuxShiftMax = 0.5;
inline constexpr int kAuxShiftTerms = 9;

/// The auxiliary functions f, g (cw/sici.hpp) at x + h from their values at x, by Taylor series in
/// h: with F_k(x) = int_0^inf t^k e^(-x t) / (1 + t^2) dt (DLMF 6.7.13-14: F_0 = f, F_1 = g),
///   f(x + h) = sum_k (-h)^k / k! F_k(x),   g(x + h) = sum_k (-h)^k / k! F_(k+1)(x),
///   F_k + F_(k+2) = int_0^inf t^k e^(-x t) dt = k! / x^(k+1)   (run forward from F_0, F_1).
/// The terms are below (|h| / x)^k of f and g (F_k <= k! / x^(k+1)). The recurrence's absolute
/// error in F_(k+2) is a few ulp of k! / x^(k+1), which the factor h^(k+1) / (k+1)! keeps below
/// eps |h| of f: the shifted f and g are within a few ulp of max(f, g) (measured 2.3 and 3.0 ulp
/// against sici_aux(x + h) for x in [1e-3, 1e7]), the accuracy the kernels need (their terms are of
/// the size of f; g << f only where x >> 1).
/// Used for the cross-track kernels, whose arguments q tau, q (tau - t) differ from the in-plane
/// ones w tau, w (tau - t) by the factor q / w = 1 + O(J2): one series in place of a Si/Ci
/// evaluation. Returns false (out untouched) outside |h| <= kAuxShiftMax, |h| <= kAuxShiftRatio x.
inline bool aux_fg_shift(double x, double h, const AuxFG<double>& at_x, AuxFG<double>& out) noexcept {
  if (!(std::fabs(h) <= kAuxShiftMax && std::fabs(h) <= kAuxShiftRatio * x)) return false;
  const double ix = 1.0 / x;
  double f_prev = at_x.f, f_cur = at_x.g;  // F_(k-1), F_k
  double p = ix;                           // (k-1)! / x^k
  double c = 1.0;                          // (-h)^k / k!
  double sf = at_x.f, sg = at_x.g;
  for (int k = 1; k <= kAuxShiftTerms; ++k) {
    c *= -h / double(k);
    const double f_next = p - f_prev;  // F_(k+1)
    sf += c * f_cur;
    sg += c * f_next;
    f_prev = f_cur;
    f_cur = f_next;
    p *= double(k) * ix;
  }
  out = AuxFG<double>{sf, sg};
  return true;
}

/// The two cross-track kernels S, C of regime (F) (the z entries need no others), written as in
/// lm_kernels_fg_aux (cw/detail/linear_mass_impl.hpp) at the phase thz = fl(q t) (rounding error
/// thz_lo, sin and cos sz, cz), bz = q (tau - t), l0 = ln(1 + v) (common to both frequencies) and
/// the auxiliary functions f, g of bz + thz (fa) and bz (fb, for bz < kLmAsymptotic).
inline void ss_cross_track_fg(double thz, double thz_lo, double bz, double l0, double sz, double cz,
                              const AuxFG<double>& fa, const AuxFG<double>& fb, LmKernels& kz) noexcept {
  const double sn = sz + thz_lo * cz;
  const double cs = cz - thz_lo * sz;
  if (bz >= kLmAsymptotic) {
    double df = 0.0, dg = 0.0;
    lm_fg_differences(bz, l0, df, dg);
    const double omc = one_minus_cos(thz) + thz_lo * sz;
    kz.s = df + omc * fa.f - sn * fa.g;
    kz.c = dg + omc * fa.g + sn * fa.f;
  } else {
    kz.s = fb.f - cs * fa.f - sn * fa.g;
    kz.c = fb.g - cs * fa.g + sn * fa.f;
  }
}

/// The linear-mass kernels at the in-plane frequency (k: phase th = fl(w t) with its rounding error
/// th_lo, b = w (tau - t)) and, when `cross_track`, at the cross-track frequency (kz: thz, thz_lo,
/// bz = q (tau - t)); v = t / (tau - t) is common; `sincos_th`, `sincos_thz` are {sin, cos} of th,
/// thz or null (cw/detail/linear_mass_impl.hpp for the regimes). When both phases are in the
/// regime (F), the cross-track f, g come from the in-plane ones by aux_fg_shift (the arguments
/// differ by the factor q / w) instead of two more Si/Ci evaluations, and only the two kernels the
/// cross-track entries use are formed (kz's other fields are left zero).
inline void ss_lm_kernels(double th, double th_lo, double b, double thz, double thz_lo, double bz, double v,
                          bool cross_track, const double* sincos_th, const double* sincos_thz, LmKernels& k,
                          LmKernels& kz) noexcept {
  const bool shared = cross_track && th >= kLmSmallPhase && thz >= kLmSmallPhase;
  if (!shared) {
    k = lm_kernels(th, th_lo, b, v, sincos_th);
    if (cross_track) kz = lm_kernels(thz, thz_lo, bz, v, sincos_thz);
    return;
  }
  const double a = b + th, az = bz + thz;
  const AuxFG<double> fa = sici_aux(a);
  const AuxFG<double> fb = b < kLmAsymptotic ? sici_aux(b) : AuxFG<double>{0.0, 0.0};
  AuxFG<double> fa_z{}, fb_z{0.0, 0.0};
  if (!aux_fg_shift(a, az - a, fa, fa_z)) fa_z = sici_aux(az);
  if (bz < kLmAsymptotic && !(b < kLmAsymptotic && aux_fg_shift(b, bz - b, fb, fb_z))) fb_z = sici_aux(bz);
  const double s0 = sincos_th != nullptr ? sincos_th[0] : std::sin(th);
  const double c0 = sincos_th != nullptr ? sincos_th[1] : std::cos(th);
  const double sz = sincos_thz != nullptr ? sincos_thz[0] : std::sin(thz);
  const double cz = sincos_thz != nullptr ? sincos_thz[1] : std::cos(thz);
  k = lm_kernels_fg_aux(th, th_lo, b, v, s0, c0, fa, fb);
  ss_cross_track_fg(thz, thz_lo, bz, k.l0, sz, cz, fa_z, fb_z, kz);
}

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
