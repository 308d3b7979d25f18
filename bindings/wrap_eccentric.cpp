// Eccentric chief orbits: Kepler's equation, the Yamanaka-Ankersen STM and the eccentric CVODE
// reference (Model::kEccentricLinear / kEccentricNonlinear).
#include <string>

#include "burn_plan.hpp"
#include "common.hpp"
#include "cw/burn.hpp"
#include "cw/kepler.hpp"
#include "cw/yamanaka_ankersen.hpp"

#if CW_HAS_CVODE
#include "cw/reference_burn_plan.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

namespace {

void check_chief(double n, double e, double nu0) { raise_if(cw::check_eccentric_chief(n, e, nu0)); }

/// (N,) times -> (N, 6, 6) YA matrices.
Array ya_stm_batch(double n, double e, double nu0, const Array& t) {
  check_chief(n, e, nu0);
  require_shape(t, "t", 1, -1);
  require_finite(t, kTimeFinite);
  const py::ssize_t count = t.shape(0);
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) {
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) =
          cw::detail::ya_stm(n, e, nu0, tp[i]);
    }
    return overflow_flag(op + 36 * begin, std::size_t(36 * (end - begin)));
  });
  raise_batch_flags(flags, "t, n, e, nu0", "the Yamanaka-Ankersen matrix");
  return out;
}

/// (N, 6) states, (N,) times -> (N, 6).
Array propagate_eccentric_batch(const Array& x0, const Array& t, double n, double e, double nu0) {
  check_chief(n, e, nu0);
  require_shape(x0, "x0", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  if (t.shape(0) != count) throw py::value_error("t: must have one time per state in x0");
  require_finite(t, kTimeFinite);
  require_finite(x0, kStateFinite);
  Array out({count, py::ssize_t(6)});
  const double* xp = x0.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) {
      const cw::Vec6<double> x = Eigen::Map<const cw::Vec6<double>>(xp + 6 * i);
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::detail::ya_stm(n, e, nu0, tp[i]) * x;
    }
    return overflow_flag(op + 6 * begin, std::size_t(6 * (end - begin)));
  });
  raise_batch_flags(flags, "x0, t, n, e, nu0", "the propagated state");
  return out;
}

/// (N,) times -> (N,) true anomalies (revolutions counted).
Array true_anomaly_at_batch(double n, double e, double nu0, const Array& t) {
  check_chief(n, e, nu0);
  require_shape(t, "t", 1, -1);
  require_finite(t, kTimeFinite);
  const py::ssize_t count = t.shape(0);
  Array out(std::vector<py::ssize_t>{count});
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) op[i] = cw::detail::true_anomaly_at(n, e, nu0, tp[i]);
    return overflow_flag(op + begin, std::size_t(end - begin));
  });
  raise_batch_flags(flags, "t, n, e, nu0", "the true anomaly (revolutions counted)");
  return out;
}

/// (N,) anomalies -> (N,) anomalies: conversion "mean->eccentric", "eccentric->mean",
/// "eccentric->true", "true->eccentric", "mean->true" or "true->mean".
Array anomaly_batch(const Array& x, double e, const std::string& conversion) {
  raise_if(cw::check_eccentricity(e));
  require_shape(x, "anomaly", 1, -1);
  const std::string from = conversion.substr(0, conversion.find("->"));
  const char* rule = from == "mean"        ? "M: mean anomaly must be finite (rad)"
                     : from == "eccentric" ? "E: eccentric anomaly must be finite (rad)"
                                           : "nu: true anomaly must be finite (rad)";
  require_finite(x, rule);
  using F = double (*)(double, double);
  F f = nullptr;
  if (conversion == "mean->eccentric") f = [](double v, double ee) { return cw::detail::eccentric_from_mean(v, ee); };
  if (conversion == "eccentric->mean") f = [](double v, double ee) { return cw::detail::mean_from_eccentric(v, ee); };
  if (conversion == "eccentric->true") f = [](double v, double ee) { return cw::detail::true_from_eccentric(v, ee); };
  if (conversion == "true->eccentric") f = [](double v, double ee) { return cw::detail::eccentric_from_true(v, ee); };
  if (conversion == "mean->true") {
    f = [](double v, double ee) { return cw::detail::true_from_eccentric(cw::detail::eccentric_from_mean(v, ee), ee); };
  }
  if (conversion == "true->mean") {
    f = [](double v, double ee) { return cw::detail::mean_from_eccentric(cw::detail::eccentric_from_true(v, ee), ee); };
  }
  if (f == nullptr) throw py::value_error("conversion: unknown anomaly conversion '" + conversion + "'");
  const py::ssize_t count = x.shape(0);
  Array out(std::vector<py::ssize_t>{count});
  const double* xp = x.data();
  double* op = out.mutable_data();
  batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) op[i] = f(xp[i], e);
    return 0;
  });
  return out;
}

#if CW_HAS_CVODE
/// Eccentric CVODE reference: (6,) state at t0, (N,) times -> ((N, 6) states, (N,) masses).
py::tuple integrate_eccentric(const Array& x0, const Array& times, double n, double e, double nu0,
                              double t0, py::handle burns, double rtol, double atol_position,
                              double atol_velocity, double atol_mass, py::handle method,
                              py::handle model, double a, double mu) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  require_shape(times, "times", 1, -1);
  cw::reference::Options opt =
      reference_options(rtol, atol_position, atol_velocity, atol_mass, method);
  opt.model = parse_enum(model, kEccentricModelNames, "model", "model");
  opt.radius = a;
  opt.mu = mu;
  opt.eccentricity = e;
  opt.true_anomaly = nu0;
  const cw::BurnPlan<double> plan = plan_from(burns);
  const auto count = static_cast<std::size_t>(times.shape(0));
  check_integration_span(times, t0, n);
  Array out({static_cast<py::ssize_t>(count), py::ssize_t(6)});
  Array masses(std::vector<py::ssize_t>{static_cast<py::ssize_t>(count)});
  value_or_raise(integrate_interruptible(opt, [&](const cw::reference::Options& o) {
    return cw::reference::integrate_burns(x, t0, times.data(), count, n, plan, o, out.mutable_data(),
                                          masses.mutable_data());
  }));
  return py::make_tuple(out, masses);
}
#endif

}  // namespace

void wrap_eccentric(py::module_& m) {
  m.def("ya_stm_batch", &ya_stm_batch, py::arg("n"), py::arg("e"), py::arg("nu0"), py::arg("t"));
  m.def("propagate_eccentric_batch", &propagate_eccentric_batch, py::arg("x0"), py::arg("t"),
        py::arg("n"), py::arg("e"), py::arg("nu0"));
  m.def("true_anomaly_at_batch", &true_anomaly_at_batch, py::arg("n"), py::arg("e"), py::arg("nu0"),
        py::arg("t"));
  m.def("anomaly_batch", &anomaly_batch, py::arg("anomaly"), py::arg("e"), py::arg("conversion"));
#if CW_HAS_CVODE
  m.def("integrate_eccentric", &integrate_eccentric, py::arg("x0"), py::arg("times"), py::arg("n"),
        py::arg("e"), py::arg("nu0"), py::arg("t0"), py::arg("burns"), py::arg("rtol"),
        py::arg("atol_position"), py::arg("atol_velocity"), py::arg("atol_mass"), py::arg("method"),
        py::arg("model"), py::arg("a"), py::arg("mu"));
#endif
}

}  // namespace cwpy
