#pragma once
/// @file detail/simd_linear_mass.hpp
/// The linear-mass thrust kernels of detail/linear_mass_impl.hpp (regime (P), and regime (F-) from
/// given f, g, sin, cos) across states, W at a time: the same templates instantiated on xsimd
/// batches, so each state gets the bits of the scalar call. Dimensionless (phases in rad); the
/// state-level assembly (RSW, [x, y, z, vx, vy, vz], km, km/s, s) is src/simd/linear_mass_batch.cpp.

#include <cstddef>
#include <xsimd/xsimd.hpp>

#include "cw/detail/linear_mass_impl.hpp"
#include "cw/detail/simd_lm_arrays.hpp"
#include "cw/detail/simd_math.hpp"

namespace cw::detail {

/// LmOps for a batch: lane-wise blend and the reductions of its masks.
template <class A>
struct LmOps<xsimd::batch<double, A>> {
  using V = xsimd::batch<double, A>;
  using Mask = xsimd::batch_bool<double, A>;
  static V select(const Mask& m, const V& a, const V& b) noexcept { return xsimd::select(m, a, b); }
  static bool all(const Mask& m) noexcept { return xsimd::all(m); }
  static bool any(const Mask& m) noexcept { return xsimd::any(m); }
  static Mask either(const Mask& a, const Mask& b) noexcept { return a || b; }
};

namespace simd {

/// Loads W entries of p from i on; past `count`, the last entry again (a lane that converges like
/// its neighbour, so the padding never lengthens a series).
template <class A>
xsimd::batch<double, A> load_padded(const double* p, std::size_t i, std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  if (i + W <= count) return B::load_unaligned(p + i);
  alignas(64) double buf[W];
  for (std::size_t l = 0; l < W; ++l) buf[l] = p[i + l < count ? i + l : count - 1];
  return B::load_aligned(buf);
}

/// Stores the lanes of v below `count - i` to p + i.
template <class A>
void store_partial(const xsimd::batch<double, A>& v, double* p, std::size_t i, std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  if (i + W <= count) return v.store_unaligned(p + i);
  alignas(64) double buf[W];
  v.store_aligned(buf);
  for (std::size_t l = 0; i + l < count; ++l) p[i + l] = buf[l];
}

template <class A>
void store_kernels(const LmKernelsOf<xsimd::batch<double, A>>& k, const LmKernelArrays& out, std::size_t i,
                   std::size_t count) noexcept {
  store_partial<A>(k.l0, out.l0, i, count);
  store_partial<A>(k.t, out.t, i, count);
  store_partial<A>(k.s, out.s, i, count);
  store_partial<A>(k.c1, out.c1, i, count);
  store_partial<A>(k.x, out.x, i, count);
  store_partial<A>(k.c, out.c, i, count);
}

/// linear_mass_particular_impl's per-state set-up (th, th_lo, v, b; detail::minus_product for the
/// mass left) across states: exact products and sums only, so the bits of the scalar lines.
template <class A>
void lm_phase_batch(const double* t, double n, double m0, double mdot, const LmPhaseArrays& out,
                    std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  using Ops = PhaseOps<B>;
  const B nb(n), m0b(m0), mdb(mdot);
  for (std::size_t i = 0; i < count; i += B::size) {
    const B td = load_padded<A>(t, i, count);
    const B th = nb * td;
    const B pq = mdb * td;
    const B e = Ops::product_error(mdb, td, pq);
    const B d = m0b - pq;
    const B z = d - m0b;
    const B d_err = (m0b - (d - z)) + (-pq - z);  // TwoSum: m0 - pq = d + d_err exactly
    const B rem = d + (d_err - e);
    store_partial<A>(th, out.th, i, count);
    store_partial<A>(Ops::product_error(nb, td, th), out.th_lo, i, count);
    store_partial<A>((mdb * td) / rem, out.v, i, count);
    store_partial<A>(nb * (rem / mdb), out.b, i, count);
  }
}

/// lm_kernels_small_phase per state (regime (P)), vectorized across states.
template <class A>
void lm_small_phase_batch(const LmSmallPhaseIn& in, const LmKernelArrays& out, std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  for (std::size_t i = 0; i < count; i += B::size) {
    const B th = load_padded<A>(in.th, i, count), v = load_padded<A>(in.v, i, count);
    const B l0 = load_padded<A>(in.l0, i, count);
    store_kernels<A>(lm_kernels_small_phase_of<B>(th, v, l0), out, i, count);
  }
}

/// lm_kernels_fg_aux's regime (F-) per state, vectorized across states.
template <class A>
void lm_fg_near_batch(const LmFgNearIn& in, const LmKernelArrays& out, std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  for (std::size_t i = 0; i < count; i += B::size) {
    const auto ld = [&](const double* p) { return load_padded<A>(p, i, count); };
    store_kernels<A>(lm_kernels_fg_near<B>(ld(in.th), ld(in.th_lo), ld(in.v), ld(in.s), ld(in.c), ld(in.fa),
                                           ld(in.ga), ld(in.fb), ld(in.gb), ld(in.l0)),
                     out, i, count);
  }
}

}  // namespace simd
}  // namespace cw::detail
