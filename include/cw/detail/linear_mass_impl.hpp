#pragma once
/// @file detail/linear_mass_impl.hpp
/// Internals of cw/linear_mass.hpp: the five dimensionless thrust kernels of a linear-mass arc,
/// evaluated to full double precision in every regime.
///
/// Notation (see cw/linear_mass.hpp): phase Th = n t, b = n (tau - t) = n (m0 - mdot t) / mdot,
/// a = b + Th = n tau, v = Th / b = mdot t / (m0 - mdot t) = u / (1 - u) with u the burnt fraction.
/// The kernels are
///   L0 = int_0^Th dth / (b + th)              = ln(1 + v) = -ln(1 - u)       (Tsiolkovsky)
///   T  = int_0^Th th / (b + th) dth           = Th - b ln(1 + v)
///   S  = int_0^Th sin th / (b + th) dth
///   C1 = int_0^Th (1 - cos th) / (b + th) dth
///   X  = int_0^Th (th - sin th) / (b + th) dth = T - S
///   C  = int_0^Th cos th / (b + th) dth       = L0 - C1.
/// Accuracy requirement, derived from how they enter the state (cw/linear_mass.hpp): position is a
/// combination of S, C1 and T - 4 X, velocity of C, S and L0 - 4 C1, so each kernel must carry an
/// absolute error of a few ulp of the largest kernel of its block. For Th -> 0 this means relative
/// accuracy for S ~ T ~ Th L0 and for C1 ~ Th^2 L0 / 2 (not obtainable from L0 - C); for b >> Th it
/// means T ~ Th v / 2 must not be formed as Th - b L0.
///
/// Regimes (thresholds in the constants below, errors measured in tests/cw/test_linear_mass.cpp):
///  (P) Th < kLmSmallPhase = 1: Taylor expansion of h(th) under the integral. With the moments
///      N_k(v) = int_0^1 w^k v / (1 + v w) dw  (so int_0^Th th^k / (b + th) dth = Th^k N_k),
///        S  = sum_j (-1)^j Th^(2j+1) / (2j+1)! N_(2j+1),   X = sum_(j>=1) (-1)^(j+1) Th^(2j+1)/(2j+1)! N_(2j+1)
///        C1 = sum_j (-1)^j Th^(2j+2) / (2j+2)! N_(2j+2),   T = Th N_1,   L0 = N_0 = log1p(v).
///      The N_k obey N_k = 1/k - N_(k-1) / v. For v >= kLmForwardMoments = 1/2 this is run forward
///      from N_0 (an error in N_(k-1) is multiplied by 1/v <= 2; it enters S, C1 weighted by
///      Th^k / k!, so the total amplification is at most sum 2^k / k! = e^2). For v < 1/2 it is run
///      backward, N_(k-1) = v (1/k - N_k) (errors multiplied by v < 1/2 per step), from N_K given by
///      its convergent series N_K = sum_j (-1)^j v^(j+1) / (K + j + 1) (ratio <= v). The Taylor
///      series in Th converge with term ratio <= Th^2 / ((2j+2)(2j+3)) < 1/6 and all N_k > 0, so
///      their rounding error is a few ulp. This is the stable replacement of the dissertation's
///      factorial series (65), (106), (107): those are the same power series in n tau and n (tau - t)
///      taken separately, whose difference cancels catastrophically for small n t.
///  (F) Th >= kLmSmallPhase: the exact closed form through the auxiliary functions f, g of DLMF 6.2.17-18.
///      With E(x) = int_x^inf e^(ip) / p dp = e^(ix) (g(x) + i f(x)) (from DLMF 6.2.19-20),
///        C + i S = int_b^a e^(i(p - b)) / p dp = (g(b) + i f(b)) - e^(i Th) (g(a) + i f(a)),
///      i.e.  S = f(b) - cos Th f(a) - sin Th g(a),   C = g(b) - cos Th g(a) + sin Th f(a),
///      then C1 = L0 - C and X = T - S. This replaces the Si/Ci differences (66)-(67) of the
///      dissertation: Si(a) - Si(b) and Ci(a) - Ci(b) for a, b up to 1e13 are differences of
///      oscillating O(1/a) quantities, whereas f, g are smooth and positive, so an error of one ulp in
///      a or b (a and b are rounded products) changes f, g only by one ulp; the phase enters only
///      through Th = n t, which is computed directly. The absolute error is a few ulp of
///      f(b) + |g(b)| ~ max(1/b, L0), which for Th >= 1 is at most ~ 5 ulp of the position and
///      velocity kernels (e.g. at Th = 1, b >> 1: C1 ~ 0.16/b, S ~ 0.46/b, T ~ 0.5/b).
///      (F-) b < kLmAsymptotic = 48: as written. There S and C can be much smaller than f(b) only
///      near Th = k pi (e.g. S ~ (1 - cos Th)/b + 2 pi / b^2 at Th ~ 2 pi), by at most a factor ~b/2pi
///      < 8, which matters only for a thrust along a single axis (then one block is S or C alone).
///      (F+) b >= 48: regrouped as S = [f(b) - f(a)] + (1 - cos Th) f(a) - sin Th g(a),
///      C = [g(b) - g(a)] + (1 - cos Th) g(a) + sin Th f(a), with the bracketed differences from the
///      asymptotic series differenced term by term (lm_fg_differences), so that no term cancels and
///      S, C keep relative accuracy even where they nearly vanish. The phase is used as the exact
///      double-double n t = th + th_lo (exact product error), since near those zeros the condition number with
///      respect to the phase is ~ Th / |Th - k pi|.
///  Measured over the 1292 reference cases of tests/cw/test_linear_mass.cpp: worst normwise error
///  4.7e-16 in (P), 1.6e-15 in (F-), 1.3e-15 in (F+), axis-aligned thrust included (2.7e-15 over
///  2.2e4 further random cases of the same box, checked during development). The naive Si/Ci difference formula (S = cos b (Si(a) - Si(b)) -
///  sin b (Ci(a) - Ci(b)), C1 = ln(a/b) - C, T = n t - b ln(a/b)) measured on the same box: 3e8 at
///  burnt fraction 1e-12, 4e-4 at 1e-6, 6e-9 at n t ~ 1e-6 near depletion; ~1e-14 only for n t >= 1
///  and burnt fraction >= 1/2.
///  T in both regimes is Th N_1(v), N_1(v) = 1 - log1p(v)/v = sum_j (-1)^j v^(j+1)/(j+2): the series
///  for v < 1/2, the subtraction (which then loses at most 2 bits) above.

