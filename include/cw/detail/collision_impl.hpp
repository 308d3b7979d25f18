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

/// r, r' and the oscillating part osc = -r'' of a harmonic arc at phase tau (c, s = cos, sin tau).
template <typename Scalar>
struct ArcPoint {
  Vec3<Scalar> r, r1, osc;
};

template <typename Scalar>
ArcPoint<Scalar> arc_point(const HarmonicArc<Scalar>& h, Scalar tau, Scalar c, Scalar s) noexcept {
  const Vec3<Scalar> osc = h.a * c + h.b * s;
  return {h.p + h.q * tau + osc, h.q - h.a * s + h.b * c, osc};
}

/// F, g, g' from r, r', r'' = -osc.
template <typename Scalar>
ArcSample<Scalar> arc_sample(const ArcPoint<Scalar>& p, Scalar tau, Scalar c, Scalar s) noexcept {
  return {tau, c, s, p.r.squaredNorm(), p.r.dot(p.r1), p.r1.squaredNorm() - p.r.dot(p.osc)};
}

template <typename Scalar>
ArcSample<Scalar> arc_sample(const HarmonicArc<Scalar>& h, Scalar tau, Scalar c, Scalar s) noexcept {
  return arc_sample(arc_point(h, tau, c, s), tau, c, s);
}

