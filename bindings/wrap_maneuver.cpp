// Maneuver design (cw/maneuver.hpp): burn response and derivatives, optimal thrust direction,
// max-min direction over a window, minimum-propellant burn. The searches release the GIL.
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "cw/maneuver.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "enums.hpp"

namespace cwpy {

namespace {

Array mat63(const cw::Mat63<double>& m) {
  Array a(std::vector<py::ssize_t>{6, 3});
  double* p = a.mutable_data();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 3; ++j) p[3 * i + j] = m(i, j);
  }
  return a;
}

cw::DirectionMode mode_of(py::handle mode) {
  return parse_enum(mode, kDirectionModeNames, "mode", "direction mode");
}

cw::Mat3<double> mat3(const Array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3) {
    throw py::type_error(std::string(name) + ": expected an array of shape (3, 3)");
  }
  cw::Mat3<double> m;
  const double* p = a.data();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = p[3 * i + j];
  }
  return m;
}

/// Inputs that set the scale of a design's miss and gradient (the overflow message).
constexpr const char* kDesignInputs = "x0, n, tc, m0, dry_mass, ve";

py::dict design_dict(const cw::BurnDesign<double>& d) {
  const bool finite = std::isfinite(d.start) && std::isfinite(d.duration) && std::isfinite(d.mdot) &&
                      std::isfinite(d.propellant) && d.u.allFinite() && std::isfinite(d.miss) &&
                      std::isfinite(d.miss_tc) && std::isfinite(d.coast_miss) &&
                      std::isfinite(d.dmiss_dstart) && std::isfinite(d.dmiss_dduration) &&
                      std::isfinite(d.dmiss_dmdot);
  if (!finite) throw py::value_error(overflow_message(kDesignInputs, "the design's miss or gradient"));
  py::dict out;
  out["start"] = d.start;
  out["duration"] = d.duration;
  out["mdot"] = d.mdot;
  out["propellant"] = d.propellant;
  out["u"] = to_array(d.u);
  out["miss"] = d.miss;
  out["miss_tc"] = d.miss_tc;
  out["coast_miss"] = d.coast_miss;
  out["dmiss_dstart"] = d.dmiss_dstart;
  out["dmiss_dduration"] = d.dmiss_dduration;
  out["dmiss_dmdot"] = d.dmiss_dmdot;
  out["depletes"] = d.depletes;
  return out;
}

struct Inputs {
  cw::Encounter<double> enc;
  cw::ManeuverVehicle<double> veh;
  cw::DesignOptions<double> opt;
};

/// The J2 model of an encounter: None (CW of the encounter's n) or a bound SchweighartSedwick.
std::optional<cw::SchweighartSedwick<double>> model_of(py::handle model) {
  if (model.is_none()) return std::nullopt;
  return model.cast<cw::SchweighartSedwick<double>>();
}

Inputs inputs(const Array& x0, double n, double tc, double m0, double dry, double mdot_min,
              double mdot_max, double ve, py::handle on, py::handle mode, const Array& fixed,
              py::handle metric, py::handle model) {
  Inputs in;
  in.enc.x0 = vec6(x0, "x0");
  in.enc.n = n;
  in.enc.tc = tc;
  in.enc.model = model_of(model);
  in.veh = {m0, dry, mdot_min, mdot_max, ve, parse_thruster(on)};
  in.opt.mode = mode_of(mode);
  in.opt.fixed = vec3(fixed, "fixed");
  in.opt.metric = parse_miss_metric(metric);
  return in;
}

/// burn_response of either model (n: cw::MeanMotion or cw::SchweighartSedwick), checked.
template <class Model>
py::tuple checked_burn_response(const Model& n, double tc, double start, double duration,
                                double m0, double mdot, py::handle on) {
  const cw::Thruster who = parse_thruster(on);
  raise_if(cw::check_model(n));
  const bool finite = std::isfinite(tc) && std::isfinite(start) && std::isfinite(duration) &&
                      std::isfinite(m0) && std::isfinite(mdot);
  if (!finite || !(start >= 0.0) || !(duration >= 0.0) || !(start + duration <= tc) ||
      !(m0 > 0.0) || !(mdot > 0.0) || !(m0 - mdot * duration > 0.0)) {
    throw py::value_error(
        "tc, start, duration, m0, mdot: burn_response needs finite values with start >= 0, "
        "duration >= 0, start + duration <= tc, m0 > 0, mdot > 0 and m0 - mdot duration > 0");
  }
  const auto r = cw::burn_response<double>(tc, n, start, duration, m0, mdot, who);
  if (!(r.m.allFinite() && r.d_start.allFinite() && r.d_duration.allFinite() &&
        r.d_mdot.allFinite())) {
    throw py::value_error("tc, n, m0: the burn response overflows (n tc or m0 too large)");
  }
  return py::make_tuple(mat63(r.m), mat63(r.d_start), mat63(r.d_duration), mat63(r.d_mdot));
}

py::tuple burn_response(double n, double tc, double start, double duration, double m0, double mdot,
                        py::handle on) {
  return checked_burn_response(cw::MeanMotion<double>(n), tc, start, duration, m0, mdot, on);
}

py::tuple ss_burn_response(const cw::SchweighartSedwick<double>& model, double tc, double start,
                           double duration, double m0, double mdot, py::handle on) {
  return checked_burn_response(model, tc, start, duration, m0, mdot, on);
}

