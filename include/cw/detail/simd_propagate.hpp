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

/// The kernel: count states of x0 (rows of 6) at times t -> out (rows of 6), on instruction set A.
template <class A, typename T>
void propagate_batch(const T* x0, const T* t, double n, T* out, std::size_t count) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  const double inv_n = 1.0 / n;
  PropagateBlock<W> blk;
  std::size_t base = 0;
  for (; base + W <= count; base += W) {
#pragma GCC unroll 8
    for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
      for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
      blk.in[6][l] = double(t[base + l]);
    }
    propagate_lanes<A>(n, inv_n, blk.in, blk.out);
#pragma GCC unroll 8
    for (std::size_t l = 0; l < W; ++l) {
#pragma GCC unroll 6
      for (std::size_t j = 0; j < 6; ++j) out[6 * (base + l) + j] = T(blk.out[j][l]);
    }
  }
  if (base == count) return;
  const std::size_t lanes = count - base;  // the tail, padded with zero states at t = 0
  for (std::size_t l = 0; l < W; ++l) {
    for (std::size_t j = 0; j < 7; ++j) blk.in[j][l] = 0.0;
  }
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
    blk.in[6][l] = double(t[base + l]);
  }
  propagate_lanes<A>(n, inv_n, blk.in, blk.out);
  for (std::size_t l = 0; l < lanes; ++l) {
    for (std::size_t j = 0; j < 6; ++j) out[6 * (base + l) + j] = T(blk.out[j][l]);
  }
}

}  // namespace cw::detail::simd
