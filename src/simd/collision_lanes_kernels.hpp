#pragma once
// The per-level entry points of the lanes' Strategy II kernels (collision_lanes_body.inc, compiled
// in collision_lanes_<level>.cpp with that level's flags): steps 1-2 alone, the whole case (and
// its floor variant without step 3, for the benchmark), and the
// kernel's quotient by a t_c's divisor (detail::lanes_quotient) over an array, for the test.
#include <cstddef>
#include <cstdint>

#include "cw/detail/collision_lanes.hpp"

#define CW_COLLISION_LANES_DECLARE(level)                                                          \
  namespace cw::simd::level {                                                                      \
  void collision_lanes_samples(const detail::ArcLanes<double, detail::kCollisionLanes<double>>& h, \
                               const detail::PhaseTable<double>& t, double* f, double* top,        \
                               int* first, std::uint64_t* keep) noexcept;                          \
  void collision_lanes_samples(const detail::ArcLanes<float, detail::kCollisionLanes<float>>& h,   \
                               const detail::PhaseTable<float>& t, float* f, float* top,           \
                               int* first, std::uint64_t* keep) noexcept;                          \
  detail::CaseLanesExits collision_lanes_cases(                                                    \
      const detail::CaseTime<double>& ct,                                                          \
      detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept;                    \
  detail::CaseLanesExits collision_lanes_cases(                                                    \
      const detail::CaseTime<float>& ct,                                                           \
      detail::CaseLanes<float, detail::kCollisionLanes<float>>& io) noexcept;                      \
  /* the floor benchmark's variants (bench only, not collision_case_at's outputs): no step 3, */   \
  /* and one refinement per lane without certificates (detail::LanesStep3) */                     \
  detail::CaseLanesExits collision_lanes_floor(                                                    \
      const detail::CaseTime<double>& ct,                                                          \
      detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept;                    \
  detail::CaseLanesExits collision_lanes_floor_refine(                                             \
      const detail::CaseTime<double>& ct,                                                          \
      detail::CaseLanes<double, detail::kCollisionLanes<double>>& io) noexcept;                    \
  void collision_lanes_quotients(const double* a, std::size_t count, double b, double* q) noexcept; \
  void collision_lanes_quotients(const float* a, std::size_t count, float b, float* q) noexcept;    \
  }

CW_COLLISION_LANES_DECLARE(sse2)
CW_COLLISION_LANES_DECLARE(avx2)
CW_COLLISION_LANES_DECLARE(avx512)
