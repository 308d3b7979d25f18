#pragma once
/// @file constant_acceleration.hpp
/// Clohessy-Wiltshire response to a constant acceleration (fixed in the rotating frame).
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal).
/// State order: [x, y, z, vx, vy, vz]. Units: km, s, km/s; acceleration in km/s^2; n in rad/s.
///
/// Equations of motion (homework eq. (1)):
///   x'' - 2 n y' - 3 n^2 x = ax,   y'' + 2 n x' = ay,   z'' + n^2 z = az.
/// Particular solution from rest (Duhamel, x_p(t) = int_0^t Phi(t - s) B a ds, B = [0; I]), with
/// theta = n t and the entries of Phi of cw/stm.hpp integrated in closed form:
///   x = [ ax (1 - cos th) + 2 ay (th - sin th) ] / n^2
///   y = [ -2 ax (th - sin th) + ay (th^2/2 - 4 q(th)) ] / n^2,  q(th) = th^2/2 - (1 - cos th)
///   z = az (1 - cos th) / n^2
///   vx = [ ax sin th + 2 ay (1 - cos th) ] / n
///   vy = [ -2 ax (1 - cos th) + ay (th - 4 (th - sin th)) ] / n
///   vz = az sin th / n
/// This is the mdot -> 0 limit of the linear-mass thrust arc (cw/linear_mass.hpp) with
/// a = sgn ve mdot / m0. 1 - cos, th - sin th and q are each evaluated without cancellation
/// (cw/detail/trig.hpp and below), so every component keeps full relative precision as n t -> 0,
/// where x ~ ax t^2 / 2, y ~ ay t^2 / 2, v ~ a t.

#include <cmath>

#include "cw/detail/trig.hpp"
#include "cw/types.hpp"

namespace cw {

namespace detail {

/// q(x) = x^2/2 - (1 - cos x) = x^4/4! - x^6/6! + ..., accurate to a few ulp for every x.
/// For |x| < 2 the alternating Taylor series (term ratio <= x^2/30 < 0.14) is summed; beyond, the
/// subtraction loses less than 2 bits (q(2) / (2^2/2) = 0.29, and the ratio grows towards 1).
template <typename Scalar>
Scalar half_square_minus_one_minus_cos(Scalar x) noexcept {
  using std::abs;
  const Scalar x2 = x * x;
  if (!(abs(x) < Scalar(2))) return x2 / Scalar(2) - one_minus_cos(x);
  Scalar term = x2 * x2 / Scalar(24);
  Scalar sum = term;
  for (int k = 3; k < 24; ++k) {
    term *= -x2 / Scalar((2 * k - 1) * (2 * k));
    const Scalar next = sum + term;
    if (next == sum) break;
    sum = next;
  }
  return sum;
}

}  // namespace detail

/// State reached from the origin (zero initial relative state) after thrusting for a time t with a
/// constant acceleration `a` (km/s^2, RSW, fixed in the rotating frame). Any sign of t is valid.
/// Preconditions: n finite and > 0, t and a finite.
template <typename Scalar>
Vec6<Scalar> constant_acceleration_particular(Scalar t, MeanMotion<Scalar> mean_n,
                                              const Vec3<Scalar>& a) noexcept {
  using std::cos;
  using std::sin;
  const Scalar n = mean_n.value;
  const Scalar th = n * t;
  const Scalar s = sin(th);
  const Scalar omc = detail::one_minus_cos(th);
  const Scalar xms = detail::x_minus_sin(th);
  const Scalar q = detail::half_square_minus_one_minus_cos(th);
  const Scalar in2 = Scalar(1) / (n * n);
  const Scalar in1 = Scalar(1) / n;
  Vec6<Scalar> x;
  x << (a(0) * omc + Scalar(2) * a(1) * xms) * in2,                         //
      (-Scalar(2) * a(0) * xms + a(1) * (th * th / Scalar(2) - Scalar(4) * q)) * in2,  //
      a(2) * omc * in2,                                                      //
      (a(0) * s + Scalar(2) * a(1) * omc) * in1,                             //
      (-Scalar(2) * a(0) * omc + a(1) * (th - Scalar(4) * xms)) * in1,       //
      a(2) * s * in1;
  return x;
}

/// Deprecated spelling (mean motion first, as a bare number), kept for one release.
template <typename Scalar>
CW_DEPRECATED("use constant_acceleration_particular(t, MeanMotion(n), a)")
Vec6<Scalar> constant_acceleration_particular(Scalar n, Scalar t, const Vec3<Scalar>& a) noexcept {
  return constant_acceleration_particular(t, MeanMotion<Scalar>(n), a);
}

}  // namespace cw
