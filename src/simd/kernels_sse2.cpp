// The batch kernels for sse2 (compiled with that instruction set's flags, cmake/CwSimd.cmake).
#include "cw/detail/simd_linear_mass.hpp"
#include "cw/detail/simd_propagate.hpp"
#include "cw/detail/simd_sincos_batch.hpp"
#include "kernels.hpp"

#define CW_SIMD_KERNELS_SICI 0

namespace cw::simd::sse2 {

using Arch = xsimd::sse2;

#include "kernels_body.inc"

}  // namespace cw::simd::sse2
