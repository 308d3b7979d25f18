#pragma once
/// @file detail/simd_propagate.hpp
/// The homogeneous batch propagation, vectorized across states: x(t_i) = Phi(t_i) x0_i for count
/// states, each computed exactly as cw::propagate does (stm.hpp: the phase n t with its exact
/// rounding error, sin, cos, 1 - cos, x - sin x, then Phi x0 entry by entry), W = batch size lanes
/// at a time. Frame RSW, state [x, y, z, vx, vy, vz], km, km/s, s; n in rad/s.
///
/// Layout: x0 and out are count rows of 6 (C order, numpy's (N, 6)), t is count times; float or
/// double storage, computed in double (as cw::propagate<float> does). Each state's result depends on
/// its own inputs only (tails are padded, phases beyond the vector reduction are patched per lane),
/// so it is the same for any chunking of the batch.
/// The arithmetic is detail/phase_kernel.hpp's, as in cw::propagate: the same bits on every
/// instruction set (tests/simd/test_simd.cpp checks it). Double rows go two blocks of W states at a
/// time in lockstep (Twin, detail/simd_math.hpp), with the rows and times kPrefetchStates ahead
/// prefetched, so the arithmetic overlaps the memory traffic (docs/simd.md).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <xsimd/xsimd.hpp>

#include "cw/detail/simd_math.hpp"

namespace cw::detail::simd {

/// The x0 rows and times of one block, transposed (component-major) into double lanes.
template <std::size_t kLanes>
struct alignas(64) PropagateBlock {
  double in[7][kLanes];   ///< x, y, z, vx, vy, vz, t
  double out[6][kLanes];  ///< the propagated components
};

/// What a kernel call found, per lane: every output finite (ok), a phase |n t| >= kRedoPhase (large;
/// detail/phase_kernel.hpp).
template <class A>
struct BatchCheck {
  // (parentheses: braces would pick batch_bool's per-lane list constructor)
  xsimd::batch_bool<double, A> ok = xsimd::batch_bool<double, A>(true);
  xsimd::batch_bool<double, A> large = xsimd::batch_bool<double, A>(false);
};

template <class A>
void propagate_lanes(double n, double inv_n, const double (&in)[7][xsimd::batch<double, A>::size],
                     double (&out)[6][xsimd::batch<double, A>::size], BatchCheck<A>& check) noexcept {
  using B = xsimd::batch<double, A>;
  const B nb(n);
  const B t = B::load_aligned(in[6]);
  const B x = nb * t;
  check.large = check.large || (xsimd::abs(x) >= B(kRedoPhase));
  const B dx = PhaseOps<B>::product_error(nb, t, x);
  const B r[3] = {B::load_aligned(in[0]), B::load_aligned(in[1]), B::load_aligned(in[2])};
  const B v[3] = {B::load_aligned(in[3]), B::load_aligned(in[4]), B::load_aligned(in[5])};
  B res[6];
  propagate_state<B>(nb, B(inv_n), x, dx, phase_sincos<A>(x), r, v, res);
  for (std::size_t j = 0; j < 6; ++j) res[j].store_aligned(out[j]);
}

// ---- rows <-> lanes in registers (double storage) -----------------------------------------------
// W states' rows are 6W consecutive doubles, i.e. 6 registers V[0..5]. The first three hold the
// first W/2 states, the last three the others. Component c of state l is element 6l + c; within a
// half, the lanes of one parity carry each of the W/2 states once (6 l' mod W runs over the even
// residues), so one register P per half and component pair (2p, 2p + 1) gathers both components
// by blends, and a swizzle per half puts them in state order. Moves only: the bits are unchanged.

/// Where the rows' components sit (the comment above), for W lanes. (Members of a template on W,
/// so each instruction set's kernel file has its own: no inline function compiled under two sets.)
template <std::size_t W>
struct RowLayout {
  /// The state l' (< W/2) of a half whose component c sits at lane i of that half's P register:
  /// 6 l' + c = i (mod W); 0 for the lanes of the other parity.
  static constexpr std::size_t half_state(std::size_t i, std::size_t c) noexcept {
    for (std::size_t l = 0; l < W / 2; ++l) {
      if ((6 * l + c) % W == i % W) return l;
    }
    return 0;
  }
  /// Register (0, 1, 2 within the half) holding lane i of the half's P register of pair p.
  static constexpr std::size_t pair_register(std::size_t i, std::size_t p) noexcept {
    const std::size_t c = 2 * p + i % 2;
    return (6 * half_state(i, c) + c) / W;
  }
};

template <std::size_t W, std::size_t P, std::size_t K>
struct FromRegister {  ///< lanes of pair P's register taken from the half's register K
  static constexpr bool get(std::size_t i, std::size_t) noexcept { return RowLayout<W>::pair_register(i, P) == K; }
};
template <std::size_t W, std::size_t K, std::size_t P>
struct FromPair {  ///< lanes of the half's register K taken from pair P's register
  static constexpr bool get(std::size_t i, std::size_t) noexcept { return (W * K + i) % 6 / 2 == P; }
};
template <std::size_t W>
struct LowHalf {
  static constexpr bool get(std::size_t l, std::size_t) noexcept { return l < W / 2; }
};
struct OddLane {
  static constexpr bool get(std::size_t i, std::size_t) noexcept { return i % 2 == 1; }
};
template <std::size_t W, std::size_t C>
struct StateOrder {  ///< lane l of component C <- lane (6 l' + C) mod W of its pair register
  static constexpr std::uint64_t get(std::size_t l, std::size_t) noexcept { return (6 * (l % (W / 2)) + C) % W; }
};
template <std::size_t W, std::size_t H, std::size_t C>
struct PairOrder {  ///< lane i of half H's pair register <- lane (state) of component C
  static constexpr std::uint64_t get(std::size_t i, std::size_t) noexcept {
    return i % 2 == C % 2 ? RowLayout<W>::half_state(i, C) + H * (W / 2) : 0;
  }
};

template <std::size_t W, class M, class Oa, class Ob>
struct TwoSourceOrder {  ///< a two-source permute's index: lanes in M <- a[Oa], the others <- b[Ob]
  static constexpr std::uint64_t get(std::size_t i, std::size_t n) noexcept {
    return M::get(i, n) ? Oa::get(i, n) : W + Ob::get(i, n);
  }
};

template <class A, class G>
constexpr auto lanes_where() noexcept {
  return xsimd::make_batch_bool_constant<xsimd::batch<double, A>, G>();
}
template <class A, class G>
constexpr auto lane_order() noexcept {
  return xsimd::make_batch_constant<xsimd::batch<std::uint64_t, A>, G>();
}

/// select(M, swizzle(a, Oa), swizzle(b, Ob)): on AVX-512 one two-source permute (vpermt2pd), else
/// two swizzles and a blend. Moves only.
template <class A, class M, class Oa, class Ob>
CW_SIMD_INLINE xsimd::batch<double, A> permute_select(const xsimd::batch<double, A>& a,
                                                      const xsimd::batch<double, A>& b) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  if constexpr (kAvx512<A>) {
    const xsimd::batch<std::uint64_t, A> index = lane_order<A, TwoSourceOrder<W, M, Oa, Ob>>();
    return _mm512_permutex2var_pd(a, index, b);
  } else {
    return xsimd::select(lanes_where<A, M>(), xsimd::swizzle(a, lane_order<A, Oa>()),
                         xsimd::swizzle(b, lane_order<A, Ob>()));
  }
}

