#pragma once
/// @file simd_dispatch.hpp
/// Run-time instruction-set dispatch of the vectorized batch kernels (cw::simd, compiled: the
/// kernels of include/cw/detail/simd_*.hpp built once per instruction set in kernels_*.cpp, each
/// with its own -m flags, so one binary serves every x86-64). Frame RSW, state
/// [x, y, z, vx, vy, vz], km, km/s, s; n in rad/s.
///
/// The level used is the best this CPU and this build have, unless the environment variable
/// CW_SIMD (scalar, sse2, avx2, avx512), read at the first call, or set_isa asks for a lower one.
/// scalar is cw::propagate per state; every level gives its bits (include/cw/detail/phase_kernel.hpp).

#include <cstddef>

namespace cw::simd {

/// Instruction-set levels, in increasing order.
enum class Isa { kScalar = 0, kSse2 = 1, kAvx2 = 2, kAvx512 = 3 };

/// "scalar", "sse2", "avx2" (with FMA3) or "avx512" (AVX-512F, CD, DQ, BW).
const char* isa_name(Isa isa) noexcept;

/// True if this build has the level's kernels and this CPU runs them.
bool isa_available(Isa isa) noexcept;

/// The best available level.
Isa best_isa() noexcept;

/// The level the batch calls use now (CW_SIMD or set_isa, else best_isa()).
Isa active_isa() noexcept;

/// Makes the batch calls use `isa`; false (and nothing changed) if it is not available.
bool set_isa(Isa isa) noexcept;

/// How a batch call writes its output: ordinary (cached) stores, or non-temporal ones that send
/// the lines to memory without first reading them in (for outputs far beyond the caches); kBySize
/// streams from kStreamingBytes of output on.
enum class Stores { kBySize, kCached, kStreaming };
inline constexpr std::size_t kStreamingBytes = std::size_t(8) << 20;

/// count states x0 (rows of 6, C order) at times t -> out (rows of 6): cw::propagate per state,
/// vectorized across states (include/cw/detail/simd_propagate.hpp for the accuracy). Returns true
/// if every output is finite (checked inside the kernel pass, not by reading out again). `stores`
/// changes only how the output is written, never its bits (a chunk of a large batch: kStreaming).
bool propagate_batch(const double* x0, const double* t, double n, double* out, std::size_t count,
                     Stores stores = Stores::kBySize) noexcept;
/// The same in float storage (computed in double, as cw::propagate<float>; finite in float).
bool propagate_batch(const float* x0, const float* t, float n, float* out,
                     std::size_t count) noexcept;

/// sin x, cos x, 1 - cos x of count phases (rad): detail::phase_sincos per phase, vectorized
/// (include/cw/detail/phase_kernel.hpp for the method and its accuracy; the same bits at every level).
void sincos_omc(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept;

/// Si(x), Ci(x) of count arguments (cw::sici<double> per argument, vectorized across arguments at
/// the AVX2 and AVX-512 levels; scalar and sse2 run cw::sici): detail/simd_sici.hpp for the method
/// and its accuracy (within test_sici.cpp's ulp bounds; the bits of cw::sici below x = 2).
void sici_batch(const double* x, double* si, double* ci, std::size_t count) noexcept;

/// The auxiliary functions f(x), g(x) of count arguments (cw::sici_aux<double> per argument,
/// vectorized for x in [1/2, 1e6] at the AVX2 and AVX-512 levels: the same fits, within
/// test_sici.cpp's ulp bounds). The building block of the linear-mass batch (issue 14).
void sici_aux_batch(const double* x, double* f, double* g, std::size_t count) noexcept;

/// count states x0 (rows of 6) after a linear-mass arc of length t[i] from each (rows of 6 -> out):
/// cw::linear_mass_propagate<double>(x0_i, t_i, MeanMotion(n), m0, mdot, accel_dir_ve) per state,
/// the same preconditions (0 <= t < m0 / mdot), with Phi(t) x0 (propagate_batch) and the auxiliary
/// functions f, g of regime (F) (sici_aux_batch) vectorized across states and the regimes
/// partitioned per block (src/simd/linear_mass_batch.cpp); tests/simd/test_simd_linear_mass.cpp
/// compares it with the scalar call at every level.
void linear_mass_propagate_batch(const double* x0, const double* t, double n, double m0, double mdot,
                                 const double* accel_dir_ve, double* out, std::size_t count) noexcept;

}  // namespace cw::simd
