// Relative <-> inertial states (dissertation (113)-(119)), Gibbs method, orbital elements.
#include <vector>

#include "common.hpp"
#include "cw/inertial.hpp"
#include "cw/orbit_determination.hpp"

namespace cwpy {

namespace {

Array to_array6(const cw::Vec6<double>& v) {
  Array a(std::vector<py::ssize_t>{6});
  for (int i = 0; i < 6; ++i) a.mutable_data()[i] = v(i);
  return a;
}

cw::CircularOrbit<double> orbit(double a, double inc, double raan, double u0, double mu) {
  cw::CircularOrbit<double> o;
  o.a = a;
  o.inc = inc;
  o.raan = raan;
  o.u0 = u0;
  o.mu = mu;
  return o;
}

py::tuple inertial_from_relative(const Array& rel, double a, double inc, double raan, double u0,
                                 double t, double mu) {
  const auto p = value_or_raise(
      cw::inertial_from_relative<double>(vec6(rel, "rel"), t, orbit(a, inc, raan, u0, mu)));
  return py::make_tuple(to_array6(p.chief), to_array6(p.deputy));
}

Array relative_from_inertial(const Array& deputy, double a, double inc, double raan, double u0,
                             double t, double mu) {
  return to_array6(value_or_raise(cw::relative_from_inertial<double>(
      vec6(deputy, "deputy"), t, orbit(a, inc, raan, u0, mu))));
}

Array relative_state_from_inertial(const Array& chief, const Array& deputy) {
  return to_array6(finite_value_or_raise(
      cw::relative_state_from_inertial<double>(vec6(chief, "chief"), vec6(deputy, "deputy")),
      "chief, deputy", "the relative state"));
}

Array inertial_state_from_relative(const Array& chief, const Array& rel) {
  return to_array6(finite_value_or_raise(
      cw::inertial_state_from_relative<double>(vec6(chief, "chief"), vec6(rel, "rel")),
      "chief, rel", "the deputy state"));
}

Array gibbs(const Array& r1, const Array& r2, const Array& r3, double mu, double coplanar_tol) {
  cw::GibbsOptions<double> opt;
  opt.coplanar_tol = coplanar_tol;
  return to_array(
      value_or_raise(cw::gibbs<double>(vec3(r1, "r1"), vec3(r2, "r2"), vec3(r3, "r3"), mu, opt)));
}

double gibbs_coplanarity(const Array& r1, const Array& r2, const Array& r3) {
  return finite_value_or_raise(
      cw::gibbs_coplanarity<double>(vec3(r1, "r1"), vec3(r2, "r2"), vec3(r3, "r3")), "r1, r2, r3",
      "the coplanarity");
}

py::tuple orbital_elements(const Array& r, const Array& v, double mu) {
  const auto e = value_or_raise(cw::orbital_elements<double>(vec3(r, "r"), vec3(v, "v"), mu));
  return py::make_tuple(e.a, e.e, e.inc, e.raan, e.argp, e.nu, e.p, e.equatorial, e.circular);
}

}  // namespace

void wrap_inertial(py::module_& m) {
  m.def("inertial_from_relative", &inertial_from_relative, py::arg("rel"), py::arg("a"),
        py::arg("inc"), py::arg("raan"), py::arg("u0"), py::arg("t"), py::arg("mu"));
  m.def("relative_from_inertial", &relative_from_inertial, py::arg("deputy"), py::arg("a"),
        py::arg("inc"), py::arg("raan"), py::arg("u0"), py::arg("t"), py::arg("mu"));
  m.def("relative_state_from_inertial", &relative_state_from_inertial, py::arg("chief"),
        py::arg("deputy"));
  m.def("inertial_state_from_relative", &inertial_state_from_relative, py::arg("chief"),
        py::arg("rel"));
  m.def("gibbs", &gibbs, py::arg("r1"), py::arg("r2"), py::arg("r3"), py::arg("mu"),
        py::arg("coplanar_tol"));
  m.attr("GIBBS_COPLANAR_TOL") = cw::GibbsOptions<double>{}.coplanar_tol;
  m.def("gibbs_coplanarity", &gibbs_coplanarity, py::arg("r1"), py::arg("r2"), py::arg("r3"));
  m.def("orbital_elements", &orbital_elements, py::arg("r"), py::arg("v"), py::arg("mu"));
}

}  // namespace cwpy