/// A half's register of pair P (components 2P, 2P + 1 of its W/2 states) from the half's three
/// row registers u[0..2].
template <class A, std::size_t P>
CW_SIMD_INLINE xsimd::batch<double, A> pair_register(const xsimd::batch<double, A>* u) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  return xsimd::select(lanes_where<A, FromRegister<W, P, 1>>(), u[1],
                       xsimd::select(lanes_where<A, FromRegister<W, P, 2>>(), u[2], u[0]));
}

/// Component C of the W states from the two halves' pair registers pr[h][C / 2].
template <class A, std::size_t C>
CW_SIMD_INLINE xsimd::batch<double, A> component(const xsimd::batch<double, A> (&pr)[2][3]) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  using Order = StateOrder<W, C>;
  return permute_select<A, LowHalf<W>, Order, Order>(pr[0][C / 2], pr[1][C / 2]);
}

/// The W rows' components from their registers v[0..5] (the comment above; W > 2).
template <class A, std::size_t... P>
CW_SIMD_INLINE void components_of_rows(const xsimd::batch<double, A> (&v)[6], xsimd::batch<double, A> (&c)[6],
                                       std::index_sequence<P...>) noexcept {
  using B = xsimd::batch<double, A>;
  const B pr[2][3] = {{pair_register<A, P>(v)...}, {pair_register<A, P>(v + 3)...}};
  ((c[2 * P] = component<A, 2 * P>(pr), c[2 * P + 1] = component<A, 2 * P + 1>(pr)), ...);
}

