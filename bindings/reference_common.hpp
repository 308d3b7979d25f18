// Shared by the bindings of the CVODE reference (wrap_reference, wrap_burns, wrap_eccentric):
// compiled only when the extension is built with SUNDIALS.
#pragma once

#include <algorithm>
#include <cmath>

#include "common.hpp"
#include "cw/constants.hpp"
#include "cw/reference_integrator.hpp"
#include "enums.hpp"

namespace cwpy {

/// The CVODE options every reference binding takes: tolerances (checked by the core, whose message
/// names the tolerance) and the method ("adams" / "bdf" or a CvodeMethod, parsed by enums.hpp).
/// Model and chief-orbit fields keep their defaults.
inline cw::reference::Options reference_options(double rtol, double atol_position,
                                                double atol_velocity, double atol_mass,
                                                py::handle method) {
  cw::reference::Options opt;
  opt.tol.rtol = rtol;
  opt.tol.atol_position = atol_position;
  opt.tol.atol_velocity = atol_velocity;
  opt.tol.atol_mass = atol_mass;
  opt.method = parse_cvode_method(method);
  return opt;
}

/// Raises ValueError before integrating when the span n max|t - t0| of `times` is above the work
/// bound max_integration_phase (interrupt.hpp). Non-finite inputs are left to the core's checks.
inline void check_integration_span(const Array& times, double t0, double n) {
  double span = 0.0;
  for (py::ssize_t i = 0; i < times.size(); ++i) span = std::max(span, std::fabs(times.data()[i] - t0));
  const double phase = n * span;
  const double bound = limits().max_integration_phase.load();
  if (std::isfinite(phase) && phase > bound) {
    throw py::value_error("t: the integration span n |t - t0| = " + format_count(phase) + " rad (" +
                          format_count(phase / (2.0 * cw::kPi)) + " orbits) is above max_integration_phase = " +
                          format_count(bound) + " rad (raise it with cwpy.limits.set(max_integration_phase=...))");
  }
}

/// Runs a CVODE reference call `integrate(opt)` with Ctrl-C checked from its right-hand side;
/// raises KeyboardInterrupt when interrupted, else returns its cw::Result.
template <typename Integrate>
auto integrate_interruptible(cw::reference::Options opt, const Integrate& integrate) {
  return run_interruptible([&](cw::Cancellation* cancel) {
    opt.cancel = cancel;
    return integrate(opt);
  });
}

}  // namespace cwpy
