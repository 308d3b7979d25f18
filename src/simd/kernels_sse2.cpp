// The batch kernels for sse2 (compiled with that instruction set's flags, cmake/CwSimd.cmake).
// Only the kernel headers here: nothing inline from the rest of cw is instantiated with these flags.
#include "cw/detail/simd_linear_mass.hpp"
#include "cw/detail/simd_propagate.hpp"
#include "cw/detail/simd_sincos_batch.hpp"
#include "kernels.hpp"

namespace cw::simd::sse2 {

using Arch = xsimd::sse2;

void propagate_batch(const double* x0, const double* t, double n, double* out,
                     std::size_t count) noexcept {
  detail::simd::propagate_batch<Arch>(x0, t, n, out, count);
}

void propagate_batch(const float* x0, const float* t, double n, float* out,
                     std::size_t count) noexcept {
  detail::simd::propagate_batch<Arch>(x0, t, n, out, count);
}

void sincos_omc(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept {
  detail::simd::sincos_omc_batch<Arch>(x, s, c, omc, count);
}

void lm_small_phase(const detail::LmSmallPhaseIn& in, const detail::LmKernelArrays& out,
                    std::size_t count) noexcept {
  detail::simd::lm_small_phase_batch<Arch>(in, out, count);
}

void lm_fg_near(const detail::LmFgNearIn& in, const detail::LmKernelArrays& out, std::size_t count) noexcept {
  detail::simd::lm_fg_near_batch<Arch>(in, out, count);
}

}  // namespace cw::simd::sse2