#include <cmath>

#include "cw/detail/trig.hpp"
#include "cw/sici.hpp"

namespace cw::detail {

inline constexpr double kLmSmallPhase = 1.0;      ///< regime (P) below, (F) at and above (Th = n t)
inline constexpr double kLmForwardMoments = 0.5;  ///< N_k recursion forward for v >= this
inline constexpr int kLmMoments = 22;             ///< N_0..N_22: Th^22/22! < 1e-21 for Th < 1
inline constexpr double kLmAsymptotic = 48.0;     ///< (F): differenced asymptotic f, g for b >= this

/// The five kernels (dimensionless), see the file comment; V is double, or a batch of W states
/// (src/simd/, detail/simd_linear_mass.hpp) computed by the same templates with the same bits.
template <class V>
struct LmKernelsOf {
  V l0;  ///< int dth / (b + th) = ln(1 + v)
  V t;   ///< int th / (b + th)
  V s;   ///< int sin th / (b + th)
  V c1;  ///< int (1 - cos th) / (b + th)
  V x;   ///< int (th - sin th) / (b + th)
  V c;   ///< int cos th / (b + th)
};
using LmKernels = LmKernelsOf<double>;

/// Lane operations of the kernel templates below: a value type V, its mask (the type of V < V),
/// blend, all, any. This is double's; detail/simd_linear_mass.hpp specializes it for xsimd batches.
template <class V>
struct LmOps {
  using Mask = bool;
  static double select(bool m, double a, double b) noexcept { return m ? a : b; }
  static bool all(bool m) noexcept { return m; }
  static bool any(bool m) noexcept { return m; }
  static bool either(bool a, bool b) noexcept { return a || b; }
};

/// 1/k for k = 0..kLmMoments + 1 (entry 0 unused): the correctly rounded quotients 1.0 / k, so a
/// product with an entry has the bits of the division it replaces where the code divides 1 by k.
inline constexpr double kLmInverse[kLmMoments + 2] = {
    0.0,        1.0 / 1,  1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,  1.0 / 7,
    1.0 / 8,    1.0 / 9,  1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13, 1.0 / 14, 1.0 / 15,
    1.0 / 16,   1.0 / 17, 1.0 / 18, 1.0 / 19, 1.0 / 20, 1.0 / 21, 1.0 / 22, 1.0 / 23};

/// sum_(j >= 0) (-1)^j v^(j+1) / (j + k0) for 0 <= v < 1/2, in the lanes not `done` on entry
/// (the others return `first`, untouched): alternating with decreasing terms (ratio < v), summed
/// from `first` = v / k0 until a term no longer changes the sum (per lane: a lane that has converged
/// keeps its sum while the others go on), at most `limit` terms.
template <class V>
V lm_alternating_series(const V& v, const V& first, int k0, int limit,
                        typename LmOps<V>::Mask done) noexcept {
  using Ops = LmOps<V>;
  V p = v;
  V sum = first;
  for (int j = 1; j < limit; ++j) {
    p *= -v;
    const V next = sum + p / V(double(j + k0));
    done = Ops::either(done, next == sum);
    if (Ops::all(done)) break;
    sum = Ops::select(done, sum, next);
  }
  return sum;
}

/// N_1(v) = 1 - log1p(v) / v = int_0^1 w v / (1 + v w) dw, v >= 0, to a few ulp; l0 = log1p(v).
template <class V>
V lm_n1_of(const V& v, const V& l0) noexcept {
  using Ops = LmOps<V>;
  const typename Ops::Mask forward = v >= V(kLmForwardMoments);
  const V by_log = V(1.0) - l0 / v;
  if (Ops::all(forward)) return by_log;
  // sum_j (-1)^j v^(j+1) / (j + 2): alternating, terms decreasing (ratio < v < 1/2)
  const V series = lm_alternating_series(v, v / V(2.0), 2, 200, forward);
  return Ops::select(forward, by_log, series);
}

/// Moments N_0..N_K (K = kLmMoments) of the file comment; v > 0, l0 = log1p(v) = N_0.
template <class V>
void lm_moments_of(const V& v, const V& l0, V (&nk)[kLmMoments + 1]) noexcept {
  using Ops = LmOps<V>;
  constexpr int K = kLmMoments;
  const typename Ops::Mask forward = v >= V(kLmForwardMoments);
  nk[0] = l0;
  if (Ops::all(forward)) {
    const V iv = V(1.0) / v;
    for (int k = 1; k <= K; ++k) nk[k] = V(kLmInverse[k]) - nk[k - 1] * iv;
    return;
  }
  // N_K by its series, then backward (the lanes with v >= 1/2 forward, blended in).
  V back[K + 1];
  back[0] = l0;
  back[K] = lm_alternating_series(v, v / V(double(K + 1)), K + 1, 400, forward);
  for (int k = K; k >= 2; --k) back[k - 1] = v * (V(kLmInverse[k]) - back[k]);
  if (!Ops::any(forward)) {
    for (int k = 1; k <= K; ++k) nk[k] = back[k];
    return;
  }
  const V iv = V(1.0) / v;
  for (int k = 1; k <= K; ++k) nk[k] = Ops::select(forward, V(kLmInverse[k]) - nk[k - 1] * iv, back[k]);
}

/// Regime (P): Th < kLmSmallPhase; l0 = log1p(v).
template <class V>
LmKernelsOf<V> lm_kernels_small_phase_of(const V& th, const V& v, const V& l0) noexcept {
  V nk[kLmMoments + 1];
  lm_moments_of<V>(v, l0, nk);
  LmKernelsOf<V> k{};
  k.l0 = nk[0];
  k.t = th * nk[1];
  // term_k = (-1)^.. th^k / k! N_k, accumulated from the small end for the best rounding
  V pw[kLmMoments + 1];  // th^k / k!
  pw[0] = V(1.0);
  for (int i = 1; i <= kLmMoments; ++i) pw[i] = pw[i - 1] * th / V(double(i));
  V s(0.0), x(0.0), c1(0.0);
  for (int i = kLmMoments; i >= 1; --i) {
    const V term = pw[i] * nk[i];
    const bool neg = ((i - 1) / 2) % 2 == 1;  // i = 1,2: +; 3,4: -; 5,6: +; ...
    if (i % 2 == 1) {
      s += neg ? -term : term;
      if (i >= 3) x += neg ? term : -term;  // X = -(S - th N_1)
    } else {
      c1 += neg ? -term : term;
    }
  }
  k.s = s;
  k.x = x;
  k.c1 = c1;
  k.c = k.l0 - k.c1;
  return k;
}

/// Regime (P): Th < kLmSmallPhase.
inline LmKernels lm_kernels_small_phase(double th, double v) noexcept {
  return lm_kernels_small_phase_of<double>(th, v, std::log1p(v));
}

/// f(b) - f(a) and g(b) - g(a) for a = b (1 + v), b >= kLmAsymptotic, from the asymptotic series
/// (DLMF 6.12.3-6.12.4) f ~ sum_k (-1)^k (2k)! / x^(2k+1), g ~ sum_k (-1)^k (2k+1)! / x^(2k+2),
/// differenced term by term: b^-m - a^-m = b^-m D_m, D_m = 1 - (1 + v)^-m = -expm1(-m log1p(v)),
/// which has full relative precision for every v (no cancellation as a -> b). The series are
/// enveloping; for b >= 48 their smallest term is below e^-48 (48)^(1/2) ~ 1e-20 of the first, so
/// they are summed until the terms fall below 1e-18 of the sum.
inline void lm_fg_differences(double b, double l0, double& df, double& dg) noexcept {
  const double ib = 1.0 / b;
  const double ib2 = ib * ib;
  double pf = ib;        // (2k)! / b^(2k+1), signed
  double pg = ib2;       // (2k+1)! / b^(2k+2), signed
  df = pf * -std::expm1(-l0);
  dg = pg * -std::expm1(-2.0 * l0);
  for (int k = 1; k < 40; ++k) {
    pf *= -double((2 * k - 1) * (2 * k)) * ib2;
    pg *= -double((2 * k) * (2 * k + 1)) * ib2;
    const double tf = pf * -std::expm1(-double(2 * k + 1) * l0);
    const double tg = pg * -std::expm1(-double(2 * k + 2) * l0);
    df += tf;
    dg += tg;
    if (std::fabs(tf) <= 1e-18 * std::fabs(df) && std::fabs(tg) <= 1e-18 * std::fabs(dg)) break;
  }
}

/// Regime (F-) of lm_kernels_fg_aux (b < kLmAsymptotic), as a template over V: s0, c0 are sin th,
/// cos th, (fa, ga), (fb, gb) the auxiliary functions of a = b + th and b, l0 = log1p(v).
template <class V>
LmKernelsOf<V> lm_kernels_fg_near(const V& th, const V& th_lo, const V& v, const V& s0, const V& c0,
                                  const V& fa, const V& ga, const V& fb, const V& gb,
                                  const V& l0) noexcept {
  const V sn = s0 + th_lo * c0;
  const V cs = c0 - th_lo * s0;
  LmKernelsOf<V> k{};
  k.l0 = l0;
  k.t = th * lm_n1_of<V>(v, l0);
  k.s = fb - cs * fa - sn * ga;
  k.c = gb - cs * ga + sn * fa;
  k.c1 = k.l0 - k.c;
  k.x = k.t - k.s;
  return k;
}

/// Regime (F): Th >= kLmSmallPhase, through the auxiliary functions f, g.
/// `th_lo` is the rounding error of th = fl(n t) (th + th_lo = n t exactly, product_error): it is fed
/// into sin, cos and 1 - cos to first order, so that the phase is exact to ~eps^2 and the kernels
/// stay accurate for the exact inputs even where they vanish (e.g. S ~ (1 - cos Th) / b near
/// Th = 2 pi k, b >> 1, where a phase error of one ulp of Th would otherwise dominate).
/// `s0`, `c0` are sin th and cos th (shared with the homogeneous part by linear_mass_propagate);
/// `fa`, `fb` are f, g of a = b + th and of b (fb unused for b >= kLmAsymptotic), computed by the
/// caller (lm_kernels_fg, or the batch of src/simd/linear_mass_batch.cpp across states).
inline LmKernels lm_kernels_fg_aux(double th, double th_lo, double b, double v, double s0, double c0,
                                   const AuxFG<double>& fa, const AuxFG<double>& fb) noexcept {
  const double l0 = std::log1p(v);
  if (!(b >= kLmAsymptotic)) return lm_kernels_fg_near<double>(th, th_lo, v, s0, c0, fa.f, fa.g, fb.f, fb.g, l0);
  // S = (f(b) - f(a)) + (1 - cos Th) f(a) - sin Th g(a), C = (g(b) - g(a)) + (1 - cos Th) g(a)
  // + sin Th f(a): every term has full relative precision, so the absolute error is a few ulp of
  // the terms, which are each at most of the size of the kernel's natural scale Th/b.
  const double sn = s0 + th_lo * c0;
  const double omc = one_minus_cos(th) + th_lo * s0;
  LmKernels k{};
  k.l0 = l0;
  k.t = th * lm_n1_of<double>(v, l0);
  double df = 0.0, dg = 0.0;
  lm_fg_differences(b, k.l0, df, dg);
  k.s = df + omc * fa.f - sn * fa.g;
  k.c = dg + omc * fa.g + sn * fa.f;
  k.c1 = k.l0 - k.c;
  k.x = k.t - k.s;
  return k;
}

/// lm_kernels_fg_aux with f, g of a = b + th and (for b < kLmAsymptotic) of b computed here.
inline LmKernels lm_kernels_fg(double th, double th_lo, double b, double v, double s0,
                               double c0) noexcept {
  const AuxFG<double> fa = sici_aux(b + th);
  const AuxFG<double> fb = b < kLmAsymptotic ? sici_aux(b) : AuxFG<double>{0.0, 0.0};
  return lm_kernels_fg_aux(th, th_lo, b, v, s0, c0, fa, fb);
}

/// All kernels for phase th = fl(n t) > 0 (th_lo its rounding error), b = n (tau - t) > 0,
/// v = th / b; `sincos_th` is {sin th, cos th} when the caller has them, else null.
inline LmKernels lm_kernels(double th, double th_lo, double b, double v,
                            const double* sincos_th) noexcept {
  if (th < kLmSmallPhase) return lm_kernels_small_phase(th, v);
  if (sincos_th != nullptr) return lm_kernels_fg(th, th_lo, b, v, sincos_th[0], sincos_th[1]);
  return lm_kernels_fg(th, th_lo, b, v, std::sin(th), std::cos(th));
}

}  // namespace cw::detail
