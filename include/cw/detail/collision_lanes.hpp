#pragma once
/// @file detail/collision_lanes.hpp
/// The Strategy II case for W directions at one collision time at once, lanes = directions
/// (issue 14; wired into collision_map by the caller of src/simd/collision_lanes.hpp). Frame RSW,
/// arc in harmonic form of the phase tau = n t (rad), F = |r|^2 in km^2; state order of the arcs
/// as cw::HarmonicArc (p, q, a, b per RSW component); km, s, km/s.
///
/// Every direction of a t_c shares the t_c's factors (STM terms, Cramer factors) and the phase
/// table (tau_j, cos tau_j, sin tau_j); only the direction and what follows from it differ. So
/// lanes_cases runs collision_case_at's operations, in its order, on W lanes:
///  0. the prologue: collision_velocity_at (b = -Phi_rr r0 in Eigen's summation order, the
///     Cramer solve, v_z = b_z n / sin(n t_c)), V0, harmonic_arc, table_bounds (sqrt is correctly
///     rounded, so a vector sqrt keeps its bits), radial_max (its sign tests as masks);
///  1. F(tau_j) = r_x^2 + r_y^2 + r_z^2 at every table sample (table_samples' operations), the
///     largest per lane and the first sample holding it (lanes_samples);
///  2. the skip test of table_range_max per interval and lane against that largest sample,
///     max(F_j, F_j+1) + slack < F_best, as one bit per interval (at most 64 intervals) per lane,
///     then the quadratic skip test on the intervals it kept (an interval it drops holds no F the
///     scalar engine computes above F_best: docs/strategy-ii-simd.md, "The quadratic skip bound");
///  3. the kept intervals (1.96 per case on the README grid; 2.59 with the linear test alone) in table order, slot k holding each
///     lane's k-th: table_range_max's certificates as masks; the first two intervals that yield a
///     candidate (a certified single root: refine_max_in in lanes, its iterations in lockstep
///     until every lane stops; or one bisection level), the second re-tested against the best
///     after the first, as the scalar loop does;
///  4. the exact start, as collision_case_at's: F(0) = |r0|^2 from r0 where the best is the start
///     or below it (and radial_max's start value is r0_x).
/// A lane that leaves this path (r0, v0 or the bounds not finite, more than eight kept intervals,
/// a third candidate, a bisection deeper than one level) is reported in CaseLanesExits and redone
/// by the scalar code; a t_c with a singular solve or an arc beyond the table is the caller's.
/// Since the best only grows, a kept bit against the largest sample keeps a superset of the
/// intervals the scalar loop refines (less those where nothing it computes can exceed the best),
/// and an interval that yields no candidate changes nothing:
/// so every output has collision_case_at's bits (tests/simd/test_collision_lanes.cpp).
/// Compiled per instruction set (src/simd/collision_lanes_<isa>.cpp) with -ffp-contract=off (no
/// implicit fused multiply-add); at AVX-512 the prologue's divisions by the t_c's divisors are
/// explicit FMA quotients with the division's bits (lanes_quotient, Markstein's theorem).
/// Measurements and the proof: docs/strategy-ii-simd.md.

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "cw/collision.hpp"