/// The sample at tau of any arc (HarmonicArc, SsHarmonicArc) from the cos and sin of tau.
template <typename Scalar, class Arc>
ArcSample<Scalar> arc_sample(const Arc& h, Scalar tau) noexcept {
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
bool bounds_finite(const ArcBounds<Scalar>& bd) noexcept {
  return std::isfinite(bd.m2) && std::isfinite(bd.m3) && std::isfinite(bd.eg) &&
         std::isfinite(bd.edg) && std::isfinite(bd.ef);
}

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
template <typename Scalar, class Arc>
ArcSample<Scalar> refine_root(const Arc& h, const ArcSample<Scalar>& lo,
                              const ArcSample<Scalar>& hi) noexcept {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const auto g = [&h](Scalar tau) { return arc_sample(h, tau).g; };
  return arc_sample(h, brent_root(g, lo.tau, hi.tau, lo.g, hi.g, Scalar(4) * eps).x);
}

/// Extremum of F = |r|^2 over tau in [tau0, tau1]: the maximum when `want_max`, else the minimum.
/// Returns the sample (tau, F) of the extremum. Fixed-size work space, no heap. `Arc` is
/// HarmonicArc (CW) or SsHarmonicArc (cw/detail/ss_collision_impl.hpp): the scan needs only its
/// arc_sample and arc_bounds.
template <typename Scalar, class Arc>
ArcSample<Scalar> range_extremum(const Arc& h, Scalar tau0, Scalar tau1, bool want_max) noexcept {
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
  const bool can_bisect = bounds_finite(bd);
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
/// Returns (tau, c). c_start, c_end are c(tau0), c(tau1) from the caller's exact evaluation (the
/// STM, or r0 itself): the harmonic form cancels to ~eps (|c0| + |c1 tau| + |(cc, cs)|) there,
/// a relative ~eps / (n t) when the arc is short (collision_case).
template <typename Scalar>
Vec2<Scalar> component_max(Scalar c0, Scalar c1, Scalar cc, Scalar cs, Scalar tau0, Scalar tau1,
                           Scalar c_start, Scalar c_end) noexcept {
  using std::acos;
  using std::atan2;
  using std::ceil;
  using std::cos;
  using std::floor;
  using std::hypot;
  using std::sin;
  auto value = [&](Scalar tau) { return c0 + c1 * tau + cc * cos(tau) + cs * sin(tau); };
  Vec2<Scalar> best(tau0, c_start);
  if (c_end > best(1)) best << tau1, c_end;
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

// --- The shared-table scan (Strategy II grids; method in cw/collision.hpp "Grids") -------------

/// Most uniform samples of the shared phase table: an arc of up to 4 pi rad (two orbits) at the
/// step of range_extremum; a longer arc is scanned by range_extremum itself.
inline constexpr int kPhaseTableSamples = 65;
/// The sample loop of the table scan runs over whole blocks of this many samples (so it vectorizes
/// without a remainder loop); the table repeats its last sample up to the next whole block.
inline constexpr int kPhaseBlock = 4;
inline constexpr int kPhaseTableSlots = (kPhaseTableSamples + kPhaseBlock - 1) / kPhaseBlock * kPhaseBlock;

/// The uniform phase samples of the arc [0, tau1], exactly those range_extremum takes (step
/// tau1 / ceil(tau1 / (pi/16))), with cos and sin of each: they depend on tau1 only, so one table
/// serves every direction of a grid at one collision time. `count` is 0 when the arc is too long;
/// slots count..padded-1 repeat the last sample (F there is F(tau1): never a new maximum).
template <typename Scalar>
struct PhaseTable {
  int count = 0;
  int padded = 0;  ///< count rounded up to a whole kPhaseBlock
  Scalar step = Scalar(0);
  Scalar tau[kPhaseTableSlots];
  Scalar c[kPhaseTableSlots];
  Scalar s[kPhaseTableSlots];
};

template <typename Scalar>
void fill_phase_table(PhaseTable<Scalar>& t, Scalar tau1) noexcept {
  using std::ceil;
  using std::cos;
  using std::sin;
  t.count = 0;
  t.padded = 0;
  const Scalar steps_real = ceil(tau1 / Scalar(kPi / 16));
  if (!(steps_real <= Scalar(kPhaseTableSamples - 1))) return;  // too long (or not finite)
  const int steps = steps_real < Scalar(1) ? 1 : static_cast<int>(steps_real);
  t.step = tau1 / static_cast<Scalar>(steps);
  for (int j = 0; j <= steps; ++j) {
    const Scalar tau = j == steps ? tau1 : static_cast<Scalar>(j) * t.step;
    t.tau[j] = tau;
    t.c[j] = cos(tau);
    t.s[j] = sin(tau);
  }
  t.count = steps + 1;
  t.padded = (t.count + kPhaseBlock - 1) / kPhaseBlock * kPhaseBlock;
  for (int j = t.count; j < t.padded; ++j) {
    t.tau[j] = t.tau[steps];
    t.c[j] = t.c[steps];
    t.s[j] = t.s[steps];
  }
}

/// cos d and sin d for |d| <= pi/16 by their Taylor series (remainder below 2e-21), so a refined
/// phase costs no libm call: cos(tau + d) = c cos d - s sin d from a table sample.
template <typename Scalar>
void small_sincos(Scalar d, Scalar& cd, Scalar& sd) noexcept {
  // (-1)^k / (2k)! and (-1)^k / (2k+1)!, k = 1..6
  const Scalar c1 = Scalar(-0.5), c2 = Scalar(1.0 / 24), c3 = Scalar(-1.0 / 720), c4 = Scalar(1.0 / 40320),
               c5 = Scalar(-1.0 / 3628800), c6 = Scalar(1.0 / 479001600);
  const Scalar s1 = Scalar(-1.0 / 6), s2 = Scalar(1.0 / 120), s3 = Scalar(-1.0 / 5040),
               s4 = Scalar(1.0 / 362880), s5 = Scalar(-1.0 / 39916800), s6 = Scalar(1.0 / 6227020800.0);
  const Scalar z = d * d;
  cd = Scalar(1) + z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * c6)))));
  sd = d + d * z * (s1 + z * (s2 + z * (s3 + z * (s4 + z * (s5 + z * s6)))));
}

/// arc_sample for the arc of a collision case, whose p_z, q_x and q_z are zero (harmonic_arc):
/// the same quantities from the non-zero coefficients only.
template <typename Scalar>
ArcSample<Scalar> case_sample(const HarmonicArc<Scalar>& h, Scalar tau, Scalar c, Scalar s) noexcept {
  const Scalar ox = h.a(0) * c + h.b(0) * s, oy = h.a(1) * c + h.b(1) * s, oz = h.a(2) * c + h.b(2) * s;
  const Scalar rx = h.p(0) + ox, ry = h.p(1) + h.q(1) * tau + oy, rz = oz;
  const Scalar dx = h.b(0) * c - h.a(0) * s, dy = h.q(1) + h.b(1) * c - h.a(1) * s,
               dz = h.b(2) * c - h.a(2) * s;
  return {tau, c, s, rx * rx + ry * ry + rz * rz, rx * dx + ry * dy + rz * dz,
          dx * dx + dy * dy + dz * dz - (rx * ox + ry * oy + rz * oz)};
}

