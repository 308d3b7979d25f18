#pragma once
/// @file detail/sici_impl.hpp
/// Internals of cw/sici.hpp: coefficients and the double-precision kernels for Si, Ci, f, g.
///
/// Everything here works in double for x > 0 finite; the public templates in cw/sici.hpp handle
/// signs, 0, inf, NaN and the float instantiation (which rounds these double results).
///
/// Algorithm by range (x > 0):
///   Si:  x < 2      Taylor series Si(x) = x sum_k (-1)^k x^(2k) / ((2k+1)(2k+1)!)      (DLMF 6.6.5)
///        x >= 2     Si = pi/2 - f cos x - g sin x                                       (DLMF 6.2.20)
///   Ci:  x < 1/2    Ci = (gamma + ln x) + x^2 P(x^2), with gamma + ln x = ln(x e^gamma)
///                   evaluated with an exact product (fma) so it stays accurate near x = e^-gamma
///                   (DLMF 6.6.6)
///        [1/2, 1)   Ci = (x - x0) Q0(x), Chebyshev; x0 = 0.6165... the first zero of Ci
///        [1, 2)     Ci direct Chebyshev
///        [2, 4)     Ci = (x - x1) Q1(x), Chebyshev; x1 = 3.3842... the second zero of Ci
///        x >= 4     Ci = f sin x - g cos x                                              (DLMF 6.2.19)
///   f,g: x < 1/2    from Si and Ci by their definitions (DLMF 6.2.17-6.2.18), rearranged so that
///                   no cancellation occurs: f = pi/2 + [Ci sin x - Si cos x - (pi/2)(1 - cos x)],
///                   g = -Ci cos x + (pi/2 - Si) sin x
///        [1/2, 64)  a Chebyshev series per octave [2^k, 2^(k+1)], in u = x / 2^(k-1) - 3, which is
///                   exact in floating point; of f and g on [1/2, 2), of the flatter x f and x^2 g
///                   (both -> 1) from 2 on
///        x >= 64    asymptotic series x f ~ sum (-1)^k (2k)!/x^(2k), x^2 g ~ sum (-1)^k (2k+1)!/x^(2k)
///                   (DLMF 6.12.3-6.12.4); enveloping for x > 0, truncation error < 1e-18 at x = 64
/// All coefficients are generated with mpmath by tools/gen_sici_tables.py into
/// cw/detail/sici_tables.hpp (do not edit that file; regenerate it); the Chebyshev series are
/// truncated where the dropped tail is below 2e-19 relative.
/// Near the zeros of Ci beyond x1 the error of Ci is absolute, about one ulp of the envelope
/// sqrt(f^2 + g^2) ~ 1/x, which is what the sin/cos representation can deliver.

#include <cmath>
#include <cstddef>

#include "cw/detail/sici_tables.hpp"

namespace cw::detail {

/// Horner evaluation of sum_k c[k] t^k.
template <std::size_t N>
inline double sici_horner(const double (&c)[N], double t) noexcept {
  double r = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) r = std::fma(r, t, c[k]);
  return r;
}

/// Clenshaw evaluation of c[0] + sum_{k>=1} c[k] T_k(u) (c[0] is stored already halved).
template <std::size_t N>
inline double sici_clenshaw(const double (&c)[N], double u) noexcept {
  const double u2 = 2.0 * u;
  double b1 = 0.0;
  double b2 = 0.0;
  for (std::size_t k = N - 1; k >= 1; --k) {
    const double b0 = std::fma(u2, b1, c[k] - b2);
    b2 = b1;
    b1 = b0;
  }
  return std::fma(u, b1, c[0] - b2);
}

/// gamma + ln x for 0 < x <= 1/2 (or any finite x > 0), accurate also where it is small: it is
/// ln(p) with p = x e^gamma held as an unevaluated sum p_hi + p_lo.
inline double sici_gamma_plus_log(double x) noexcept {
  if (x < 0x1p-1000) return std::log(x) + kEulerGamma;  // |result| > 690: no cancellation
  const double p = x * kExpGammaHi;
  const double p_lo = std::fma(x, kExpGammaHi, -p) + x * kExpGammaLo;
  return std::log(p) + p_lo / p;
}

/// g = p / x^2, with x^2 = xx + xx_lo held exactly (one rounding less than p / (x * x)).
inline double sici_over_square(double p, double x) noexcept {
  if (x < 0x1p500) {
    const double xx = x * x;
    const double xx_lo = std::fma(x, x, -xx);
    const double q = p / xx;
    return std::fma(-q, xx_lo / xx, q);
  }
  const double r = 1.0 / x;
  return (p * r) * r;  // the result is ~1/x^2: subnormal or zero here
}