namespace cw::detail {

/// Directions per call: one AVX-512 register (8 doubles, 16 floats; two AVX2, four SSE2 ones).
template <typename Scalar>
inline constexpr int kCollisionLanes = int(64 / sizeof(Scalar));

/// The arc coefficients of W collision cases, lane-major (structure of arrays).
template <typename Scalar, int W>
struct ArcLanes {
  alignas(64) Scalar p0[W], p1[W], q1[W], a0[W], a1[W], a2[W], b0[W], b1[W], b2[W];
  alignas(64) Scalar slack[W];  ///< table_range_max's skip margin of each lane
  alignas(64) Scalar quad[W];   ///< the quadratic skip test's margin (quadratic_margin; inf: none)
};

/// The margin of the quadratic skip test (docs/strategy-ii-simd.md, "The quadratic skip bound"):
/// the interpolation error of the quadratic through three neighbouring samples,
/// |F'''| / 6 * 2 / (3 sqrt 3) h^3 <= 2 / (9 sqrt 3) m2 h^3 (|F'''| = 2 |g''| <= 2 m2; the factor
/// 0.1284 >= 2 / (9 sqrt 3) = 0.12830..., h = step * 1.0001), plus the rounding: 6 ef (the samples,
/// the candidate's F, the bound's own arithmetic) and eg tau1 / 64 (the table's phases are within an
/// ulp of j * step). kq = 0.1284 h^3 and tq = tau1 / 64 are the table's (quadratic_factors).
/// Infinite (the test never drops) when ef is not a normal number: the proof needs the bound's
/// product by 1/8 to round within u ef.
template <typename Scalar>
Scalar quadratic_margin(Scalar m2, Scalar eg, Scalar ef, Scalar kq, Scalar tq) noexcept {
  if (!(ef >= std::numeric_limits<Scalar>::min())) return std::numeric_limits<Scalar>::infinity();
  return m2 * kq + (Scalar(6) * ef + eg * tq);
}

/// The table's factors of quadratic_margin: kq = 0.1284 (step * 1.0001)^3, tq = tau1 / 64.
template <typename Scalar>
void quadratic_factors(const PhaseTable<Scalar>& t, Scalar& kq, Scalar& tq) noexcept {
  const Scalar h = t.step * Scalar(1.0001);
  kq = Scalar(0.1284) * (h * h * h);
  tq = (t.count > 0 ? t.tau[t.count - 1] : Scalar(0)) / Scalar(64);
}

/// Gathers the coefficients of h[0..W) and each lane's slack (table_range_max's expression).
template <typename Scalar, int W>
void arc_lanes(const HarmonicArc<Scalar>* h, const TableBounds<Scalar>* bd, const PhaseTable<Scalar>& t,
               ArcLanes<Scalar, W>& out) noexcept {
  const Scalar grow = Scalar(1.0001);
  Scalar kq, tq;
  quadratic_factors(t, kq, tq);
  for (int l = 0; l < W; ++l) {
    out.p0[l] = h[l].p(0);
    out.p1[l] = h[l].p(1);
    out.q1[l] = h[l].q(1);
    out.a0[l] = h[l].a(0);
    out.a1[l] = h[l].a(1);
    out.a2[l] = h[l].a(2);
    out.b0[l] = h[l].b(0);
    out.b1[l] = h[l].b(1);
    out.b2[l] = h[l].b(2);
    out.slack[l] = bd[l].mf * (t.step * t.step / Scalar(8)) * grow + Scalar(4) * bd[l].ef;
    out.quad[l] = quadratic_margin(bd[l].m2, bd[l].eg, bd[l].ef, kq, tq);
  }
}

/// Steps 1 and 2 of the file comment: f[j * W + l] = F of lane l at sample j (j < t.count),
/// top[l] = the largest, first[l] = the first sample holding it (table_samples' index), keep[l] =
/// bit j set when interval [j, j + 1] survives the skip test against top[l] and the quadratic one
/// (h.quad = inf: the skip test alone, table_range_max's first). (The table's padding slots repeat F(tau1) and are not needed here.)
/// A template on a tag local to each instruction set's file (src/simd/collision_lanes_<isa>.cpp),
/// so no instantiation is shared between levels; it calls no other function. The lanes are GCC
/// vector types of the level's register width, kBytes (16 SSE2, 32 AVX2, 64 AVX-512), W lanes
/// in W * sizeof(Scalar) / kBytes registers: plain loops over the W lanes were not vectorized (the
/// compiler cannot rule out aliasing), and a 64-byte vector type on a narrower level is lowered
/// through memory (2.5-4x slower than scalar code, measured).
template <typename Tag, typename Scalar, int W, int kBytes>
void lanes_samples(const ArcLanes<Scalar, W>& h, const PhaseTable<Scalar>& t, Scalar* f, Scalar* top,
                   int* first, std::uint64_t* keep) noexcept {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  using V [[gnu::vector_size(kBytes)]] = Scalar;
  using U [[gnu::vector_size(kBytes)]] = Bits;
  constexpr int kL = kBytes / int(sizeof(Scalar));  // lanes per register
  static_assert(W % kL == 0, "whole registers of lanes");
  // (by reference: a vector returned by value has a level-dependent ABI)
  const auto load = [](V& v, const Scalar* p) { std::memcpy(&v, p, sizeof v); };
  constexpr int kBitsPerWord = int(8 * sizeof(Bits));  // intervals per word of bits
  const int intervals = t.count - 1;
  const bool three = t.count >= 3;  // the quadratic test needs three samples
  for (int l = 0; l < W; ++l) keep[l] = 0;
  for (int q = 0; q < W; q += kL) {  // one register of lanes at a time
    V p0, p1, q1, a0, a1, a2, b0, b1, b2, slack;
    load(p0, h.p0 + q), load(p1, h.p1 + q), load(q1, h.q1 + q), load(a0, h.a0 + q);
    load(a1, h.a1 + q), load(a2, h.a2 + q), load(b0, h.b0 + q), load(b1, h.b1 + q);
    load(b2, h.b2 + q), load(slack, h.slack + q);
    V quad;
    load(quad, h.quad + q);
    V best = p0 - p0;  // 0 (F >= 0)
    U at = U{};        // where best was first reached (strictly larger only: the first maximum)
    for (int j = 0; j < t.count; ++j) {
      const Scalar c = t.c[j], s = t.s[j], tau = t.tau[j];
      // case_sample's F, the same operations in the same order
      const V rx = p0 + a0 * c + b0 * s;
      const V ry = p1 + q1 * tau + a1 * c + b1 * s;
      const V rz = a2 * c + b2 * s;
      const V v = rx * rx + ry * ry + rz * rz;
      std::memcpy(f + j * W + q, &v, sizeof v);
      at = v > best ? U{} + Bits(j) : at;  // (a select on the compare: no mask materialized)
      best = best > v ? best : v;
    }
    std::memcpy(top + q, &best, sizeof best);
    for (int l = 0; l < kL; ++l) first[q + l] = int(at[l]);
    for (int base = 0; base < intervals; base += kBitsPerWord) {
      const int end = intervals - base < kBitsPerWord ? intervals : base + kBitsPerWord;
      U acc = U{};
      for (int j = base; j < end; ++j) {
        V fa, fb;
        load(fa, f + j * W + q), load(fb, f + (j + 1) * W + q);
        const V m = (fa > fb ? fa : fb) + slack;
        const U below = (U)(m < best);  // all ones where the interval is skipped
        acc |= (~below & Bits(1)) << Bits(j - base);
      }
      if (three) {
        // The quadratic test on the intervals some lane of the register kept (~2.6 per lane of
        // 63): the quadratic through samples jm - 1, jm, jm + 1 (jm = j, or 1 for the first
        // interval) is at most max(F_j, F_j+1) + max(0, -D) / 8 on [j, j + 1], D its second
        // difference (docs/strategy-ii-simd.md, "The quadratic skip bound").
        Bits kept_somewhere = 0;
        for (int l = 0; l < kL; ++l) kept_somewhere |= acc[l];
        for (; kept_somewhere != 0; kept_somewhere &= kept_somewhere - 1) {
          const int j = base + __builtin_ctzll(std::uint64_t(kept_somewhere));
          const int jm = j == 0 ? 1 : j;
          V fa, fb, fo, fm, fi;
          load(fa, f + j * W + q), load(fb, f + (j + 1) * W + q);
          load(fo, f + (jm - 1) * W + q), load(fm, f + jm * W + q), load(fi, f + (jm + 1) * W + q);
          const V lin = fa > fb ? fa : fb;
          const V minus_d = Scalar(2) * fm - (fo + fi);
          // (NaN, from two overflowed terms, stays NaN: the interval is kept)
          const V bow = (minus_d <= V{} ? V{} : minus_d) * Scalar(0.125);
          const U below = (U)((lin + bow) + quad < best);
          acc &= ~((below & Bits(1)) << Bits(j - base));
        }
      }
      for (int l = 0; l < kL; ++l) keep[q + l] |= std::uint64_t(acc[l]) << base;
    }
  }
}

/// The input and the outputs of lanes_cases: W directions (lane-major), every output of
/// collision_case_at for the lanes that stay on the common path (bit l of `fallback` clear).
template <typename Scalar, int W>
struct CaseLanes {
  alignas(64) Scalar rx[W], ry[W], rz[W];                  ///< r0 (km, RSW)
  alignas(64) Scalar v0x[W], v0y[W], v0z[W], speed[W];     ///< v0 (km/s), V0
  alignas(64) Scalar r_max[W], t_r_max[W], y_max[W];       ///< km, s, km
  // work space between the passes
  ArcLanes<Scalar, W> arc;
  alignas(64) Scalar m2[W], m3[W], mf[W], eg[W], edg[W], ef[W];  ///< table_bounds per lane
  alignas(64) Scalar f[kPhaseTableSamples * W];            ///< F at the samples (lanes_samples)
  alignas(64) Scalar top[W];
  int first[W];
  std::uint64_t keep[W];
};

/// A divisor shared by every lane of a t_c and what the lanes need to divide by it without a
/// division: y = RN(1/b), and the numerators a with lo <= |a| <= hi, for which the FMA quotient
/// (lanes_quotient) is RN(a/b) by Markstein's theorem (docs/strategy-ii-simd.md, "The prologue
/// without divisions"). Outside [lo, hi] (0, subnormal or huge quotients, NaN, inf) the lanes
/// divide; lo = inf, hi = 0 (every lane divides) when b or y is not a finite normal number.
template <typename Scalar>
struct Reciprocal {
  Scalar b, y, lo, hi;
};

/// 2^e, exactly (a normal e).
template <typename Scalar>
constexpr Scalar power_of_two(int e) noexcept {
  Scalar r = Scalar(1);
  for (; e > 0; --e) r *= Scalar(2);
  for (; e < 0; ++e) r /= Scalar(2);
  return r;
}

/// Reciprocal of b (one scalar division per divisor and block). The bounds are products by powers
/// of two, taken only where they are exact normal numbers (a subnormal product would also cost a
/// microcode assist, ~150 cycles: measured as 12% of the case when it was computed every time):
/// 2^(emin+2) |b| >= 2^(emin+2p) iff |b| >= 2^(2p-2), and 2^(emax-2) |b| <= max iff |b| < 8.
template <typename Scalar>
Reciprocal<Scalar> reciprocal(Scalar b) noexcept {
  using Limits = std::numeric_limits<Scalar>;
  constexpr int kP = Limits::digits, kEmin = Limits::min_exponent - 1, kEmax = Limits::max_exponent - 1;
  constexpr Scalar kLoR = power_of_two<Scalar>(kEmin + 2 * kP);  // r = a - b q is normal or zero
  constexpr Scalar kLoQ = power_of_two<Scalar>(kEmin + 2);       // |a y| >= 2^(emin + 1)
  constexpr Scalar kHiQ = power_of_two<Scalar>(kEmax - 2);       // |a y| <= 2^(emax - 1)
  const Scalar y = Scalar(1) / b;
  const Scalar ab = b < Scalar(0) ? -b : b, ay = y < Scalar(0) ? -y : y;
  const bool normal = ab >= Limits::min() && ab <= Limits::max() && ay >= Limits::min() && ay <= Limits::max();
  if (!normal) return {b, y, Limits::infinity(), Scalar(0)};
  const Scalar lo = ab >= kLoR / kLoQ ? kLoQ * ab : kLoR;
  const Scalar hi = ab < Scalar(8) ? kHiQ * ab : Limits::max();
  return {b, y, lo, hi};
}

/// What lanes_cases needs of a CollisionTime, in plain scalars: the level's build must not read
/// CollisionTime itself (its Eigen members are aligned per instruction set: Mat2<double> is 32-byte
/// aligned with AVX, so the layout differs between the baseline and the AVX builds).
template <typename Scalar>
struct CaseTime {
  Scalar tc, n, tau1, sin_tau1;   ///< t_c (s), n (rad/s), n t_c, ct.terms.s
  Scalar rr[3][3];                ///< ct.blk.rr (row, column)
  Scalar u00, u01, u10, u11, det, scale;  ///< the in-plane Cramer factors
  const PhaseTable<Scalar>* table;
  Reciprocal<Scalar> by_det, by_scale, by_sin, by_n;  ///< the divisors det, scale, sin_tau1, n
};

template <typename Scalar>
CaseTime<Scalar> case_time(const CollisionTime<Scalar>& ct) noexcept {
  CaseTime<Scalar> k{};
  k.tc = ct.tc, k.n = ct.n, k.tau1 = ct.tau1, k.sin_tau1 = ct.terms.s;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) k.rr[i][j] = ct.blk.rr(i, j);
  }
  k.u00 = ct.u(0, 0), k.u01 = ct.u(0, 1), k.u10 = ct.u(1, 0), k.u11 = ct.u(1, 1);
  k.det = ct.det, k.scale = ct.scale;
  k.table = &ct.table;
  k.by_det = reciprocal(k.det), k.by_scale = reciprocal(k.scale);
  k.by_sin = reciprocal(k.sin_tau1), k.by_n = reciprocal(k.n);
  return k;
}