/// The maximum at g's single root in [u, w] (g(u) > 0 > g(w), g' certified nonzero there):
/// Newton from the root of the cubic Hermite interpolant of g (one Newton step on it from the
/// secant point), kept inside the shrinking bracket (bisection when a step leaves it). Phases are
/// offsets from u, rotated from u's cos and sin (small_sincos).
/// Stop: near the root tau*, F(tau*) - F(d) = g(d)^2 / g'(xi) to first order (F' = 2 g, the
/// Newton error e = -g / g'), so once g(d)^2 <= eps F(d) |g'(d)| / 16 the sample's F is the maximum
/// to well below its own rounding (the second-order term, of relative size |g'' e / g'|, is
/// ~1e-9 there): the iteration returns that F with the phase of one more Newton step (no
/// evaluation; its error is second order in e, i.e. at rounding; c, s, g, dg of the result are
/// then those of the evaluated phase: callers use its tau and f only). From the Hermite start
/// (|e| ~ 1e-4 of the step) that is one Newton evaluation. Otherwise, once a step is below sqrt(eps)
/// of the width the next one is at rounding level: the iteration takes that step and stops.
template <typename Scalar>
ArcSample<Scalar> refine_max_in(const HarmonicArc<Scalar>& h, const ArcSample<Scalar>& u,
                                const ArcSample<Scalar>& w) noexcept {
  using std::abs;
  using std::sqrt;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar width = w.tau - u.tau;
  const Scalar near = sqrt(eps) * width;
  const Scalar stationary = eps / Scalar(16);
  auto at = [&](Scalar off) {
    Scalar cd, sd;
    small_sincos(off, cd, sd);
    return case_sample(h, u.tau + off, u.c * cd - u.s * sd, u.s * cd + u.c * sd);
  };
  // Hermite cubic of g on [0, width] in x = off / width; one Newton step from the secant root.
  Scalar lo = Scalar(0), hi = width;
  Scalar d = width * (u.g / (u.g - w.g));
  {
    const Scalar x = d / width, m0 = u.dg * width, m1 = w.dg * width;
    const Scalar x2 = x * x, x3 = x2 * x;
    const Scalar hv = (Scalar(2) * x3 - Scalar(3) * x2 + Scalar(1)) * u.g + (x3 - Scalar(2) * x2 + x) * m0 +
                      (Scalar(3) * x2 - Scalar(2) * x3) * w.g + (x3 - x2) * m1;
    const Scalar hd = (Scalar(6) * x2 - Scalar(6) * x) * u.g + (Scalar(3) * x2 - Scalar(4) * x + Scalar(1)) * m0 +
                      (Scalar(6) * x - Scalar(6) * x2) * w.g + (Scalar(3) * x2 - Scalar(2) * x) * m1;
    const Scalar dn = d - width * hv / hd;
    if (dn > lo && dn < hi) d = dn;
  }
  ArcSample<Scalar> x = at(d);
  for (int it = 0; it < 16; ++it) {
    if (x.g > Scalar(0)) lo = d; else if (x.g < Scalar(0)) hi = d; else break;
    Scalar next = d - x.g / x.dg;
    if (x.g * x.g <= stationary * x.f * abs(x.dg)) {  // F(d) is the maximum to rounding
      if (next >= lo && next <= hi) x.tau = u.tau + next;
      break;
    }
    const bool last = abs(next - d) <= near;
    if (!(next >= lo && next <= hi)) next = (lo + hi) / Scalar(2);
    if (next == d) break;
    d = next;
    x = at(d);
    if (last) break;
  }
  return x;
}

/// Bounds for the table scan over |tau| <= tmax, as ArcBounds but componentwise (Cauchy-Schwarz
/// per component instead of on the Euclidean norms: tighter, and no square root but the three
/// amplitudes): with b0_k, b1_k, b2_k the bounds of |r_k|, |r'_k| and of every higher derivative
/// |r^(j)_k| <= A_k (file comment of cw/collision.hpp),
///   |g''| <= m2 = sum_k (3 b1_k + b0_k) b2_k,   |g'''| <= m3 = sum_k (b0_k + 4 b1_k + 3 b2_k) b2_k,
///   |F''| = 2 |r'.r' + r.r''| <= mf = 2 sum_k (b1_k^2 + b0_k b2_k),
/// and the rounding levels of g, g' and F from the same products (the margins of arc_bounds).
template <typename Scalar>
struct TableBounds {
  Scalar m2, m3, mf, eg, edg, ef;
  bool finite;
};

