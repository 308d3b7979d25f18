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
/// instruction set (tests/simd/test_simd.cpp checks it).

#include <cmath>
#include <cstddef>
#include <limits>
#include <xsimd/xsimd.hpp>

#include "cw/detail/simd_math.hpp"

namespace cw::detail::simd {

/// The x0 rows and times of one block, transposed (component-major) into double lanes.
template <std::size_t kLanes>
struct alignas(64) PropagateBlock {
  double in[7][kLanes];   ///< x, y, z, vx, vy, vz, t
  double out[6][kLanes];  ///< the propagated components
};

template <class A>
void propagate_lanes(double n, double inv_n, const double (&in)[7][xsimd::batch<double, A>::size],
                     double (&out)[6][xsimd::batch<double, A>::size]) noexcept {
  using B = xsimd::batch<double, A>;
  const B nb(n);
  const B t = B::load_aligned(in[6]);
  const B x = nb * t;
  const B dx = PhaseOps<B>::product_error(nb, t, x);
  const B r[3] = {B::load_aligned(in[0]), B::load_aligned(in[1]), B::load_aligned(in[2])};
  const B v[3] = {B::load_aligned(in[3]), B::load_aligned(in[4]), B::load_aligned(in[5])};
  B res[6];
  propagate_state<B>(nb, B(inv_n), x, dx, phase_sincos<A>(x), r, v, res);
  for (std::size_t j = 0; j < 6; ++j) res[j].store_aligned(out[j]);
}

/// ok &= (every lane of the block's outputs is finite in T: |value| <= T's largest; NaN fails).
template <class A, typename T, std::size_t W>
void and_finite(const double (&out)[6][W], xsimd::batch_bool<double, A>& ok) noexcept {
  using B = xsimd::batch<double, A>;
  const B limit(double(std::numeric_limits<T>::max()));
  for (std::size_t j = 0; j < 6; ++j) ok = ok && (xsimd::abs(B::load_aligned(out[j])) <= limit);
}

/// The kernel: count states of x0 (rows of 6) at times t -> out (rows of 6), on instruction set A.
/// Returns true if every output is finite (checked on the block while it is in registers and L1,
/// so a caller need not read the output again).
template <class A, typename T>
bool propagate_batch(const T* x0, const T* t, double n, T* out, std::size_t count) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  const double inv_n = 1.0 / n;
  PropagateBlock<W> blk;
  xsimd::batch_bool<double, A> ok(true);
  std::size_t base = 0;
  for (; base + W <= count; base += W) {
#pragma GCC unroll 8
    for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
      for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
      blk.in[6][l] = double(t[base + l]);
    }
    propagate_lanes<A>(n, inv_n, blk.in, blk.out);
    and_finite<A, T>(blk.out, ok);
#pragma GCC unroll 8
    for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
      for (std::size_t j = 0; j < 6; ++j) out[6 * (base + l) + j] = T(blk.out[j][l]);
    }
  }
  if (base == count) return xsimd::all(ok);
  const std::size_t lanes = count - base;  // the tail, padded with zero states at t = 0
  for (std::size_t l = 0; l < W; ++l) {
    for (std::size_t j = 0; j < 7; ++j) blk.in[j][l] = 0.0;
  }
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
    blk.in[6][l] = double(t[base + l]);
  }
  propagate_lanes<A>(n, inv_n, blk.in, blk.out);
  and_finite<A, T>(blk.out, ok);  // (the padding lanes are zero states: finite)
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) out[6 * (base + l) + j] = T(blk.out[j][l]);
  }
  return xsimd::all(ok);
}

}  // namespace cw::detail::simd
