#pragma once
/// @file detail/maneuver_response_impl.hpp
/// Internals of cw/maneuver.hpp: the response matrices of a linear-mass burn, M = sgn Phi(t_c - s
/// - d) P(d) and its derivatives in start, duration and mdot (the by-parts Q and its quadrature
/// for a small burnt fraction), under CW or Schweighart-Sedwick (equations in the public header's
/// file comment).
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle. Units: km, s, kg, km/s, rad/s. Everything in double (the float API
/// rounds the double results, cw/maneuver.hpp).
///
/// Not self-contained: cw/maneuver.hpp (through detail/maneuver_impl.hpp) includes it after
/// defining Mat63 and BurnResponse.
///
/// Compile time: the helpers here are function templates on Scalar = double, the working precision
/// of every call (the public functions convert to double), so that a translation unit instantiates
/// their Eigen code (JacobiSVD, LLT, SelfAdjointEigenSolver, the expression templates) only when it
/// calls one, not by merely including the header (docs/compile-time.md).

#include <cmath>

#include "cw/linear_mass.hpp"
#include "cw/relative_model.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

using Mat63d = Mat63<double>;

/// Burnt fraction below which Q (dM/dmdot) is integrated by quadrature (file comment): at u the
/// by-parts form loses ~log10(1/u) digits; measured (tests/cw/test_maneuver.cpp) 2e-13 relative
/// at u = 1e-2 against a long-double quadrature.
inline constexpr double kSmallBurn = 1e-2;

// The response chain below takes the model (cw/relative_model.hpp): MeanMotion<double> for CW or
// SchweighartSedwick<double> for J2; the CW instantiation is the CW code it always was.

/// Columns of P(d): the thrust part with ve = e_x, e_y, e_z. For CW the z column's entries are
/// those of the x column's S / n and C kernels (linear_mass.hpp), so two evaluations suffice.
template <typename Scalar = double>
Mat63d particular_matrix(MeanMotion<double> n, double d, double m0, double mdot) noexcept {
  Mat63d p = Mat63d::Zero();
  if (!(d > 0.0)) return p;
  const Vec6<double> cx = linear_mass_particular<double>(d, n, m0, mdot, Vec3<double>(1.0, 0.0, 0.0));
  const Vec6<double> cy = linear_mass_particular<double>(d, n, m0, mdot, Vec3<double>(0.0, 1.0, 0.0));
  p.col(0) = cx;
  p.col(1) = cy;
  p(2, 2) = cx(0);
  p(5, 2) = cx(3);
  return p;
}
template <typename Scalar = double>
Mat63d particular_matrix(double n, double d, double m0, double mdot) noexcept {
  return particular_matrix(MeanMotion<double>(n), d, m0, mdot);
}

/// Columns of P(d) under SS: the cross-track column has its own frequency q, so three evaluations.
template <typename Scalar = double>
Mat63d particular_matrix(const SchweighartSedwick<double>& m, double d, double m0,
                         double mdot) noexcept {
  Mat63d p = Mat63d::Zero();
  if (!(d > 0.0)) return p;
  for (int k = 0; k < 3; ++k) {
    p.col(k) = linear_mass_particular<double>(d, m, m0, mdot, Vec3<double>::Unit(k));
  }
  return p;
}

/// A M for the CW system matrix A (RSW): r' = v, v' = [3n^2 x + 2n vy, -2n vx, -n^2 z].
template <typename Scalar = double>
Mat63d apply_system(MeanMotion<double> mean_n, const Mat63d& m) noexcept {
  const double n = mean_n.value;
  Mat63d out;
  out.topRows<3>() = m.bottomRows<3>();
  out.row(3) = 3.0 * n * n * m.row(0) + 2.0 * n * m.row(4);
  out.row(4) = -2.0 * n * m.row(3);
  out.row(5) = -n * n * m.row(2);
  return out;
}

/// A M for the SS system matrix (cw/schweighart_sedwick.hpp): v' = [(5c^2 - 2) n^2 x + 2 n c vy,
/// -2 n c vx, -q^2 z], written with w^2 (kappa^2 - 1) = (5c^2 - 2) n^2 and w kappa = 2 n c.
template <typename Scalar = double>
Mat63d apply_system(const SchweighartSedwick<double>& ss, const Mat63d& m) noexcept {
  const double w = ss.in_plane_frequency, q = ss.cross_track_frequency;
  Mat63d out;
  out.topRows<3>() = m.bottomRows<3>();
  out.row(3) = ss.radial_gain * w * w * m.row(0) + ss.coupling * w * m.row(4);
  out.row(4) = -ss.coupling * w * m.row(3);
  out.row(5) = -q * q * m.row(2);
  return out;
}

/// Phi(t) B: the velocity columns of the STM.
template <class Model>
Mat63d stm_velocity_columns(const Model& n, double t) noexcept {
  const StmBlocks<double> b = stm_blocks(t, n);
  Mat63d out;
  out << b.rv, b.vv;
  return out;
}

/// Q = int_0^d Phi(d - sigma) B m0 / (m0 - mdot sigma)^2 dsigma by composite 8-point
/// Gauss-Legendre, panels of at most 0.5 rad of phase (the integrand is smooth for a small burnt
/// fraction: the kernel varies by less than 2 %).
template <class Model>
Mat63d q_quadrature(const Model& model, double d, double m0, double mdot) noexcept {
  static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const double n = max_frequency(model);
  const int panels = static_cast<int>(std::ceil(n * d / 0.5)) > 0
                         ? static_cast<int>(std::ceil(n * d / 0.5)) : 1;
  const double h = d / static_cast<double>(panels);
  Mat63d q = Mat63d::Zero();
  for (int k = 0; k < panels; ++k) {
    const double mid = (static_cast<double>(k) + 0.5) * h;
    for (int j = 0; j < 4; ++j) {
      for (int side = -1; side <= 1; side += 2) {
        const double sigma = mid + static_cast<double>(side) * 0.5 * h * kX[j];
        const double mass = std::fma(-mdot, sigma, m0);
        q += (0.5 * h * kW[j] * m0 / (mass * mass)) * stm_velocity_columns(model, d - sigma);
      }
    }
  }
  return q;
}

/// dP/dmdot (see the file comment).
template <class Model>
Mat63d particular_d_mdot(const Model& n, double d, double m0, double mdot, const Mat63d& p) noexcept {
  if (!(d > 0.0)) return Mat63d::Zero();
  if (mdot * d / m0 < kSmallBurn) return q_quadrature(n, d, m0, mdot);
  const double rem = std::fma(-mdot, d, m0);
  Mat63d b = Mat63d::Zero();
  b.bottomRows<3>().setIdentity();
  const Mat63d phib = stm_velocity_columns(n, d);
  return (m0 / mdot) * (b / rem - phib / m0) + (m0 / (mdot * mdot)) * apply_system(n, p);
}

/// Phi(t) M for a 6x3 M.
template <class Model>
Mat63d stm_times(const Model& n, double t, const Mat63d& m) noexcept {
  const StmBlocks<double> b = stm_blocks(t, n);
  Mat63d out;
  out.topRows<3>() = b.rr * m.topRows<3>() + b.rv * m.bottomRows<3>();
  out.bottomRows<3>() = b.vr * m.topRows<3>() + b.vv * m.bottomRows<3>();
  return out;
}

template <class Model>
BurnResponse<double> response(const Model& n, double tc, double s, double d, double m0,
                              double mdot, double sgn, bool derivatives) noexcept {
  BurnResponse<double> r;
  const double coast = (tc - s) - d;
  const Mat63d p = particular_matrix(n, d, m0, mdot);
  r.m = sgn * stm_times(n, coast, p);
  if (!derivatives) return r;
  const double rem = std::fma(-mdot, d, m0);
  r.d_duration = (sgn * mdot / rem) * stm_velocity_columns(n, coast);
  r.d_start = -apply_system(n, r.m);
  r.d_mdot = sgn * stm_times(n, coast, particular_d_mdot(n, d, m0, mdot, p));
  return r;
}
template <typename Scalar = double>
BurnResponse<double> response(double n, double tc, double s, double d, double m0,
                              double mdot, double sgn, bool derivatives) noexcept {
  return response(MeanMotion<double>(n), tc, s, d, m0, mdot, sgn, derivatives);
}

}  // namespace detail

}  // namespace cw
