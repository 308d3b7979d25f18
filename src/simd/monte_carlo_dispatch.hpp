#pragma once
/// @file monte_carlo_dispatch.hpp
/// cw::monte_carlo_count with the coast block kernel (include/cw/detail/monte_carlo_simd.hpp)
/// compiled per instruction set (src/simd/monte_carlo_<isa>.cpp) and chosen at run time like the
/// other batch kernels (simd_dispatch.hpp: CW_SIMD, set_isa). Every level gives the same hit count
/// as the header's cw::monte_carlo_count for the same seed (the same operations on every lane).
/// Frame RSW, state [x, y, z, vx, vy, vz] at t = 0; km, km/s, s.

#include <cstddef>
#include <cstdint>

#include "cw/monte_carlo.hpp"

namespace cw::simd {

/// cw::monte_carlo_count (same arguments, result and cancellation), screened by the active level.
Result<MonteCarloCount> monte_carlo_count(const MonteCarloEncounter<double>& enc, std::uint64_t seed,
                                          std::uint64_t first, std::uint64_t count,
                                          unsigned threads = 1, Cancellation* cancel = nullptr);
Result<MonteCarloCount> monte_carlo_count(const MonteCarloEncounter<float>& enc, std::uint64_t seed,
                                          std::uint64_t first, std::uint64_t count,
                                          unsigned threads = 1, Cancellation* cancel = nullptr);

/// The initial states of samples [first, first + count) of `seed` into out (rows of 6): the
/// active level's draw, the bits of cw::monte_carlo_sample.
void monte_carlo_states(const MonteCarloEncounter<double>& enc, std::uint64_t seed,
                        std::uint64_t first, std::size_t count, double* out) noexcept;
void monte_carlo_states(const MonteCarloEncounter<float>& enc, std::uint64_t seed,
                        std::uint64_t first, std::size_t count, float* out) noexcept;

}  // namespace cw::simd
