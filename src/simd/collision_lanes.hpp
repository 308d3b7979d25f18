#pragma once
/// @file collision_lanes.hpp
/// The Strategy II cases of many directions at one collision time in SIMD lanes (issue 14):
/// collision_lanes_cases, every output of detail::collision_case_at for up to W directions
/// (include/cw/detail/collision_lanes.hpp), compiled per instruction set
/// (collision_lanes_<isa>.cpp) like the other batch kernels; and its steps 1-2 alone
/// (collision_lanes_samples, for the micro benchmark and the test). Frame RSW, km, s,
/// km/s; arcs in the phase tau = n t (rad), F = |r|^2 in km^2. Every level returns the scalar
/// engine's bits.

#include <cstddef>

#include "cw/detail/collision_lanes.hpp"
#include "simd_dispatch.hpp"

namespace cw::simd {

/// Every output of detail::collision_case_at(ct, r0[l], false) for the lanes l < count of one
/// block (count <= detail::kCollisionLanes<Scalar>): collision_map's per-case outputs, NaN in
/// every value of a case whose status is not ok (as collision_map). Lane-major arrays.
template <typename Scalar>
struct CollisionLaneCases {
  static constexpr int kLanes = detail::kCollisionLanes<Scalar>;
  alignas(64) Scalar v0x[kLanes], v0y[kLanes], v0z[kLanes];  ///< collision velocity (km/s, RSW)
  alignas(64) Scalar speed[kLanes];                          ///< V0 (km/s)
  alignas(64) Scalar r_max[kLanes];                          ///< max |r| on [0, t_c] (km)
  alignas(64) Scalar t_r_max[kLanes];                        ///< where (s)
  alignas(64) Scalar y_max[kLanes];                          ///< max radial coordinate (km)
  StatusCode status[kLanes];
};

/// The cases of `count` directions r0[0..count) (RSW, km; count <= kCollisionLanes) at the
/// collision time `ct`, with the lanes of `isa` (kScalar: collision_case_at per case). Bit for bit
/// collision_case_at's results at every level (lanes that leave the common path, e.g. a singular
/// t_c, an arc beyond the table or a failed certificate, run the scalar code for that lane).
/// Returns false, writing nothing, when `isa` is not available in this build or on this CPU.
bool collision_lanes_cases(Isa isa, const detail::CollisionTime<double>& ct, const Vec3<double>* r0,
                           std::size_t count, CollisionLaneCases<double>& out) noexcept;
bool collision_lanes_cases(Isa isa, const detail::CollisionTime<float>& ct, const Vec3<float>* r0,
                           std::size_t count, CollisionLaneCases<float>& out) noexcept;

/// collision_lanes_cases (double), and which lanes the scalar code computed and why (`time`: the
/// whole block, at kScalar or a t_c the lanes do not take): for the tests and the benchmark.
bool collision_lanes_cases_exits(Isa isa, const detail::CollisionTime<double>& ct,
                                 const Vec3<double>* r0, std::size_t count,
                                 CollisionLaneCases<double>& out, detail::CaseLanesExits& exits) noexcept;

/// Steps 1-2 only (F at the samples, the max, where it is first reached and the kept intervals
/// per lane) for one lane block
/// at `isa` (not kScalar): for the micro benchmark. False if the level is not available.
bool collision_lanes_samples(Isa isa, const detail::ArcLanes<double, detail::kCollisionLanes<double>>& h,
                             const detail::PhaseTable<double>& t, double* f, double* top,
                             int* first, std::uint64_t* keep) noexcept;

}  // namespace cw::simd
