#pragma once
/// @file types.hpp
/// Fixed-size Eigen aliases used throughout cw.
///
/// Frame: whatever the using function states (RSW unless said otherwise).
/// State order: [r; v] = [x, y, z, vx, vy, vz]. Units: km, s, km/s.

#include <Eigen/Core>

namespace cw {

template <typename Scalar> using Vec2 = Eigen::Matrix<Scalar, 2, 1>;
template <typename Scalar> using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar> using Vec4 = Eigen::Matrix<Scalar, 4, 1>;
template <typename Scalar> using Vec6 = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar> using Mat2 = Eigen::Matrix<Scalar, 2, 2>;
template <typename Scalar> using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar> using Mat4 = Eigen::Matrix<Scalar, 4, 4>;
template <typename Scalar> using Mat6 = Eigen::Matrix<Scalar, 6, 6>;

}  // namespace cw
