#pragma once
// An independent reference for the harmonic arcs of the collision scan (tests only).

#include <cmath>

#include "cw/collision.hpp"

namespace cw_test {

/// F = |r|^2 of the arc at tau (rad, km^2) in long double, from the arc's coefficients with
/// cosl/sinl: not the engine's evaluation (case_sample, table_samples, small_sincos).
template <typename Scalar>
long double arc_f_long(const cw::HarmonicArc<Scalar>& h, long double tau) {
  long double f = 0;
  for (int k = 0; k < 3; ++k) {
    const long double r = (long double)h.p(k) + (long double)h.q(k) * tau + (long double)h.a(k) * cosl(tau) +
                          (long double)h.b(k) * sinl(tau);
    f += r * r;
  }
  return f;
}

}  // namespace cw_test
