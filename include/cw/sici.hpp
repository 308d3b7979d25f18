#pragma once
/// @file sici.hpp
/// Sine and cosine integrals Si, Ci and their auxiliary functions f, g (DLMF 6.2).
///
/// Units: the argument is dimensionless (in cw it is an angle in radians, e.g. n t for mean motion n
/// and time t). Domain: every real x; the accuracy target (a few ulp, see below) is stated for
/// |x| in [1e-300, 1e300], and results remain correct down to subnormal x and up to DBL_MAX.
///
///   Si(x) = int_0^x sin t / t dt                                      (DLMF 6.2.9)
///   Ci(x) = -int_x^inf cos t / t dt = gamma + ln x - int_0^x (1 - cos t)/t dt   (DLMF 6.2.11-6.2.13)
///   f(x)  = Ci(x) sin x - (Si(x) - pi/2) cos x                         (DLMF 6.2.17)
///   g(x)  = -Ci(x) cos x - (Si(x) - pi/2) sin x                        (DLMF 6.2.18)
/// so that Ci = f sin x - g cos x and Si = pi/2 - f cos x - g sin x (DLMF 6.2.19-6.2.20). For large
/// x, f ~ 1/x and g ~ 1/x^2 are smooth and positive while Si - pi/2 and Ci are tiny and
/// oscillatory; formulas that need those small quantities should be written in terms of f and g.
///
/// Precision: the computation is done in double for both instantiations; `float` results are the
/// double results rounded to float (so they are within ~0.5 float ulp). Measured double accuracy
/// against a 50-digit reference (tests/data/sici_reference.txt) is given in tests/cw/test_sici.cpp.
/// Ci has infinitely many zeros; near those beyond the second (x > 4) its error is absolute, about
/// one ulp of the envelope sqrt(f^2 + g^2) ~ 1/x. The first two zeros (0.6165..., 3.3842...) are
/// handled with zero-factored fits, so Ci keeps its relative accuracy there.
///
/// The functions are noexcept, allocation-free and need neither exceptions nor RTTI.

#include <limits>
#include <type_traits>

#include "cw/detail/sici_impl.hpp"

namespace cw {

/// Si(x) and Ci(x) evaluated together.
template <typename Scalar>
struct SiCi {
  Scalar si;  ///< Si(x)
  Scalar ci;  ///< Ci(|x|), the real part of Ci for x < 0 (as scipy.special.sici)
};

/// The auxiliary functions f(x), g(x) (DLMF 6.2.17-6.2.18).
template <typename Scalar>
struct AuxFG {
  Scalar f;  ///< f(x) = Ci(x) sin x - (Si(x) - pi/2) cos x; f(0) = pi/2, f ~ 1/x (DLMF 6.12.3)
  Scalar g;  ///< g(x) = -Ci(x) cos x - (Si(x) - pi/2) sin x; g(0+) = +inf, g ~ 1/x^2 (DLMF 6.12.4)
};

/// Si(x) and Ci(x).
///
/// Si is odd (DLMF 6.4). For x < 0, ci = Ci(|x|), the real part of the principal branch (DLMF 6.4:
/// Ci(-x +- i0) = Ci(x) +- i pi; the imaginary part is dropped). Special values: x = +-0: si = x,
/// ci = -inf; x = +-inf: si = +-pi/2, ci = 0 (DLMF 6.12.3-6.12.4 with f, g -> 0); NaN gives NaN.
template <typename Scalar>
SiCi<Scalar> sici(Scalar x) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::sici: Scalar must be float or double");
  const double xd = static_cast<double>(x);
  double si = 0.0;
  double ci = 0.0;
  if (xd != xd) {
    si = xd;
    ci = xd;
  } else if (xd == 0.0) {
    si = xd;  // keeps the sign of zero
    ci = -std::numeric_limits<double>::infinity();
  } else {
    const double ax = xd < 0.0 ? -xd : xd;
    if (ax == std::numeric_limits<double>::infinity()) {
      si = detail::kHalfPiHi;
      ci = 0.0;
    } else {
      detail::sici_positive(ax, si, ci);
    }
    if (xd < 0.0) si = -si;
  }
  return SiCi<Scalar>{static_cast<Scalar>(si), static_cast<Scalar>(ci)};
}

/// The auxiliary functions f(x) and g(x) of DLMF 6.2.17-6.2.18, for x >= 0.
///
/// They are accurate (relative error of a few ulp) over the whole range, in particular for large
/// x, where they are computed directly rather than from Si and Ci. Special values: x = 0:
/// f = pi/2, g = +inf (DLMF 6.2.17-6.2.18 with Ci ~ ln x); x = +inf: f = g = 0; x < 0 or NaN: NaN
/// (outside the domain; for negative x use the connection formulas of DLMF 6.4).
template <typename Scalar>
AuxFG<Scalar> sici_aux(Scalar x) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::sici_aux: Scalar must be float or double");
  const double xd = static_cast<double>(x);
  double f = 0.0;
  double g = 0.0;
  if (!(xd >= 0.0)) {
    f = std::numeric_limits<double>::quiet_NaN();
    g = f;
  } else if (xd == 0.0) {
    f = detail::kHalfPiHi;
    g = std::numeric_limits<double>::infinity();
  } else if (xd == std::numeric_limits<double>::infinity()) {
    f = 0.0;
    g = 0.0;
  } else {
    detail::sici_aux_positive(xd, f, g);
  }
  return AuxFG<Scalar>{static_cast<Scalar>(f), static_cast<Scalar>(g)};
}

/// Si(x), the sine integral (DLMF 6.2.9). See sici().
template <typename Scalar>
Scalar si(Scalar x) noexcept {
  return sici(x).si;
}

/// Ci(|x|), the cosine integral (DLMF 6.2.11), real part for x < 0. See sici().
template <typename Scalar>
Scalar ci(Scalar x) noexcept {
  return sici(x).ci;
}

}  // namespace cw
