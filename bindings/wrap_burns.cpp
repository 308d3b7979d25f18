// Burn plans (cw/burn.hpp), rocket relations (cw/rocket.hpp) and, with SUNDIALS, the CVODE
// reference for burn plans and the nonlinear model (cw/reference_burn_plan.hpp).
//
// The three arc types and cw::BurnPlan are bound classes (LinearMassArc, ExponentialMassArc,
// ConstantAccelerationArc, BurnPlan). The cwpy burn objects (python/cwpy/burns.py) each hold their
// validated bound arc as `_arc`, so a call with burns converts them with a type check and a copy
// per arc (plan_from), without any Python-side array.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "burn_plan.hpp"
#include "common.hpp"
#include "cw/orbit.hpp"
#include "cw/rocket.hpp"
#include "enums.hpp"
#include "simd_dispatch.hpp"

#if CW_HAS_CVODE
#include "cw/reference_burn_plan.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

namespace {

using Linear = cw::LinearMassArc<double>;
using Exponential = cw::ExponentialMassArc<double>;
using Constant = cw::ConstantAccelerationArc<double>;
using Arc = cw::BurnArc<double>;
using Plan = cw::BurnPlan<double>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr const char* kNotABurn =
    "burns: expected LinearMassBurn, ExponentialMassBurn or ConstantAccelerationBurn objects";

Arc holder(const Linear& a) {
  Arc b;
  b.kind = cw::ArcKind::kLinearMass;
  b.linear = a;
  return b;
}
Arc holder(const Exponential& a) {
  Arc b;
  b.kind = cw::ArcKind::kExponentialMass;
  b.exponential = a;
  return b;
}
Arc holder(const Constant& a) {
  Arc b;
  b.kind = cw::ArcKind::kConstantAcceleration;
  b.constant = a;
  return b;
}

/// The Python object of one arc of a plan, as its own bound type.
py::object arc_object(const Arc& a) {
  switch (a.kind) {
    case cw::ArcKind::kLinearMass: return py::cast(a.linear);
    case cw::ArcKind::kExponentialMass: return py::cast(a.exponential);
    case cw::ArcKind::kConstantAcceleration: break;
  }
  return py::cast(a.constant);
}

/// The bound types of the arcs, looked up once (after wrap_burns registered them).
struct ArcTypes {
  PyTypeObject* linear;
  PyTypeObject* exponential;
  PyTypeObject* constant;
};
const ArcTypes& arc_types() {
  static const ArcTypes types{
      reinterpret_cast<PyTypeObject*>(py::type::of<Linear>().ptr()),
      reinterpret_cast<PyTypeObject*>(py::type::of<Exponential>().ptr()),
      reinterpret_cast<PyTypeObject*>(py::type::of<Constant>().ptr())};
  return types;
}

/// `o` as an arc if its type is exactly a bound arc type (a pointer compare, then the cast).
bool load_exact(py::handle o, Arc& out) {
  const ArcTypes& t = arc_types();
  PyTypeObject* const type = Py_TYPE(o.ptr());
  if (type == t.linear) {
    out = holder(o.cast<const Linear&>());
  } else if (type == t.exponential) {
    out = holder(o.cast<const Exponential&>());
  } else if (type == t.constant) {
    out = holder(o.cast<const Constant&>());
  } else {
    return false;
  }
  return true;
}

/// `o` as an arc if it is an instance of a bound arc type or of a subclass of one.
bool load_bound_arc(py::handle o, Arc& out) {
  if (load_exact(o, out)) return true;
  if (py::isinstance<Linear>(o)) {
    out = holder(o.cast<const Linear&>());
  } else if (py::isinstance<Exponential>(o)) {
    out = holder(o.cast<const Exponential&>());
  } else if (py::isinstance<Constant>(o)) {
    out = holder(o.cast<const Constant&>());
  } else {
    return false;
  }
  return true;
}

/// `item` as an arc: a bound arc, or an object holding one as `_arc` (the cwpy burns; their
/// exact type is checked first, the common case).
bool load_arc(py::handle item, Arc& out) {
  if (load_exact(item, out)) return true;
  static PyObject* const name = PyUnicode_InternFromString("_arc");
  PyObject* held = PyObject_GetAttr(item.ptr(), name);
  if (held == nullptr) {
    PyErr_Clear();
    return load_bound_arc(item, out);
  }
  return load_bound_arc(py::reinterpret_steal<py::object>(held), out);
}

/// Fills the empty `plan` from the Python argument (see plan_from).
void fill_plan(py::handle burns, Plan& plan) {
  if (burns.is_none()) return;
  if (py::isinstance<Plan>(burns)) {
    plan = burns.cast<const Plan&>();
    return;
  }
  Arc one;
  const bool sequence = PyList_Check(burns.ptr()) || PyTuple_Check(burns.ptr());
  if (!sequence && load_arc(burns, one)) {
    raise_if(plan.add(one));
    raise_if(plan.validate());
    return;
  }
  PyObject* it = PyObject_GetIter(burns.ptr());
  if (it == nullptr) {
    PyErr_Clear();
    throw py::type_error("burns: expected a burn or a sequence of burns");
  }
  // Arcs go straight into the plan; out of order ones are sorted afterwards. Every item is
  // type-checked before a capacity error is reported.
  const py::object iter = py::reinterpret_steal<py::object>(it);
  bool ordered = true;
  cw::Error full{};
  while (PyObject* next = PyIter_Next(iter.ptr())) {
    const py::object item = py::reinterpret_steal<py::object>(next);
    if (!load_arc(item, one)) throw py::type_error(kNotABurn);
    if (!plan.empty() && one.start() < plan[plan.size() - 1].start()) ordered = false;
    const cw::Error e = plan.add(one);
    if (!e.ok()) full = e;
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  raise_if(full);
  if (!ordered) {
    std::array<Arc, Plan::kCapacity> arcs;
    const std::size_t count = plan.size();
    std::copy(plan.begin(), plan.end(), arcs.begin());
    std::stable_sort(arcs.begin(), arcs.begin() + static_cast<std::ptrdiff_t>(count),
                     [](const Arc& x, const Arc& y) { return x.start() < y.start(); });
    plan.clear();
    for (std::size_t i = 0; i < count; ++i) raise_if(plan.add(arcs[i]));
  }
  raise_if(plan.validate());
}

}  // namespace

cw::BurnPlan<double> plan_from(py::handle burns) {
  Plan plan;
  fill_plan(burns, plan);
  return plan;
}

namespace {

std::string num(double v) { return std::string(py::repr(py::float_(v))); }

std::string vec(const cw::Vec3<double>& v) {
  return "[" + num(v(0)) + ", " + num(v(1)) + ", " + num(v(2)) + "]";
}

std::string thruster_label(cw::Thruster t) { return label_of(t, kThrusterNames); }

/// Members and queries shared by the three bound arc types.
template <typename A>
void bind_arc_common(py::class_<A>& c) {
  c.def_readwrite("start", &A::start, "Arc start, s (>= 0), on the plan's time axis.")
      .def_readwrite("duration", &A::duration, "Cut-off, s (>= 0).")
      .def_property(
          "thruster", [](const A& a) { return a.thruster; },
          [](A& a, py::handle on) { a.thruster = parse_thruster(on); },
          "Who thrusts (Thruster, or 'chief' / 'deputy').")
      .def("validate", [](const A& a) { raise_if(cw::validate_arc(holder(a))); },
           "Raises ValueError (the core's message) unless the arc is valid on its own.")
      .def("effective_duration", [](const A& a) { return holder(a).effective_duration(); },
           "Length actually flown, s (the cut-off, or the burnout if earlier).")
      .def("end", [](const A& a) { return holder(a).end(); }, "Effective end time, s.")
      .def("burns_out", [](const A& a) { return holder(a).burns_out(); },
           "True when the arc ends by reaching its dry mass before its cut-off.")
      .def("has_mass", [](const A& a) { return holder(a).has_mass(); },
           "True when the thrusting vehicle's absolute mass is known.")
      .def("mass_at", [](const A& a, double t) { return holder(a).mass_at(t); }, py::arg("t"),
           "Thrusting vehicle's mass (kg) at plan time t; NaN without a mass model.")
      .def("propellant", [](const A& a) { return holder(a).propellant(); },
           "Propellant expelled over the arc, kg.");
}

void bind_arcs(py::module_& m) {
  py::class_<Linear> linear(m, "LinearMassArc",
                            "cw::LinearMassArc: mass m0 - mdot s over the arc (km, s, kg, RSW).");
  linear
      .def(py::init([](double m0, double mdot, const Array& ve, py::handle thruster, double start,
                       double duration, double dry_mass) {
             Linear a;
             a.m0 = m0;
             a.mdot = mdot;
             a.ve = vec3(ve, "ve");
             a.thruster = parse_thruster(thruster);
             a.start = start;
             a.duration = duration;
             a.dry_mass = dry_mass;
             return a;
           }),
           py::arg("m0"), py::arg("mdot"), py::arg("ve"), py::arg("thruster"),
           py::arg("start") = 0.0, py::arg("duration") = kInf, py::arg("dry_mass") = 0.0)
      .def_readwrite("m0", &Linear::m0, "Total mass at the start, kg.")
      .def_readwrite("mdot", &Linear::mdot, "Propellant flow, kg/s (> 0).")
      .def_readwrite("dry_mass", &Linear::dry_mass, "Burnout mass, kg; 0 = no limit.")
      .def_property(
          "ve", [](const Linear& a) { return to_array(a.ve); },
          [](Linear& a, const Array& v) { a.ve = vec3(v, "ve"); }, "Exhaust velocity, km/s (RSW).")
      .def("__repr__", [](const Linear& a) {
        return "LinearMassArc(m0=" + num(a.m0) + ", mdot=" + num(a.mdot) + ", ve=" + vec(a.ve) +
               ", thruster='" + thruster_label(a.thruster) + "', start=" + num(a.start) +
               ", duration=" + num(a.duration) + ", dry_mass=" + num(a.dry_mass) + ")";
      });
  bind_arc_common(linear);

  py::class_<Exponential> expo(
      m, "ExponentialMassArc",
      "cw::ExponentialMassArc: mass m0 (chi + exp(-gamma s)) over the arc (km, s, kg, RSW).");
  expo.def(py::init([](double chi, double gamma, const Array& ve, py::handle thruster,
                       double start, double duration, double m0) {
             Exponential a;
             a.chi = chi;
             a.gamma = gamma;
             a.ve = vec3(ve, "ve");
             a.thruster = parse_thruster(thruster);
             a.start = start;
             a.duration = duration;
             a.m0 = m0;
             return a;
           }),
           py::arg("chi"), py::arg("gamma"), py::arg("ve"), py::arg("thruster"),
           py::arg("start") = 0.0, py::arg("duration") = kNaN, py::arg("m0") = 0.0)
      .def_readwrite("chi", &Exponential::chi, "Dry-to-propellant mass ratio.")
      .def_readwrite("gamma", &Exponential::gamma, "Mass decay rate, 1/s.")
      .def_readwrite("m0", &Exponential::m0, "Propellant mass at the start, kg; 0 = unspecified.")
      .def_property(
          "ve", [](const Exponential& a) { return to_array(a.ve); },
          [](Exponential& a, const Array& v) { a.ve = vec3(v, "ve"); },
          "Exhaust velocity, km/s (RSW).")
      .def("__repr__", [](const Exponential& a) {
        return "ExponentialMassArc(chi=" + num(a.chi) + ", gamma=" + num(a.gamma) +
               ", ve=" + vec(a.ve) + ", thruster='" + thruster_label(a.thruster) +
               "', start=" + num(a.start) + ", duration=" + num(a.duration) +
               ", m0=" + num(a.m0) + ")";
      });
  bind_arc_common(expo);

  py::class_<Constant> constant(
      m, "ConstantAccelerationArc",
      "cw::ConstantAccelerationArc: the thruster's own acceleration, fixed in RSW (km/s^2).");
  constant
      .def(py::init([](const Array& accel, py::handle thruster, double start, double duration) {
             Constant a;
             a.accel = vec3(accel, "accel");
             a.thruster = parse_thruster(thruster);
             a.start = start;
             a.duration = duration;
             return a;
           }),
           py::arg("accel"), py::arg("thruster"), py::arg("start") = 0.0,
           py::arg("duration") = kNaN)
      .def_property(
          "accel", [](const Constant& a) { return to_array(a.accel); },
          [](Constant& a, const Array& v) { a.accel = vec3(v, "accel"); },
          "Thrust acceleration of the thrusting vehicle, km/s^2 (RSW).")
      .def("__repr__", [](const Constant& a) {
        return "ConstantAccelerationArc(accel=" + vec(a.accel) + ", thruster='" +
               thruster_label(a.thruster) + "', start=" + num(a.start) +
               ", duration=" + num(a.duration) + ")";
      });
  bind_arc_common(constant);
}

/// Mass (kg) of one vehicle at (N,) plan times.
Array vehicle_mass(const Plan& plan, const Array& t, py::handle on) {
  require_shape(t, "t", 1, -1);
  const cw::Thruster who = parse_thruster(on);
  require_finite(t, kTimeFinite);
  Array out(std::vector<py::ssize_t>{t.shape(0)});
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    out.mutable_data()[i] = value_or_raise(cw::vehicle_mass(plan, who, t.data()[i]));
  }
  return out;
}

void bind_plan(py::module_& m) {
  py::class_<Plan>(m, "BurnPlan",
                   "cw::BurnPlan: validated arcs in order of start (at most `capacity`).")
      .def(py::init(&plan_from), py::arg("burns"),
           "From None, one arc or burn, or a sequence of them (any order); raises ValueError "
           "(the core's message) for an invalid plan.")
      .def("__len__", &Plan::size)
      .def("__getitem__", [](const Plan& p, py::ssize_t i) {
        const auto size = static_cast<py::ssize_t>(p.size());
        if (i < 0) i += size;
        if (i < 0 || i >= size) throw py::index_error("BurnPlan index out of range");
        return arc_object(p[static_cast<std::size_t>(i)]);
      })
      .def_property_readonly_static("capacity", [](py::handle) { return Plan::kCapacity; })
      .def("vehicle_mass", &vehicle_mass, py::arg("t"), py::arg("on"),
           "Mass (kg) of vehicle `on` at the (N,) plan times t.")
      .def("__repr__", [](const Plan& p) {
        std::string s = "BurnPlan([";
        for (std::size_t i = 0; i < p.size(); ++i) {
          s += (i ? ", " : "") + std::string(py::repr(arc_object(p[i])));
        }
        return s + "])";
      });
}

/// The arc of a plan that is one linear-mass arc from t = 0 (else null): the states with
/// 0 < t < its effective duration are linear_mass_propagate_batch's (cw::propagate's bits).
const cw::BurnArc<double>* single_linear_arc(const Plan& plan) {
  if (plan.size() != 1 || plan[0].kind != cw::ArcKind::kLinearMass || plan[0].start() != 0.0) return nullptr;
  return &plan[0];
}

/// States [begin, end) of propagate_burns_batch under a single linear arc from 0: blocks of 256
/// wholly inside the arc (finite input) go to the vectorized batch; false for a block that is not
/// (the caller's per-state loop then does it).
bool linear_arc_block(const cw::BurnArc<double>& arc, double n, const double* xp, const double* tp,
                      double* op, std::size_t begin, std::size_t end) {
  const double d = arc.effective_duration();
  for (std::size_t i = begin; i < end; ++i) {
    if (!(tp[i] > 0.0 && tp[i] < d)) return false;
    for (int c = 0; c < 6; ++c) {
      if (!std::isfinite(xp[6 * i + c])) return false;
    }
  }
  const double sgn = cw::thrust_sign<double>(arc.thruster());
  const double ad[3] = {sgn * arc.linear.ve(0), sgn * arc.linear.ve(1), sgn * arc.linear.ve(2)};
  cw::simd::linear_mass_propagate_batch(xp + 6 * begin, tp + begin, n, arc.linear.m0, arc.linear.mdot, ad,
                                        op + 6 * begin, end - begin);
  return true;
}

/// (N, 6) states at t = 0, (N,) plan times -> (N, 6), closed form; threaded above kParallelMin.
Array propagate_burns_batch(const Array& x0, const Array& t, double n, py::handle burns) {
  raise_if(cw::check_mean_motion(n));
  require_shape(x0, "x0", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  if (t.shape(0) != count) throw py::value_error("t: must have one time per state in x0");
  // Finiteness is checked per item inside the loop. A bad plan still reports a bad t or x0 first
  // (the order of the checks before the loop, and of the homogeneous propagate_batch).
  Plan plan;
  try {
    plan = plan_from(burns);
  } catch (...) {
    require_finite(t, kTimeFinite);
    require_finite(x0, kStateFinite);
    throw;
  }
  const bool coast = plan.empty();  // bit-identical to the homogeneous propagate_batch
  Array out({count, py::ssize_t(6)});
  const double* xp = x0.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  const cw::BurnArc<double>* linear = single_linear_arc(plan);
  const int flags = batch_for(count, [=, &plan](py::ssize_t begin, py::ssize_t end) {
    int bad = 0;
    for (py::ssize_t i = begin; i < end; ++i) {
      if (linear != nullptr && (i - begin) % 256 == 0) {  // a block of 256 states inside the arc
        const auto block_end = std::size_t(std::min<py::ssize_t>(end, i + 256));
        if (linear_arc_block(*linear, n, xp, tp, op, std::size_t(i), block_end)) {
          i = py::ssize_t(block_end) - 1;
          continue;
        }
      }
      const cw::Vec6<double> x = Eigen::Map<const cw::Vec6<double>>(xp + 6 * i);
      const bool ok_t = std::isfinite(tp[i]);
      const bool ok_x = x.allFinite();
      if (!(ok_t && ok_x)) {  // the plan walk assumes finite input: skip, the call raises
        bad |= (ok_t ? 0 : kBadTime) | (ok_x ? 0 : kBadState);
        continue;
      }
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) =
          coast ? cw::propagate(x, tp[i], cw::MeanMotion(n)) : cw::propagate(x, tp[i], cw::MeanMotion(n), plan);
      bad |= overflow_flag(op + 6 * i, 6);
    }
    return bad;
  });
  raise_batch_flags(flags, "x0, t, n, burns", "the propagated state");
  return out;
}

/// propagate_burns_batch under the Schweighart-Sedwick model (cw::propagate(x0, t, model, plan)).
Array ss_propagate_burns_batch(const Array& x0, const Array& t, const cw::SchweighartSedwick<double>& model,
                               py::handle burns) {
  raise_if(cw::check_model(model));
  require_shape(x0, "x0", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  if (t.shape(0) != count) throw py::value_error("t: must have one time per state in x0");
  require_finite(t, kTimeFinite);
  require_finite(x0, kStateFinite);
  const Plan plan = plan_from(burns);
  Array out({count, py::ssize_t(6)});
  const double* xp = x0.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=, &plan, &model](py::ssize_t begin, py::ssize_t end) {
    int bad = 0;
    for (py::ssize_t i = begin; i < end; ++i) {
      const cw::Vec6<double> x = Eigen::Map<const cw::Vec6<double>>(xp + 6 * i);
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::propagate(x, tp[i], model, plan);
      bad |= overflow_flag(op + 6 * i, 6);
    }
    return bad;
  });
  raise_batch_flags(flags, "x0, t, model, burns", "the propagated state");
  return out;
}

