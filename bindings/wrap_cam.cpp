// Collision-avoidance maneuver (cw/cam.hpp): the least-propellant burn that brings the Pc of a
// conjunction under a threshold, its impulsive limit, and a batch evaluation of given burns (for
// brute-force checks). The searches release the GIL.
#include <optional>
#include <string>
#include <vector>

#include "cam_common.hpp"
#include "common.hpp"
#include "cw/cam.hpp"
#include "enums.hpp"
#include "interrupt.hpp"

namespace cwpy {

namespace {

inline constexpr std::array<Spelling<cw::CamInfeasibility>, 3> kCamInfeasibilityNames{{
    {cw::CamInfeasibility::kNone, "NONE", "none"},
    {cw::CamInfeasibility::kPropellant, "PROPELLANT", "propellant"},
    {cw::CamInfeasibility::kTime, "TIME", "time"},
}};

inline constexpr std::array<Spelling<cw::CamModel>, 3> kCamModelNames{{
    {cw::CamModel::kCw, "CW", "CW"},
    {cw::CamModel::kYamanakaAnkersen, "YAMANAKA_ANKERSEN", "YA"},
    {cw::CamModel::kSchweighartSedwick, "SCHWEIGHART_SEDWICK", "SS"},
}};

/// CamOptions::model from the Python argument: None (the eccentricity rule) or a bound
/// SchweighartSedwick.
std::optional<cw::SchweighartSedwick<double>> deviation_model(py::handle model) {
  if (model.is_none()) return std::nullopt;
  return model.cast<cw::SchweighartSedwick<double>>();
}

cw::Mat3<double> mat3(const Array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3) {
    throw py::type_error(std::string(name) + ": expected an array of shape (3, 3)");
  }
  cw::Mat3<double> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a.data()[3 * i + j];
  return m;
}

template <int R, int C>
Array matrix_array(const Eigen::Matrix<double, R, C>& m) {
  Array a(std::vector<py::ssize_t>{R, C});
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) a.mutable_data()[C * i + j] = m(i, j);
  return a;
}

}  // namespace

CamInputs cam_inputs(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                     double hbr, double n, double m0, double dry_mass, double mdot_min,
                     double mdot_max, double ve, double pc_max, double lead_min, double lead_max,
                     double margin, py::handle method, py::handle direction, const Array& fixed,
                     double e, double nu) {
  CamInputs in;
  in.enc = {vec3(r, "r"), vec3(v, "v"), vec3(v_rot, "v_rot"), mat3(cov, "cov"), hbr, n, e, nu};
  in.veh = {m0, dry_mass, mdot_min, mdot_max, ve, cw::Thruster::kChief};
  in.opt.pc_max = pc_max;
  in.opt.lead_min = lead_min;
  in.opt.lead_max = lead_max;
  in.opt.margin = margin;
  in.opt.method = parse_pc_method(method);
  in.opt.mode = parse_enum(direction, kDirectionModeNames, "direction", "direction mode");
  in.opt.fixed = vec3(fixed, "direction");
  return in;
}

static py::dict impulse_dict(const cw::CamImpulse<double>& i) {
  py::dict d;
  d["feasible"] = i.feasible;
  d["start_before_tca"] = i.start_before_tca;
  d["delta_v_vector"] = to_array(i.delta_v_vector);
  d["delta_v"] = i.delta_v;
  d["propellant"] = i.propellant;
  d["pc_after"] = i.pc_after;
  d["miss_after"] = i.miss_after;
  d["position_after"] = to_array(i.miss_vector_after);
  return d;
}

