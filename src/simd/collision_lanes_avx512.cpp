// The Strategy II lanes' sample and skip steps for avx512 (its flags in cmake/CwSimd.cmake; body in
// collision_lanes_body.inc).
#include "collision_lanes_kernels.hpp"

namespace cw::simd::avx512 {

constexpr int kVectorBytes = 64;

#include "collision_lanes_body.inc"

}  // namespace cw::simd::avx512