#if CW_HAS_CVODE
/// CVODE reference with a burn plan: (6,) state at t0, (N,) times -> ((N, 6) states, (N,) masses).
py::tuple integrate_burns(const Array& x0, const Array& times, double n, double t0,
                          py::handle burns, double rtol, double atol_position,
                          double atol_velocity, double atol_mass, py::handle method,
                          py::handle model, double radius, double mu) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  require_shape(times, "times", 1, -1);
  const Plan plan = plan_from(burns);
  cw::reference::Options opt =
      reference_options(rtol, atol_position, atol_velocity, atol_mass, method);
  opt.model = parse_enum(model, kCircularModelNames, "model", "model");
  opt.radius = radius;
  opt.mu = mu;
  const auto count = static_cast<std::size_t>(times.shape(0));
  check_integration_span(times, t0, n);
  Array out({static_cast<py::ssize_t>(count), py::ssize_t(6)});
  Array masses(std::vector<py::ssize_t>{static_cast<py::ssize_t>(count)});
  value_or_raise(integrate_interruptible(opt, [&](const cw::reference::Options& o) {
    return cw::reference::integrate_burns(x, t0, times.data(), count, n, plan, o,
                                          out.mutable_data(), masses.mutable_data());
  }));
  return py::make_tuple(out, masses);
}
#endif

}  // namespace

void wrap_burns(py::module_& m) {
  bind_arcs(m);
  bind_plan(m);
  m.def("propagate_burns_batch", &propagate_burns_batch, py::arg("x0"), py::arg("t"), py::arg("n"),
        py::arg("burns"));
  m.def("propagate_burns_batch", &ss_propagate_burns_batch, py::arg("x0"), py::arg("t"),
        py::arg("model"), py::arg("burns"));
  m.def("vehicle_mass_batch", [](py::handle burns, const Array& t, py::handle on) {
    return vehicle_mass(plan_from(burns), t, on);
  }, py::arg("burns"), py::arg("t"), py::arg("on"));
#if CW_HAS_CVODE
  m.def("integrate_burns", &integrate_burns, py::arg("x0"), py::arg("times"), py::arg("n"),
        py::arg("t0"), py::arg("burns"), py::arg("rtol"), py::arg("atol_position"),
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
