// The encounter truth (cw/reference_encounter.hpp), when the extension was built with SUNDIALS.
#include "common.hpp"

#if CW_HAS_CVODE
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "cw/reference_encounter.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

#if CW_HAS_CVODE
namespace {

namespace ref = cw::reference;

inline constexpr std::array<Spelling<ref::Gravity>, 2> kGravityNames{{
    {ref::Gravity::kPointMass, "POINT_MASS", "two-body"},
    {ref::Gravity::kZonal, "ZONAL", "zonal"},
}};

Array to_array6(const cw::Vec6<double>& v) {
  Array a(std::vector<py::ssize_t>{6});
  for (int i = 0; i < 6; ++i) a.mutable_data()[i] = v(i);
  return a;
}

ref::EncounterBurn make_burn(double start, double duration, double m0, double mdot,
                             double dry_mass, const Array& ve) {
  ref::EncounterBurn b;
  b.start = start;
  b.duration = duration;
  b.m0 = m0;
  b.mdot = mdot;
  b.dry_mass = dry_mass;
  b.ve = vec3(ve, "ve");
  return b;
}

/// Object 1's mean motion (rad/s) from its energy; on an open orbit its angular rate |r x v| / r^2.
double mean_motion_of(const cw::Vec6<double>& x, double mu) {
  const double r = x.head<3>().norm();
  const double energy = 0.5 * x.tail<3>().squaredNorm() - mu / r;
  if (energy < 0.0) {
    const double a = -mu / (2.0 * energy);
    return std::sqrt(mu / a) / a;
  }
  return x.head<3>().cross(x.tail<3>()).norm() / (r * r);
}

/// Raises ValueError before integrating when the encounter's span (the backward coast to
/// t_start = min(burn.start, window_begin), then forward to window_end) is above
/// max_integration_phase in object 1's mean motion. Non-finite inputs are left to the core.
void check_encounter_span(const cw::Vec6<double>& x1, const ref::EncounterBurn* burn,
                          double window_begin, double window_end, double mu) {
  const double start = burn != nullptr ? std::min(burn->start, window_begin) : window_begin;
  const double span = std::fabs(start) + (window_end - start);
  const double phase = mean_motion_of(x1, mu) * span;
  const double bound = limits().max_integration_phase.load();
  if (std::isfinite(phase) && phase > bound) {
    throw py::value_error(std::string(burn != nullptr ? "window, burn.start" : "window") +
                          ": the encounter integration spans " + format_count(span) + " s = " +
                          format_count(phase) + " rad of object 1's orbit (" +
                          format_count(phase / (2.0 * cw::kPi)) +
                          " orbits), above max_integration_phase = " + format_count(bound) +
                          " rad (raise it with cwpy.limits.set(max_integration_phase=...))");
  }
}

ref::Encounter integrate_encounter(const Array& object1, const Array& object2,
                                   const ref::EncounterBurn* burn, double window_begin,
                                   double window_end, double rtol, double atol_position,
                                   double atol_velocity, double atol_mass, py::handle method,
                                   double mu, py::handle gravity, double j2, double j3, double j4,
                                   double body_radius) {
  const cw::Vec6<double> x1 = vec6(object1, "object1");
  const cw::Vec6<double> x2 = vec6(object2, "object2");
  const ref::Options common = reference_options(rtol, atol_position, atol_velocity, atol_mass, method);
  ref::EncounterOptions opt;
  opt.tol = common.tol;
  opt.method = common.method;
  opt.mu = mu;
  opt.gravity = parse_enum(gravity, kGravityNames, "gravity", "gravity model",
                           "must be 'two-body' or 'zonal'");
  opt.j2 = j2;
  opt.j3 = j3;
  opt.j4 = j4;
  opt.body_radius = body_radius;
  check_encounter_span(x1, burn, window_begin, window_end, mu);
  const cw::Result<ref::Encounter> r = run_interruptible([&](cw::Cancellation* cancel) {
    opt.cancel = cancel;
    return ref::integrate_encounter(x1, x2, burn, window_begin, window_end, opt);
  });
  return value_or_raise(r);
}

std::string approach_repr(const ref::EncounterApproach& a) {
  return "EncounterApproach(time=" + std::to_string(a.time) + ", miss=" + std::to_string(a.miss) +
         ", local_minimum=" + (a.local_minimum ? "True" : "False") + ")";
}

}  // namespace
#endif

