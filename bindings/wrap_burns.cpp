// Burn plans (cw/burn.hpp), rocket relations (cw/rocket.hpp) and, with SUNDIALS, the CVODE
// reference for burn plans and the nonlinear model (cw/reference_burn_plan.hpp).
//
// A plan crosses the boundary as a (K, 12) float64 array, one row per arc (python/cwpy/burns.py
// builds it):  [kind, thruster, start, duration, m0, mdot, dry_mass, chi, gamma, v0, v1, v2]
// kind 0 = linear mass (v = ve), 1 = exponential mass (v = ve; m0 = the dissertation's m0),
// 2 = constant acceleration (v = accel); thruster 0 = chief, 1 = deputy; unused columns ignored.
#include <cmath>
#include <string>

#include "common.hpp"
#include "cw/burn.hpp"
#include "cw/orbit.hpp"
#include "cw/rocket.hpp"

#if CW_HAS_CVODE
#include "cw/reference_burn_plan.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

namespace {
constexpr py::ssize_t kRowWidth = 12;
}  // namespace

/// Also used by wrap_eccentric.cpp (the eccentric CVODE reference takes the same burn rows).
cw::BurnPlan<double> plan_from_rows(const Array& rows) {
  if (rows.ndim() != 2 || rows.shape(1) != kRowWidth) {
    throw py::type_error("burns: expected an array of shape (K, 12) (use cwpy burn objects)");
  }
  cw::BurnPlan<double> plan;
  const double* r = rows.data();
  for (py::ssize_t i = 0; i < rows.shape(0); ++i, r += kRowWidth) {
    const cw::Thruster who = r[1] == 0.0   ? cw::Thruster::kChief
                             : r[1] == 1.0 ? cw::Thruster::kDeputy
                                           : cw::detail::kThrusterUnset;
    const cw::Vec3<double> v(r[9], r[10], r[11]);
    cw::Error e;
    if (r[0] == 0.0) {
      cw::LinearMassArc<double> a;
      a.start = r[2];
      a.duration = r[3];
      a.m0 = r[4];
      a.mdot = r[5];
      a.dry_mass = r[6];
      a.ve = v;
      a.thruster = who;
      e = plan.add(a);
    } else if (r[0] == 1.0) {
      cw::ExponentialMassArc<double> a;
      a.start = r[2];
      a.duration = r[3];
      a.m0 = r[4];
      a.chi = r[7];
      a.gamma = r[8];
      a.ve = v;
      a.thruster = who;
      e = plan.add(a);
    } else if (r[0] == 2.0) {
      cw::ConstantAccelerationArc<double> a;
      a.start = r[2];
      a.duration = r[3];
      a.accel = v;
      a.thruster = who;
      e = plan.add(a);
    } else {
      throw py::value_error("burns: unknown arc kind");
    }
    raise_if(e);
  }
  raise_if(plan.validate());
  return plan;
}

namespace {

/// Validates a plan; returns per arc [effective duration, burns out (0/1), end mass (NaN if none)].
Array burn_plan_check(const Array& rows) {
  const cw::BurnPlan<double> plan = plan_from_rows(rows);
  Array out({static_cast<py::ssize_t>(plan.size()), py::ssize_t(3)});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const cw::BurnArc<double>& a = plan[i];
    o[3 * i] = a.effective_duration();
    o[3 * i + 1] = a.burns_out() ? 1.0 : 0.0;
    o[3 * i + 2] = a.has_mass() ? a.mass_at(a.end()) : std::nan("");
  }
  return out;
}

/// (N, 6) states at t = 0, (N,) plan times -> (N, 6), closed form; threaded above kParallelMin.
Array propagate_burns_batch(const Array& x0, const Array& t, double n, const Array& rows) {
  raise_if(cw::check_mean_motion(n));
  require_shape(x0, "x0", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  if (t.shape(0) != count) throw py::value_error("t: must have one time per state in x0");
  // Finiteness is checked per item inside the loop. A bad plan still reports a bad t or x0 first
  // (the order of the checks before the loop, and of the homogeneous propagate_batch).
  cw::BurnPlan<double> plan;
  try {
    plan = plan_from_rows(rows);
  } catch (...) {
    require_finite(t, kTimeFinite);
    require_finite(x0, kStateFinite);
    throw;
  }
  Array out({count, py::ssize_t(6)});
  const double* xp = x0.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  int flags = 0;
  {
    py::gil_scoped_release release;
    flags = parallel_for(count, [=, &plan](py::ssize_t begin, py::ssize_t end) {
      int bad = 0;
      for (py::ssize_t i = begin; i < end; ++i) {
        const cw::Vec6<double> x = Eigen::Map<const cw::Vec6<double>>(xp + 6 * i);
        const bool ok_t = std::isfinite(tp[i]);
        const bool ok_x = x.allFinite();
        if (!(ok_t && ok_x)) {  // the plan walk assumes finite input: skip, the call raises
          bad |= (ok_t ? 0 : kBadTime) | (ok_x ? 0 : kBadState);
          continue;
        }
        Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::propagate(x, tp[i], cw::MeanMotion(n), plan);
      }
      return bad;
    });
  }
  raise_batch_flags(flags);
  return out;
}

/// Mass (kg) of one vehicle (0 chief, 1 deputy) at (N,) plan times.
Array vehicle_mass_batch(const Array& rows, const Array& t, int who) {
  const cw::BurnPlan<double> plan = plan_from_rows(rows);
  require_shape(t, "t", 1, -1);
  const cw::Thruster th = who == 1 ? cw::Thruster::kDeputy : cw::Thruster::kChief;
  require_finite(t, kTimeFinite);
  Array out(std::vector<py::ssize_t>{t.shape(0)});
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    out.mutable_data()[i] = value_or_raise(cw::vehicle_mass(plan, th, t.data()[i]));
  }
  return out;
}