/// c[j] = component j of the W rows at `rows` (6W doubles, any alignment).
template <class A>
CW_SIMD_INLINE void load_rows(const double* rows, xsimd::batch<double, A> (&c)[6]) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  B v[6];
  for (std::size_t k = 0; k < 6; ++k) v[k] = B::load_unaligned(rows + W * k);
  if constexpr (W == 2) {
    for (std::size_t p = 0; p < 3; ++p) {
      c[2 * p] = xsimd::zip_lo(v[p], v[3 + p]);
      c[2 * p + 1] = xsimd::zip_hi(v[p], v[3 + p]);
    }
  } else {
    components_of_rows<A>(v, c, std::make_index_sequence<3>());
  }
}

/// Half H's register of pair P (components 2P, 2P + 1) from the component registers.
template <class A, std::size_t H, std::size_t P>
CW_SIMD_INLINE xsimd::batch<double, A> pair_from_components(const xsimd::batch<double, A> (&c)[6]) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  return permute_select<A, OddLane, PairOrder<W, H, 2 * P + 1>, PairOrder<W, H, 2 * P>>(c[2 * P + 1], c[2 * P]);
}

/// Half H's register K of rows from its three pair registers.
template <class A, std::size_t K>
CW_SIMD_INLINE xsimd::batch<double, A> row_register(const xsimd::batch<double, A> (&pr)[3]) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  return xsimd::select(lanes_where<A, FromPair<W, K, 1>>(), pr[1],
                       xsimd::select(lanes_where<A, FromPair<W, K, 2>>(), pr[2], pr[0]));
}

/// The W rows' registers v[0..5] from their components (the inverse of components_of_rows).
template <class A, std::size_t... K>
CW_SIMD_INLINE void rows_of_components(const xsimd::batch<double, A> (&c)[6], xsimd::batch<double, A> (&v)[6],
                                       std::index_sequence<K...>) noexcept {
  using B = xsimd::batch<double, A>;
  const B lo[3] = {pair_from_components<A, 0, K>(c)...};
  const B hi[3] = {pair_from_components<A, 1, K>(c)...};
  ((v[K] = row_register<A, K>(lo), v[3 + K] = row_register<A, K>(hi)), ...);
}

/// The inverse of load_rows: v[k] = the k-th register of the W rows of components c.
template <class A>
CW_SIMD_INLINE void rows_of(const xsimd::batch<double, A> (&c)[6], xsimd::batch<double, A> (&v)[6]) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  if constexpr (W == 2) {
    for (std::size_t p = 0; p < 3; ++p) {
      v[p] = xsimd::zip_lo(c[2 * p], c[2 * p + 1]);
      v[3 + p] = xsimd::zip_hi(c[2 * p], c[2 * p + 1]);
    }
  } else {
    rows_of_components<A>(c, v, std::make_index_sequence<3>());
  }
}

/// A non-temporal (streaming) store of one register at `p` (aligned to the register's size):
/// the line goes to memory without being read first and without displacing the cache.
template <class A>
CW_SIMD_INLINE void stream_store(const xsimd::batch<double, A>& v, double* p) noexcept {
  if constexpr (kAvx512<A>) {
    _mm512_stream_pd(p, v);
  } else if constexpr (xsimd::batch<double, A>::size == 4) {
    _mm256_stream_pd(p, v);
  } else {
    _mm_stream_pd(p, v);
  }
}

/// The W rows of components c stored at `rows` (any alignment; Stream: aligned to W doubles).
template <class A, bool Stream>
CW_SIMD_INLINE void store_rows(const xsimd::batch<double, A> (&c)[6], double* rows) noexcept {
  using B = xsimd::batch<double, A>;
  B v[6];
  rows_of<A>(c, v);
  for (std::size_t k = 0; k < 6; ++k) {
    if constexpr (Stream) {
      stream_store<A>(v[k], rows + B::size * k);
    } else {
      v[k].store_unaligned(rows + B::size * k);
    }
  }
}

/// How many states ahead of the block being computed the kernel prefetches rows and times. On a
/// batch far beyond the caches the hardware prefetchers alone left the loads waiting on memory
/// while the arithmetic idled: avx512, 1e6 states, 10.8 -> 7.9 ns/state (bench, same run, one
/// block per step); 24 to 64 states measured the same, and with the lockstep pairs 32 to 160 did.
inline constexpr std::size_t kPrefetchStates = 48;

