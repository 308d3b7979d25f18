// The CVODE reference integrator, when the extension was built with SUNDIALS.
#include "common.hpp"

#if CW_HAS_CVODE
#include <string>

#include "burn_plan.hpp"
#include "cw/reference_burn_plan.hpp"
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

/// The J2 truth (Model::kZonal, reference_integrator.hpp), coast or burn plan: (6,) state at t0,
/// (N,) times -> ((N, 6) states, (N,) masses).
py::tuple integrate_zonal(const Array& x0, const Array& times, double n, double t0, py::handle burns,
                          double mass0, double rtol, double atol_position, double atol_velocity,
                          double atol_mass, py::handle method, double radius, double mu, double j2,
                          double j3, double j4, double body_radius, double inclination, double raan,
                          double argument_of_latitude, double chief_speed) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  require_shape(times, "times", 1, -1);
  const cw::BurnPlan<double> plan = plan_from(burns);
  cw::reference::Options opt = reference_options(rtol, atol_position, atol_velocity, atol_mass, method);
  opt.model = cw::reference::Model::kZonal;
  opt.radius = radius;
  opt.mu = mu;
  opt.j2 = j2;
  opt.j3 = j3;
  opt.j4 = j4;
  opt.body_radius = body_radius;
  opt.inclination = inclination;
  opt.raan = raan;
  opt.argument_of_latitude = argument_of_latitude;
  opt.chief_speed = chief_speed;
  const auto count = static_cast<std::size_t>(times.shape(0));
  check_integration_span(times, t0, n);
  Array out({static_cast<py::ssize_t>(count), py::ssize_t(6)});
  Array masses(std::vector<py::ssize_t>{static_cast<py::ssize_t>(count)});
  value_or_raise(integrate_interruptible(opt, [&](const cw::reference::Options& o) {
    if (plan.empty()) {
      return cw::reference::integrate_reference(x, mass0, t0, times.data(), count, n, nullptr, o,
                                                out.mutable_data(), masses.mutable_data());
    }
    return cw::reference::integrate_burns(x, t0, times.data(), count, n, plan, o, out.mutable_data(),
                                          masses.mutable_data());
  }));
  return py::make_tuple(out, masses);
}

}  // namespace
#endif

void wrap_reference(py::module_& m) {
#if CW_HAS_CVODE
  m.def("integrate", &integrate, py::arg("x0"), py::arg("times"), py::arg("n"), py::arg("t0"),
        py::arg("rtol"), py::arg("atol_position"), py::arg("atol_velocity"), py::arg("method"));
  m.def("integrate_zonal", &integrate_zonal, py::arg("x0"), py::arg("times"), py::arg("n"),
        py::arg("t0"), py::arg("burns"), py::arg("mass0"), py::arg("rtol"), py::arg("atol_position"),
        py::arg("atol_velocity"), py::arg("atol_mass"), py::arg("method"), py::arg("a"), py::arg("mu"),
        py::arg("j2"), py::arg("j3"), py::arg("j4"), py::arg("body_radius"), py::arg("inclination"),
        py::arg("raan"), py::arg("argument_of_latitude"), py::arg("chief_speed"));
#else
  (void)m;
#endif
}

}  // namespace cwpy
