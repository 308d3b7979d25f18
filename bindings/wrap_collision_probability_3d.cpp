// cwpy._core bindings of cw/collision_probability_3d.hpp: the 3D Pc (Hall's 3D-Nc, Coppola's entry
// rate) of a linear encounter under CW (`n`), Schweighart-Sedwick (`model`) or Yamanaka-Ankersen
// about an eccentric chief (`n`, `e`, `nu0`), with the GIL released and Ctrl-C polled per rate
// evaluation. The argument checks and the conjunction front end live in
// python/cwpy/collision_probability_3d.py.
#include <string>

#include "common.hpp"
#include "cw/collision_probability_3d.hpp"
#include "interrupt.hpp"

namespace cwpy {

namespace {

template <class Model>
cw::Pc3d<double> pc_3d(const Array& x0, const Array& covariance, double t0, double t1,
                       const Model& model, double hbr, double rtol) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const cw::Mat6<double> p = mat6(covariance, "covariance");
  const cw::Result<cw::Pc3d<double>> r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::collision_probability_3d(x, p, t0, t1, model, hbr, rtol, cancel);
  });
  return value_or_raise(r);
}

cw::Pc3d<double> cw_pc_3d(const Array& x0, const Array& covariance, double t0, double t1, double n,
                          double hbr, double rtol) {
  return pc_3d(x0, covariance, t0, t1, cw::MeanMotion<double>(n), hbr, rtol);
}

cw::Pc3d<double> eccentric_pc_3d(const Array& x0, const Array& covariance, double t0, double t1,
                                 double n, double e, double nu0, double hbr, double rtol) {
  return pc_3d(x0, covariance, t0, t1, cw::EccentricChief<double>{n, e, nu0}, hbr, rtol);
}

}  // namespace

void wrap_collision_probability_3d(py::module_& m) {
  py::class_<cw::Pc3d<double>>(m, "Pc3d", "3D Pc of an encounter (cw/collision_probability_3d.hpp).")
      .def_readonly("pc", &cw::Pc3d<double>::pc)
      .def_readonly("nc", &cw::Pc3d<double>::nc)
      .def_readonly("initial", &cw::Pc3d<double>::initial)
      .def_readonly("entries", &cw::Pc3d<double>::entries)
      .def_readonly("error", &cw::Pc3d<double>::error)
      .def_readonly("converged", &cw::Pc3d<double>::converged)
      .def("__repr__", [](const cw::Pc3d<double>& r) {
        return "Pc3d(pc=" + py::repr(py::float_(r.pc)).cast<std::string>() +
               ", nc=" + py::repr(py::float_(r.nc)).cast<std::string>() +
               ", initial=" + py::repr(py::float_(r.initial)).cast<std::string>() +
               ", entries=" + py::repr(py::float_(r.entries)).cast<std::string>() +
               ", converged=" + (r.converged ? "True" : "False") + ")";
      });
  m.def("collision_probability_3d", &cw_pc_3d, py::arg("x0"), py::arg("covariance"), py::arg("t0"),
        py::arg("t1"), py::arg("n"), py::arg("hbr"), py::arg("rtol") = 1e-6);
  m.def("collision_probability_3d", &pc_3d<cw::SchweighartSedwick<double>>, py::arg("x0"),
        py::arg("covariance"), py::arg("t0"), py::arg("t1"), py::arg("model"), py::arg("hbr"),
        py::arg("rtol") = 1e-6);
  m.def("eccentric_collision_probability_3d", &eccentric_pc_3d, py::arg("x0"),
        py::arg("covariance"), py::arg("t0"), py::arg("t1"), py::arg("n"), py::arg("e"),
        py::arg("nu0"), py::arg("hbr"), py::arg("rtol") = 1e-6);
}

}  // namespace cwpy