/// RN(a / d.b) in the lanes without a division where the level has fused multiply-adds
/// (Ops::kFma; Ops::template fma<Scalar>(a, b, c) = RN(a b + c)): q0 = RN(a y), one correction
/// q1 = RN(q0 + RN(a - b q0) y), which makes q1 a faithful quotient, then Markstein's step
/// q2 = RN(q1 + r1 y) with r1 = a - b q1 exact, which is RN(a / b) (the proof and the range:
/// docs/strategy-ii-simd.md, "The prologue without divisions"). Lanes outside d's range (zero
/// included: the corrections lose the sign of a zero quotient; NaN) are set in `slow`: their value
/// is then not RN(a / b), the caller divides them or does not use them. Without FMA: a / b.
template <typename Scalar, class V, class U, class Ops>
V lanes_quotient(const V& a, const Reciprocal<Scalar>& d, U& slow) noexcept {
  if constexpr (Ops::kFma) {
    using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
    const V size = (V)((U)a & ~(Bits(1) << (8 * sizeof(Scalar) - 1)));
    slow |= ~((U)(size >= d.lo) & (U)(size <= d.hi));  // (0 and NaN included)
    const V y = V{} + d.y, minus_b = V{} - d.b;
    const V q0 = a * y;
    const V q1 = Ops::template fma<Scalar>(Ops::template fma<Scalar>(minus_b, q0, a), y, q0);
    return Ops::template fma<Scalar>(Ops::template fma<Scalar>(minus_b, q1, a), y, q1);
  } else {
    return a / d.b;
  }
}

