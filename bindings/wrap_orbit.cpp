#include "common.hpp"
#include "cw/orbit.hpp"

namespace cwpy {

void wrap_orbit(py::module_& m) {
  m.def(
      "mean_motion",
      [](double a, double mu) { return value_or_raise(cw::mean_motion(a, mu)); }, py::arg("a"),
      py::arg("mu"));
  m.def(
      "mean_motion_from_period",
      [](double period) { return value_or_raise(cw::mean_motion_from_period(period)); },
      py::arg("period"));
  m.def(
      "semi_major_axis_from_period",
      [](double period, double mu) {
        return value_or_raise(cw::semi_major_axis_from_period(period, mu));
      },
      py::arg("period"), py::arg("mu"));
  m.def(
      "check_mean_motion", [](double n) { raise_if(cw::check_mean_motion(n)); }, py::arg("n"));
}

}  // namespace cwpy