/// Prefetches (into L1) the rows and times of the W states from `first` on.
template <std::size_t W, typename T>
CW_SIMD_INLINE void prefetch_states(const T* x0, const T* t, std::size_t first) noexcept {
  const char* rows = reinterpret_cast<const char*>(x0 + 6 * first);
  for (std::size_t b = 0; b < 6 * W * sizeof(T); b += 64) _mm_prefetch(rows + b, _MM_HINT_T0);
  const char* times = reinterpret_cast<const char*>(t + first);
  for (std::size_t b = 0; b < W * sizeof(T); b += 64) _mm_prefetch(times + b, _MM_HINT_T0);
}

/// The block kernels' prefetch: the states kPrefetchStates after `base`, or (near the end) the last
/// whole block, so no address beyond the arrays is formed. (count >= W.)
template <std::size_t W, typename T>
CW_SIMD_INLINE void prefetch_ahead(const T* x0, const T* t, std::size_t base, std::size_t count) noexcept {
  const std::size_t ahead = base + kPrefetchStates;
  prefetch_states<W>(x0, t, ahead + W <= count ? ahead : count - W);
}

/// One block of W double states in registers: rows in, rows out; check updated.
template <class A, bool Stream>
CW_SIMD_INLINE void propagate_rows_block(const double* x0, const double* t, double n, double inv_n, double* out,
                                         BatchCheck<A>& check) noexcept {
  using B = xsimd::batch<double, A>;
  B c[6];
  load_rows<A>(x0, c);
  const B nb(n);
  const B tb = B::load_unaligned(t);
  const B x = nb * tb;
  check.large = check.large || (xsimd::abs(x) >= B(kRedoPhase));
  const B dx = PhaseOps<B>::product_error(nb, tb, x);
  const B r[3] = {c[0], c[1], c[2]};
  const B v[3] = {c[3], c[4], c[5]};
  B res[6];
  propagate_state<B>(nb, B(inv_n), x, dx, phase_sincos<A>(x), r, v, res);
  const B limit(std::numeric_limits<double>::max());
  for (std::size_t j = 0; j < 6; ++j) check.ok = check.ok && (xsimd::abs(res[j]) <= limit);
  store_rows<A, Stream>(res, out);
}

/// Two blocks of W double states (rows at x0, 2W times at t) in lockstep (Twin): rows in, rows out.
template <class A, bool Stream>
CW_SIMD_INLINE void propagate_rows_twin(const double* x0, const double* t, double n, double inv_n, double* out,
                                        BatchCheck<A>& check) noexcept {
  using B = xsimd::batch<double, A>;
  using V = Twin<B>;
  constexpr std::size_t W = B::size;
  B c[2][6];
  load_rows<A>(x0, c[0]);
  load_rows<A>(x0 + 6 * W, c[1]);
  const V nb(n);
  const V tb(B::load_unaligned(t), B::load_unaligned(t + W));
  const V x = nb * tb;
  const V dx = PhaseOps<V>::product_error(nb, tb, x);
  SinCosOmc<V> k = sincos_omc<V>(x);
  if (xsimd::any(needs_libm<A>(x.a) || needs_libm<A>(x.b))) {  // (rare; large phases are a subset)
    check.large = check.large || (xsimd::abs(x.a) >= B(kRedoPhase)) || (xsimd::abs(x.b) >= B(kRedoPhase));
    SinCosOmc<B> first{k.s.a, k.c.a, k.omc.a}, second{k.s.b, k.c.b, k.omc.b};
    patch_libm_lanes<A>(x.a, first);
    patch_libm_lanes<A>(x.b, second);
    k = {V(first.s, second.s), V(first.c, second.c), V(first.omc, second.omc)};
  }
  const V r[3] = {V(c[0][0], c[1][0]), V(c[0][1], c[1][1]), V(c[0][2], c[1][2])};
  const V v[3] = {V(c[0][3], c[1][3]), V(c[0][4], c[1][4]), V(c[0][5], c[1][5])};
  V res[6];
  propagate_state<V>(nb, V(inv_n), x, dx, k, r, v, res);
  const B limit(std::numeric_limits<double>::max());
  B first[6], second[6];
  for (std::size_t j = 0; j < 6; ++j) {
    first[j] = res[j].a;
    second[j] = res[j].b;
    check.ok = check.ok && (xsimd::abs(first[j]) <= limit) && (xsimd::abs(second[j]) <= limit);
  }
  store_rows<A, Stream>(first, out);
  store_rows<A, Stream>(second, out + 6 * W);
}

