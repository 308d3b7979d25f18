#pragma once
/// @file types.hpp
/// Fixed-size Eigen aliases used throughout cw.
///
/// Frame: whatever the using function states (RSW unless said otherwise).
/// State order: [r; v] = [x, y, z, vx, vy, vz]. Units: km, s, km/s.

#include <Eigen/Core>

/// Marks a spelling kept for one release after a rename (docs/conventions.md, deprecation table).
#define CW_DEPRECATED(msg) [[deprecated(msg)]]

namespace cw {

template <typename Scalar> using Vec2 = Eigen::Matrix<Scalar, 2, 1>;
template <typename Scalar> using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar> using Vec4 = Eigen::Matrix<Scalar, 4, 1>;
template <typename Scalar> using Vec6 = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar> using Mat2 = Eigen::Matrix<Scalar, 2, 2>;
template <typename Scalar> using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar> using Mat4 = Eigen::Matrix<Scalar, 4, 4>;
template <typename Scalar> using Mat6 = Eigen::Matrix<Scalar, 6, 6>;

/// Mean motion n of the circular reference orbit, rad/s, as a type of its own: every entry point
/// takes it after the state and the times, `f(x0, t, MeanMotion(n))` (docs/conventions.md), and
/// because the constructor is explicit a swapped call `f(x0, MeanMotion(n), t)` or `f(x0, n, t)`
/// with a bare number does not compile (tests/compile/swapped_mean_motion.cpp).
template <typename Scalar>
struct MeanMotion {
  Scalar value;  ///< rad/s
  explicit constexpr MeanMotion(Scalar v) noexcept : value(v) {}
};

}  // namespace cw