void wrap_reference_encounter(py::module_& m) {
#if CW_HAS_CVODE
  py::enum_<ref::Gravity> gravity(m, "EncounterGravity",
                                  "Gravity field of the encounter truth (cw::reference::Gravity).");
  for (const Spelling<ref::Gravity>& s : kGravityNames) gravity.value(s.member, s.value);
  gravity.def_property_readonly(
      "label", [](ref::Gravity g) { return label_of(g, kGravityNames); },
      "The string spelling (\"two-body\", \"zonal\").");
  py::class_<ref::EncounterBurn>(m, "EncounterBurn",
                                 "Object 1's linear-mass burn on the encounter axis "
                                 "(cw::reference::EncounterBurn): s, kg, kg/s, km/s (RSW).")
      .def(py::init(&make_burn), py::arg("start"), py::arg("duration"), py::arg("m0"),
           py::arg("mdot"), py::arg("dry_mass"), py::arg("ve"))
      .def_readonly("start", &ref::EncounterBurn::start)
      .def_readonly("duration", &ref::EncounterBurn::duration)
      .def_readonly("m0", &ref::EncounterBurn::m0)
      .def_readonly("mdot", &ref::EncounterBurn::mdot)
      .def_readonly("dry_mass", &ref::EncounterBurn::dry_mass)
      .def_property_readonly("ve", [](const ref::EncounterBurn& b) { return to_array(b.ve); });
  py::class_<ref::EncounterApproach>(m, "EncounterApproach",
                                     "Closest approach of one pair over the window "
                                     "(cw::reference::EncounterApproach).")
      .def_readonly("time", &ref::EncounterApproach::time)
      .def_readonly("miss", &ref::EncounterApproach::miss)
      .def_readonly("local_minimum", &ref::EncounterApproach::local_minimum)
      .def_property_readonly("relative", [](const ref::EncounterApproach& a) { return to_array6(a.relative); })
      .def_property_readonly("relative_rsw",
                             [](const ref::EncounterApproach& a) { return to_array6(a.relative_rsw); })
      .def_property_readonly("object1", [](const ref::EncounterApproach& a) { return to_array6(a.object1); })
      .def("__repr__", &approach_repr);
  py::class_<ref::Encounter>(m, "Encounter", "Result of integrate_encounter (cw::reference::Encounter).")
      .def_readonly("burned", &ref::Encounter::burned)
      .def_readonly("nominal", &ref::Encounter::nominal)
      .def_readonly("start_time", &ref::Encounter::start_time)
      .def_readonly("final_mass", &ref::Encounter::final_mass)
      .def_property_readonly("deviation_rsw", [](const ref::Encounter& e) { return to_array6(e.deviation_rsw); })
      .def_property_readonly("deviation_at_tca",
                             [](const ref::Encounter& e) { return to_array6(e.deviation_at_tca); })
      .def_property_readonly("object1_start", [](const ref::Encounter& e) { return to_array6(e.object1_start); })
      .def_property_readonly("object2_start", [](const ref::Encounter& e) { return to_array6(e.object2_start); })
      .def_property_readonly("steps", [](const ref::Encounter& e) { return e.stats.steps; });
  m.def("integrate_encounter", &integrate_encounter, py::arg("object1"), py::arg("object2"),
        py::arg("burn").none(true), py::arg("window_begin"), py::arg("window_end"),
        py::arg("rtol"), py::arg("atol_position"), py::arg("atol_velocity"), py::arg("atol_mass"),
        py::arg("method"), py::arg("mu"), py::arg("gravity") = "two-body",
        py::arg("j2") = 1.08262668e-3, py::arg("j3") = 0.0, py::arg("j4") = 0.0,
        py::arg("body_radius") = cw::kEarthRadiusWgs84);
#else
  (void)m;
#endif
}

}  // namespace cwpy
