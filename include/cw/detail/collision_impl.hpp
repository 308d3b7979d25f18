#pragma once
/// @file detail/collision_impl.hpp
/// Internals of cw/collision.hpp: the certified scan for the extrema of |r|^2 on a coast arc in
/// harmonic form (derivative bounds, certificates, root refinement), the closed-form maximum of one
/// component, and the argument checks (method in the public header's file comment).

#include <cmath>
#include <cstdint>
#include <limits>

#include "cw/constants.hpp"
#include "cw/detail/roots.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Declared here, defined (and documented) in cw/collision.hpp.
template <typename Scalar>
struct ArcExtremum;
template <typename Scalar>
struct HarmonicArc;
template <typename Scalar>
HarmonicArc<Scalar> harmonic_arc(const Vec6<Scalar>& x0, Scalar n) noexcept;

namespace detail {

/// F = |r|^2, g = r . r', dg = g' at one phase (derivatives with respect to tau).
template <typename Scalar>
struct ArcSample {
  Scalar tau, c, s, f, g, dg;
};

template <typename Scalar>
ArcSample<Scalar> arc_sample(const HarmonicArc<Scalar>& h, Scalar tau, Scalar c, Scalar s) noexcept {
  const Vec3<Scalar> osc = h.a * c + h.b * s;
  const Vec3<Scalar> r = h.p + h.q * tau + osc;
  const Vec3<Scalar> r1 = h.q - h.a * s + h.b * c;
  // r'' = -osc
  return {tau, c, s, r.squaredNorm(), r.dot(r1), r1.squaredNorm() - r.dot(osc)};
}

template <typename Scalar>
ArcSample<Scalar> arc_sample(const HarmonicArc<Scalar>& h, Scalar tau) noexcept {
  using std::cos;
  using std::sin;
  return arc_sample(h, tau, cos(tau), sin(tau));
}

/// Derivative bounds of g over |tau| <= tmax (file comment) and rounding margins.
template <typename Scalar>
struct ArcBounds {
  Scalar m2, m3, eg, edg;
  Scalar ef;  ///< rounding level of F = |r|^2 over the arc
};

template <typename Scalar>
ArcBounds<Scalar> arc_bounds(const HarmonicArc<Scalar>& h, Scalar tmax) noexcept {
  using std::hypot;
  using std::sqrt;
  Vec3<Scalar> b0, b1, b2;
  for (int k = 0; k < 3; ++k) {
    const Scalar amp = hypot(h.a(k), h.b(k));
    b0(k) = std::abs(h.p(k)) + std::abs(h.q(k)) * tmax + amp;
    b1(k) = std::abs(h.q(k)) + amp;
    b2(k) = amp;
  }
  const Scalar n0 = b0.norm(), n1 = b1.norm(), n2 = b2.norm();
  // Rounding: every term of g, g' is a sum of a few dozen products of the bounded quantities,
  // with cos/sin carried by rotation over at most kAnchor steps (a few ulp each).
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar k = Scalar(256) * eps;
  return {(Scalar(3) * n1 + n0) * n2, (n0 + Scalar(4) * n1 + Scalar(3) * n2) * n2,
          k * (n0 * n1 + n0 * n2 + n1 * n1), k * (n1 * n1 + n0 * n2 + n1 * n2 + n2 * n2),
          Scalar(16) * eps * n0 * n0};
}

/// True when v(u), v(w) have the same strict sign and cannot reach zero in between.
template <typename Scalar>
bool certified_nonzero(Scalar vu, Scalar vw, Scalar bound) noexcept {
  if (vu > Scalar(0) && vw > Scalar(0)) return (vu < vw ? vu : vw) > bound;
  if (vu < Scalar(0) && vw < Scalar(0)) return (vu > vw ? -vu : -vw) > bound;
  return false;
}

/// The single root of g in [lo, hi] (g(lo), g(hi) of opposite signs), by Brent's method
/// (cw/detail/roots.hpp) to a few ulp of max(|tau|, 1); returns the sample there.
template <typename Scalar>
ArcSample<Scalar> refine_root(const HarmonicArc<Scalar>& h, const ArcSample<Scalar>& lo,
                              const ArcSample<Scalar>& hi) noexcept {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const auto g = [&h](Scalar tau) { return arc_sample(h, tau).g; };
  return arc_sample(h, brent_root(g, lo.tau, hi.tau, lo.g, hi.g, Scalar(4) * eps).x);
}

/// Extremum of F = |r|^2 over tau in [tau0, tau1]: the maximum when `want_max`, else the minimum.
/// Returns the sample (tau, F) of the extremum. Fixed-size work space, no heap.
template <typename Scalar>
ArcSample<Scalar> range_extremum(const HarmonicArc<Scalar>& h, Scalar tau0, Scalar tau1,
                                 bool want_max) noexcept {
  using std::abs;
  using std::ceil;
  using std::cos;
  using std::sin;
  constexpr int kAnchor = 16;     // exact cos/sin every kAnchor uniform samples, rotation between
  constexpr int kMaxDepth = 40;   // bisection depth below the uniform step
  const Scalar tmax = abs(tau0) > abs(tau1) ? abs(tau0) : abs(tau1);
  const ArcBounds<Scalar> bd = arc_bounds(h, tmax);
  // Non-finite bounds (an overflowing arc; the checked entry points reject those first) would
  // make every certificate fail and the bisection run to full depth: sample uniformly only.
  const bool can_bisect = std::isfinite(bd.m2) && std::isfinite(bd.m3) && std::isfinite(bd.eg) &&
                          std::isfinite(bd.edg) && std::isfinite(bd.ef);
  const Scalar span = tau1 - tau0;
  const Scalar target_step = Scalar(kPi / 16);
  const Scalar steps_real = ceil(span / target_step);
  const long steps = steps_real < Scalar(1) ? 1L : static_cast<long>(steps_real);
  const Scalar step = span / static_cast<Scalar>(steps);
  const Scalar cstep = cos(step), sstep = sin(step);

  ArcSample<Scalar> best = arc_sample(h, tau0);
  auto consider = [&](const ArcSample<Scalar>& p) {
    if (want_max ? p.f > best.f : p.f < best.f) best = p;
  };
  // Work stack of sub-intervals for the bisection (depth-first: at most kMaxDepth + 1 entries).
  struct Node {
    ArcSample<Scalar> u, w;
    int depth;
  };
  Node stack[kMaxDepth + 2];

  ArcSample<Scalar> left = best;
  for (long k = 1; k <= steps; ++k) {
    ArcSample<Scalar> right;
    if (k == steps) {
      right = arc_sample(h, tau1);
    } else {
      const Scalar tau = tau0 + static_cast<Scalar>(k) * step;
      if (k % kAnchor == 0) {
        right = arc_sample(h, tau);
      } else {
        right = arc_sample(h, tau, left.c * cstep - left.s * sstep, left.s * cstep + left.c * sstep);
      }
    }
    consider(right);
    int top = 0;
    if (can_bisect) stack[top++] = Node{left, right, 0};
    while (top > 0) {
      const Node nd = stack[--top];
      const Scalar w = nd.w.tau - nd.u.tau;
      const Scalar w2 = w * w / Scalar(8);
      if (certified_nonzero(nd.u.g, nd.w.g, bd.m2 * w2 + bd.eg)) continue;  // no root of g
      if (certified_nonzero(nd.u.dg, nd.w.dg, bd.m3 * w2 + bd.edg)) {      // at most one root
        const bool up_down = nd.u.g > Scalar(0) && nd.w.g < Scalar(0);
        const bool down_up = nd.u.g < Scalar(0) && nd.w.g > Scalar(0);
        if (want_max ? up_down : down_up) consider(refine_root(h, nd.u, nd.w));
        continue;
      }
      // Negligible: |g| <= G on the interval, so F changes by at most 2 G w there; below the
      // rounding of F itself the end points (already considered) represent it. Without this a
      // range that is constant to rounding (x0 = 0, or a stationary along-track offset: g = 0
      // identically) was bisected to full depth on every step (2^41 samples per step).
      {
        const Scalar gu = abs(nd.u.g), gw = abs(nd.w.g);
        const Scalar gmax = (gu > gw ? gu : gw) + bd.m2 * w2 + bd.eg;
        if (Scalar(2) * gmax * w <= bd.ef) continue;
      }
      if (nd.depth >= kMaxDepth) continue;  // end points already considered
      if (!(std::isfinite(nd.u.g) && std::isfinite(nd.w.g))) continue;  // overflowed samples
      const ArcSample<Scalar> mid = arc_sample(h, nd.u.tau + w / Scalar(2));
      consider(mid);
      stack[top++] = Node{mid, nd.w, nd.depth + 1};
      stack[top++] = Node{nd.u, mid, nd.depth + 1};
    }
    left = right;
  }
  return best;
}

/// Maximum of c(tau) = c0 + c1 tau + cc cos tau + cs sin tau over [tau0, tau1] (closed form).
/// Returns (tau, c).
template <typename Scalar>
Vec2<Scalar> component_max(Scalar c0, Scalar c1, Scalar cc, Scalar cs, Scalar tau0,
                           Scalar tau1) noexcept {
  using std::acos;
  using std::atan2;
  using std::ceil;
  using std::cos;
  using std::floor;
  using std::hypot;
  using std::sin;
  auto value = [&](Scalar tau) { return c0 + c1 * tau + cc * cos(tau) + cs * sin(tau); };
  Vec2<Scalar> best(tau0, value(tau0));
  const Scalar v1 = value(tau1);
  if (v1 > best(1)) best << tau1, v1;
  const Scalar rho = hypot(cc, cs);
  if (!(rho > Scalar(0)) || !(std::abs(c1) <= rho)) return best;  // monotone
  const Scalar beta = acos(-c1 / rho);
  const Scalar base = beta - atan2(cc, cs);  // maxima at base + 2 pi k
  const Scalar two_pi = Scalar(2 * kPi);
  const Scalar kmin = ceil((tau0 - base) / two_pi), kmax = floor((tau1 - base) / two_pi);
  for (Scalar k = kmin; k <= kmax; k += Scalar(1)) {
    const Scalar tau = base + k * two_pi;
    if (!(tau > tau0 && tau < tau1)) continue;
    const Scalar v = value(tau);
    if (v > best(1)) best << tau, v;
  }
  return best;
}

/// Longest arc the certified scan accepts, in phase n (t1 - t0) (rad): ~1.6e4 orbits, 5e5 uniform
/// steps. The scan's work grows linearly with the phase span; without a bound a huge span (e.g.
/// n t = 1e18) was an effectively endless loop and the step count overflowed `long` (UB).
inline constexpr double kMaxArcPhase = 1e5;

template <typename Scalar>
Error check_arc_phase(Scalar n, Scalar t0, Scalar t1) noexcept {
  if (!(n * t1 - n * t0 <= Scalar(kMaxArcPhase) && std::abs(n * t0) <= Scalar(1e15) &&
        std::abs(n * t1) <= Scalar(1e15))) {
    return {Status::kInvalidArgument,
            "t0, t1: arc too long for the certified scan: n (t1 - t0) must be <= 1e5 rad "
            "(|n t| <= 1e15)"};
  }
  return {};
}

template <typename Scalar>
bool harmonic_finite(const HarmonicArc<Scalar>& h, Scalar tmax) noexcept {
  if (!(h.p.allFinite() && h.q.allFinite() && h.a.allFinite() && h.b.allFinite())) return false;
  const ArcBounds<Scalar> bd = arc_bounds(h, tmax);
  return std::isfinite(bd.m2) && std::isfinite(bd.m3) && std::isfinite(bd.eg) &&
         std::isfinite(bd.edg) && std::isfinite(bd.ef);
}

inline constexpr const char* kArcOverflow =
    "x0: state too large for the scan (|r| + |v| / n overflows the working precision)";

template <typename Scalar>
Error check_arc(const Vec6<Scalar>& x0, Scalar n, Scalar t0, Scalar t1) noexcept {
  if (const Error e = check_mean_motion(n); !e.ok()) return e;
  if (!x0.allFinite()) return {Status::kInvalidArgument, "x0: initial state must be finite"};
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 <= t1)) {
    return {Status::kInvalidArgument, "t0, t1: arc bounds must be finite with t0 <= t1 (s)"};
  }
  return check_arc_phase(n, t0, t1);
}