/// f and g for x >= 1/2 (finite).
inline void sici_aux_large(double x, double& f, double& g) noexcept {
  if (x < 2.0) {
    if (x < 1.0) {
      const double u = 4.0 * x - 3.0;
      f = sici_clenshaw(kFChebHalf, u);
      g = sici_clenshaw(kGChebHalf, u);
    } else {
      const double u = 2.0 * x - 3.0;
      f = sici_clenshaw(kFCheb1, u);
      g = sici_clenshaw(kGCheb1, u);
    }
    return;
  }
  // From here on the fits and the asymptotic series give x f(x) and x^2 g(x).
  double pf = 0.0;
  double pg = 0.0;
  if (x < 64.0) {
    if (x < 8.0) {
      if (x < 4.0) {
        const double u = x - 3.0;
        pf = sici_clenshaw(kFCheb2, u);
        pg = sici_clenshaw(kGCheb2, u);
      } else {
        const double u = 0.5 * x - 3.0;
        pf = sici_clenshaw(kFCheb4, u);
        pg = sici_clenshaw(kGCheb4, u);
      }
    } else if (x < 16.0) {
      const double u = 0.25 * x - 3.0;
      pf = sici_clenshaw(kFCheb8, u);
      pg = sici_clenshaw(kGCheb8, u);
    } else if (x < 32.0) {
      const double u = 0.125 * x - 3.0;
      pf = sici_clenshaw(kFCheb16, u);
      pg = sici_clenshaw(kGCheb16, u);
    } else {
      const double u = 0.0625 * x - 3.0;
      pf = sici_clenshaw(kFCheb32, u);
      pg = sici_clenshaw(kGCheb32, u);
    }
  } else {
    // Asymptotic series in t = 1/x^2 (t only scales corrections below 2.5e-4, so r*r is ample).
    const double r = 1.0 / x;
    const double t = r * r;
    pf = sici_horner(kFAsymptotic, t);
    pg = sici_horner(kGAsymptotic, t);
  }
  f = pf / x;
  g = sici_over_square(pg, x);
}

// Every std::fma above is a call into libm unless the compiler may emit the fma instruction
// (__FMA__, e.g. -march=haswell); a call per Horner / Clenshaw step costs more than the step. On
// x86-64 with GCC or Clang, sici_aux_large therefore also exists compiled for CPUs with fma, with
// everything inlined so that each std::fma is the instruction, and is chosen at run time when the
// CPU has fma. The arithmetic, and so every result, is the same in both versions (fma is exact
// rounding in hardware and in libm).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__FMA__)
#define CW_SICI_FMA_DISPATCH 1
__attribute__((target("fma"), flatten)) inline void sici_aux_large_fma(double x, double& f,
                                                                       double& g) noexcept {
  sici_aux_large(x, f, g);
}

inline bool sici_cpu_has_fma() noexcept {
  // __builtin_cpu_init: the feature query may run before the constructors that set it up
  // (a static initializer of the caller's).
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("fma") != 0);
  return has;
}
#endif

/// sici_aux_large through the fastest exact-fma version this CPU runs.
inline void sici_aux_large_dispatch(double x, double& f, double& g) noexcept {
#if defined(CW_SICI_FMA_DISPATCH)
  if (sici_cpu_has_fma()) {
    sici_aux_large_fma(x, f, g);
    return;
  }
#endif
  sici_aux_large(x, f, g);
}

/// Si(x) for 0 < x < 2.
inline double sici_si_small(double x) noexcept { return x * sici_horner(kSiTaylor, x * x); }

/// Ci(x) for 0 < x < 4.
inline double sici_ci_small(double x) noexcept {
  if (x < 0.5) {
    const double t = x * x;
    return sici_gamma_plus_log(x) + t * sici_horner(kCinTaylor, t);
  }
  if (x < 1.0) {
    const double d = (x - kCiZero0Hi) - kCiZero0Lo;  // x - kCiZero0Hi is exact (Sterbenz)
    return d * sici_clenshaw(kCiChebHalf, 4.0 * x - 3.0);
  }
  if (x < 2.0) return sici_clenshaw(kCiCheb1, 2.0 * x - 3.0);
  const double d = (x - kCiZero1Hi) - kCiZero1Lo;  // exact first difference again
  return d * sici_clenshaw(kCiCheb2, x - 3.0);
}

/// Si(x) and Ci(x) for finite x > 0.
inline void sici_positive(double x, double& si, double& ci) noexcept {
  if (x < 4.0) {
    ci = sici_ci_small(x);
    if (x < 2.0) {
      si = sici_si_small(x);
      return;
    }
  }
  double f = 0.0;
  double g = 0.0;
  sici_aux_large_dispatch(x, f, g);
  const double s = std::sin(x);
  const double c = std::cos(x);
  // Si = pi/2 - (f cos x + g sin x); adding the tail of pi/2 first keeps the constant exact.
  si = kHalfPiHi + (kHalfPiLo - std::fma(f, c, g * s));
  if (x >= 4.0) ci = std::fma(f, s, -(g * c));
}

/// f(x) and g(x) for finite x > 0.
inline void sici_aux_positive(double x, double& f, double& g) noexcept {
  if (x >= 0.5) {
    sici_aux_large_dispatch(x, f, g);
    return;
  }
  // f = (pi/2) cos x + Ci sin x - Si cos x, with cos x = 1 - h, h = 2 sin^2(x/2): the terms of
  // d = -(pi/2) h + Ci sin x - Si cos x all have the sign of f - pi/2 < 0 here (Ci < 0 for
  // x < 0.6165), so f = pi/2 + d is free of cancellation and the constant stays exact.
  const double ci = sici_ci_small(x);
  const double si = sici_si_small(x);
  const double s = std::sin(x);
  const double c = std::cos(x);
  const double sh = std::sin(0.5 * x);
  const double h = 2.0 * sh * sh;
  const double d = std::fma(ci, s, -std::fma(kHalfPiHi, h, si * c));
  f = kHalfPiHi + std::fma(kHalfPiLo, c, d);
  // g = -Ci cos x + (pi/2 - Si) sin x: both terms are positive for x < e^-gamma.
  const double si_shift = (kHalfPiHi - si) + kHalfPiLo;  // pi/2 - Si = -si(x) (DLMF 6.2.10)
  g = std::fma(-ci, c, si_shift * s);
}

}  // namespace cw::detail