template <typename Scalar>
TableBounds<Scalar> table_bounds(const HarmonicArc<Scalar>& h, Scalar tmax) noexcept {
  using std::abs;
  using std::sqrt;
  Scalar m2 = Scalar(0), m3 = Scalar(0), mf = Scalar(0), eg = Scalar(0), edg = Scalar(0), ef = Scalar(0);
  for (int k = 0; k < 3; ++k) {
    const Scalar b2 = sqrt(h.a(k) * h.a(k) + h.b(k) * h.b(k));
    const Scalar b0 = abs(h.p(k)) + abs(h.q(k)) * tmax + b2, b1 = abs(h.q(k)) + b2;
    m2 += (Scalar(3) * b1 + b0) * b2;
    m3 += (b0 + Scalar(4) * b1 + Scalar(3) * b2) * b2;
    mf += b1 * b1 + b0 * b2;
    eg += b0 * b1 + b0 * b2 + b1 * b1;
    edg += b1 * b1 + b0 * b2 + b1 * b2 + b2 * b2;
    ef += b0 * b0;
  }
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  TableBounds<Scalar> t{m2, m3, Scalar(2) * mf, Scalar(256) * eps * eg, Scalar(256) * eps * edg,
                        Scalar(16) * eps * ef, false};
  t.finite = std::isfinite(t.m3) && std::isfinite(t.mf) && std::isfinite(t.eg) &&
             std::isfinite(t.edg) && std::isfinite(t.ef);
  return t;
}

/// F = |r|^2 of a collision case's arc at every slot of the table, a block of kPhaseBlock slots at
/// a time in Eigen arrays (packet math: the loop is vectorized whatever the compiler makes of
/// scalar code), and the index of the first largest sample (F is finite: table_bounds).
template <typename Scalar>
int table_samples(const HarmonicArc<Scalar>& h, const PhaseTable<Scalar>& t, Scalar* f) noexcept {
  using Block = Eigen::Array<Scalar, kPhaseBlock, 1>;
  using In = Eigen::Map<const Block>;
  const Scalar p0 = h.p(0), p1 = h.p(1), q1 = h.q(1);
  const Scalar a0 = h.a(0), a1 = h.a(1), a2 = h.a(2), b0 = h.b(0), b1 = h.b(1), b2 = h.b(2);
  Block top = Block::Zero();  // F >= 0
  for (int j0 = 0; j0 < t.padded; j0 += kPhaseBlock) {
    const In c(t.c + j0), s(t.s + j0), tau(t.tau + j0);
    const Block rx = p0 + a0 * c + b0 * s;
    const Block ry = p1 + q1 * tau + a1 * c + b1 * s;
    const Block rz = a2 * c + b2 * s;
    const Block fj = rx * rx + ry * ry + rz * rz;
    Eigen::Map<Block>(f + j0) = fj;
    top = top.max(fj);
  }
  const Scalar m = top.maxCoeff();
  int j = 0;
  while (j + 1 < t.count && f[j] != m) ++j;
  return j;
}