template <typename Scalar>
Result<ArcExtremum<Scalar>> range_extremum_checked(const Vec6<Scalar>& x0, Scalar n, Scalar t0,
                                                   Scalar t1, bool want_max) noexcept {
  using std::sqrt;
  using R = Result<ArcExtremum<Scalar>>;
  if (const Error e = check_arc(x0, n, t0, t1); !e.ok()) return R::failure(e.status, e.message);
  const HarmonicArc<Scalar> h = harmonic_arc(x0, n);
  if (!harmonic_finite(h, std::abs(n * t0) > std::abs(n * t1) ? std::abs(n * t0) : std::abs(n * t1))) return R::failure(Status::kInvalidArgument, kArcOverflow);
  const ArcSample<Scalar> best = range_extremum(h, n * t0, n * t1, want_max);
  ArcExtremum<Scalar> out;
  // t0 and t1 exactly when the extremum is an end point.
  out.t = best.tau == n * t0 ? t0 : (best.tau == n * t1 ? t1 : best.tau / n);
  // The value from the STM (stm.hpp: no cancellation in 1 - cos, x - sin), not the harmonic form.
  out.value = propagate(x0, out.t, MeanMotion<Scalar>(n)).template head<3>().norm();
  return R::success(out);
}

}  // namespace detail

}  // namespace cw
