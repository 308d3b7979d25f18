#pragma once
/// @file kernels.hpp
/// The per-instruction-set entry points, one namespace per kernels_<isa>.cpp (see simd_dispatch.hpp).

#include <cstddef>

#include "cw/detail/simd_lm_arrays.hpp"

#define CW_SIMD_DECLARE_KERNELS(ns)                                                              \
  namespace cw::simd::ns {                                                                       \
  unsigned propagate_batch(const double* x0, const double* t, double n, double* out,            \
                           std::size_t count, bool stream) noexcept;                             \
  unsigned propagate_batch(const float* x0, const float* t, double n, float* out,               \
                           std::size_t count, bool stream) noexcept;                             \
  void sincos_omc(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept; \
  void lm_phase(const double* t, double n, double m0, double mdot, const detail::LmPhaseArrays& out, \
                std::size_t count) noexcept;                                                     \
  void lm_small_phase(const detail::LmSmallPhaseIn& in, const detail::LmKernelArrays& out,       \
                      std::size_t count) noexcept;                                               \
  void lm_fg_near(const detail::LmFgNearIn& in, const detail::LmKernelArrays& out,               \
                  std::size_t count) noexcept;                                                   \
  }

CW_SIMD_DECLARE_KERNELS(sse2)
CW_SIMD_DECLARE_KERNELS(avx2)
CW_SIMD_DECLARE_KERNELS(avx512)

// Si/Ci needs fused multiply-adds (detail/simd_sici.hpp): AVX2 + FMA3 and AVX-512 only.
#define CW_SIMD_DECLARE_SICI(ns)                                                                 \
  namespace cw::simd::ns {                                                                       \
  void sici_batch(const double* x, double* si, double* ci, std::size_t count) noexcept;           \
  void sici_aux_batch(const double* x, double* f, double* g, std::size_t count) noexcept;         \
  }
CW_SIMD_DECLARE_SICI(avx2)
CW_SIMD_DECLARE_SICI(avx512)

namespace cw::simd {
/// cw::sici<double> of one argument, compiled for the baseline CPU (dispatch.cpp): the lanes the
/// vector Si/Ci leaves (0, inf, NaN, |x| > 1e6).
void sici_scalar(double x, double* si, double* ci) noexcept;
/// cw::sici_aux<double> of one argument, the same for the vector f, g (x < 1/2, x > 1e6, NaN).
void sici_aux_scalar(double x, double* f, double* g) noexcept;
}  // namespace cw::simd
