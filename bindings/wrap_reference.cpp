// The CVODE reference integrator, when the extension was built with SUNDIALS.
#include "common.hpp"

#if CW_HAS_CVODE
#include <string>

#include "cw/reference_integrator.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

#if CW_HAS_CVODE
namespace {

/// Coasting CW motion (the thrust models arrive with the burn plans): (6,) state, (N,) times.
Array integrate(const Array& x0, const Array& times, double n, double t0, double rtol,
                double atol_position, double atol_velocity, py::handle method) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  require_shape(times, "times", 1, -1);
  const cw::reference::Options opt = reference_options(
      rtol, atol_position, atol_velocity, cw::reference::Tolerances{}.atol_mass, method);
  const auto count = static_cast<std::size_t>(times.shape(0));
  check_integration_span(times, t0, n);
  Array out({static_cast<py::ssize_t>(count), py::ssize_t(6)});
  value_or_raise(integrate_interruptible(opt, [&](const cw::reference::Options& o) {
    return cw::reference::integrate_reference(x, 1.0, t0, times.data(), count, n, nullptr, o,
                                              out.mutable_data(), nullptr);
  }));
  return out;
}

}  // namespace
#endif

void wrap_reference(py::module_& m) {
#if CW_HAS_CVODE
  m.def("integrate", &integrate, py::arg("x0"), py::arg("times"), py::arg("n"), py::arg("t0"),
        py::arg("rtol"), py::arg("atol_position"), py::arg("atol_velocity"), py::arg("method"));
#else
  (void)m;
#endif
}

}  // namespace cwpy
