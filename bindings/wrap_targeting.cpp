#include <string>

#include "common.hpp"
#include "cw/targeting.hpp"

namespace cwpy {

namespace {

/// Runs `solve(i)` (a cw::Result) for every row with the GIL released (serial_for: Ctrl-C
/// stops it), stopping at the first
/// failure; raises its message, naming the row when there is more than one ("[at index i]"), so a
/// one-row batch raises exactly what the scalar call would.
template <typename Solve>
void for_each_row(py::ssize_t count, const Solve& solve) {
  py::ssize_t failed = -1;
  const char* why = "";
  serial_for(count, [&](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end && failed < 0; ++i) {
      const char* message = solve(i);
      if (message != nullptr) {
        failed = i;
        why = message;
      }
    }
    return 0;
  });
  if (failed >= 0) {
    throw py::value_error(count == 1 ? std::string(why)
                                     : std::string(why) + " [at index " + std::to_string(failed) + "]");
  }
}

void require_rows(const Array& a, const char* name, py::ssize_t count, const char* rule) {
  if (a.shape(0) != count) throw py::value_error(std::string(name) + ": " + rule);
}

/// (N, 3) positions, (N,) collision times -> (N, 3) velocities.
Array collision_velocity_batch(const Array& r0, const Array& tc, double n) {
  require_shape(r0, "r0", 2, 3);
  require_shape(tc, "tc", 1, -1);
  const py::ssize_t count = r0.shape(0);
  require_rows(tc, "tc", count, "must have one time per position in r0");
  Array out({count, py::ssize_t(3)});
  const double* rp = r0.data();
  const double* tp = tc.data();
  double* op = out.mutable_data();
  for_each_row(count, [=](py::ssize_t i) -> const char* {
    const auto v = cw::collision_velocity<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                                  tp[i], cw::MeanMotion<double>(n));
    if (!v.ok()) return v.message;
    Eigen::Map<cw::Vec3<double>>(op + 3 * i) = v.value;
    return nullptr;
  });
  return out;
}

/// (N, 3) positions, (N,) collision times -> ((N, 3) velocities, (N,) rcond of each solve,
/// cw::targeting_solve).
py::tuple collision_solve_batch(const Array& r0, const Array& tc, double n) {
  require_shape(r0, "r0", 2, 3);
  require_shape(tc, "tc", 1, -1);
  const py::ssize_t count = r0.shape(0);
  require_rows(tc, "tc", count, "must have one time per position in r0");
  Array out({count, py::ssize_t(3)});
  Array rcond(std::vector<py::ssize_t>{count});
  const double* rp = r0.data();
  const double* tp = tc.data();
  double* op = out.mutable_data();
  double* cp = rcond.mutable_data();
  for_each_row(count, [=](py::ssize_t i) -> const char* {
    const auto s = cw::targeting_solve<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                               cw::Vec3<double>::Zero(), tp[i],
                                               cw::MeanMotion<double>(n));
    if (!s.ok()) return s.message;
    Eigen::Map<cw::Vec3<double>>(op + 3 * i) = s.value.v;
    cp[i] = s.value.rcond;
    return nullptr;
  });
  return py::make_tuple(out, rcond);
}

/// (N, 3) start and target positions, (N,) transfer times -> (N, 3) velocities.
Array targeting_velocity_batch(const Array& r0, const Array& rf, const Array& t, double n) {
  require_shape(r0, "r0", 2, 3);
  require_shape(rf, "rf", 2, 3);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = r0.shape(0);
  require_rows(rf, "rf", count, "must have one target per position in r0");
  require_rows(t, "t", count, "must have one time per position in r0");
  Array out({count, py::ssize_t(3)});
  const double* rp = r0.data();
  const double* fp = rf.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  for_each_row(count, [=](py::ssize_t i) -> const char* {
    const auto v = cw::targeting_velocity<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                                  Eigen::Map<const cw::Vec3<double>>(fp + 3 * i),
                                                  tp[i], cw::MeanMotion<double>(n));
    if (!v.ok()) return v.message;
    Eigen::Map<cw::Vec3<double>>(op + 3 * i) = v.value;
    return nullptr;
  });
  return out;
}

