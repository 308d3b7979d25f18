#pragma once
/// @file detail/simd_sincos_batch.hpp
/// sin, cos and 1 - cos over an array of phases (rad) with detail/simd_math.hpp's sincos_omc,
/// lanes beyond its reduction by std::sin / std::cos (phase_sincos): what the tests measure.

#include <cmath>
#include <cstddef>
#include <xsimd/xsimd.hpp>

#include "cw/detail/simd_math.hpp"

namespace cw::detail::simd {

template <class A>
void sincos_omc_batch(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t W = B::size;
  std::size_t i = 0;
  for (; i + W <= count; i += W) {
    const B xi = B::load_unaligned(x + i);
    const SinCosOmc<B> r = phase_sincos<A>(xi);
    r.s.store_unaligned(s + i);
    r.c.store_unaligned(c + i);
    r.omc.store_unaligned(omc + i);
  }
  if (i < count) {  // the tail, one padded batch
    const std::size_t j = i;
    alignas(64) double xs[W] = {}, ss[W], cs[W], os[W];
    for (std::size_t l = 0; j + l < count && l < W; ++l) xs[l] = x[j + l];
    const B xb = B::load_aligned(xs);
    const SinCosOmc<B> r = phase_sincos<A>(xb);
    r.s.store_aligned(ss);
    r.c.store_aligned(cs);
    r.omc.store_aligned(os);
    for (std::size_t l = 0; j + l < count && l < W; ++l) {
      s[j + l] = ss[l];
      c[j + l] = cs[l];
      omc[j + l] = os[l];
    }
  }
}

}  // namespace cw::detail::simd