/// Why lanes left the common path (one bit per lane in each; their union is the scalar redo).
struct CaseLanesExits {
  std::uint64_t time = 0;      ///< the whole block: kScalar, or a t_c the lanes do not take (its caller's)
  std::uint64_t prologue = 0;  ///< r0 or v0 not finite, or table_bounds not finite
  std::uint64_t window = 0;    ///< more than eight kept intervals
  std::uint64_t bisect = 0;    ///< a bisection deeper than one level
  std::uint64_t refines = 0;   ///< more than two kept intervals to refine or bisect
  std::uint64_t all() const noexcept { return time | prologue | window | bisect | refines; }
};

/// Eigen's order of the sums of a 3x3 matrix times a 3-vector and of a 3-vector's squaredNorm in
/// the baseline (SSE2) build, which collision_velocity_at and V0 = v0.norm() use (measured on
/// every element, Eigen 3.4): double sums rows 0 and 1 left to right, ((t0 + t1) + t2), and row 2
/// and the norm as a tree, t0 + (t1 + t2) for the row and left to right for the norm; float sums
/// everything as the tree. tests/simd/test_collision_lanes.cpp checks the bits.
template <typename Scalar>
struct EigenSumOrder {
  static constexpr bool kDouble = sizeof(Scalar) == 8;
  static constexpr bool kRowTree[3] = {!kDouble, !kDouble, true};
  static constexpr bool kNormTree = !kDouble;
};

/// What lanes_cases runs of step 3: kWhole, the engine; the floor benchmark's variants (bench
/// only; docs/strategy-ii-simd.md, "The floors"): kNone, step 3 left out (r_max and t_r_max from
/// the largest table sample); kOneRefinement, each lane's one interval next to its largest sample
/// (on the side of the larger neighbouring sample) refined by refine_into_best as the engine
/// does where g changes sign from + to - across it, with no certificate, no other interval and no
/// bisection: the least a refined maximum costs with this start and stop, below what an exact,
/// certified r_max needs.
enum class LanesStep3 { kNone, kOneRefinement, kWhole };