/// (N, 6) states, (N, 6) targets, (N,) transfer times -> ((N, 3), (N, 3)) impulses.
py::tuple rendezvous_batch(const Array& x0, const Array& target, const Array& t, double n,
                           bool radial_impulse, bool out_of_plane) {
  require_shape(x0, "x0", 2, 6);
  require_shape(target, "target", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  require_rows(target, "target", count, "must have one target state per state in x0");
  require_rows(t, "t", count, "must have one time per state in x0");
  Array depart({count, py::ssize_t(3)});
  Array arrive({count, py::ssize_t(3)});
  const double* xp = x0.data();
  const double* gp = target.data();
  const double* tp = t.data();
  double* dp = depart.mutable_data();
  double* ap = arrive.mutable_data();
  for_each_row(count, [=](py::ssize_t i) -> const char* {
    const auto dv = cw::rendezvous<double>(Eigen::Map<const cw::Vec6<double>>(xp + 6 * i),
                                           Eigen::Map<const cw::Vec6<double>>(gp + 6 * i), tp[i],
                                           cw::MeanMotion<double>(n), radial_impulse, out_of_plane);
    if (!dv.ok()) return dv.message;
    Eigen::Map<cw::Vec3<double>>(dp + 3 * i) = dv.value.depart;
    Eigen::Map<cw::Vec3<double>>(ap + 3 * i) = dv.value.arrive;
    return nullptr;
  });
  return py::make_tuple(depart, arrive);
}

py::tuple null_out_of_plane(double z0, double vz0, double n) {
  const auto r = value_or_raise(cw::null_out_of_plane(z0, vz0, cw::MeanMotion<double>(n)));
  finite_or_raise(r.t, "z0, vz0, n", "the crossing time");
  finite_or_raise(r.dvz, "z0, vz0, n", "the impulse");
  return py::make_tuple(r.t, r.dvz);
}

cw::RadialFreeTransfer<double> radial_free_transfer_time(const Array& r0, double v0x,
                                                          const Array& rf, double t_min,
                                                          double t_max, double n) {
  return value_or_raise(cw::radial_free_transfer_time<double>(
      vec3(r0, "r0"), v0x, vec3(rf, "rf"), t_min, t_max, cw::MeanMotion<double>(n)));
}

}  // namespace

void wrap_targeting(py::module_& m) {
  py::class_<cw::RadialFreeTransfer<double>>(
      m, "RadialFreeTransfer",
      "Transfer with no radial impulse (homework eq. (16)): time t (s) and the required in-plane "
      "velocity v = (vx, vy) at departure (km/s, RSW).")
      .def_property_readonly("t", [](const cw::RadialFreeTransfer<double>& r) { return r.t; })
      .def_property_readonly("v", [](const cw::RadialFreeTransfer<double>& r) {
        return py::make_tuple(r.v(0), r.v(1));
      });
  m.def("radial_free_transfer_time", &radial_free_transfer_time, py::arg("r0"), py::arg("v0x"),
        py::arg("rf"), py::arg("t_min"), py::arg("t_max"), py::arg("n"));
  m.def("collision_velocity_batch", &collision_velocity_batch, py::arg("r0"), py::arg("tc"),
        py::arg("n"));
  m.def("collision_solve_batch", &collision_solve_batch, py::arg("r0"), py::arg("tc"),
        py::arg("n"), "(velocities (N, 3), rcond (N,)): collision velocities and the conditioning "
        "of each targeting solve (cw::targeting_solve).");
  m.attr("ILL_CONDITIONED_RCOND") = cw::kIllConditionedRcond<double>;
  m.def("targeting_velocity_batch", &targeting_velocity_batch, py::arg("r0"), py::arg("rf"),
        py::arg("t"), py::arg("n"));
  m.def("rendezvous_batch", &rendezvous_batch, py::arg("x0"), py::arg("target"), py::arg("t"),
        py::arg("n"), py::arg("radial_impulse"), py::arg("out_of_plane"));
  m.def("null_out_of_plane", &null_out_of_plane, py::arg("z0"), py::arg("vz0"), py::arg("n"));
}

}  // namespace cwpy
