#pragma once
/// @file detail/exponential_mass_impl.hpp
/// Internals of cw/exponential_mass.hpp: the thrust kernels of an exponential-mass arc,
/// evaluated to full double precision in every regime.
///
/// Notation (see cw/exponential_mass.hpp): w(s) = gamma / (chi e^(gamma s) + 1) (the thrust
/// acceleration per unit A = sgn ve), th(s) = n (t - s), and the kernels K[h] = int_0^t h(th) w ds:
///   L0 = K[1] = ln((chi + 1) / (chi + e^(-gamma t)))   (Tsiolkovsky: velocity gained as n -> 0)
///   T  = K[th],  S = K[sin th],  C1 = K[1 - cos th],  X = K[th - sin th],  C = K[cos th].
/// Position is (Ax S + 2 Ay C1, -2 Ax C1 + Ay (T - 4 X), Az S) / n, velocity
/// (Ax C + 2 Ay S, -2 Ax S + Ay (L0 - 4 C1), Az C), so each kernel needs an absolute error of a few
/// ulp of the largest kernel of its block; for n t -> 0 this means relative accuracy for
/// S ~ T ~ n t L0, C1 ~ (n t)^2 L0 / 2 and X ~ (n t)^3 L0 / 6 (none of them may be formed as a
/// difference such as L0 - C or T - S).
///
/// Singularities of the integrand: w is analytic except for simple poles at
/// gamma s = ln(1/chi) + i pi (2k + 1), a distance pi / gamma from the real axis for every chi;
/// h(th) is entire. The geometric expansions of w used by the dissertation (40)-(52),
///   w = gamma sum_(k>=1) (-1)^(k+1) (e^(-gamma s) / chi)^k          (|q| = e^(-gamma s)/chi < 1),
///   w = gamma sum_(k>=0) (-1)^k (chi e^(gamma s))^k                 (chi e^(gamma s) < 1),
/// converge geometrically with ratio q resp. 1/q and not at all at s* = ln(1/chi)/gamma (q = 1);
/// the dissertation's form needs chi > 1 and its convergence rate is 1/chi at s = 0.
///
/// Regimes (thresholds in the constants below; errors measured in tests/cw/test_exponential_mass.cpp
/// over the 1404 cases of tests/data/exponential_mass_reference.txt: worst normwise relative error of
/// the position and velocity blocks of the thrust part, double):
///  (G) geometric series, chi >= kEmSeriesChi = 4 and n t >= kEmSeriesPhase = 1 (measured 1.7e-15):
///      the dissertation's closed form (40)-(52) (corrected), w expanded in e^(-gamma s)/chi (ratio
///      <= 1/4 on all of [0, t]), term k integrated exactly, with beta = k gamma:
///        int_0^t e^(-beta s) e^(i th) ds = (e^(i n t) - e^(-beta t)) / (beta + i n),   in real form
///          C_k = (beta d + n sin n t) / (beta^2 + n^2),  S_k = (beta sin n t - n d) / (beta^2 + n^2),
///          d = cos n t - e^(-beta t) = -expm1(-beta t) - (1 - cos n t)   (two accurate terms),
///        int_0^t e^(-beta s) th ds = n t^2 phi2(beta t),  phi2(x) = (x - 1 + e^-x) / x^2
///      (Taylor series for x < 1), against the dissertation's (k gamma t - 1 + e^(-k gamma t)) /
///      (k gamma)^2, which cancels for small gamma t. With the phase n t in double-double the real
///      form keeps S_k, C_k relatively accurate where they nearly vanish (e.g. C_k ~ -2 beta / n^2 at
///      n t = pi), which the complex product e^(i n t) * (...) does not. n t >= 1 keeps
///      |beta + i n| t >= 1, so the only cancellations left are the inherent ones. The terms alternate
///      and decrease at least by 1/4 (<= 33 terms to 1e-18 of the sum). C1 = L0 - C, X = T - S are
///      differences, which for n t >= 1 costs at most a small factor (C1 and X are then at least ~1/6
///      of the largest kernel of their block, except where the block itself nearly vanishes).
///  (QG) chi < 4, gamma > n: the arc is split at s2 with chi e^(gamma s2) = 4 (em_split, exactly
///      s2 + L = t), [s2, t] is regime (G) for an arc of length L with chi' = chi e^(gamma s2) = 4,
///      [0, s2] (where chi e^(gamma s) <= 4, gamma s2 <= ln 4000 < 8.3) is (Q). Used when
///      n L >= 1 (else (Q)); measured 6.1e-16. This replaces, for chi < 1, the dissertation-style
///      expansion in chi e^(gamma s) on [0, s*]: that one converges only geometrically with ratio
///      -> 1 at s*, so the region around s* needs the quadrature anyway, and on [0, s2] the
///      quadrature costs at most 5 panels from gamma.
///  (Q) everything else (n t < 1: measured 4.3e-16; n t >= 1: 1.5e-15): composite Gauss-Legendre
///      quadrature of the analytic integrand, 20 nodes per panel, panels of length L with
///      gamma L <= 2 and n L <= 8, every h(th) evaluated without cancellation (1 - cos = 2 sin^2,
///      th - sin th by its series, detail/trig.hpp), the phase th = n t - n s carried in
///      double-double (so that sin, cos stay relatively accurate near their zeros), u = chi e^(gamma s)
///      from whichever of chi exp(gamma s), exp(fma(gamma, s, ln chi)) has the smaller argument, and
///      the panel sums added with Neumaier's compensated summation (a plain running sum over ~30
///      panels measured 5e-15 instead of 1.5e-15).
///      Error bound (Trefethen, ATAP Thm 19.3: |I - I_N| <= 64 M / (15 (rho^2 - 1) rho^(2N)) on
///      [-1, 1] for f analytic with |f| <= M inside the Bernstein ellipse E_rho): with the panel
///      half-length hh, gamma hh <= 1 puts the poles of w at |Im x| >= pi. On E_rho with rho = 4
///      (semi-axes 2.125, 1.875): |Im gamma s| <= 1.875 < pi, |1 + u| >= |1 + |u| e^(1.875 i)|
///      >= 0.954 and (1 + |u|) / |1 + u| <= 1.69, |d ln w / ds| <= gamma so |w| <= 1.69 e^(3.125)
///      w_min ~ 39 w_min (w_min the smallest w on the panel), and |sin|, |cos| <= cosh(1.875 n hh)
///      <= cosh(7.5) ~ 904 for n hh <= 4. So the error is <= hh 64 * 39 * 904 / (15 * 15 * 4^40)
///      w_min ~ 8e-21 hh w_min, i.e. < 5e-21 of the panel's int w (for the kernels that vanish like
///      th^p as th -> 0 the same argument applied to h(th) / th^p bounds the relative error by
///      (1 + 2.125)^p times that). N = 16 would give only ~5e-16.
///      Tail cut: int_s^t w <= e^(-gamma s)/chi, so beyond gamma s_c = ln(1e20) - ln(chi log1p(1/chi))
///      (<= 51.0 for chi >= 1e-3) the integral is below 1e-20 of L0; for gamma t > 2 gamma s_c the
///      quadrature runs over [0, s_c] only (the tail's |h| <= max(1, th) is bounded by the head's
///      weight, see the test's measured worst case). Cost: at most 26 panels from gamma and 8 from the
///      phase (n t <= 60), i.e. <= ~700 integrand evaluations (measured worst ~30 us, n t < 1 with
///      gamma t = 1e3; typical 2-6 us).
///      (Q-I) n t >= 1 and gamma <= n (slow mass flow over many revolutions): S and C are taken from
///      their forms integrated by parts (see em_kernels_quadrature), whose integrands
///      (1 - cos th) g and (1 - cos th) g2 do not oscillate about zero: the direct quadrature of
///      sin th w, cos th w has an absolute error ~ eps int |w|, which at n t ~ k pi with gamma t ~ 1e-8
///      is 1e9 times S or C for a single-axis thrust (measured 5.5e-8 before, 1.5e-15 after).
///  L0 is always the closed form log1p(-expm1(-gamma t) / (chi + e^(-gamma t))), exact to a few ulp.