#if CW_HAS_CVODE
cw::reference::Model parse_model(const std::string& name) {
  if (name == "cw") return cw::reference::Model::kClohessyWiltshire;
  if (name == "nonlinear") return cw::reference::Model::kNonlinear;
  throw py::value_error("model: unknown model '" + name + "' (expected 'cw' or 'nonlinear')");
}

/// CVODE reference with a burn plan: (6,) state at t0, (N,) times -> ((N, 6) states, (N,) masses).
py::tuple integrate_burns(const Array& x0, const Array& times, double n, double t0,
                          const Array& rows, double rtol, double atol_position,
                          double atol_velocity, double atol_mass, const std::string& method,
                          const std::string& model, double radius, double mu) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  require_shape(times, "times", 1, -1);
  const cw::BurnPlan<double> plan = plan_from_rows(rows);
  cw::reference::Options opt =
      reference_options(rtol, atol_position, atol_velocity, atol_mass, method);
  opt.model = parse_model(model);
  opt.radius = radius;
  opt.mu = mu;
  const auto count = static_cast<std::size_t>(times.shape(0));
  Array out({static_cast<py::ssize_t>(count), py::ssize_t(6)});
  Array masses(std::vector<py::ssize_t>{static_cast<py::ssize_t>(count)});
  cw::Result<cw::reference::Stats> r;
  {
    py::gil_scoped_release release;
    r = cw::reference::integrate_burns(x, t0, times.data(), count, n, plan, opt,
                                       out.mutable_data(), masses.mutable_data());
  }
  value_or_raise(r);
  return py::make_tuple(out, masses);
}
#endif

}  // namespace

void wrap_burns(py::module_& m) {
  m.def("burn_plan_check", &burn_plan_check, py::arg("rows"));
  m.def("propagate_burns_batch", &propagate_burns_batch, py::arg("x0"), py::arg("t"), py::arg("n"),
        py::arg("rows"));
  m.def("vehicle_mass_batch", &vehicle_mass_batch, py::arg("rows"), py::arg("t"), py::arg("who"));
#if CW_HAS_CVODE
  m.def("integrate_burns", &integrate_burns, py::arg("x0"), py::arg("times"), py::arg("n"),
        py::arg("t0"), py::arg("rows"), py::arg("rtol"), py::arg("atol_position"),
        py::arg("atol_velocity"), py::arg("atol_mass"), py::arg("method"), py::arg("model"),
        py::arg("R"), py::arg("mu"));
#endif
  m.def("rocket_delta_v", [](double ve, double m0, double m1) {
    return value_or_raise(cw::delta_v(ve, m0, m1));
  }, py::arg("ve"), py::arg("m0"), py::arg("m1"));
  m.def("rocket_exhaust_velocity_from_isp", [](double isp, double g0) {
    return value_or_raise(cw::exhaust_velocity_from_isp(isp, g0));
  }, py::arg("isp"), py::arg("g0"));
  m.def("rocket_isp_from_exhaust_velocity", [](double ve, double g0) {
    return value_or_raise(cw::isp_from_exhaust_velocity(ve, g0));
  }, py::arg("ve"), py::arg("g0"));
  m.def("rocket_thrust", [](double mdot, double ve) { return value_or_raise(cw::thrust(mdot, ve)); },
        py::arg("mdot"), py::arg("ve"));
  m.def("rocket_time_to_depletion", [](double m0, double dry, double mdot) {
    return value_or_raise(cw::time_to_depletion(m0, dry, mdot));
  }, py::arg("m0"), py::arg("dry_mass"), py::arg("mdot"));
  m.def("rocket_propellant_used", [](double m0, double dry, double mdot, double duration) {
    return value_or_raise(cw::propellant_used(m0, dry, mdot, duration));
  }, py::arg("m0"), py::arg("dry_mass"), py::arg("mdot"), py::arg("duration"));
  m.def("rocket_check_log_existence", [](double M0, double mdot, double t) {
    raise_if(cw::check_log_existence(M0, mdot, t));
  }, py::arg("M0"), py::arg("mdot"), py::arg("t"));
}

}  // namespace cwpy
