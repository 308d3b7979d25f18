// Shared by the bindings of the CVODE reference (wrap_reference, wrap_burns, wrap_eccentric):
// compiled only when the extension is built with SUNDIALS.
#pragma once

#include <string>

#include "common.hpp"
#include "cw/reference_integrator.hpp"

namespace cwpy {

/// "adams" | "bdf" -> the CVODE method; anything else is a ValueError naming the parameter.
inline cw::reference::Method parse_method(const std::string& name) {
  if (name == "adams") return cw::reference::Method::kAdams;
  if (name == "bdf") return cw::reference::Method::kBdf;
  throw py::value_error("method: unknown method '" + name + "' (expected 'adams' or 'bdf')");
}

/// The CVODE options every reference binding takes: tolerances (checked by the core, whose message
/// names the tolerance) and the method. Model and chief-orbit fields keep their defaults.
inline cw::reference::Options reference_options(double rtol, double atol_position,
                                                double atol_velocity, double atol_mass,
                                                const std::string& method) {
  cw::reference::Options opt;
  opt.tol.rtol = rtol;
  opt.tol.atol_position = atol_position;
  opt.tol.atol_velocity = atol_velocity;
  opt.tol.atol_mass = atol_mass;
  opt.method = parse_method(method);
  return opt;
}

}  // namespace cwpy