#include <cmath>

#include "cw/detail/trig.hpp"

namespace cw::detail {

inline constexpr double kEmSeriesChi = 4.0;    ///< regime (G) needs chi >= this (series ratio <= 1/4)
inline constexpr double kEmSeriesPhase = 1.0;  ///< ... and n t >= this
inline constexpr int kEmSeriesMaxTerms = 40;   ///< 4^-40 < 1e-24
inline constexpr double kEmTailDigits = 46.0517018598809136;  ///< ln(1e20): tail cut of (Q)
inline constexpr double kEmPanelGamma = 2.0;   ///< (Q): gamma L <= this (gamma hh <= 1)
inline constexpr double kEmPanelPhase = 8.0;   ///< (Q): n L <= this (n hh <= 4)

/// The six kernels (dimensionless), see the file comment.
struct EmKernels {
  double l0;  ///< int w
  double t;   ///< int th w
  double s;   ///< int sin th w
  double c1;  ///< int (1 - cos th) w
  double x;   ///< int (th - sin th) w
  double c;   ///< int cos th w
};

/// 20-point Gauss-Legendre rule on [0, 1], symmetric: nodes u_j and 1 - u_j (u_j = (1 - x_j)/2 for
/// the positive Legendre roots x_j, so the nodes near the ends keep their relative precision),
/// weights w_j / 2 (sum over both halves = 1). 20 digits, from mpmath at 40 digits.
inline constexpr double kEmGlNode[10] = {
    0.0034357004074525376069, 0.018014036361043104366, 0.043882785874337047066,
    0.080441514088890588303,  0.12683404676992460369,  0.18197315963674248727,
    0.244566499024586451,     0.31314695564229021966,  0.38610707442917746096,
    0.46173673943325133312};
inline constexpr double kEmGlWeight[10] = {
    0.0088070035695760591559, 0.020300714900193470666, 0.031336024167054531785,
    0.041638370788352374362,  0.050965059908620217518, 0.059097265980759208656,
    0.065844319224588313449,  0.071048054659191025665, 0.074586493236301873394,
    0.076376693565362925349};

/// L0 = ln((chi + 1) / (chi + e^(-gamma t))) = log1p((1 - e^(-gamma t)) / (chi + e^(-gamma t))).
inline double em_l0(double chi, double gt) noexcept {
  const double e = std::exp(-gt);
  return std::log1p(-std::expm1(-gt) / (chi + e));
}

/// phi2(x) = (x - 1 + e^-x) / x^2, x >= 0, a few ulp.
inline double em_phi2(double x) noexcept {
  if (x < 1.0) {
    // sum_j (-x)^j / (j + 2)!
    double term = 0.5, sum = 0.5;
    for (int j = 1; j < 30; ++j) {
      term *= -x / double(j + 2);
      sum += term;
      if (std::fabs(term) <= 1e-18 * sum) break;
    }
    return sum;
  }
  return (x + std::expm1(-x)) / (x * x);
}

/// Regime (G): chi >= kEmSeriesChi, n t >= kEmSeriesPhase. th + th_lo = n t (double-double).
inline EmKernels em_kernels_series(double n, double t, double chi, double gamma, double th,
                                   double th_lo) noexcept {
  EmKernels k{};
  k.l0 = em_l0(chi, gamma * t);
  const double sn = std::sin(th) + th_lo * std::cos(th);
  const double omc = one_minus_cos(th) + th_lo * std::sin(th);
  double ck = gamma / chi;  // gamma (-1)^(k+1) / chi^k
  double sc = 0.0, ss = 0.0, tk = 0.0;
  for (int j = 1; j <= kEmSeriesMaxTerms; ++j) {
    const double beta = double(j) * gamma;
    // int_0^t e^(-beta s) e^(i n (t - s)) ds = (e^(i n t) - e^(-beta t)) / (beta + i n), in real
    // form with d = cos(n t) - e^(-beta t) = -expm1(-beta t) - (1 - cos(n t)) (two accurate terms):
    //   C_k = (beta d + n sin(n t)) / (beta^2 + n^2),  S_k = (beta sin(n t) - n d) / (beta^2 + n^2)
    // so that C_k, S_k keep relative accuracy where they nearly vanish (n t near k pi, e.g.
    // C_k ~ -2 beta / n^2 at n t = pi); n t >= 1 keeps |beta + i n| t >= 1 (no cancellation in d
    // beyond the inherent one).
    const double d = -std::expm1(-beta * t) - omc;
    const double den = beta * beta + n * n;
    const double tc = ck * (beta * d + n * sn) / den;
    const double ts = ck * (beta * sn - n * d) / den;
    const double tt = ck * n * t * t * em_phi2(beta * t);
    sc += tc;
    ss += ts;
    tk += tt;
    if (std::fabs(tc) + std::fabs(ts) <= 1e-18 * (std::fabs(sc) + std::fabs(ss)) &&
        std::fabs(tt) <= 1e-18 * std::fabs(tk))
      break;
    ck = -ck / chi;
  }
  k.c = sc;
  k.s = ss;
  k.t = tk;
  k.c1 = k.l0 - k.c;
  k.x = k.t - k.s;
  return k;
}

/// Regime (Q): composite Gauss-Legendre quadrature (see the file comment). With `ibp` (regime
/// (Q-I): n t >= 1 and gamma <= n), S and C are taken from their integrated-by-parts forms
///   S = [w(0) (1 - cos n t) - int (1 - cos th) g ds] / n,
///   C = [w(0) sin n t - g(0) (1 - cos n t) / n + int (1 - cos th) g2 ds / n] / n,
/// g = -w' = w (gamma - w) = gamma^2 u / (1 + u)^2 >= 0, g2 = -g' = w'' = gamma^3 u (u - 1) / (1 + u)^3,
/// u = chi e^(gamma s): the integrands no longer oscillate about zero, so S and C keep their
/// relative accuracy where w varies slowly over many revolutions and S or C nearly vanishes
/// (n t near k pi), which the direct quadrature of sin th w, cos th w (error ~ eps int |w|) cannot.
/// `head` > 0 restricts the quadrature to s in [0, head] (regime (QG), no tail cut, no
/// integration by parts; the phase is still th = n (t - s)); L0 is then not set.
inline EmKernels em_kernels_quadrature(double n, double t, double chi, double gamma, double th,
                                       double th_lo, double head = 0.0) noexcept {
  EmKernels k{};
  const double gt = gamma * t;
  k.l0 = head > 0.0 ? 0.0 : em_l0(chi, gt);
  const bool ibp = head <= 0.0 && th >= kEmSeriesPhase && gamma <= n;
  const double lchi = std::log(chi);
  const double gsc = kEmTailDigits - std::log(chi * std::log1p(1.0 / chi));
  const double send = head > 0.0 ? head : (gt > 2.0 * gsc ? gsc / gamma : t);
  const double pg = std::ceil(gamma * send / kEmPanelGamma);
  const double pn = std::ceil(n * send / kEmPanelPhase);
  const int panels = static_cast<int>(std::fmax(1.0, std::fmax(pg, pn)));
  const double len = send / double(panels);
  // Panel sums are accumulated across panels with Neumaier's compensated summation (up to ~35
  // panels: a plain running sum would add ~sqrt(panels) eps of relative rounding error).
  constexpr int kSums = 7;  // T, S, C1, X, C, int (1 - cos) g, int (1 - cos) g2
  double tot[kSums] = {0, 0, 0, 0, 0, 0, 0};
  double comp[kSums] = {0, 0, 0, 0, 0, 0, 0};
  for (int p = 0; p < panels; ++p) {
    double st = 0.0, ss = 0.0, sc1 = 0.0, sx = 0.0, sc = 0.0, sg = 0.0, sg2 = 0.0;
    const double a = len * double(p);
    const double b = p + 1 == panels ? send : len * double(p + 1);
    const double l = b - a;
    for (int j = 0; j < 10; ++j) {
      for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? a + l * kEmGlNode[j] : b - l * kEmGlNode[j];
        // th = n t - n s in double-double: (th + th_lo) - (q + q_lo), then Fast2Sum
        const double q = n * s;
        const double q_lo = std::fma(n, s, -q);
        const double hi = th - q;             // q <= th (s <= t)
        const double hi_err = (th - hi) - q;  // exact error of hi (Fast2Sum, |th| >= |q|)
        const double lo = hi_err + (th_lo - q_lo);
        const double x = hi + lo;
        const double xl = lo - (x - hi);
        const double h2 = std::sin(0.5 * x);
        const double c2 = std::cos(0.5 * x);
        const double omc0 = 2.0 * h2 * h2;
        const double sn0 = 2.0 * h2 * c2;
        const double omc = omc0 + xl * sn0;
        const double xms = x_minus_sin(x) + xl * omc0;
        // u = chi e^(gamma s) = e^y, y = gamma s + ln chi with one rounding (fma): its relative
        // error is eps (1 + min(gamma s, |y|)) by taking whichever form has the smaller argument
        // (exp(gamma s) is exact to eps gamma s; exp(y) to eps |y|, small around u ~ 1).
        const double gs = gamma * s;
        const double y = std::fma(gamma, s, lchi);
        const double u = gs <= std::fabs(y) ? chi * std::exp(gs) : std::exp(y);
        const double wq = kEmGlWeight[j] * l;
        const double w = gamma / (1.0 + u);
        const double ww = wq * w;
        st += ww * (x + xl);
        sc1 += ww * omc;
        sx += ww * xms;
        if (ibp) {
          const double g = w * (gamma * u / (1.0 + u));
          const double g2 = g * (gamma * std::expm1(y) / (1.0 + u));
          sg += wq * g * omc;
          sg2 += wq * g2 * omc;
        } else {
          ss += ww * (sn0 + xl * (1.0 - omc0));
          sc += ww * ((1.0 - omc0) - xl * sn0);
        }
      }
    }
    const double part[kSums] = {st, ss, sc1, sx, sc, sg, sg2};
    for (int i = 0; i < kSums; ++i) {
      const double sum = tot[i] + part[i];
      comp[i] += std::fabs(tot[i]) >= std::fabs(part[i]) ? (tot[i] - sum) + part[i]
                                                          : (part[i] - sum) + tot[i];
      tot[i] = sum;
    }
  }
  const double st = tot[0] + comp[0], ss = tot[1] + comp[1], sc1 = tot[2] + comp[2];
  const double sx = tot[3] + comp[3], sc = tot[4] + comp[4], sg = tot[5] + comp[5];
  const double sg2 = tot[6] + comp[6];
  k.t = st;
  k.c1 = sc1;
  k.x = sx;
  if (ibp) {
    const double sn = std::sin(th) + th_lo * std::cos(th);
    const double omct = one_minus_cos(th) + th_lo * std::sin(th);
    const double w0 = gamma / (1.0 + chi);
    const double g0 = w0 * (gamma * chi / (1.0 + chi));
    const double in = 1.0 / n;
    k.s = (w0 * omct - sg) * in;
    k.c = (w0 * sn - (g0 * omct - sg2) * in) * in;
  } else {
    k.s = ss;
    k.c = sc;
  }
  return k;
}

