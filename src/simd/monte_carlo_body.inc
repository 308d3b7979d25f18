// The Monte Carlo block kernel entry points, included inside namespace cw::simd::<level> by
// monte_carlo_<level>.cpp (one per instruction set, each with its flags from cmake/CwSimd.cmake).
// The kernel is a template on a tag local to that file, so none of its code is shared with another
// level's build.

namespace {
struct Tag {};
}  // namespace

std::uint64_t mc_screen_chunk(const detail::CoastKernel<double>& k, std::uint64_t first,
                              std::size_t count, std::uint16_t* undecided,
                              std::size_t* undecided_count) noexcept {
  return detail::mc_screen_chunk<Tag, double>(k, first, count, undecided, undecided_count);
}

std::uint64_t mc_screen_chunk(const detail::CoastKernel<float>& k, std::uint64_t first,
                              std::size_t count, std::uint16_t* undecided,
                              std::size_t* undecided_count) noexcept {
  return detail::mc_screen_chunk<Tag, float>(k, first, count, undecided, undecided_count);
}

void mc_draw_chunk(const detail::CoastKernel<double>& k, std::uint64_t first, std::size_t count,
                   double* out) noexcept {
  detail::mc_draw_chunk<Tag, double>(k, first, count, out);
}

void mc_draw_chunk(const detail::CoastKernel<float>& k, std::uint64_t first, std::size_t count,
                   float* out) noexcept {
  detail::mc_draw_chunk<Tag, float>(k, first, count, out);
}