/// Maximum of F = |r|^2 over the table's arc [0, tau1] for a collision case's arc (case_sample;
/// cw/collision.hpp "Grids"). F at every sample; then, per interval [u, w] of width h:
///  - skipped when max(F(u), F(w)) + mf h^2 / 8 (the linear interpolant's error) + rounding is
///    below the best value found, since it cannot hold the maximum;
///  - skipped when g = F'/2 certainly has no root in it (range_extremum's certificate);
///  - refined (refine_max_in) when g' certainly does not vanish and g goes from + to -;
///  - else bisected, each half judged again the same way (as range_extremum, to 40 levels, with
///    its test for a range constant to rounding).
/// Returns the sample (tau, F) of the maximum.
template <typename Scalar>
ArcSample<Scalar> table_range_max(const HarmonicArc<Scalar>& h, const PhaseTable<Scalar>& t,
                                  const TableBounds<Scalar>& bd) noexcept {
  using std::abs;
  constexpr int kMaxDepth = 40;
  Scalar f[kPhaseTableSlots];
  const int count = t.count;
  const int jbest = table_samples(h, t, f);
  const Scalar fbest = f[jbest];
  ArcSample<Scalar> best{t.tau[jbest], t.c[jbest], t.s[jbest], fbest, Scalar(0), Scalar(0)};
  // (the last interval may be a few ulp wider than the step)
  const Scalar grow = Scalar(1.0001);
  const Scalar rounding_f = Scalar(4) * bd.ef;
  const Scalar slack = bd.mf * (t.step * t.step / Scalar(8)) * grow + rounding_f;
  struct Node {
    ArcSample<Scalar> u, w;
    int depth;
  };
  Node stack[kMaxDepth + 2];
  // Whether [u0, w0] (at bisection depth `depth`) needs no halving: it cannot hold the maximum,
  // g has no root in it, g has a certified single root (refined when a maximum), F is constant to
  // rounding on it, or the depth limit or an overflowed sample ends the search.
  auto settled = [&](const ArcSample<Scalar>& u0, const ArcSample<Scalar>& w0, int depth) {
    const Scalar width = w0.tau - u0.tau;
    const Scalar w2 = width * width / Scalar(8) * grow;
    if (depth > 0 && (u0.f > w0.f ? u0.f : w0.f) + bd.mf * w2 + rounding_f < best.f) return true;
    if (certified_nonzero(u0.g, w0.g, bd.m2 * w2 + bd.eg)) return true;  // no root of g
    if (certified_nonzero(u0.dg, w0.dg, bd.m3 * w2 + bd.edg)) {        // a single root
      if (u0.g > Scalar(0) && w0.g < Scalar(0)) {
        const ArcSample<Scalar> m = refine_max_in(h, u0, w0);
        if (m.f > best.f) best = m;
      }
      return true;
    }
    const Scalar gu = abs(u0.g), gw = abs(w0.g);  // constant to rounding (range_extremum)
    if (Scalar(2) * ((gu > gw ? gu : gw) + bd.m2 * w2 + bd.eg) * width <= bd.ef) return true;
    return depth >= kMaxDepth || !(std::isfinite(u0.g) && std::isfinite(w0.g));
  };
  int have = -1;  // index of the sample held in `w` (adjacent intervals share an end)
  ArcSample<Scalar> u{}, w{};
  for (int j = 0; j + 1 < count; ++j) {
    if ((f[j] > f[j + 1] ? f[j] : f[j + 1]) + slack < best.f) continue;
    u = have == j ? w : case_sample(h, t.tau[j], t.c[j], t.s[j]);
    w = case_sample(h, t.tau[j + 1], t.c[j + 1], t.s[j + 1]);
    have = j + 1;
    if (settled(u, w, 0)) continue;
    int top = 0;
    stack[top++] = Node{u, w, 0};
    while (top > 0) {  // bisection (rare: neither certificate holds at the table step)
      const Node nd = stack[--top];
      if (nd.depth > 0 && settled(nd.u, nd.w, nd.depth)) continue;
      const Scalar half = (nd.w.tau - nd.u.tau) / Scalar(2);
      Scalar cd, sd;
      small_sincos(half, cd, sd);
      const ArcSample<Scalar> mid = case_sample(h, nd.u.tau + half, nd.u.c * cd - nd.u.s * sd,
                                                nd.u.s * cd + nd.u.c * sd);
      if (mid.f > best.f) best = mid;
      stack[top++] = Node{mid, nd.w, nd.depth + 1};
      stack[top++] = Node{nd.u, mid, nd.depth + 1};
    }
  }
  return best;
}

/// A collision arc's exact start (collision_case): `start` (|r0|^2, |r0| or r0_x, from r0 itself)
/// replaces the scan's `value` where its best is the start (`at` == 0) or below the start.
template <typename Scalar>
void take_exact_start(Scalar start, Scalar& value, Scalar& at) noexcept {
  if (at == Scalar(0) || start > value) {
    value = start;
    at = Scalar(0);
  }
}

/// x(tau1) = p0 + a0 c1 + b0 s1 of the radial component (c1, s1 = cos, sin tau1; q_x = 0).
template <typename Scalar>
Scalar radial_end(Scalar p0, Scalar a0, Scalar b0, Scalar c1, Scalar s1) noexcept {
  return p0 + a0 * c1 + b0 * s1;
}

