#pragma once
/// @file detail/collision_lanes.hpp
/// Prototype (issue 14, not wired into collision_map): the shared-table r_max scan of
/// collision_impl.hpp (table_samples + table_range_max) for W directions at one collision time at
/// once, lanes = directions. Frame RSW, arc in harmonic form of the phase tau = n t (rad), F = |r|^2
/// in km^2; state order of the arcs as cw::HarmonicArc (p, q, a, b per RSW component).
///
/// Every direction of a t_c shares the phase table (tau_j, cos tau_j, sin tau_j) and the skip
/// test's structure; only the nine non-zero coefficients of the arc (p_x, p_y, q_y, a, b) and the
/// bounds differ. So:
///  1. F(tau_j) = r_x^2 + r_y^2 + r_z^2 (case_sample's first output, the same operations in the
///     same order) for the W lanes of one sample at a time, the running max per lane;
///  2. the skip test of table_range_max per interval and lane against that max,
///     max(F_j, F_j+1) + slack < F_best, as one bit per interval (at most 64 intervals) per lane;
///  3. per lane, the surviving intervals (2.6 of the ~40 on the README grid) run table_range_max's loop body
///     unchanged in scalar code (settled: certificates, refine_max_in, bisection), re-testing the
///     skip against the lane's best so far (best only grows, so the lanes' mask of step 2 keeps a
///     superset of the intervals the scalar loop keeps: the same intervals are refined).
/// Compiled with -ffp-contract=off (no fused multiply-add), every lane gives the bits of
/// table_range_max (tests/simd/test_collision_lanes.cpp). Steps 1-2 (lanes_samples) are compiled
/// per instruction set (src/simd/collision_lanes_<isa>.cpp), step 3 in the caller's baseline build.
/// Measurements and the plan: docs/strategy-ii-simd.md.

#include <cstdint>
#include <cstring>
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
};

/// Gathers the coefficients of h[0..W) and each lane's slack (table_range_max's expression).
template <typename Scalar, int W>
void arc_lanes(const HarmonicArc<Scalar>* h, const TableBounds<Scalar>* bd, const PhaseTable<Scalar>& t,
               ArcLanes<Scalar, W>& out) noexcept {
  const Scalar grow = Scalar(1.0001);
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
  }
}

/// Steps 1 and 2 of the file comment: f[j * W + l] = F of lane l at sample j (j < t.count),
/// top[l] = the largest, first[l] = the first sample holding it (table_samples' index), keep[l] = bit j set when interval [j, j + 1] survives the skip test
/// against top[l]. (The table's padding slots repeat F(tau1) and are not needed here.)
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
  for (int l = 0; l < W; ++l) keep[l] = 0;
  for (int q = 0; q < W; q += kL) {  // one register of lanes at a time
    V p0, p1, q1, a0, a1, a2, b0, b1, b2, slack;
    load(p0, h.p0 + q), load(p1, h.p1 + q), load(q1, h.q1 + q), load(a0, h.a0 + q);
    load(a1, h.a1 + q), load(a2, h.a2 + q), load(b0, h.b0 + q), load(b1, h.b1 + q);
    load(b2, h.b2 + q), load(slack, h.slack + q);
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
      const U larger = (U)(v > best);
      at = (at & ~larger) | (larger & Bits(j));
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
      for (int l = 0; l < kL; ++l) keep[q + l] |= std::uint64_t(acc[l]) << base;
    }
  }
}

/// Step 3 for one lane: table_range_max's interval loop on the kept intervals, from the lane's
/// samples f (stride W) and its first largest sample jbest (value fbest). Returns the sample (tau, F) of the maximum.
template <typename Scalar, int W>
ArcSample<Scalar> lane_range_max(const HarmonicArc<Scalar>& h, const PhaseTable<Scalar>& t,
                                 const TableBounds<Scalar>& bd, Scalar slack, const Scalar* f,
                                 int jbest, Scalar fbest, std::uint64_t keep) noexcept {
  using std::abs;
  constexpr int kMaxDepth = 40;
  ArcSample<Scalar> best{t.tau[jbest], t.c[jbest], t.s[jbest], fbest, Scalar(0), Scalar(0)};
  const Scalar grow = Scalar(1.0001);
  const Scalar rounding_f = Scalar(4) * bd.ef;
  struct Node {
    ArcSample<Scalar> u, w;
    int depth;
  };
  Node stack[kMaxDepth + 2];
  // table_range_max's `settled`, the same tests in the same order.
  auto settled = [&](const ArcSample<Scalar>& u0, const ArcSample<Scalar>& w0, int depth) {
    const Scalar width = w0.tau - u0.tau;
    const Scalar w2 = width * width / Scalar(8) * grow;
    if (depth > 0 && (u0.f > w0.f ? u0.f : w0.f) + bd.mf * w2 + rounding_f < best.f) return true;
    if (certified_nonzero(u0.g, w0.g, bd.m2 * w2 + bd.eg)) return true;
    if (certified_nonzero(u0.dg, w0.dg, bd.m3 * w2 + bd.edg)) {
      if (u0.g > Scalar(0) && w0.g < Scalar(0)) {
        const ArcSample<Scalar> m = refine_max_in(h, u0, w0);
        if (m.f > best.f) best = m;
      }
      return true;
    }
    const Scalar gu = abs(u0.g), gw = abs(w0.g);
    if (Scalar(2) * ((gu > gw ? gu : gw) + bd.m2 * w2 + bd.eg) * width <= bd.ef) return true;
    return depth >= kMaxDepth || !(std::isfinite(u0.g) && std::isfinite(w0.g));
  };
  while (keep != 0) {
    const int j = __builtin_ctzll(keep);
    keep &= keep - 1;
    const Scalar fu = f[j * W], fw = f[(j + 1) * W];
    if ((fu > fw ? fu : fw) + slack < best.f) continue;  // best grew since the lanes' test
    const ArcSample<Scalar> u = case_sample(h, t.tau[j], t.c[j], t.s[j]);
    const ArcSample<Scalar> w = case_sample(h, t.tau[j + 1], t.c[j + 1], t.s[j + 1]);
    if (settled(u, w, 0)) continue;
    int top = 0;
    stack[top++] = Node{u, w, 0};
    while (top > 0) {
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

/// table_range_max(h[l], t, bd[l]) for the W lanes l (every bd[l].finite, t.count > 0: the
/// caller sends the other cases to the scalar engine) into out[l], with its bits. `samples` is
/// steps 1-2 (lanes_samples of one instruction set); step 3 runs in the caller's build.
template <typename Scalar, int W, class Samples>
void lanes_range_max(const HarmonicArc<Scalar>* h, const TableBounds<Scalar>* bd,
                     const PhaseTable<Scalar>& t, const Samples& samples,
                     ArcSample<Scalar>* out) noexcept {
  ArcLanes<Scalar, W> lanes;
  arc_lanes<Scalar, W>(h, bd, t, lanes);
  alignas(64) Scalar f[kPhaseTableSamples * W];
  alignas(64) Scalar top[W];
  int first[W];
  std::uint64_t keep[W];
  samples(lanes, t, f, top, first, keep);
  for (int l = 0; l < W; ++l) {
    out[l] = lane_range_max<Scalar, W>(h[l], t, bd[l], lanes.slack[l], f + l, first[l], top[l],
                                       keep[l]);
  }
}

}  // namespace cw::detail
