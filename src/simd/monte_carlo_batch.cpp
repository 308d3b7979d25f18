// cw::simd::monte_carlo_count: the block kernel of the active level (monte_carlo_dispatch.hpp).
#include "monte_carlo_dispatch.hpp"

#include "simd_dispatch.hpp"
#if CW_SIMD_X86
#include "monte_carlo_kernels.hpp"
#endif

namespace cw::simd {

namespace {

template <typename Scalar>
detail::McScreen<Scalar> active_screen() noexcept {
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return &avx512::mc_screen_chunk;
    case Isa::kAvx2: return &avx2::mc_screen_chunk;
    case Isa::kSse2: return &sse2::mc_screen_chunk;
#endif
    default: return &detail::mc_screen_chunk<void, Scalar>;
  }
}

template <typename Scalar>
void draw(const MonteCarloEncounter<Scalar>& enc, std::uint64_t seed, std::uint64_t first,
          std::size_t count, Scalar* out) noexcept {
  const detail::CoastKernel<Scalar> k = detail::coast_kernel(enc, seed);
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::mc_draw_chunk(k, first, count, out);
    case Isa::kAvx2: return avx2::mc_draw_chunk(k, first, count, out);
    case Isa::kSse2: return sse2::mc_draw_chunk(k, first, count, out);
#endif
    default: return detail::mc_draw_chunk<void, Scalar>(k, first, count, out);
  }
}

}  // namespace

void monte_carlo_states(const MonteCarloEncounter<double>& enc, std::uint64_t seed,
                        std::uint64_t first, std::size_t count, double* out) noexcept {
  draw(enc, seed, first, count, out);
}

void monte_carlo_states(const MonteCarloEncounter<float>& enc, std::uint64_t seed,
                        std::uint64_t first, std::size_t count, float* out) noexcept {
  draw(enc, seed, first, count, out);
}

Result<MonteCarloCount> monte_carlo_count(const MonteCarloEncounter<double>& enc, std::uint64_t seed,
                                          std::uint64_t first, std::uint64_t count, unsigned threads,
                                          Cancellation* cancel) {
  return detail::monte_carlo_count_with(enc, seed, first, count, threads, cancel,
                                        active_screen<double>());
}

Result<MonteCarloCount> monte_carlo_count(const MonteCarloEncounter<float>& enc, std::uint64_t seed,
                                          std::uint64_t first, std::uint64_t count, unsigned threads,
                                          Cancellation* cancel) {
  return detail::monte_carlo_count_with(enc, seed, first, count, threads, cancel,
                                        active_screen<float>());
}

}  // namespace cw::simd
