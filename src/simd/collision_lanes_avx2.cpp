// The Strategy II lanes' sample and skip steps for avx2 (its flags in cmake/CwSimd.cmake; body in
// collision_lanes_body.inc).
#include "collision_lanes_kernels.hpp"

namespace cw::simd::avx2 {

constexpr int kVectorBytes = 32;

#include "collision_lanes_body.inc"

}  // namespace cw::simd::avx2