py::dict plan_dict(const cw::CamPlan<double>& p) {
  py::dict d;
  d["feasible"] = p.feasible;
  d["reason"] = p.reason;
  d["start_before_tca"] = p.start_before_tca;
  d["duration"] = p.duration;
  d["mdot"] = p.mdot;
  d["propellant"] = p.propellant;
  d["delta_v"] = p.delta_v;
  d["direction"] = to_array(p.direction);
  d["depletes"] = p.depletes;
  d["pc_before"] = p.pc_before;
  d["pc_after"] = p.pc_after;
  d["best_pc"] = p.best_pc;
  d["miss_before"] = p.miss_before;
  d["miss_after"] = p.miss_after;
  d["mahalanobis_before"] = p.mahalanobis_before;
  d["mahalanobis_after"] = p.mahalanobis_after;
  d["miss_vector_before"] = to_array(p.miss_vector_before);
  d["miss_vector_after"] = to_array(p.miss_vector_after);
  d["position_after"] = to_array(p.position_after);
  d["tca_shift"] = p.tca_shift;
  d["encounter_covariance"] = matrix_array(p.encounter_covariance);
  d["encounter_basis"] = matrix_array(p.encounter_basis);
  d["window_before_tca"] = p.window_before_tca;
  d["model"] = p.model;
  d["impulsive"] = impulse_dict(p.impulsive);
  return d;
}

namespace {

py::dict design_cam(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                    double hbr, double n, double m0, double dry_mass, double mdot_min,
                    double mdot_max, double ve, double pc_max, double lead_min, double lead_max,
                    double margin, py::handle method, py::handle direction, const Array& fixed,
                    int start_samples, int mdot_samples, int duration_samples, double e, double nu,
                    double eccentricity_bound, py::handle model) {
  CamInputs in = cam_inputs(r, v, v_rot, cov, hbr, n, m0, dry_mass, mdot_min, mdot_max, ve,
                            pc_max, lead_min, lead_max, margin, method, direction, fixed, e, nu);
  in.opt.start_samples = start_samples;
  in.opt.mdot_samples = mdot_samples;
  in.opt.duration_samples = duration_samples;
  in.opt.eccentricity_bound = eccentricity_bound;
  in.opt.model = deviation_model(model);
  check_design_work(start_samples, mdot_min < mdot_max ? mdot_samples : 1, duration_samples);
  const cw::Result<cw::CamPlan<double>> res = run_interruptible([&](cw::Cancellation* cancel) {
    cw::CamOptions<double> opt = in.opt;
    opt.cancel = cancel;
    return cw::design_cam(in.enc, in.veh, opt);
  });
  return plan_dict(value_or_raise(res));
}

py::dict impulsive_cam(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                       double hbr, double n, double m0, double dry_mass, double ve, double pc_max,
                       double lead, double margin, py::handle method, double e, double nu,
                       double eccentricity_bound, py::handle model) {
  CamInputs in = cam_inputs(r, v, v_rot, cov, hbr, n, m0, dry_mass, 1.0, 1.0, ve, pc_max,
                            lead, lead, margin, method, py::str("free"),
                            Array(std::vector<py::ssize_t>{3}), e, nu);
  in.opt.eccentricity_bound = eccentricity_bound;
  in.opt.model = deviation_model(model);
  return impulse_dict(value_or_raise(cw::impulsive_cam(in.enc, in.veh, lead, in.opt)));
}

/// Pc and encounter-plane miss of N given burns (rows of start_before_tca, duration, mdot, u).
py::tuple evaluate_cam_burns(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                             double hbr, double n, double m0, double dry_mass, double ve,
                             double pc_max, double margin, py::handle method,
                             const Array& start_before_tca, const Array& duration,
                             const Array& mdot, const Array& u, double e, double nu,
                             double eccentricity_bound, py::handle model) {
  const py::ssize_t count = start_before_tca.size();
  if (duration.size() != count || mdot.size() != count || u.ndim() != 2 || u.shape(0) != count ||
      u.shape(1) != 3) {
    throw py::value_error("start_before_tca, duration, mdot, u: N, N, N and (N, 3) values");
  }
  CamInputs in = cam_inputs(r, v, v_rot, cov, hbr, n, m0, dry_mass, 1.0, 1.0, ve, pc_max,
                            margin + 1.0, margin + 1.0, margin, method, py::str("free"),
                            Array(std::vector<py::ssize_t>{3}), e, nu);
  in.opt.eccentricity_bound = eccentricity_bound;
  in.opt.model = deviation_model(model);
  Array pc(std::vector<py::ssize_t>{count});
  Array miss(std::vector<py::ssize_t>{count});
  const char* failure = nullptr;
  serial_for(count, [&](py::ssize_t b, py::ssize_t end) {
    for (py::ssize_t i = b; i < end && failure == nullptr; ++i) {
      const cw::Vec3<double> ui(u.data()[3 * i], u.data()[3 * i + 1], u.data()[3 * i + 2]);
      cw::CamOptions<double> opt = in.opt;
      opt.lead_min = opt.lead_max = start_before_tca.data()[i];
      const cw::Result<cw::CamImpulse<double>> ev = cw::evaluate_cam_burn(
          in.enc, in.veh, start_before_tca.data()[i], duration.data()[i], mdot.data()[i], ui, opt);
      if (!ev) {
        failure = ev.message;
        return 1;
      }
      pc.mutable_data()[i] = ev.value.pc_after;
      miss.mutable_data()[i] = ev.value.miss_after;
    }
    return 0;
  }, 64);
  if (failure != nullptr) throw py::value_error(failure);
  return py::make_tuple(pc, miss);
}

}  // namespace

