// The lanes' sample and skip steps (include/cw/detail/collision_lanes.hpp), included inside
// namespace cw::simd::<level> by collision_lanes_<level>.cpp. The kernel is a template on a tag
// local to that file (kVectorBytes: the level's register width), so none of its code is shared with another level's build.

namespace {
struct Tag {};
}  // namespace

void collision_lanes_samples(const detail::ArcLanes<double, detail::kCollisionLanes<double>>& h,
                             const detail::PhaseTable<double>& t, double* f, double* top,
                             int* first, std::uint64_t* keep) noexcept {
  detail::lanes_samples<Tag, double, detail::kCollisionLanes<double>, kVectorBytes>(h, t, f, top, first, keep);
}

void collision_lanes_samples(const detail::ArcLanes<float, detail::kCollisionLanes<float>>& h,
                             const detail::PhaseTable<float>& t, float* f, float* top,
                             int* first, std::uint64_t* keep) noexcept {
  detail::lanes_samples<Tag, float, detail::kCollisionLanes<float>, kVectorBytes>(h, t, f, top, first, keep);
}
