#pragma once
/// @file detail/minimize.hpp
/// The library's one derivative-free minimizer on an interval: Brent's golden-section search with
/// parabolic interpolation (R. P. Brent, Algorithms for Minimization without Derivatives, 1973,
/// ch. 5, procedure "localmin").
///
/// Frame, state order, units: none (a scalar function of a scalar; the caller's units).
///
/// Keeps the best point x and the two next best w, v; tries the minimum of the parabola through
/// them, and falls back to a golden-section step (ratio (3 - sqrt 5) / 2 into the larger part)
/// when that step is not inside the interval, not smaller than half the step before last, or the
/// values are not finite (the objective may be +inf where a caller's problem is infeasible).
/// For a unimodal f it converges to the minimum; otherwise to a local one. Ends when
/// |x - (a + b) / 2| <= 2 tol - (b - a) / 2 with tol = rel |x| + xtol / 3, rel = sqrt(eps) by
/// default (the precision at which a smooth minimum can be located from its values).
/// noexcept, no heap.

#include <cmath>
#include <limits>

namespace cw {
namespace detail {

enum class MinimizeStatus {
  kConverged = 0,        ///< the interval around x is within the tolerance
  kInvalidInterval = 1,  ///< a > b or an end not finite: no search made
  kMaxIterations = 2,    ///< the iteration cap was reached; x is the best point so far
};

template <typename Scalar>
struct MinimizeResult {
  Scalar x = Scalar(0);
  Scalar fx = Scalar(0);
  int iterations = 0;
  MinimizeStatus status = MinimizeStatus::kInvalidInterval;

  [[nodiscard]] bool ok() const noexcept { return status == MinimizeStatus::kConverged; }
};

/// A local minimum of f over [a, b] (Brent). `xtol` >= 0 absolute tolerance on x, `rel` the
/// relative one (default sqrt(eps)); `max_iter` caps the evaluations of f.
template <typename Scalar, typename F>
MinimizeResult<Scalar> brent_minimize(F&& f, Scalar a, Scalar b, Scalar xtol, int max_iter = 200,
                                      Scalar rel = Scalar(-1)) noexcept {
  using std::abs;
  MinimizeResult<Scalar> out;
  if (!(std::isfinite(a) && std::isfinite(b) && a <= b)) return out;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  if (!(rel >= Scalar(0))) rel = std::sqrt(eps);
  if (rel < Scalar(2) * eps) rel = Scalar(2) * eps;
  const Scalar golden = (Scalar(3) - std::sqrt(Scalar(5))) / Scalar(2);
  Scalar x = a + golden * (b - a);
  Scalar w = x, v = x;
  Scalar fx = f(x);
  Scalar fw = fx, fv = fx;
  Scalar d = Scalar(0), e = Scalar(0);
  for (int it = 1;; ++it) {
    const Scalar mid = (a + b) / Scalar(2);
    const Scalar tol = rel * abs(x) + xtol / Scalar(3);
    const Scalar tol2 = Scalar(2) * tol;
    if (abs(x - mid) <= tol2 - (b - a) / Scalar(2)) {
      out = {x, fx, it - 1, MinimizeStatus::kConverged};
      return out;
    }
    if (it > max_iter) {
      out = {x, fx, it - 1, MinimizeStatus::kMaxIterations};
      return out;
    }
    bool parabolic = false;
    if (abs(e) > tol && std::isfinite(fx) && std::isfinite(fw) && std::isfinite(fv)) {
      // Parabola through (v, fv), (w, fw), (x, fx): step p / q from x.
      const Scalar r = (x - w) * (fx - fv);
      Scalar q = (x - v) * (fx - fw);
      Scalar p = (x - v) * q - (x - w) * r;
      q = Scalar(2) * (q - r);
      if (q > Scalar(0)) p = -p; else q = -q;
      if (abs(p) < abs(q * e / Scalar(2)) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const Scalar u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < mid ? tol : -tol;  // not too near an end
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x < mid ? b : a) - x;
      d = golden * e;
    }
    const Scalar u = abs(d) >= tol ? x + d : x + (d > Scalar(0) ? tol : -tol);
    const Scalar fu = f(u);
    if (fu <= fx) {  // u the new best point
      if (u < x) b = x; else a = x;
      v = w; fv = fw;
      w = x; fw = fx;
      x = u; fx = fu;
    } else {
      if (u < x) a = u; else b = u;
      if (fu <= fw || w == x) {
        v = w; fv = fw;
        w = u; fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u; fv = fu;
      }
    }
  }
}

}  // namespace detail
}  // namespace cw
