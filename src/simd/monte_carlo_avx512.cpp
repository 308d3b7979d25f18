// The Monte Carlo block kernel for avx512 (its flags in cmake/CwSimd.cmake; body in
// monte_carlo_body.inc).
#include "monte_carlo_kernels.hpp"

namespace cw::simd::avx512 {

#include "monte_carlo_body.inc"

}  // namespace cw::simd::avx512
