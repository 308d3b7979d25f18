// The lanes' Strategy II cases (collision_lanes.hpp): the level's kernel, and the scalar code
// (collision_case_at, in the baseline build: its bits) for the lanes and t_c it leaves.
#include "collision_lanes.hpp"

#include <cstring>
#include <limits>

#include "collision_lanes_kernels.hpp"

namespace cw::simd {

namespace {

template <typename Scalar>
using Lanes = detail::ArcLanes<Scalar, detail::kCollisionLanes<Scalar>>;

template <typename Scalar>
using SamplesFn = void (*)(const Lanes<Scalar>&, const detail::PhaseTable<Scalar>&, Scalar*, Scalar*,
                           int*, std::uint64_t*) noexcept;

/// The level's steps 1-2, or null when this build or CPU lacks it (kScalar has none).
template <typename Scalar>
SamplesFn<Scalar> samples_at(Isa isa) noexcept {
  if (!isa_available(isa)) return nullptr;
#if CW_SIMD_X86
  switch (isa) {
    case Isa::kSse2:
      return &sse2::collision_lanes_samples;
    case Isa::kAvx2:
      return &avx2::collision_lanes_samples;
    case Isa::kAvx512:
      return &avx512::collision_lanes_samples;
    case Isa::kScalar:
      break;
  }
#endif
  return nullptr;
}

template <typename Scalar>
using CasesFn = detail::CaseLanesExits (*)(const detail::CaseTime<Scalar>&,
                                           detail::CaseLanes<Scalar, detail::kCollisionLanes<Scalar>>&) noexcept;

/// The level's whole-case kernel, or null when this build or CPU lacks it (kScalar has none).
template <typename Scalar>
CasesFn<Scalar> cases_at(Isa isa) noexcept {
  if (!isa_available(isa)) return nullptr;
#if CW_SIMD_X86
  switch (isa) {
    case Isa::kSse2:
      return &sse2::collision_lanes_cases;
    case Isa::kAvx2:
      return &avx2::collision_lanes_cases;
    case Isa::kAvx512:
      return &avx512::collision_lanes_cases;
    case Isa::kScalar:
      break;
  }
#endif
  return nullptr;
}

/// Lane l of `out` from collision_case_at itself (NaN values when its status is not ok).
template <typename Scalar>
void scalar_case(const detail::CollisionTime<Scalar>& ct, const Vec3<Scalar>& r0, std::size_t l,
                 CollisionLaneCases<Scalar>& out) noexcept {
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const auto c = detail::collision_case_at<Scalar>(ct, r0, false);
  const bool ok = c.ok();
  out.status[l] = static_cast<StatusCode>(c.status);
  out.v0x[l] = ok ? c.value.v0(0) : nan;
  out.v0y[l] = ok ? c.value.v0(1) : nan;
  out.v0z[l] = ok ? c.value.v0(2) : nan;
  out.speed[l] = ok ? c.value.speed : nan;
  out.r_max[l] = ok ? c.value.r_max : nan;
  out.t_r_max[l] = ok ? c.value.t_r_max : nan;
  out.y_max[l] = ok ? c.value.y_max : nan;
}

/// Whether every direction of this t_c can take the lanes' path: its checks passed, the arc is
/// within the table, and both velocity solves are regular (else the scalar code per lane).
template <typename Scalar>
bool lanes_time(const detail::CollisionTime<Scalar>& ct) noexcept {
  using std::abs;
  return ct.pre.ok() && ct.phase_ok && ct.table.count > 1 && ct.in_plane_regular &&
         abs(ct.terms.s) >= ct.min_rcond * abs(ct.terms.x);
}

template <typename Scalar, std::size_t kN>
void copy_lanes(const Scalar (&from)[kN], Scalar (&to)[kN]) noexcept {
  std::memcpy(to, from, sizeof to);
}

template <typename Scalar>
bool lanes_cases(Isa isa, const detail::CollisionTime<Scalar>& ct, const Vec3<Scalar>* r0,
                 std::size_t count, CollisionLaneCases<Scalar>& out,
                 detail::CaseLanesExits* exits) noexcept {
  constexpr int kW = detail::kCollisionLanes<Scalar>;
  if (!isa_available(isa) || count > std::size_t(kW)) return false;
  const CasesFn<Scalar> fn = cases_at<Scalar>(isa);
  if (count == 0) return true;
  if (fn == nullptr || !lanes_time(ct)) {
    if (exits != nullptr) exits->time = (std::uint64_t(2) << (count - 1)) - 1;
    for (std::size_t l = 0; l < count; ++l) scalar_case(ct, r0[l], l, out);
    return true;
  }
  detail::CaseLanes<Scalar, kW> io;
  for (std::size_t l = 0; l < std::size_t(kW); ++l) {  // a tail: copies of its last direction
    const Vec3<Scalar>& r = r0[l < count ? l : count - 1];
    io.rx[l] = r(0), io.ry[l] = r(1), io.rz[l] = r(2);
  }
  const detail::CaseLanesExits e = fn(detail::case_time(ct), io);
  if (exits != nullptr) *exits = e;
  const std::uint64_t redo = e.all();
  if (redo == 0 && count == std::size_t(kW)) {  // the common block: whole arrays
    copy_lanes(io.v0x, out.v0x), copy_lanes(io.v0y, out.v0y), copy_lanes(io.v0z, out.v0z);
    copy_lanes(io.speed, out.speed), copy_lanes(io.r_max, out.r_max);
    copy_lanes(io.t_r_max, out.t_r_max), copy_lanes(io.y_max, out.y_max);
    for (std::size_t l = 0; l < count; ++l) out.status[l] = static_cast<StatusCode>(Status::kOk);
    return true;
  }
  for (std::size_t l = 0; l < count; ++l) {
    if ((redo >> l) & 1) {
      scalar_case(ct, r0[l], l, out);
      continue;
    }
    out.status[l] = static_cast<StatusCode>(Status::kOk);
    out.v0x[l] = io.v0x[l], out.v0y[l] = io.v0y[l], out.v0z[l] = io.v0z[l];
    out.speed[l] = io.speed[l];
    out.r_max[l] = io.r_max[l], out.t_r_max[l] = io.t_r_max[l], out.y_max[l] = io.y_max[l];
  }
  return true;
}

}  // namespace

bool collision_lanes_cases(Isa isa, const detail::CollisionTime<double>& ct, const Vec3<double>* r0,
                           std::size_t count, CollisionLaneCases<double>& out) noexcept {
  return lanes_cases(isa, ct, r0, count, out, nullptr);
}

bool collision_lanes_cases(Isa isa, const detail::CollisionTime<float>& ct, const Vec3<float>* r0,
                           std::size_t count, CollisionLaneCases<float>& out) noexcept {
  return lanes_cases(isa, ct, r0, count, out, nullptr);
}

bool collision_lanes_cases_exits(Isa isa, const detail::CollisionTime<double>& ct,
                                 const Vec3<double>* r0, std::size_t count,
                                 CollisionLaneCases<double>& out, detail::CaseLanesExits& exits) noexcept {
  exits = {};
  return lanes_cases(isa, ct, r0, count, out, &exits);
}

bool collision_lanes_samples(Isa isa, const Lanes<double>& h, const detail::PhaseTable<double>& t,
                             double* f, double* top, int* first, std::uint64_t* keep) noexcept {
  const SamplesFn<double> fn = samples_at<double>(isa);
  if (fn == nullptr) return false;
  fn(h, t, f, top, first, keep);
  return true;
}

}  // namespace cw::simd
