// Shared by the bindings of the CVODE reference (wrap_reference, wrap_burns, wrap_eccentric):
// compiled only when the extension is built with SUNDIALS.
#pragma once

#include <string>

#include "common.hpp"
#include "cw/cvode_reference.hpp"

namespace cwpy {

/// "adams" | "bdf" -> the CVODE method; anything else is a ValueError naming the parameter.
inline cw::reference::Method parse_method(const std::string& name) {
  if (name == "adams") return cw::reference::Method::kAdams;
  if (name == "bdf") return cw::reference::Method::kBdf;
  throw py::value_error("method: unknown method '" + name + "' (expected 'adams' or 'bdf')");
}

}  // namespace cwpy
