#pragma once
/// @file monte_carlo_kernels.hpp
/// The Monte Carlo block kernel's entry per instruction set, one namespace per
/// src/simd/monte_carlo_<isa>.cpp (monte_carlo_dispatch.hpp).

#include <cstddef>
#include <cstdint>

#include "cw/detail/monte_carlo_simd.hpp"

#define CW_SIMD_DECLARE_MONTE_CARLO(ns)                                                          \
  namespace cw::simd::ns {                                                                       \
  std::uint64_t mc_screen_chunk(const detail::CoastKernel<double>& k, std::uint64_t first,        \
                                std::size_t count, std::uint16_t* undecided,                      \
                                std::size_t* undecided_count) noexcept;                           \
  std::uint64_t mc_screen_chunk(const detail::CoastKernel<float>& k, std::uint64_t first,         \
                                std::size_t count, std::uint16_t* undecided,                      \
                                std::size_t* undecided_count) noexcept;                           \
  void mc_draw_chunk(const detail::CoastKernel<double>& k, std::uint64_t first, std::size_t count, \
                     double* out) noexcept;                                                       \
  void mc_draw_chunk(const detail::CoastKernel<float>& k, std::uint64_t first, std::size_t count,  \
                     float* out) noexcept;                                                        \
  }

CW_SIMD_DECLARE_MONTE_CARLO(sse2)
CW_SIMD_DECLARE_MONTE_CARLO(avx2)
CW_SIMD_DECLARE_MONTE_CARLO(avx512)
