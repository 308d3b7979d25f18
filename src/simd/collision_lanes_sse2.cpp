// The Strategy II lanes' sample and skip steps for sse2 (its flags in cmake/CwSimd.cmake; body in
// collision_lanes_body.inc).
#include "collision_lanes_kernels.hpp"

namespace cw::simd::sse2 {

constexpr int kVectorBytes = 16;

#include "collision_lanes_body.inc"

}  // namespace cw::simd::sse2
