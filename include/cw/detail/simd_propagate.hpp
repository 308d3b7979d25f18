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
/// Accuracy: that of cw::propagate with its sin and cos replaced by detail/simd_math.hpp's (a few
/// ulp each), and 1 / n rounded once; tests/cw/test_simd.cpp bounds the difference.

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
  constexpr std::size_t W = B::size;
  const B nb(n);
  const B t = B::load_aligned(in[6]);
  const B x = nb * t;
  const B dx = product_error<A>(nb, t, x);
  SinCosOmc<A> sc = sincos_omc<A>(x);
  const auto scalar = needs_scalar_phase<A>(x);
  if (xsimd::any(scalar)) {  // per lane, so a lane never depends on its neighbours
    alignas(64) double xs[W], ss[W], cs[W], os[W];
    x.store_aligned(xs);
    sc.s.store_aligned(ss);
    sc.c.store_aligned(cs);
    sc.omc.store_aligned(os);
    for (std::size_t l = 0; l < W; ++l) {
      if (std::abs(xs[l]) <= kSimdPhaseMax) continue;
      ss[l] = std::sin(xs[l]);
      cs[l] = std::cos(xs[l]);
      os[l] = cs[l] <= 0.5 ? 1.0 - cs[l] : ss[l] * ss[l] / (1.0 + cs[l]);
    }
    sc = {B::load_aligned(ss), B::load_aligned(cs), B::load_aligned(os)};
  }
  const B small_x = x * (x * x) * x_minus_sin_over_cube<A>(x);
  const B xms0 = xsimd::select(xsimd::abs(x) < B(2.0), small_x, x - sc.s);
  // stm_terms_from_sincos: first-order corrections for the rounding error dx of the phase
  const B s = xsimd::fma(dx, sc.c, sc.s);
  const B c = xsimd::fnma(dx, sc.s, sc.c);
  const B omc = xsimd::fma(dx, sc.s, sc.omc);
  const B xms = xsimd::fma(dx, sc.omc, xms0);
  const B phase = x + dx;
  // propagate_with_terms, with 1 / n as one multiplication
  const B r0 = B::load_aligned(in[0]), r1 = B::load_aligned(in[1]), r2 = B::load_aligned(in[2]);
  const B v0 = B::load_aligned(in[3]), v1 = B::load_aligned(in[4]), v2 = B::load_aligned(in[5]);
  const B inb(inv_n);
  const B two_omc = omc + omc, two_s = s + s;
  const B ns = nb * s;
  xsimd::fma(B(1.0) + B(3.0) * omc, r0, xsimd::fma(s, v0, two_omc * v1) * inb).store_aligned(out[0]);
  xsimd::fma(B(-6.0) * xms, r0, r1 + xsimd::fms(phase - B(4.0) * xms, v1, two_omc * v0) * inb)
      .store_aligned(out[1]);
  xsimd::fma(c, r2, s * v2 * inb).store_aligned(out[2]);
  xsimd::fma(B(3.0) * ns, r0, xsimd::fma(c, v0, two_s * v1)).store_aligned(out[3]);
  xsimd::fms(B(1.0) - B(4.0) * omc, v1, xsimd::fma(two_s, v0, B(6.0) * nb * omc * r0))
      .store_aligned(out[4]);
  xsimd::fnma(ns, r2, c * v2).store_aligned(out[5]);
}

/// The kernel: count states of x0 (rows of 6) at times t -> out (rows of 6), on instruction set A.
template <class A, typename T>
void propagate_batch(const T* x0, const T* t, double n, T* out, std::size_t count) noexcept {
  constexpr std::size_t W = xsimd::batch<double, A>::size;
  const double inv_n = 1.0 / n;
  PropagateBlock<W> blk;
  std::size_t base = 0;
  for (; base + W <= count; base += W) {
    for (std::size_t l = 0; l < W; ++l) {
      for (std::size_t j = 0; j < 6; ++j) blk.in[j][l] = double(x0[6 * (base + l) + j]);
      blk.in[6][l] = double(t[base + l]);
    }
    propagate_lanes<A>(n, inv_n, blk.in, blk.out);
    for (std::size_t l = 0; l < W; ++l) {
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
