// The CAM lead-time trade (cw/cam_trade.hpp): one least-propellant design per lead time, the loop
// in C++ with the GIL released and Ctrl-C honoured (interrupt.hpp).
#include <string>
#include <vector>

#include "cam_common.hpp"
#include "common.hpp"
#include "cw/cam_trade.hpp"
#include "interrupt.hpp"

namespace cwpy {

namespace {

py::list cam_trade(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                   double hbr, double n, double m0, double dry_mass, double mdot_min,
                   double mdot_max, double ve, double pc_max, const Array& lead_times,
                   double margin, py::handle method, py::handle direction, const Array& fixed,
                   int start_samples, int mdot_samples, int duration_samples, double e, double nu,
                   double eccentricity_bound, py::handle model) {
  require_shape(lead_times, "lead_times", 1, -1);
  const double first = lead_times.size() > 0 ? lead_times.data()[0] : margin + 1.0;
  CamInputs in = cam_inputs(r, v, v_rot, cov, hbr, n, m0, dry_mass, mdot_min, mdot_max, ve,
                            pc_max, first, first, margin, method, direction, fixed, e, nu);
  in.opt.start_samples = start_samples;
  in.opt.mdot_samples = mdot_samples;
  in.opt.duration_samples = duration_samples;
  in.opt.eccentricity_bound = eccentricity_bound;
  if (!model.is_none()) in.opt.model = model.cast<cw::SchweighartSedwick<double>>();
  check_design_work(start_samples, mdot_min < mdot_max ? mdot_samples : 1, duration_samples);
  const std::size_t count = std::size_t(lead_times.size());
  check_output_size("lead_times: " + std::to_string(count) + " designs", double(count),
                    double(sizeof(cw::CamPlan<double>)));
  std::vector<cw::CamPlan<double>> plans(count);
  const cw::Error err = run_interruptible([&](cw::Cancellation* cancel) {
    cw::CamOptions<double> opt = in.opt;
    opt.cancel = cancel;
    return cw::cam_trade(in.enc, in.veh, lead_times.data(), count, plans.data(), opt);
  });
  raise_if(err);
  py::list out;
  for (const cw::CamPlan<double>& p : plans) out.append(plan_dict(p));
  return out;
}

}  // namespace

void wrap_cam_trade(py::module_& m) {
  m.def("cam_trade", &cam_trade, py::arg("r"), py::arg("v"), py::arg("v_rot"), py::arg("cov"),
        py::arg("hbr"), py::arg("n"), py::arg("m0"), py::arg("dry_mass"), py::arg("mdot_min"),
        py::arg("mdot_max"), py::arg("ve"), py::arg("pc_max"), py::arg("lead_times"),
        py::arg("margin"), py::arg("method"), py::arg("direction"), py::arg("fixed"),
        py::arg("start_samples") = 48, py::arg("mdot_samples") = 7,
        py::arg("duration_samples") = 24, py::arg("e") = 0.0, py::arg("nu") = 0.0,
        py::arg("eccentricity_bound") = 0.01, py::arg("model") = py::none(),
        "Least-propellant CAM for a burn starting at each lead time (cw::cam_trade): a list of "
        "plan dicts, as design_cam's.");
}

}  // namespace cwpy