void wrap_cam(py::module_& m) {
  py::enum_<cw::CamInfeasibility> e(m, "CamInfeasibility",
                                    "Why a collision-avoidance maneuver is infeasible (cw::CamInfeasibility).");
  for (const Spelling<cw::CamInfeasibility>& s : kCamInfeasibilityNames) e.value(s.member, s.value);
  e.def_property_readonly(
      "label", [](cw::CamInfeasibility v) { return label_of(v, kCamInfeasibilityNames); },
      "The string spelling.");
  py::enum_<cw::CamModel> model(m, "CamModel",
                                "The linear model of object 1's deviation under a CAM burn (cw::CamModel).");
  for (const Spelling<cw::CamModel>& s : kCamModelNames) model.value(s.member, s.value);
  model.def_property_readonly(
      "label", [](cw::CamModel v) { return label_of(v, kCamModelNames); },
      "The short spelling (\"CW\", \"YA\", \"SS\").");
  m.def("design_cam", &design_cam, py::arg("r"), py::arg("v"), py::arg("v_rot"), py::arg("cov"),
        py::arg("hbr"), py::arg("n"), py::arg("m0"), py::arg("dry_mass"), py::arg("mdot_min"),
        py::arg("mdot_max"), py::arg("ve"), py::arg("pc_max"), py::arg("lead_min"),
        py::arg("lead_max"), py::arg("margin"), py::arg("method"), py::arg("direction"),
        py::arg("fixed"), py::arg("start_samples") = 48, py::arg("mdot_samples") = 7,
        py::arg("duration_samples") = 24, py::arg("e") = 0.0, py::arg("nu") = 0.0,
        py::arg("eccentricity_bound") = 0.01, py::arg("model") = py::none(),
        "Least-propellant CAM (cw::design_cam): a dict of the plan's fields; model: None (CW or "
        "Yamanaka-Ankersen by the eccentricity) or a SchweighartSedwick.");
  m.def("impulsive_cam", &impulsive_cam, py::arg("r"), py::arg("v"), py::arg("v_rot"),
        py::arg("cov"), py::arg("hbr"), py::arg("n"), py::arg("m0"), py::arg("dry_mass"),
        py::arg("ve"), py::arg("pc_max"), py::arg("lead"), py::arg("margin"), py::arg("method"),
        py::arg("e") = 0.0, py::arg("nu") = 0.0, py::arg("eccentricity_bound") = 0.01,
        py::arg("model") = py::none(),
        "Impulsive limit of the CAM at `lead` s before TCA (cw::impulsive_cam): a dict.");
  m.def("evaluate_cam_burns", &evaluate_cam_burns, py::arg("r"), py::arg("v"), py::arg("v_rot"),
        py::arg("cov"), py::arg("hbr"), py::arg("n"), py::arg("m0"), py::arg("dry_mass"),
        py::arg("ve"), py::arg("pc_max"), py::arg("margin"), py::arg("method"),
        py::arg("start_before_tca"), py::arg("duration"), py::arg("mdot"), py::arg("u"),
        py::arg("e") = 0.0, py::arg("nu") = 0.0, py::arg("eccentricity_bound") = 0.01,
        py::arg("model") = py::none(),
        "(pc, miss) of N given burns (cw::evaluate_cam_burn), one pass in C++.");
}

}  // namespace cwpy
