#pragma once
/// @file adaptive_gk15.hpp
/// Heap-free globally adaptive Gauss-Kronrod (7-15) quadrature on a caller-given partition.
///
/// The strategy is the classic QAG one (Piessens et al., QUADPACK, 1983, sec. 2.2): every interval
/// carries its 15-point Kronrod estimate K and the error estimate |K - G| against the embedded
/// 7-point Gauss rule; the interval with the largest error is bisected until the summed error is
/// below rtol times the summed integral, or the fixed interval budget is spent. |K - G| is the
/// plain (unscaled) difference: for smooth integrands it overstates the Kronrod error by many
/// orders, so the stopping test is conservative. Nodes and weights: Kronrod (1965), checked to
/// integrate x^k exactly for k <= 22 (the degree of the 15-point rule).

#include <array>
#include <cmath>
#include <cstddef>

namespace cw::detail {

/// Integral estimate and its error bound.
template <typename Scalar>
struct Quadrature {
  Scalar value = Scalar(0);
  Scalar error = Scalar(0);
  bool converged = false;
};

/// Kronrod nodes on [-1, 1] (positive half; kXk[1], kXk[3], kXk[5], kXk[7] are the Gauss nodes).
inline constexpr long double kXk[8] = {
    0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
    0.207784955007898467600689403773245L, 0.0L};
/// Kronrod weights of kXk.
inline constexpr long double kWk[8] = {
    0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
/// 7-point Gauss weights of the nodes kXk[1], kXk[3], kXk[5], kXk[7].
inline constexpr long double kWg[4] = {
    0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

/// One 15-point Kronrod estimate over [a, b] with the 7-point Gauss error estimate.
template <typename Scalar, typename F>
Quadrature<Scalar> gk15(const F& f, Scalar a, Scalar b) noexcept {
  const Scalar center = (a + b) / Scalar(2);
  const Scalar half = (b - a) / Scalar(2);
  const Scalar fc = f(center);
  Scalar kronrod = fc * Scalar(kWk[7]);
  Scalar gauss = fc * Scalar(kWg[3]);
  for (int i = 0; i < 7; ++i) {
    const Scalar dx = half * Scalar(kXk[i]);
    const Scalar pair = f(center - dx) + f(center + dx);
    kronrod += Scalar(kWk[i]) * pair;
    if (i % 2 == 1) gauss += Scalar(kWg[i / 2]) * pair;
  }
  Quadrature<Scalar> q;
  q.value = kronrod * half;
  q.error = std::abs((kronrod - gauss) * half);
  return q;
}

/// Adaptive integral of f over the partition points[0] < ... < points[count-1]. kCapacity bounds
/// the number of intervals (and so the stack used: 4 Scalars per interval).
template <std::size_t kCapacity, typename Scalar, typename F>
Quadrature<Scalar> integrate_adaptive(const F& f, const Scalar* points, std::size_t count,
                                      Scalar rtol) noexcept {
  struct Piece {
    Scalar a, b;
    Quadrature<Scalar> q;  // q.converged unused
  };
  std::array<Piece, kCapacity> pieces{};
  std::size_t used = 0;
  for (std::size_t i = 0; i + 1 < count && used < kCapacity; ++i) {
    if (!(points[i] < points[i + 1])) continue;
    pieces[used] = Piece{points[i], points[i + 1], gk15(f, points[i], points[i + 1])};
    ++used;
  }
  Quadrature<Scalar> total;
  for (;;) {
    total.value = Scalar(0);
    total.error = Scalar(0);
    std::size_t worst = 0;
    for (std::size_t i = 0; i < used; ++i) {
      total.value += pieces[i].q.value;
      total.error += pieces[i].q.error;
      if (pieces[i].q.error > pieces[worst].q.error) worst = i;
    }
    if (total.error <= rtol * std::abs(total.value)) {
      total.converged = true;
      return total;
    }
    const Piece split = pieces[worst];
    const Scalar mid = (split.a + split.b) / Scalar(2);
    // Out of budget, or the interval cannot be halved any more in this precision.
    if (used == kCapacity || !(split.a < mid && mid < split.b)) return total;
    pieces[worst] = Piece{split.a, mid, gk15(f, split.a, mid)};
    pieces[used] = Piece{mid, split.b, gk15(f, mid, split.b)};
    ++used;
  }
}

}  // namespace cw::detail