/// Maximum of x(tau) = p0 + a0 cos tau + b0 sin tau over [0, tau1] (the radial component: q_x = 0),
/// given c1, s1 = cos, sin tau1: p0 + |(a0, b0)| when the angle psi of (a0, b0) lies in (0, tau1)
/// (decided by signs and sin(tau1 - psi), no atan2), else the larger end value. x0 = x(0) is the
/// caller's exact start (r0_x): p0 + a0 would cancel to ~eps |v0| / n (collision_case); x1 =
/// x(tau1) is p0 + a0 c1 + b0 s1 (radial_end).
template <typename Scalar>
Scalar radial_max(Scalar x0, Scalar x1, Scalar p0, Scalar a0, Scalar b0, Scalar tau1, Scalar c1,
                  Scalar s1) noexcept {
  using std::sqrt;
  const Scalar ends = x0 > x1 ? x0 : x1;
  const Scalar rho = sqrt(a0 * a0 + b0 * b0);
  if (!(rho > Scalar(0))) return ends;
  const bool before_end = s1 * a0 - c1 * b0 > Scalar(0);  // sin(tau1 - psi) > 0
  bool inside;
  if (tau1 >= Scalar(2 * kPi)) {
    inside = true;
  } else if (tau1 <= Scalar(kPi)) {
    inside = b0 > Scalar(0) && before_end;
  } else {
    inside = b0 > Scalar(0) || (b0 == Scalar(0) && a0 < Scalar(0)) || (b0 < Scalar(0) && before_end);
  }
  const Scalar top = p0 + rho;
  return inside && top > ends ? top : ends;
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
  return bounds_finite(arc_bounds(h, tmax));
}

inline constexpr const char* kArcOverflow =
    "x0: state too large for the scan (|r| + |v| / n overflows the working precision)";

/// The checks every coast arc shares, after the model's: x0 finite, t0 <= t1 finite, and the
/// phase span at the arc's fastest frequency `w` within the scan's bound.
template <typename Scalar>
Error check_arc_span(const Vec6<Scalar>& x0, Scalar w, Scalar t0, Scalar t1) noexcept {
  if (!x0.allFinite()) return {Status::kInvalidArgument, "x0: initial state must be finite"};
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 <= t1)) {
    return {Status::kInvalidArgument, "t0, t1: arc bounds must be finite with t0 <= t1 (s)"};
  }
  return check_arc_phase(w, t0, t1);
}

template <typename Scalar>
Error check_arc(const Vec6<Scalar>& x0, Scalar n, Scalar t0, Scalar t1) noexcept {
  if (const Error e = check_mean_motion(n); !e.ok()) return e;
  return check_arc_span(x0, n, t0, t1);
}

/// The extremum over [t0, t1] of an arc `h` in the phase tau = w t (range_extremum), in time: t0
/// and t1 exactly when it is an end point, the value |r(t)| from `position(t)` (the model's
/// propagate: no cancellation in 1 - cos, x - sin), not from the harmonic form.
template <typename Scalar, class Arc, class Position>
Result<ArcExtremum<Scalar>> arc_extremum(const Arc& h, Scalar w, Scalar t0, Scalar t1,
                                         bool want_max, const Position& position) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  using std::abs;
  const Scalar tau0 = w * t0, tau1 = w * t1;
  if (!harmonic_finite(h, abs(tau0) > abs(tau1) ? abs(tau0) : abs(tau1))) {
    return R::failure(Status::kInvalidArgument, kArcOverflow);
  }
  const ArcSample<Scalar> best = range_extremum(h, tau0, tau1, want_max);
  ArcExtremum<Scalar> out;
  out.t = best.tau == tau0 ? t0 : (best.tau == tau1 ? t1 : best.tau / w);
  out.value = position(out.t).norm();
  return R::success(out);
}

template <typename Scalar>
Result<ArcExtremum<Scalar>> range_extremum_checked(const Vec6<Scalar>& x0, Scalar n, Scalar t0,
                                                   Scalar t1, bool want_max) noexcept {
  using R = Result<ArcExtremum<Scalar>>;
  if (const Error e = check_arc(x0, n, t0, t1); !e.ok()) return R::failure(e.status, e.message);
  return arc_extremum(harmonic_arc(x0, n), n, t0, t1, want_max, [&](Scalar t) {
    return Vec3<Scalar>(propagate(x0, t, MeanMotion<Scalar>(n)).template head<3>());
  });
}

}  // namespace detail

}  // namespace cw