/// The whole blocks of states [base, count): pairs in lockstep, then a last single block.
/// Returns the first state not done (count - base mod W are left for the tail).
template <class A, bool Stream>
CW_SIMD_INLINE std::size_t propagate_blocks(const double* x0, const double* t, double n, double inv_n, double* out,
                                            std::size_t base, std::size_t count, BatchCheck<A>& check) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  for (; base + 2 * W <= count; base += 2 * W) {
    prefetch_ahead<2 * W>(x0, t, base, count);
    propagate_rows_twin<A, Stream>(x0 + 6 * base, t + base, n, inv_n, out + 6 * base, check);
  }
  if (base + W <= count) {
    propagate_rows_block<A, Stream>(x0 + 6 * base, t + base, n, inv_n, out + 6 * base, check);
    base += W;
  }
  return base;
}

/// ok &= (every lane of the block's outputs is finite in T: |value| <= T's largest; NaN fails).
template <class A, typename T, std::size_t W>
void and_finite(const double (&out)[6][W], xsimd::batch_bool<double, A>& ok) noexcept {
  using B = xsimd::batch<double, A>;
  const B limit(double(std::numeric_limits<T>::max()));
  for (std::size_t j = 0; j < 6; ++j) ok = ok && (xsimd::abs(B::load_aligned(out[j])) <= limit);
}

/// The states count - lanes.. of a call (lanes < W), as one block padded with zero states at t = 0.
template <class A, typename T>
void propagate_tail(const T* x0, const T* t, double n, double inv_n, T* out, std::size_t lanes,
                    BatchCheck<A>& check) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  PropagateBlock<W> blk;
  for (std::size_t l = 0; l < W; ++l) {
    for (std::size_t j = 0; j < 7; ++j) blk.in[j][l] = 0.0;
  }
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * l + j]);
    blk.in[6][l] = double(t[l]);
  }
  propagate_lanes<A>(n, inv_n, blk.in, blk.out, check);
  and_finite<A, T>(blk.out, check.ok);  // (the padding lanes are zero states at t = 0: finite, phase 0)
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) out[6 * l + j] = T(blk.out[j][l]);
  }
}

/// The first state whose output row starts on a whole register (W doubles) of `out`; SIZE_MAX if
/// none does (rows of 48 bytes reach every 16-byte offset, so only for an output not 16-aligned).
template <class A>
std::size_t streams_after(const double* out) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  const auto address = reinterpret_cast<std::uintptr_t>(out);
  for (std::size_t i = 0; i < W; ++i) {
    if ((address + 48 * i) % (8 * W) == 0) return i;
  }
  return std::numeric_limits<std::size_t>::max();
}

/// The kernel: count states of x0 (rows of 6) at times t -> out (rows of 6), on instruction set A.
/// Returns kBatchFinite if every output is finite (checked on the block while it is in registers,
/// so a caller need not read the output again), | kBatchLargePhase if some |n t| >= kRedoPhase
/// (detail/phase_kernel.hpp; the dispatcher redoes those states). stream: the double rows go out
/// by non-temporal stores (an output far larger than the caches, that would otherwise be read in
/// before each write); float rows always take ordinary stores.
template <class A, typename T>
CW_SIMD_FLATTEN unsigned propagate_batch(const T* x0, const T* t, double n, T* out, std::size_t count, bool stream) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  const double inv_n = 1.0 / n;
  BatchCheck<A> check;
  std::size_t base = 0;
  if constexpr (std::is_same<T, double>::value) {
    const std::size_t head = stream ? streams_after<A>(out) : count;
    if (head < count) {
      // up to the first state whose row starts a whole register of output, then streaming blocks
      propagate_tail<A, T>(x0, t, n, inv_n, out, head, check);
      base = propagate_blocks<A, true>(x0, t, n, inv_n, out, head, count, check);
      _mm_sfence();  // the streamed lines are visible before the caller (or a joining thread) reads
    }
    if (base < count) base = propagate_blocks<A, false>(x0, t, n, inv_n, out, base, count, check);
  } else {
    PropagateBlock<W> blk;
    for (; base + W <= count; base += W) {
      prefetch_ahead<W>(x0, t, base, count);
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
        for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
        blk.in[6][l] = double(t[base + l]);
      }
      propagate_lanes<A>(n, inv_n, blk.in, blk.out, check);
      and_finite<A, T>(blk.out, check.ok);
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
        for (std::size_t j = 0; j < 6; ++j) out[6 * (base + l) + j] = T(blk.out[j][l]);
      }
    }
  }
  if (base < count) propagate_tail<A, T>(x0 + 6 * base, t + base, n, inv_n, out + 6 * base, count - base, check);
  return (xsimd::all(check.ok) ? kBatchFinite : 0u) | (xsimd::any(check.large) ? kBatchLargePhase : 0u);
}

}  // namespace cw::detail::simd
