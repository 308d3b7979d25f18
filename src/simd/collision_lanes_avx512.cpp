// The Strategy II lanes' kernels (steps 1-2; the whole case) for avx512 (its flags in cmake/CwSimd.cmake; body in
// collision_lanes_body.inc).
#include <immintrin.h>

#include "collision_lanes_kernels.hpp"

namespace cw::simd::avx512 {

constexpr int kVectorBytes = 64;

#include "collision_lanes_body.inc"

}  // namespace cw::simd::avx512