py::tuple best_direction(const Array& c, const Array& g, py::handle mode, const Array& fixed) {
  const auto r = value_or_raise(
      cw::best_direction<double>(vec3(c, "c"), mat3(g, "G"), mode_of(mode), vec3(fixed, "fixed")));
  return py::make_tuple(to_array(r.u), r.miss);
}

py::dict evaluate_burn(const Array& x0, double n, double tc, double m0, double dry, double ve,
                       py::handle on, double start, double duration, double mdot, py::handle mode,
                       const Array& fixed, py::handle metric, double window_start, double window_end,
                       py::handle model) {
  Inputs in = inputs(x0, n, tc, m0, dry, mdot, mdot, ve, on, mode, fixed, metric, model);
  in.opt.window_start = window_start;
  in.opt.window_end = window_end;
  return design_dict(
      value_or_raise(cw::evaluate_burn<double>(in.enc, in.veh, start, duration, mdot, in.opt)));
}

py::dict design_min_propellant(const Array& x0, double n, double tc, double m0, double dry,
                               double mdot_min, double mdot_max, double ve, py::handle on,
                               double required, py::handle mode, const Array& fixed, double start_min,
                               double end_max, int start_samples, int mdot_samples,
                               int duration_samples, py::handle metric, double window_start,
                               double window_end, py::handle model) {
  Inputs in = inputs(x0, n, tc, m0, dry, mdot_min, mdot_max, ve, on, mode, fixed, metric, model);
  in.opt.window_start = window_start;
  in.opt.window_end = window_end;
  in.opt.start_min = start_min;
  in.opt.end_max = end_max;
  in.opt.start_samples = start_samples;
  in.opt.mdot_samples = mdot_samples;
  in.opt.duration_samples = duration_samples;
  check_design_work(start_samples, mdot_min < mdot_max ? mdot_samples : 1, duration_samples);
  const auto r = run_interruptible([&](cw::Cancellation* cancel) {
    in.opt.cancel = cancel;
    return cw::design_min_propellant<double>(in.enc, in.veh, required, in.opt);
  });
  return design_dict(value_or_raise(r));
}

py::tuple max_min_direction(const Array& x0, double n, double m0, double dry, double ve,
                            py::handle on, double start, double duration, double mdot,
                            double t_a, double t_b, int starts, py::handle model) {
  cw::Encounter<double> enc;
  enc.x0 = vec6(x0, "x0");
  enc.n = n;
  enc.tc = t_b;
  enc.model = model_of(model);
  const cw::ManeuverVehicle<double> veh{m0, dry, mdot, mdot, ve, parse_thruster(on)};
  const auto r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::max_min_direction<double>(enc, veh, start, duration, mdot, t_a, t_b, starts, cancel);
  });
  const auto& v = value_or_raise(r);
  if (!(v.u.allFinite() && std::isfinite(v.distance) && std::isfinite(v.t))) {
    throw py::value_error(overflow_message("x0, n, m0, dry_mass, ve", "the max-min distance"));
  }
  return py::make_tuple(to_array(v.u), v.distance, v.t);
}

}  // namespace

void wrap_maneuver(py::module_& m) {
  m.def("burn_response", &burn_response, py::arg("n"), py::arg("tc"), py::arg("start"),
        py::arg("duration"), py::arg("m0"), py::arg("mdot"), py::arg("on"),
        "(M, dM/dstart, dM/dduration, dM/dmdot), each (6, 3): x(tc) = Phi(tc) x0 + M ve.");
  m.def("burn_response", &ss_burn_response, py::arg("model"), py::arg("tc"), py::arg("start"),
        py::arg("duration"), py::arg("m0"), py::arg("mdot"), py::arg("on"),
        "The same under a SchweighartSedwick model.");
  m.def("best_direction", &best_direction, py::arg("c"), py::arg("G"), py::arg("mode"),
        py::arg("fixed"), "(u, miss): the unit u maximizing |c + G u| under mode.");
  m.def("evaluate_burn", &evaluate_burn, py::arg("x0"), py::arg("n"), py::arg("tc"), py::arg("m0"),
        py::arg("dry_mass"), py::arg("ve"), py::arg("on"), py::arg("start"), py::arg("duration"),
        py::arg("mdot"), py::arg("mode"), py::arg("fixed"), py::arg("metric"),
        py::arg("window_start"), py::arg("window_end"), py::arg("model") = py::none(),
        "Miss at tc of one burn with the direction chosen by mode, and its gradient (dict).");
  m.def("design_min_propellant", &design_min_propellant, py::arg("x0"), py::arg("n"),
        py::arg("tc"), py::arg("m0"), py::arg("dry_mass"), py::arg("mdot_min"),
        py::arg("mdot_max"), py::arg("ve"), py::arg("on"), py::arg("required"), py::arg("mode"),
        py::arg("fixed"), py::arg("start_min"), py::arg("end_max"), py::arg("start_samples"),
        py::arg("mdot_samples"), py::arg("duration_samples"), py::arg("metric"),
        py::arg("window_start"), py::arg("window_end"), py::arg("model") = py::none(),
        "Minimum-propellant burn-then-coast reaching the metric's miss >= required (dict).");
  m.def("max_min_direction", &max_min_direction, py::arg("x0"), py::arg("n"), py::arg("m0"),
        py::arg("dry_mass"), py::arg("ve"), py::arg("on"), py::arg("start"), py::arg("duration"),
        py::arg("mdot"), py::arg("t_a"), py::arg("t_b"), py::arg("starts"),
        py::arg("model") = py::none(),
        "(u, distance, t): the direction maximizing min |r(t)| over [t_a, t_b] after the burn.");
}

}  // namespace cwpy
