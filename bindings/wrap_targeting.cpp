#include <string>

#include "common.hpp"
#include "cw/targeting.hpp"

namespace cwpy {

namespace {

/// (N, 3) positions, (N,) collision times -> (N, 3) velocities. The first failure raises, naming
/// the offending row.
Array collision_velocity_batch(const Array& r0, const Array& tc, double n) {
  require_shape(r0, "r0", 2, 3);
  require_shape(tc, "tc", 1, -1);
  const py::ssize_t count = r0.shape(0);
  if (tc.shape(0) != count) throw py::value_error("tc: must have one time per position in r0");
  Array out({count, py::ssize_t(3)});
  const double* rp = r0.data();
  const double* tp = tc.data();
  double* op = out.mutable_data();
  py::ssize_t failed = -1;
  const char* why = "";
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      const auto v = cw::collision_velocity<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                                    tp[i], n);
      if (!v.ok()) {
        failed = i;
        why = v.message;
        break;
      }
      Eigen::Map<cw::Vec3<double>>(op + 3 * i) = v.value;
    }
  }
  if (failed >= 0) {
    throw py::value_error(count == 1 ? std::string(why)
                                     : std::string(why) + " [at index " + std::to_string(failed) + "]");
  }
  return out;
}

/// (N, 3) positions, (N,) collision times -> ((N, 3) velocities, (N,) rcond of each solve,
/// cw::targeting_solve). The first failure raises, naming the offending row.
py::tuple collision_solve_batch(const Array& r0, const Array& tc, double n) {
  require_shape(r0, "r0", 2, 3);
  require_shape(tc, "tc", 1, -1);
  const py::ssize_t count = r0.shape(0);
  if (tc.shape(0) != count) throw py::value_error("tc: must have one time per position in r0");
  Array out({count, py::ssize_t(3)});
  Array rcond(std::vector<py::ssize_t>{count});
  const double* rp = r0.data();
  const double* tp = tc.data();
  double* op = out.mutable_data();
  double* cp = rcond.mutable_data();
  py::ssize_t failed = -1;
  const char* why = "";
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      const auto s = cw::targeting_solve<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                                 cw::Vec3<double>::Zero(), tp[i], n);
      if (!s.ok()) {
        failed = i;
        why = s.message;
        break;
      }
      Eigen::Map<cw::Vec3<double>>(op + 3 * i) = s.value.v;
      cp[i] = s.value.rcond;
    }
  }
  if (failed >= 0) {
    throw py::value_error(count == 1 ? std::string(why)
                                     : std::string(why) + " [at index " + std::to_string(failed) + "]");
  }
  return py::make_tuple(out, rcond);
}

py::tuple rendezvous(const Array& x0, const Array& target, double t, double n, bool radial_impulse,
                     bool out_of_plane) {
  const auto dv = value_or_raise(cw::rendezvous<double>(vec6(x0, "x0"), vec6(target, "target"), t,
                                                        n, radial_impulse, out_of_plane));
  return py::make_tuple(to_array(dv.depart), to_array(dv.arrive));
}

py::tuple null_out_of_plane(double z0, double vz0, double n) {
  const auto r = value_or_raise(cw::null_out_of_plane(z0, vz0, n));
  return py::make_tuple(r.t, r.dvz);
}

Array targeting_velocity(const Array& r0, const Array& rf, double t, double n) {
  return to_array(
      value_or_raise(cw::targeting_velocity<double>(vec3(r0, "r0"), vec3(rf, "rf"), t, n)));
}

}  // namespace

void wrap_targeting(py::module_& m) {
  m.def("collision_velocity_batch", &collision_velocity_batch, py::arg("r0"), py::arg("tc"),
        py::arg("n"));
  m.def("collision_solve_batch", &collision_solve_batch, py::arg("r0"), py::arg("tc"),
        py::arg("n"), "(velocities (N, 3), rcond (N,)): collision velocities and the conditioning "
        "of each targeting solve (cw::targeting_solve).");
  m.attr("ILL_CONDITIONED_RCOND") = cw::kIllConditionedRcond<double>;
  m.def("targeting_velocity", &targeting_velocity, py::arg("r0"), py::arg("rf"), py::arg("t"),
        py::arg("n"));
  m.def("rendezvous", &rendezvous, py::arg("x0"), py::arg("target"), py::arg("t"), py::arg("n"),
        py::arg("radial_impulse"), py::arg("out_of_plane"));
  m.def("null_out_of_plane", &null_out_of_plane, py::arg("z0"), py::arg("vz0"), py::arg("n"));
}

}  // namespace cwpy
