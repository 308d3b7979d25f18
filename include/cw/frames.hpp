#pragma once
/// @file frames.hpp
/// Rotating relative-motion frames and conversions between them.
///
/// All three frames share the origin (the chief on its circular orbit) and the angular velocity
/// (n along the orbit normal); they differ by a constant rotation C, so a state [r; v] converts as
/// [C r; C v] and a 6x6 matrix M (STM, covariance) as T M T^T with T = diag(C, C).
///
/// - RSW (canonical): x radial outward, y along-track (direction of motion), z orbit normal.
/// - CW1960 (Clohessy & Wiltshire 1960; the dissertation's frame): x along-track opposite to the
///   motion, y radial outward, z orbit normal. RSW = (y_d, -x_d, z_d) (seed notes, sec. 1).
/// - LVLH (CCSDS OEM convention): z to nadir (-R), y opposite the orbit normal (-W), x = y cross z
///   (along-track, +S on a circular orbit).
/// Every C is a signed permutation, so conversions and their round trips are exact in floating point.
/// Units are untouched (km, km/s).

#include "cw/types.hpp"

namespace cw {

enum class Frame { kRsw, kCw1960, kLvlh };

/// Rotation C with r_frame = C r_rsw.
template <typename Scalar>
Mat3<Scalar> rotation_from_rsw(Frame to) noexcept {
  Mat3<Scalar> c = Mat3<Scalar>::Zero();
  switch (to) {
    case Frame::kRsw:
      c.setIdentity();
      break;
    case Frame::kCw1960:  // x_d = -y_rsw, y_d = x_rsw, z_d = z_rsw
      c(0, 1) = Scalar(-1);
      c(1, 0) = Scalar(1);
      c(2, 2) = Scalar(1);
      break;
    case Frame::kLvlh:  // x_l = y_rsw, y_l = -z_rsw, z_l = -x_rsw
      c(0, 1) = Scalar(1);
      c(1, 2) = Scalar(-1);
      c(2, 0) = Scalar(-1);
      break;
  }
  return c;
}

/// Rotation C with r_to = C r_from.
template <typename Scalar>
Mat3<Scalar> rotation(Frame from, Frame to) noexcept {
  return rotation_from_rsw<Scalar>(to) * rotation_from_rsw<Scalar>(from).transpose();
}

/// Position or velocity vector from one frame to another.
template <typename Scalar>
Vec3<Scalar> convert_vector(const Vec3<Scalar>& v, Frame from, Frame to) noexcept {
  return rotation<Scalar>(from, to) * v;
}

/// State [r; v] from one frame to another.
template <typename Scalar>
Vec6<Scalar> convert_state(const Vec6<Scalar>& x, Frame from, Frame to) noexcept {
  const Mat3<Scalar> c = rotation<Scalar>(from, to);
  Vec6<Scalar> y;
  y << c * x.template head<3>(), c * x.template tail<3>();
  return y;
}

/// A 6x6 matrix acting on states (STM, covariance): M_to = T M_from T^T, T = diag(C, C).
template <typename Scalar>
Mat6<Scalar> convert_matrix(const Mat6<Scalar>& m, Frame from, Frame to) noexcept {
  const Mat3<Scalar> c = rotation<Scalar>(from, to);
  Mat6<Scalar> t = Mat6<Scalar>::Zero();
  t.template topLeftCorner<3, 3>() = c;
  t.template bottomRightCorner<3, 3>() = c;
  return t * m * t.transpose();
}

}  // namespace cw
