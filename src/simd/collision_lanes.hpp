#pragma once
/// @file collision_lanes.hpp
/// Prototype (issue 14; not wired into cw::collision_map): the Strategy II r_max scan of many
/// directions at one collision time with the sample and skip steps in SIMD lanes
/// (include/cw/detail/collision_lanes.hpp), compiled per instruction set
/// (collision_lanes_<isa>.cpp) like the other batch kernels. Frame RSW, arcs in the phase
/// tau = n t (rad), F = |r|^2 in km^2. Every level returns detail::table_range_max's samples
/// (tau, F) bit for bit.

#include <cstddef>

#include "cw/detail/collision_lanes.hpp"
#include "simd_dispatch.hpp"

namespace cw::simd {

/// out[k] = detail::table_range_max(h[k], t, bd[k]) for k < count, with the lanes of `isa`
/// (kScalar: table_range_max itself, per case). Cases whose bounds are not finite, or a table with
/// count 0, are not the grid's: the call then returns false and writes nothing (as it does for
/// a level this build or CPU lacks).
bool collision_lanes_range_max(Isa isa, const HarmonicArc<double>* h,
                               const detail::TableBounds<double>* bd,
                               const detail::PhaseTable<double>& t, std::size_t count,
                               detail::ArcSample<double>* out) noexcept;
bool collision_lanes_range_max(Isa isa, const HarmonicArc<float>* h,
                               const detail::TableBounds<float>* bd,
                               const detail::PhaseTable<float>& t, std::size_t count,
                               detail::ArcSample<float>* out) noexcept;

/// Steps 1-2 only (F at the samples, the max, where it is first reached and the kept intervals
/// per lane) for one lane block
/// at `isa` (not kScalar): for the micro benchmark. False if the level is not available.
bool collision_lanes_samples(Isa isa, const detail::ArcLanes<double, detail::kCollisionLanes<double>>& h,
                             const detail::PhaseTable<double>& t, double* f, double* top,
                             int* first, std::uint64_t* keep) noexcept;

}  // namespace cw::simd
