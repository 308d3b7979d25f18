// Shared by the bindings of the CVODE reference (wrap_reference, wrap_burns, wrap_eccentric):
// compiled only when the extension is built with SUNDIALS.
#pragma once

#include "common.hpp"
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

}  // namespace cwpy
