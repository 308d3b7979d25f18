#pragma once
/// @file relative_model.hpp
/// The relative-dynamics model argument: one value that selects the closed forms a function uses.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal) of the circular reference orbit.
/// State order: [x, y, z, vx, vy, vz]. Units: km, s, km/s, rad/s.
///
/// Two models (docs/j2.md, "One model argument"):
///   MeanMotion<Scalar>          Clohessy-Wiltshire of mean motion n (cw/types.hpp), and
///   SchweighartSedwick<Scalar>  the Schweighart-Sedwick J2 model (cw/schweighart_sedwick.hpp).
/// A function that accepts either is a template on `Model` constrained by is_relative_model_v; the
/// calls inside it (propagate, stm_blocks, linear_mass_propagate, ...) pick the model's overload,
/// so the CW instantiation is the code it was before the model argument existed (same operations,
/// same bits, same speed) and cw::propagate(x0, t, MeanMotion(n), plan) keeps compiling.

#include <cmath>
#include <type_traits>

#include "cw/orbit.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/schweighart_sedwick_burns.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// True for the model types of the file comment.
template <class Model>
struct is_relative_model : std::false_type {};
template <typename Scalar>
struct is_relative_model<MeanMotion<Scalar>> : std::true_type {};
template <typename Scalar>
struct is_relative_model<SchweighartSedwick<Scalar>> : std::true_type {};
template <class Model>
inline constexpr bool is_relative_model_v = is_relative_model<Model>::value;

/// Checks a CW model: n finite and > 0 (check_mean_motion's message).
template <typename Scalar>
Error check_model(MeanMotion<Scalar> n) noexcept {
  return check_mean_motion(n.value);
}

/// Checks an SS model: both frequencies finite and > 0 and kappa finite (make_schweighart_sedwick
/// guarantees it; a hand-filled struct may not).
template <typename Scalar>
Error check_model(const SchweighartSedwick<Scalar>& m) noexcept {
  using std::isfinite;
  const bool ok = isfinite(m.in_plane_frequency) && m.in_plane_frequency > Scalar(0) &&
                  isfinite(m.cross_track_frequency) && m.cross_track_frequency > Scalar(0) &&
                  isfinite(m.coupling) && isfinite(m.radial_gain);
  if (!ok) {
    return {Status::kInvalidArgument,
            "model: Schweighart-Sedwick frequencies must be finite and > 0 (build it with "
            "make_schweighart_sedwick)"};
  }
  return {};
}

/// The in-plane angular frequency (rad/s) that sets the phase tau = f t of the coast arc: n for
/// CW, w = n sqrt(1 - s) for SS.
template <typename Scalar>
Scalar in_plane_frequency(MeanMotion<Scalar> n) noexcept {
  return n.value;
}
template <typename Scalar>
Scalar in_plane_frequency(const SchweighartSedwick<Scalar>& m) noexcept {
  return m.in_plane_frequency;
}

/// The largest angular frequency of the model (rad/s): n for CW, max(w, q) for SS.
template <typename Scalar>
Scalar max_frequency(MeanMotion<Scalar> n) noexcept {
  return n.value;
}
template <typename Scalar>
Scalar max_frequency(const SchweighartSedwick<Scalar>& m) noexcept {
  return m.in_plane_frequency > m.cross_track_frequency ? m.in_plane_frequency
                                                        : m.cross_track_frequency;
}

}  // namespace cw
