#pragma once
/// @file detail/roots.hpp
/// The library's one bracketed root finder: Brent's method (R. P. Brent, Algorithms for
/// Minimization without Derivatives, 1973, ch. 4, procedure "zero").
///
/// Frame, state order, units: none (a scalar function of a scalar; the caller's units).
///
/// Given f(a), f(b) of opposite signs, every iterate keeps a bracket [b, c] of the root with
/// |f(b)| <= |f(c)|, and tries inverse quadratic interpolation (or the secant) through the last
/// three points; a step that is not small enough (less than half of the step before last, inside
/// the bracket) is replaced by bisection, so the bracket at least halves every two iterations and
/// the iteration ends after at most ~2 log2((b - a) / tol) + a few steps, superlinearly fast for a
/// smooth simple root. Termination: |c - b| / 2 <= tol = 2 eps |b| + xtol / 2, or f(b) = 0.
/// noexcept, no heap; the caller's function must be noexcept-safe.

#include <cmath>
#include <limits>

namespace cw {
namespace detail {

enum class RootStatus {
  kConverged = 0,      ///< the bracket is within the tolerance, or f(x) = 0 exactly
  kNotBracketed = 1,   ///< f(a), f(b) of the same strict sign (or not finite): no search made
  kMaxIterations = 2,  ///< the iteration cap was reached; x is the best point so far
};

/// A root and the bracket it ends with: the root lies between x and other (f(x), f(other) of
/// opposite signs or f(x) = 0), |f(x)| <= |f(other)|.
template <typename Scalar>
struct RootResult {
  Scalar x = Scalar(0);
  Scalar fx = Scalar(0);
  Scalar other = Scalar(0);
  Scalar f_other = Scalar(0);
  int iterations = 0;
  RootStatus status = RootStatus::kNotBracketed;

  [[nodiscard]] bool ok() const noexcept { return status == RootStatus::kConverged; }
};

/// Brent's root of f in [a, b] from the known end values fa = f(a), fb = f(b) (callers that have
/// sampled f already pass them). `xtol` >= 0 is an absolute tolerance on x added to the relative
/// 2 eps |x|; `max_iter` caps the evaluations of f.
template <typename Scalar, typename F>
RootResult<Scalar> brent_root(F&& f, Scalar a, Scalar b, Scalar fa, Scalar fb, Scalar xtol,
                              int max_iter = 200) noexcept {
  using std::abs;
  RootResult<Scalar> out;
  if (fa == Scalar(0) || fb == Scalar(0)) {  // a root at an end (a first when both)
    const bool at_a = fa == Scalar(0);
    out = {at_a ? a : b, Scalar(0), at_a ? b : a, at_a ? fb : fa, 0, RootStatus::kConverged};
    return out;
  }
  if (!((fa < Scalar(0)) != (fb < Scalar(0))) || !std::isfinite(fa) || !std::isfinite(fb)) {
    out = {abs(fa) <= abs(fb) ? a : b, abs(fa) <= abs(fb) ? fa : fb, abs(fa) <= abs(fb) ? b : a,
           abs(fa) <= abs(fb) ? fb : fa, 0, RootStatus::kNotBracketed};
    return out;
  }
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  Scalar c = a, fc = fa;
  Scalar d = b - a, e = d;  // last step and the one before
  for (int it = 1;; ++it) {
    if ((fb > Scalar(0)) == (fc > Scalar(0))) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (abs(fc) < abs(fb)) {  // b the best point so far
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const Scalar tol = Scalar(2) * eps * abs(b) + xtol / Scalar(2);
    const Scalar m = (c - b) / Scalar(2);
    if (abs(m) <= tol || fb == Scalar(0)) {
      out = {b, fb, c, fc, it - 1, RootStatus::kConverged};
      return out;
    }
    if (it > max_iter) {
      out = {b, fb, c, fc, it - 1, RootStatus::kMaxIterations};
      return out;
    }
    if (abs(e) >= tol && abs(fa) > abs(fb)) {
      // Interpolation: secant when a == c, else inverse quadratic through a, b, c.
      Scalar p, q;
      const Scalar s = fb / fa;
      if (a == c) {
        p = Scalar(2) * m * s;
        q = Scalar(1) - s;
      } else {
        const Scalar qa = fa / fc, r = fb / fc;
        p = s * (Scalar(2) * m * qa * (qa - r) - (b - a) * (r - Scalar(1)));
        q = (qa - Scalar(1)) * (r - Scalar(1)) * (s - Scalar(1));
      }
      if (p > Scalar(0)) q = -q; else p = -p;
      // Accept when inside the bracket and less than half the step before last.
      if (Scalar(2) * p < Scalar(3) * m * q - abs(tol * q) && p < abs(e * q / Scalar(2))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += abs(d) > tol ? d : (m > Scalar(0) ? tol : -tol);
    fb = f(b);
  }
}

/// Brent's root of f in [a, b], evaluating f at both ends first.
template <typename Scalar, typename F>
RootResult<Scalar> brent_root(F&& f, Scalar a, Scalar b, Scalar xtol, int max_iter = 200) noexcept {
  const Scalar fa = f(a);
  const Scalar fb = f(b);
  return brent_root(f, a, b, fa, fb, xtol, max_iter);
}

}  // namespace detail
}  // namespace cw