/// The whole of collision_case_at(ct, r0[l], false) for the W lanes of `io` (lanes = directions),
/// at one level: the prologue (collision_velocity_at, V0, harmonic_arc, table_bounds,
/// radial_max), steps 1-2 (lanes_samples) and step 3 on the window of the four intervals around
/// each lane's largest sample (certificates as masks, refine_max_in in lanes until every lane
/// stops), every operation as the scalar code's, in its order (-ffp-contract=off). The caller has
/// checked the t_c (ct.pre ok, phase_ok, table.count > 0, both velocity solves regular) and
/// redoes by the scalar code every lane of the returned exits. `Sqrt` is the level's correctly
/// rounded vector square root (Ops::template sqrt<Scalar>(v)), its indexed load
/// (Ops::template gather<Scalar, V>(base, idx), idx a U of indices) and a mask's lanes as bits (Ops::template
/// bits<Scalar>(m)). kStep3 other than kWhole: the floor benchmark's variants (LanesStep3; their
/// r_max and t_r_max are not collision_case_at's outputs; bench only).
template <typename Tag, typename Scalar, int W, int kBytes, class Ops, LanesStep3 kStep3 = LanesStep3::kWhole>
CaseLanesExits lanes_cases(const CaseTime<Scalar>& ct, CaseLanes<Scalar, W>& io) noexcept {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  using V [[gnu::vector_size(kBytes)]] = Scalar;
  using U [[gnu::vector_size(kBytes)]] = Bits;
  constexpr int kL = kBytes / int(sizeof(Scalar));
  static_assert(W % kL == 0 && W <= 64, "whole registers of lanes, one bit per lane");
  using Order = EigenSumOrder<Scalar>;
  const PhaseTable<Scalar>& t = *ct.table;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar grow = Scalar(1.0001);
  const Bits sign = Bits(1) << (8 * sizeof(Scalar) - 1);
  const auto load = [](V& v, const Scalar* p) { std::memcpy(&v, p, sizeof v); };
  const auto store = [](Scalar* p, const V& v) { std::memcpy(p, &v, sizeof v); };
  const auto vabs = [sign](const V& v) -> V { return (V)((U)v & ~sign); };
  const auto finite = [](const V& v) -> U { return (U)(v - v == V{}); };
  const auto pick = [](const U& m, const V& a, const V& b) -> V { return (V)((m & (U)a) | (~m & (U)b)); };
  const auto larger = [](const V& a, const V& b) -> V { return a > b ? a : b; };
  const auto any = [](const U& m) { return Ops::template bits<Scalar>(m) != 0; };
  const auto lane_bits = [](const U& m, int q) {
    std::uint64_t b = std::uint64_t(Ops::template bits<Scalar>(m)) << q;
    // kept in a general register: else GCC packs two exit words into one vector store through
    // the stack (a narrow store reloaded wide: a store-forwarding stall, ~2% of the case, perf)
    __asm__("" : "+r"(b));
    return b;
  };
  const auto sum3 = [](bool tree, const V& t0, const V& t1, const V& t2) -> V {
    return tree ? t0 + (t1 + t2) : (t0 + t1) + t2;
  };
  CaseLanesExits exits;

  // The prologue, one register of lanes at a time.
  const auto& rr = ct.rr;
  const Scalar n = ct.n, tau1 = ct.tau1;
  const Scalar u00 = ct.u00, u01 = ct.u01, u10 = ct.u10, u11 = ct.u11;
  const Scalar slack_h = t.step * t.step / Scalar(8);
  Scalar kq, tq;
  quadratic_factors(t, kq, tq);
  const int last = t.count - 1;
  const Scalar c1 = t.c[last], s1 = t.s[last];
  const bool whole_turn = tau1 >= Scalar(2 * kPi), half_turn = tau1 <= Scalar(kPi);
  for (int q = 0; q < W; q += kL) {
    V x, y, z;
    load(x, io.rx + q), load(y, io.ry + q), load(z, io.rz + q);
    U bad = ~(finite(x) & finite(y) & finite(z));
    // collision_velocity_at: b = 0 - rr r0, the in-plane Cramer solve, vz = b_z n / sin(n t_c)
    const V bx = Scalar(0) - sum3(Order::kRowTree[0], rr[0][0] * x, rr[0][1] * y, rr[0][2] * z);
    const V by = Scalar(0) - sum3(Order::kRowTree[1], rr[1][0] * x, rr[1][1] * y, rr[1][2] * z);
    const V bz = Scalar(0) - sum3(Order::kRowTree[2], rr[2][0] * x, rr[2][1] * y, rr[2][2] * z);
    const U in_zero = (U)(bx == Scalar(0)) & (U)(by == Scalar(0)), z_zero = (U)(bz == Scalar(0));
    const V num_x = u11 * bx - u01 * by, num_y = u00 * by - u10 * bx, num_z = bz * n;
    // Every division of the prologue is by one of the t_c's divisors: FMA quotients (RN(a / b),
    // lanes_quotient) where Ops::kFma (AVX-512), unless a lane the scalar code does not redo is
    // outside their proven range: then true divisions for the whole register (rare).
    struct Divided {
      V vx, vy, vz, ux, uy, uz;
    };
    // (the zero velocities the scalar code sets, and their v / n: 0 / n, are picked, not divided)
    const V zero_n = V{} + Scalar(0) / n;
    const auto divided = [&](const auto& div) -> Divided {
      const V dx = pick(in_zero, V{}, div(div(num_x, ct.by_det, in_zero), ct.by_scale, in_zero));
      const V dy = pick(in_zero, V{}, div(div(num_y, ct.by_det, in_zero), ct.by_scale, in_zero));
      const V dz = pick(z_zero, V{}, div(num_z, ct.by_sin, z_zero));
      return {dx, dy, dz, pick(in_zero, zero_n, div(dx, ct.by_n, in_zero)),  // harmonic_arc's v / n
              pick(in_zero, zero_n, div(dy, ct.by_n, in_zero)), pick(z_zero, zero_n, div(dz, ct.by_n, z_zero))};
    };
    U slow = U{};
    Divided dv = divided([&slow](const V& a, const Reciprocal<Scalar>& d, const U& unused) {
      U out = U{};
      const V quot = lanes_quotient<Scalar, V, U, Ops>(a, d, out);
      slow |= out & ~unused;
      return quot;
    });
    if (Ops::kFma && any(slow & ~bad)) {
      dv = divided([](const V& a, const Reciprocal<Scalar>& d, const U&) -> V { return a / d.b; });
    }
    const V vx = dv.vx, vy = dv.vy, vz = dv.vz;
    bad |= ~(finite(vx) & finite(vy) & finite(vz));
    store(io.v0x + q, vx), store(io.v0y + q, vy), store(io.v0z + q, vz);
    store(io.speed + q, Ops::template sqrt<Scalar>(sum3(Order::kNormTree, vx * vx, vy * vy, vz * vz)));
    // harmonic_arc
    const V ux = dv.ux, uy = dv.uy, uz = dv.uz;
    const V p0 = Scalar(4) * x + Scalar(2) * uy, p1 = y - Scalar(2) * ux;
    const V q1 = -(Scalar(6) * x + Scalar(3) * uy);
    const V a0 = -(Scalar(3) * x + Scalar(2) * uy), a1 = Scalar(2) * ux, a2 = z;
    const V b0 = ux, b1 = Scalar(6) * x + Scalar(4) * uy, b2 = uz;
    // table_bounds(h, tau1); p_z = q_x = q_z = 0, so |p_k| + |q_k| tau1 is |p_0|, |p_1| + |q_1| tau1, 0
    V m2 = V{}, m3 = V{}, mf = V{}, eg = V{}, edg = V{}, ef = V{};
    const V amp0 = Ops::template sqrt<Scalar>(a0 * a0 + b0 * b0);
    const V amp[3] = {amp0, Ops::template sqrt<Scalar>(a1 * a1 + b1 * b1),
                      Ops::template sqrt<Scalar>(a2 * a2 + b2 * b2)};
    const V zero = V{};
    const V lin[3] = {vabs(p0) + zero * tau1, vabs(p1) + vabs(q1) * tau1, zero + zero * tau1};
    const V drift[3] = {zero, vabs(q1), zero};
    for (int k = 0; k < 3; ++k) {
      const V bb2 = amp[k];
      const V bb0 = lin[k] + bb2, bb1 = drift[k] + bb2;
      m2 += (Scalar(3) * bb1 + bb0) * bb2;
      m3 += (bb0 + Scalar(4) * bb1 + Scalar(3) * bb2) * bb2;
      mf += bb1 * bb1 + bb0 * bb2;
      eg += bb0 * bb1 + bb0 * bb2 + bb1 * bb1;
      edg += bb1 * bb1 + bb0 * bb2 + bb1 * bb2 + bb2 * bb2;
      ef += bb0 * bb0;
    }
    mf = Scalar(2) * mf;
    eg = Scalar(256) * eps * eg;
    edg = Scalar(256) * eps * edg;
    ef = Scalar(16) * eps * ef;
    bad |= ~(finite(m3) & finite(mf) & finite(eg) & finite(edg) & finite(ef));
    exits.prologue |= lane_bits(bad, q);
    store(io.m2 + q, m2), store(io.m3 + q, m3), store(io.mf + q, mf), store(io.eg + q, eg), store(io.edg + q, edg);
    store(io.ef + q, ef);
    store(io.arc.p0 + q, p0), store(io.arc.p1 + q, p1), store(io.arc.q1 + q, q1);
    store(io.arc.a0 + q, a0), store(io.arc.a1 + q, a1), store(io.arc.a2 + q, a2);
    store(io.arc.b0 + q, b0), store(io.arc.b1 + q, b1), store(io.arc.b2 + q, b2);
    store(io.arc.slack + q, mf * slack_h * grow + Scalar(4) * ef);
    const V quad = m2 * kq + (Scalar(6) * ef + eg * tq);  // quadratic_margin, the same operations
    store(io.arc.quad + q, pick((U)(ef >= std::numeric_limits<Scalar>::min()), quad,
                                V{} + std::numeric_limits<Scalar>::infinity()));
    // radial_max(x, radial_end(p_x, a_x, b_x, c1, s1), p_x, a_x, b_x, tau1, c1, s1); its rho is
    // table_bounds' amplitude of x
    const V x0 = x, x1 = p0 + a0 * c1 + b0 * s1;
    const V ends = larger(x0, x1);
    const U before_end = (U)(s1 * a0 - c1 * b0 > Scalar(0));
    U inside;
    if (whole_turn) {
      inside = ~U{};
    } else if (half_turn) {
      inside = (U)(b0 > Scalar(0)) & before_end;
    } else {
      inside = (U)(b0 > Scalar(0)) | ((U)(b0 == Scalar(0)) & (U)(a0 < Scalar(0))) |
               ((U)(b0 < Scalar(0)) & before_end);
    }
    const V crest = p0 + amp0;
    store(io.y_max + q, pick((U)(amp0 > Scalar(0)) & inside & (U)(crest > ends), crest, ends));
  }

  // Steps 1-2
  lanes_samples<Tag, Scalar, W, kBytes>(io.arc, t, io.f, io.top, io.first, io.keep);

  // collision_case_at's exact start: F(0) = |r0|^2 (Eigen's squaredNorm order) when the best is
  // the start or below that.
  const auto start_is_exact = [&](int q, V& best_f, V& best_tau) {
    V x, y, z;
    load(x, io.rx + q), load(y, io.ry + q), load(z, io.rz + q);
    const V f0 = sum3(Order::kNormTree, x * x, y * y, z * z);
    const U start = (U)(best_tau == Scalar(0)) | (U)(f0 > best_f);
    best_f = pick(start, f0, best_f);
    best_tau = pick(start, V{}, best_tau);
  };

  // Step 3 on each lane's kept intervals, at most kSlots of them (more: the scalar code).
  constexpr int kSlots = 8;
  struct Sample {
    V tau, c, s, f, g, dg;
  };
  for (int q = 0; q < W; q += kL) {
    if constexpr (kStep3 == LanesStep3::kNone) {  // the floor: the outputs from the largest sample
      U first_j;
      Bits first_bits[kL];
      for (int l = 0; l < kL; ++l) first_bits[l] = Bits(io.first[q + l]);
      std::memcpy(&first_j, first_bits, sizeof(U));
      V top;
      load(top, io.top + q);
      V tau = Ops::template gather<Scalar, V>(t.tau, first_j);
      start_is_exact(q, top, tau);
      store(io.r_max + q, Ops::template sqrt<Scalar>(top));
      U slow_t = U{};
      V t_best = lanes_quotient<Scalar, V, U, Ops>(tau, ct.by_n, slow_t);
      if (Ops::kFma && any(slow_t)) t_best = pick(slow_t, tau / n, t_best);
      store(io.t_r_max + q, t_best);
      continue;
    }
    V p0, p1, q1, a0, a1, a2, b0, b1, b2, m2, m3, mf, eg, edg, ef;
    load(p0, io.arc.p0 + q), load(p1, io.arc.p1 + q), load(q1, io.arc.q1 + q);
    load(a0, io.arc.a0 + q), load(a1, io.arc.a1 + q), load(a2, io.arc.a2 + q);
    load(b0, io.arc.b0 + q), load(b1, io.arc.b1 + q), load(b2, io.arc.b2 + q);
    load(m2, io.m2 + q), load(m3, io.m3 + q), load(mf, io.mf + q), load(eg, io.eg + q), load(edg, io.edg + q);
    load(ef, io.ef + q);
    // case_sample, its operations in its order
    const auto sample = [&](const V& tau, const V& c, const V& s) -> Sample {
      const V ox = a0 * c + b0 * s, oy = a1 * c + b1 * s, oz = a2 * c + b2 * s;
      const V rx = p0 + ox, ry = p1 + q1 * tau + oy, rz = oz;
      const V dx = b0 * c - a0 * s, dy = q1 + b1 * c - a1 * s, dz = b2 * c - a2 * s;
      return {tau, c, s, rx * rx + ry * ry + rz * rz, rx * dx + ry * dy + rz * dz,
              dx * dx + dy * dy + dz * dz - (rx * ox + ry * oy + rz * oz)};
    };
    // Slot k holds each lane's k-th kept interval (in table order: the scalar loop's order).
    // (indices as lanes of U: slot tests, candidate picks and gathers stay in registers)
    U in_slot[kSlots], js[kSlots], first_j, lane;
    int slots = 0;
    Bits first_bits[kL], lane_index_bits[kL];
    for (int l = 0; l < kL; ++l) first_bits[l] = Bits(io.first[q + l]), lane_index_bits[l] = Bits(q + l);
    if constexpr (kStep3 != LanesStep3::kWhole) {
      // (the floor variants take no slots)
    } else if constexpr (sizeof(Bits) == sizeof(std::uint64_t)) {
      // a lane's word of kept bits fits its lane: the k-th lowest set bit of every lane at once
      U kept;
      std::memcpy(&kept, io.keep + q, sizeof kept);
      for (; slots < kSlots; ++slots) {
        const U has = (U)(kept != Bits(0));
        if (!any(has)) break;
        const V lowest = __builtin_convertvector(kept & (Bits(0) - kept), V);  // 2^j: exact
        constexpr int kMantissa = std::numeric_limits<Scalar>::digits - 1;
        constexpr Bits kBias = Bits(std::numeric_limits<Scalar>::max_exponent - 1);
        in_slot[slots] = has;
        js[slots] = has & (((U)lowest >> kMantissa) - kBias);
        kept &= kept - Bits(1);
      }
      exits.window |= lane_bits((U)(kept != Bits(0)), q);
    } else {
      Bits slot_js[kSlots][kL] = {};
      Bits slot_bits[kSlots][kL] = {};
      for (int l = 0; l < kL; ++l) {
        std::uint64_t kept = io.keep[q + l];
        int k = 0;  // slots this lane fills
        for (; kept != 0 && k < kSlots; ++k) {
          slot_bits[k][l] = ~Bits(0);
          slot_js[k][l] = Bits(__builtin_ctzll(kept));
          kept &= kept - 1;
        }
        if (kept != 0) exits.window |= std::uint64_t(1) << (q + l);
        if (k > slots) slots = k;
      }
      for (int k = 0; k < slots; ++k) {
        std::memcpy(&in_slot[k], slot_bits[k], sizeof(U));
        std::memcpy(&js[k], slot_js[k], sizeof(U));
      }
    }
    std::memcpy(&first_j, first_bits, sizeof(U));
    std::memcpy(&lane, lane_index_bits, sizeof(U));
    // the best so far: the first largest table sample
    V btau = Ops::template gather<Scalar, V>(t.tau, first_j), bf;
    load(bf, io.top + q);
    const auto gather = [&](const U& j, int plus) {
      return sample(Ops::template gather<Scalar, V>(t.tau + plus, j),
                    Ops::template gather<Scalar, V>(t.c + plus, j),
                    Ops::template gather<Scalar, V>(t.s + plus, j));
    };
    // certified_nonzero(vu, vw, bound) as a mask
    const auto nonzero = [](const V& vu, const V& vw, const V& bound) -> U {
      const U pos = (U)(vu > Scalar(0)) & (U)(vw > Scalar(0));
      const U neg = (U)(vu < Scalar(0)) & (U)(vw < Scalar(0));
      const V lo = vu < vw ? vu : vw;
      const V hi = vu > vw ? -vu : -vw;
      return (pos & (U)(lo > bound)) | (neg & (U)(hi > bound));
    };
    // small_sincos and the sample at offset `off` from u (cos, sin rotated from u's)
    const auto offset_sample = [&](const Sample& u, const V& off) -> Sample {
      const V z2 = off * off;
      const V cd = Scalar(1) + z2 * (Scalar(-0.5) + z2 * (Scalar(1.0 / 24) + z2 * (Scalar(-1.0 / 720) +
                   z2 * (Scalar(1.0 / 40320) + z2 * (Scalar(-1.0 / 3628800) + z2 * Scalar(1.0 / 479001600))))));
      const V sd = off + off * z2 * (Scalar(-1.0 / 6) + z2 * (Scalar(1.0 / 120) + z2 * (Scalar(-1.0 / 5040) +
                   z2 * (Scalar(1.0 / 362880) + z2 * (Scalar(-1.0 / 39916800) + z2 * Scalar(1.0 / 6227020800.0))))));
      return sample(u.tau + off, u.c * cd - u.s * sd, u.s * cd + u.c * sd);
    };
    const auto choose = [&](const U& m, const Sample& a, const Sample& b) -> Sample {
      return {pick(m, a.tau, b.tau), pick(m, a.c, b.c), pick(m, a.s, b.s),
              pick(m, a.f, b.f),     pick(m, a.g, b.g), pick(m, a.dg, b.dg)};
    };
    // table_range_max's `settled` on [u, w] for the lanes `live`: the lanes where it refines and
    // those where it bisects (`deep`: a bisection half, with the skip test against best_f).
    struct Verdict {
      U refine, bisect;
    };
    const V rounding_f = Scalar(4) * ef;
    const auto judge = [&](const Sample& u, const Sample& w, const U& live, bool deep,
                           const V& best_f) -> Verdict {
      const V width = w.tau - u.tau;
      const V w2 = width * width / Scalar(8) * grow;
      U alive = live;
      if (deep) alive &= ~(U)(larger(u.f, w.f) + mf * w2 + rounding_f < best_f);
      const U no_root = nonzero(u.g, w.g, m2 * w2 + eg);
      const U single = ~no_root & nonzero(u.dg, w.dg, m3 * w2 + edg);
      const V gu = vabs(u.g), gw = vabs(w.g);
      const U flat = (U)(Scalar(2) * (larger(gu, gw) + m2 * w2 + eg) * width <= ef);
      const U overflow = ~(finite(u.g) & finite(w.g));
      return {alive & single & (U)(u.g > Scalar(0)) & (U)(w.g < Scalar(0)),
              alive & ~no_root & ~single & ~flat & ~overflow};
    };
    // refine_max_in(h, u, w) in the lanes of `mask`, its iterations in lockstep; then the best.
    const auto refine_into_best = [&](const Sample& u, const Sample& w, const U& mask) {
      using std::sqrt;
      const V width = w.tau - u.tau;
      const V near = sqrt(eps) * width;
      const Scalar stationary = eps / Scalar(16);
      V lo = V{}, hi = width;
      V d = width * (u.g / (u.g - w.g));
      {
        const V xx = d / width, m0 = u.dg * width, m1 = w.dg * width;
        const V x2 = xx * xx, x3 = x2 * xx;
        const V hv = (Scalar(2) * x3 - Scalar(3) * x2 + Scalar(1)) * u.g + (x3 - Scalar(2) * x2 + xx) * m0 +
                     (Scalar(3) * x2 - Scalar(2) * x3) * w.g + (x3 - x2) * m1;
        const V hd = (Scalar(6) * x2 - Scalar(6) * xx) * u.g + (Scalar(3) * x2 - Scalar(4) * xx + Scalar(1)) * m0 +
                     (Scalar(6) * xx - Scalar(6) * x2) * w.g + (Scalar(3) * x2 - Scalar(2) * xx) * m1;
        const V dn = d - width * hv / hd;
        d = pick((U)(dn > lo) & (U)(dn < hi), dn, d);
      }
      Sample xs = offset_sample(u, d);
      U live = mask;
      for (int it = 0; it < 16 && any(live); ++it) {
        const U up = (U)(xs.g > Scalar(0)), down = (U)(xs.g < Scalar(0));
        lo = pick(live & up, d, lo);
        hi = pick(live & ~up & down, d, hi);
        live &= up | down;
        V next = d - xs.g / xs.dg;
        const U stop = live & (U)(xs.g * xs.g <= stationary * xs.f * vabs(xs.dg));
        xs.tau = pick(stop & (U)(next >= lo) & (U)(next <= hi), u.tau + next, xs.tau);
        live &= ~stop;
        const U last_step = (U)(vabs(next - d) <= near);
        next = pick((U)(next >= lo) & (U)(next <= hi), next, (lo + hi) / Scalar(2));
        live &= ~(U)(next == d);
        if (!any(live)) break;
        d = pick(live, next, d);
        xs = choose(live, offset_sample(u, d), xs);
        live &= ~last_step;
      }
      const U better = mask & (U)(xs.f > bf);
      btau = pick(better, xs.tau, btau);
      bf = pick(better, xs.f, bf);
    };
    // The work of one interval [u, w] that yields a candidate, in the lanes `refine` (a
    // certified single root) and `split` (one bisection level, as table_range_max's stack: the
    // midpoint, then [u, mid], then [mid, w]; a half that bisects again, or both halves
    // refining, leave the lane to the scalar code: `deeper`).
    U deeper = U{};
    const auto candidate = [&](const Sample& u, const Sample& w, U refine, const U& split) __attribute__((always_inline)) {
      Sample ru = u, rw = w;
      if (any(split)) {
        const Sample mid = offset_sample(u, (w.tau - u.tau) / Scalar(2));
        const U up = split & (U)(mid.f > bf);
        btau = pick(up, mid.tau, btau);
        bf = pick(up, mid.f, bf);
        const Verdict vl = judge(u, mid, split, true, bf);
        const Verdict vr = judge(mid, w, split, true, bf);  // (bf: a lower bound of the best there)
        deeper |= split & (vl.bisect | vr.bisect | (vl.refine & vr.refine));
        refine |= vl.refine | vr.refine;
        ru = choose(vr.refine, mid, u);
        rw = choose(vl.refine, mid, w);
      }
      if (any(refine)) refine_into_best(ru, rw, refine);
    };
    if constexpr (kStep3 == LanesStep3::kOneRefinement) {
      // [j, j + 1] with j the largest sample or its neighbour on the side of the larger F
      const Bits end = Bits(t.count - 1);
      const U has_left = (U)(first_j > Bits(0)), has_right = (U)(first_j < end);
      const U left = first_j + has_left, right = first_j - has_right;  // (a mask is -1)
      const V fl = Ops::template gather<Scalar, V>(io.f, left * Bits(W) + lane);
      const V fr = Ops::template gather<Scalar, V>(io.f, right * Bits(W) + lane);
      const U go_left = has_left & ((U)(fl > fr) | ~has_right);
      const U j = (go_left & left) | (~go_left & first_j);
      const Sample u = gather(j, 0), w = gather(j, 1);
      refine_into_best(u, w, (U)(u.g > Scalar(0)) & (U)(w.g < Scalar(0)));  // (a crest inside)
    } else {
      // The kept intervals in table order: the first two that yield a candidate (a third: the
      // scalar code), the second re-tested against the best after the first, as the scalar loop.
      U refine1 = U{}, split1 = U{}, refine2 = U{}, split2 = U{}, crowded = U{};
      // The first one's end samples are kept from the slots (most registers have one); the second's
      // intervals are kept and their samples regathered (rare: cheaper than keeping them).
      Sample u1{}, w1{};
      U j2 = U{};
      Sample w_prev{};
      for (int k = 0; k < slots; ++k) {
        // u is the previous slot's w when every lane's interval follows its previous one
        const bool follows = k > 0 && !any(in_slot[k] & (U)(js[k] != js[k - 1] + Bits(1)));
        const Sample u = follows ? w_prev : gather(js[k], 0);
        w_prev = gather(js[k], 1);
        const Verdict v = judge(u, w_prev, in_slot[k], false, bf);
        const U cand = v.refine | v.bisect;
        const U had1 = refine1 | split1, had2 = refine2 | split2;
        crowded |= had2 & cand;
        const U first_one = cand & ~had1, second = cand & had1 & ~had2;
        refine1 |= first_one & v.refine, split1 |= first_one & v.bisect;
        refine2 |= second & v.refine, split2 |= second & v.bisect;
        if (any(first_one)) u1 = choose(first_one, u, u1), w1 = choose(first_one, w_prev, w1);
        j2 = (second & js[k]) | (~second & j2);
      }
      candidate(u1, w1, refine1, split1);
      const U more = (refine2 | split2) & ~crowded;
      if (any(more)) {
        V fu, fw, slack;
        load(slack, io.arc.slack + q);
        const U at = j2 * Bits(W) + lane;  // F of lane l at sample j: f[j * W + l]
        fu = Ops::template gather<Scalar, V>(io.f, at), fw = Ops::template gather<Scalar, V>(io.f + W, at);
        const U again = more & ~(U)(larger(fu, fw) + slack < bf);  // table_range_max's skip test
        candidate(gather(j2, 0), gather(j2, 1), refine2 & again, split2 & again);
      }
      exits.bisect |= lane_bits(deeper, q);
      exits.refines |= lane_bits(crowded, q);
    }
    start_is_exact(q, bf, btau);
    store(io.r_max + q, Ops::template sqrt<Scalar>(bf));
    U slow_t = U{};
    V t_best = lanes_quotient<Scalar, V, U, Ops>(btau, ct.by_n, slow_t);
    if (Ops::kFma && any(slow_t)) t_best = pick(slow_t, btau / n, t_best);
    store(io.t_r_max + q, pick((U)(btau == tau1), V{} + ct.tc, t_best));
  }
  return exits;
}

}  // namespace cw::detail
