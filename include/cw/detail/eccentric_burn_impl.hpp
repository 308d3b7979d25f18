#pragma once
/// @file detail/eccentric_burn_impl.hpp
/// Internals of cw/eccentric_burn.hpp: the Duhamel integrand Phi_YA(t, tau) B mdot / m(tau) and
/// its heap-free adaptive Gauss-Kronrod (7-15) quadrature for a matrix-valued integrand.
///
/// The quadrature is the QAG strategy of cw/detail/adaptive_gk15.hpp (same Kronrod nodes and
/// weights, the worst interval bisected until the summed |K - G| is below rtol times the
/// integral), applied to the whole 6x3 matrix at once so that each node costs one STM: the error of
/// an interval is the largest entry of |K - G| in scaled units (position rows times n, so km/s
/// like the velocity rows), the size of the integral the largest scaled entry of the sum.
/// Frame, state order and units as cw/eccentric_burn.hpp.

#include <array>
#include <cmath>
#include <cstddef>

#include "cw/detail/adaptive_gk15.hpp"
#include "cw/detail/kepler_impl.hpp"
#include "cw/types.hpp"
#include "cw/yamanaka_ankersen.hpp"

namespace cw {
namespace detail {

using Mat63e = Eigen::Matrix<double, 6, 3>;

/// Intervals of the adaptive quadrature (stack: ~0.3 kB each).
inline constexpr std::size_t kEccentricBurnPieces = 200;
/// Relative tolerance of the quadrature (scaled max-norm; |K - G| overstates the error of the
/// 15-point rule by orders of magnitude for this analytic integrand).
inline constexpr double kEccentricBurnRtol = 1e-12;
/// Largest phase n dtau of an interval of the initial partition (rad).
inline constexpr double kEccentricBurnPanel = 0.5;

/// The chief orbit of the integrand and the evaluation time (s after the burn start).
struct EccentricKernel {
  double n, e, nu0, t, m0, mdot;
  /// Phi_YA(t, tau) B mdot / m(tau): the response of the state at t to a unit exhaust-velocity
  /// impulse rate at tau (cw/eccentric_burn.hpp, eq. (1)).
  Mat63e operator()(double tau) const noexcept {
    const double nu_tau = true_anomaly_at(n, e, nu0, tau);
    const Mat6<double> phi = ya_stm(n, e, nu_tau, t - tau);
    return (mdot / std::fma(-mdot, tau, m0)) * phi.rightCols<3>();
  }
};

/// Scaled size of a 6x3 matrix: largest entry, position rows times n.
inline double scaled_norm(const Mat63e& m, double n) noexcept {
  return std::max(n * m.topRows<3>().cwiseAbs().maxCoeff(), m.bottomRows<3>().cwiseAbs().maxCoeff());
}

struct MatrixQuadrature {
  Mat63e value = Mat63e::Zero();
  double error = 0.0;  ///< scaled (km/s per km/s of ve)
  bool converged = false;
};

/// One 15-point Kronrod estimate of the kernel over [a, b] with the 7-point Gauss difference.
inline MatrixQuadrature gk15_matrix(const EccentricKernel& f, double a, double b) noexcept {
  const double center = 0.5 * (a + b), half = 0.5 * (b - a);
  const Mat63e fc = f(center);
  Mat63e kronrod = double(kWk[7]) * fc;
  Mat63e gauss = double(kWg[3]) * fc;
  for (int i = 0; i < 7; ++i) {
    const double dx = half * double(kXk[i]);
    const Mat63e pair = f(center - dx) + f(center + dx);
    kronrod += double(kWk[i]) * pair;
    if (i % 2 == 1) gauss += double(kWg[i / 2]) * pair;
  }
  MatrixQuadrature q;
  q.value = half * kronrod;
  q.error = scaled_norm(half * (kronrod - gauss), f.n);
  return q;
}

/// Adaptive integral of the kernel over [0, d]: initial panels of at most kEccentricBurnPanel rad
/// of phase, then QAG bisection of the worst interval (file comment).
inline MatrixQuadrature integrate_kernel(const EccentricKernel& f, double d) noexcept {
  struct Piece {
    double a, b;
    MatrixQuadrature q;
  };
  std::array<Piece, kEccentricBurnPieces> pieces;
  MatrixQuadrature total;
  if (!(d > 0.0)) {
    total.converged = true;
    return total;
  }
  const double phase = f.n * d / kEccentricBurnPanel;
  const std::size_t panels =
      phase < double(kEccentricBurnPieces / 2) ? std::size_t(std::ceil(phase > 1.0 ? phase : 1.0))
                                               : kEccentricBurnPieces / 2;
  std::size_t used = 0;
  for (; used < panels; ++used) {
    const double a = d * double(used) / double(panels);
    const double b = used + 1 == panels ? d : d * double(used + 1) / double(panels);
    pieces[used] = Piece{a, b, gk15_matrix(f, a, b)};
  }
  for (;;) {
    total.value.setZero();
    total.error = 0.0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < used; ++i) {
      total.value += pieces[i].q.value;
      total.error += pieces[i].q.error;
      if (pieces[i].q.error > pieces[worst].q.error) worst = i;
    }
    if (total.error <= kEccentricBurnRtol * scaled_norm(total.value, f.n)) {
      total.converged = true;
      return total;
    }
    const Piece split = pieces[worst];
    const double mid = 0.5 * (split.a + split.b);
    if (used == kEccentricBurnPieces || !(split.a < mid && mid < split.b)) return total;
    pieces[worst] = Piece{split.a, mid, gk15_matrix(f, split.a, mid)};
    pieces[used] = Piece{mid, split.b, gk15_matrix(f, mid, split.b)};
    ++used;
  }
}

/// M(t) of cw/eccentric_burn.hpp eq. (1), unchecked: the burn [0, d] cut at t when t < d.
inline MatrixQuadrature eccentric_burn_matrix(double n, double e, double nu0, double d, double m0,
                                              double mdot, double t) noexcept {
  const EccentricKernel f{n, e, nu0, t, m0, mdot};
  return integrate_kernel(f, t < d ? t : d);
}

}  // namespace detail
}  // namespace cw
