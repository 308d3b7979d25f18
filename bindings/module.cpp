// cwpy._core: the compiled half of the cwpy package. The Python layer (python/cwpy) broadcasts,
// documents and re-exports; everything numerical happens here.
#include "common.hpp"
#include "cw/constants.hpp"

namespace cwpy {
void wrap_monte_carlo_eccentric(py::module_& m);  // wrap_monte_carlo_eccentric.cpp (issue 15)
void wrap_monte_carlo_truth(py::module_& m);      // wrap_monte_carlo_truth.cpp (issue 15)
void wrap_collision_probability_3d(py::module_& m);  // wrap_collision_probability_3d.cpp (issue 15)
}  // namespace cwpy

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of cwpy (C++ library cw). Use the cwpy package, not this module.";
  m.attr("MU_EARTH") = cw::kMuEarth;
  m.attr("R_EARTH") = cw::kEarthRadiusWgs84;
  m.attr("R_EARTH_DISSERTATION") = cw::kEarthRadiusDissertation;
  m.attr("G0") = cw::kStandardGravity;
  m.attr("HAS_CVODE") = bool(CW_HAS_CVODE);
  cwpy::wrap_types(m);  // first: the enums and classes the other signatures name
  cwpy::wrap_orbit(m);
  cwpy::wrap_stm(m);
  cwpy::wrap_frames(m);
  cwpy::wrap_targeting(m);
  cwpy::wrap_uncertainty(m);
  cwpy::wrap_sici(m);
  cwpy::wrap_reference(m);
  cwpy::wrap_reference_encounter(m);
  cwpy::wrap_burns(m);
  cwpy::wrap_collision(m);
  cwpy::wrap_inertial(m);
  cwpy::wrap_eccentric(m);
  cwpy::wrap_maneuver(m);
  cwpy::wrap_collision_probability(m);
  cwpy::wrap_cam(m);
  cwpy::wrap_cam_trade(m);
  cwpy::wrap_monte_carlo(m);
  cwpy::wrap_collision_probability_3d(m);
  cwpy::wrap_monte_carlo_eccentric(m);
  cwpy::wrap_monte_carlo_truth(m);
  cwpy::wrap_schweighart_sedwick(m);
  cwpy::bind_limits(m);
}
