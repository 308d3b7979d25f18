#pragma once
/// @file cam_trade.hpp
/// The CAM lead-time trade ("earlier is cheaper", issue 12): the least-propellant CAM of
/// cw/cam.hpp for a burn starting exactly at each of several lead times before TCA.
///
/// Frame: RSW (= RTN) of object 1 at TCA; relative quantities object 2 minus object 1. Units: km,
/// s, kg, km/s. Each entry is cw::design_cam with lead_min = lead_max = lead_times[i] (the other
/// options as given), so the trade carries the same model choice (CW or Yamanaka-Ankersen), the
/// same infeasibility reports and the same impulsive limit. Cancellable through opt.cancel between
/// and inside the designs (Status::kCancelled; the outputs are then incomplete). noexcept, no heap.

#include <cmath>
#include <cstddef>

#include "cw/cam.hpp"
#include "cw/parallel.hpp"
#include "cw/status.hpp"

namespace cw {

/// Writes the plan for lead_times[i] into plans[i], i < count. Fails on the first invalid lead
/// time (its message names lead_times) or other invalid input, or when cancelled.
template <typename Scalar>
Error cam_trade(const CamEncounter<Scalar>& enc, const ManeuverVehicle<Scalar>& vehicle,
                const Scalar* lead_times, std::size_t count, CamPlan<Scalar>* plans,
                const CamOptions<Scalar>& opt = {}) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (stop_requested(opt.cancel, true)) {
      return {Status::kCancelled, "cancelled: the CAM trade was interrupted"};
    }
    const Scalar lead = lead_times[i];
    if (!(std::isfinite(double(lead)) && lead > opt.margin)) {
      return {Status::kInvalidArgument,
              "lead_times: each burn start must be finite and more than margin s before TCA"};
    }
    CamOptions<Scalar> o = opt;
    o.lead_min = lead;
    o.lead_max = lead;
    const Result<CamPlan<Scalar>> r = design_cam(enc, vehicle, o);
    if (!r) return {r.status, r.message};
    plans[i] = r.value;
  }
  return {};
}

}  // namespace cw
