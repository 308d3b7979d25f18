// The batch kernels for avx2 (compiled with that instruction set's flags, cmake/CwSimd.cmake).
#include "cw/detail/simd_linear_mass.hpp"
#include "cw/detail/simd_propagate.hpp"
#include "cw/detail/simd_sici.hpp"
#include "cw/detail/simd_sincos_batch.hpp"
#include "kernels.hpp"

#define CW_SIMD_KERNELS_SICI 1

namespace cw::simd::avx2 {

using Arch = xsimd::fma3<xsimd::avx2>;

#include "kernels_body.inc"

}  // namespace cw::simd::avx2