/// Split point of regime (QG): s2 with chi e^(gamma s2) = kEmSeriesChi, adjusted by at most an ulp
/// so that s2 + (t - s2) = t exactly (Sterbenz), and the length L = t - s2 of the series part.
inline void em_split(double t, double chi, double gamma, double& s2, double& len) noexcept {
  const double raw = std::log(kEmSeriesChi / chi) / gamma;
  if (raw <= 0.5 * t) {
    len = t - raw;  // >= t/2, so t - len is exact
    s2 = t - len;
  } else {
    s2 = raw;
    len = t - s2;  // exact: t/2 < s2 <= t
  }
}

/// Regime of the inputs: 0 = (Q), 1 = (G), 2 = (QG).
inline int em_regime(double n, double t, double chi, double gamma) noexcept {
  const double th = n * t;
  if (th < kEmSeriesPhase) return 0;
  if (chi >= kEmSeriesChi) return 1;
  if (!(gamma > n)) return 0;
  double s2 = 0.0, len = 0.0;
  em_split(t, chi, gamma, s2, len);
  return n * len >= kEmSeriesPhase ? 2 : 0;
}

/// All kernels; th = fl(n t), th_lo its rounding error; n, t, chi, gamma > 0.
inline EmKernels em_kernels(double n, double t, double chi, double gamma, double th,
                            double th_lo) noexcept {
  const int regime = em_regime(n, t, chi, gamma);
  if (regime == 1) return em_kernels_series(n, t, chi, gamma, th, th_lo);
  if (regime == 0) return em_kernels_quadrature(n, t, chi, gamma, th, th_lo);
  // (QG): quadrature on [0, s2], where chi e^(gamma s) <= 4 (<= 5 panels from gamma), series on
  // [s2, t], which is regime (G) for the arc [0, L] with chi' = chi e^(gamma s2) = 4 (ratio 1/4).
  double s2 = 0.0, len = 0.0;
  em_split(t, chi, gamma, s2, len);
  const EmKernels h = em_kernels_quadrature(n, t, chi, gamma, th, th_lo, s2);
  const double thl = n * len;
  const double thl_lo = std::fma(n, len, -thl);
  const double gs2 = gamma * s2;
  const double y2 = std::fma(gamma, s2, std::log(chi));
  const double chi2 = gs2 <= std::fabs(y2) ? chi * std::exp(gs2) : std::exp(y2);
  const EmKernels g = em_kernels_series(n, len, chi2, gamma, thl, thl_lo);
  EmKernels k{};
  k.l0 = em_l0(chi, gamma * t);
  k.t = h.t + g.t;
  k.s = h.s + g.s;
  k.c1 = h.c1 + g.c1;
  k.x = h.x + g.x;
  k.c = h.c + g.c;
  return k;
}

}  // namespace cw::detail
