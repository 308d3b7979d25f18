// cwpy._core: the Schweighart-Sedwick J2 relative model (cw/schweighart_sedwick.hpp and
// cw/schweighart_sedwick_burns.hpp). The model is a bound class; every function takes it first and
// works on flat batches ((N,) times, (N, 6) states, (N, 3) vectors), threaded with the GIL released
// (batch_for); python/cwpy/schweighart_sedwick.py broadcasts the leading dimensions.
#include <string>

#include "common.hpp"
#include "propagate_rows.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/schweighart_sedwick_burns.hpp"

namespace cwpy {

namespace {

using Model = cw::SchweighartSedwick<double>;

/// The count of rows of a flat batch argument; every argument must have it.
py::ssize_t rows_of(const Array& a, const char* name, py::ssize_t ndim, py::ssize_t last) {
  require_shape(a, name, ndim, last);
  return a.shape(0);
}

void require_rows(py::ssize_t got, py::ssize_t want, const char* name) {
  if (got != want) throw py::value_error(std::string(name) + ": must have one row per time in t");
}

Array new_rows(py::ssize_t count, py::ssize_t width) {
  return Array(std::vector<py::ssize_t>{count, width});
}

Array ss_stm_batch(const Model& m, const Array& t) {
  const py::ssize_t count = rows_of(t, "t", 1, -1);
  require_finite(t, kTimeFinite);
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  batch_for(count, [=, &m](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i)
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) = cw::stm(tp[i], m);
    return 0;
  });
  return out;
}

/// (N, 6) states and (N,) times -> (N, 6) states under the model: the output path of
/// propagate_batch (propagate_rows.hpp), cw::propagate per state.
Array ss_propagate_batch(const Model& m, const Array& x0, const Array& t) {
  const py::ssize_t count = rows_of(t, "t", 1, -1);
  require_rows(rows_of(x0, "x0", 2, 6), count, "x0");
  require_finite(t, kTimeFinite);
  require_finite(x0, kStateFinite);
  auto kernel = [&m](const double* x, const double* tt, double* o, std::size_t rows, cw::simd::Stores) {
    for (std::size_t i = 0; i < rows; ++i)
      Eigen::Map<cw::Vec6<double>>(o + 6 * i) =
          cw::propagate(cw::Vec6<double>(Eigen::Map<const cw::Vec6<double>>(x + 6 * i)), tt[i], m);
    return all_finite(o, 6 * rows);
  };
  return propagate_rows(x0, t, count, std::nullopt, "x0, t, model", kernel);
}

Array ss_cross_track_batch(const Model& m, const Array& t, double di, double d_node, double u0) {
  const py::ssize_t count = rows_of(t, "t", 1, -1);
  require_finite(t, kTimeFinite);
  if (!std::isfinite(di) || !std::isfinite(d_node) || !std::isfinite(u0))
    throw py::value_error("di: di, d_node and u0 must be finite (rad)");
  Array out = new_rows(count, 2);
  const double* tp = t.data();
  double* op = out.mutable_data();
  batch_for(count, [=, &m](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i)
      Eigen::Map<cw::Vec2<double>>(op + 2 * i) = cw::ss_cross_track(tp[i], m, di, d_node, u0);
    return 0;
  });
  return out;
}

Array ss_constant_acceleration_batch(const Model& m, const Array& t, const Array& a) {
  const py::ssize_t count = rows_of(t, "t", 1, -1);
  require_rows(rows_of(a, "a", 2, 3), count, "a");
  require_finite(t, kTimeFinite);
  require_finite(a, "a: acceleration must be finite (km/s^2)");
  Array out = new_rows(count, 6);
  const double* tp = t.data();
  const double* ap = a.data();
  double* op = out.mutable_data();
  batch_for(count, [=, &m](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i)
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::constant_acceleration_particular(
          tp[i], m, cw::Vec3<double>(Eigen::Map<const cw::Vec3<double>>(ap + 3 * i)));
    return 0;
  });
  return out;
}

/// Shared checks of the mass-flow arcs: (N,) t, p1, p2, (N, 3) A, (N, 6) x0.
void check_arc(const Array& x0, const Array& t, const Array& p1, const char* n1, const Array& p2,
               const char* n2, const Array& a) {
  const py::ssize_t count = rows_of(t, "t", 1, -1);
  require_rows(rows_of(x0, "x0", 2, 6), count, "x0");
  require_rows(rows_of(p1, n1, 1, -1), count, n1);
  require_rows(rows_of(p2, n2, 1, -1), count, n2);
  require_rows(rows_of(a, "accel_dir_ve", 2, 3), count, "accel_dir_ve");
  require_finite(t, kTimeFinite);
  require_finite(x0, kStateFinite);
  require_finite(a, "accel_dir_ve: exhaust vector must be finite (km/s)");
}

Array ss_linear_mass_batch(const Model& m, const Array& x0, const Array& t, const Array& m0,
                           const Array& mdot, const Array& a) {
  check_arc(x0, t, m0, "m0", mdot, "mdot", a);
  const py::ssize_t count = t.shape(0);
  const double *tp = t.data(), *mp = m0.data(), *fp = mdot.data();
  for (py::ssize_t i = 0; i < count; ++i) {
    if (!(std::isfinite(mp[i]) && mp[i] > 0.0)) throw py::value_error("m0: mass must be finite and > 0 (kg)");
    if (!(std::isfinite(fp[i]) && fp[i] > 0.0)) throw py::value_error("mdot: mass flow must be finite and > 0 (kg/s)");
    if (!(tp[i] >= 0.0 && fp[i] * tp[i] < mp[i]))
      throw py::value_error("t: arc length must be >= 0 and end before the mass is exhausted (mdot t < m0)");
  }
  Array out = new_rows(count, 6);
  const double *xp = x0.data(), *ap = a.data();
  double* op = out.mutable_data();
  batch_for(count, [=, &m](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i)
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::linear_mass_propagate(
          cw::Vec6<double>(Eigen::Map<const cw::Vec6<double>>(xp + 6 * i)), tp[i], m, mp[i], fp[i],
          cw::Vec3<double>(Eigen::Map<const cw::Vec3<double>>(ap + 3 * i)));
    return 0;
  });
  return out;
}

Array ss_exponential_mass_batch(const Model& m, const Array& x0, const Array& t, const Array& chi,
                                const Array& gamma, const Array& a) {
  check_arc(x0, t, chi, "chi", gamma, "gamma", a);
  const py::ssize_t count = t.shape(0);
  const double *tp = t.data(), *cp = chi.data(), *gp = gamma.data();
  for (py::ssize_t i = 0; i < count; ++i) {
    if (!(std::isfinite(cp[i]) && cp[i] > 0.0)) throw py::value_error("chi: dry-mass ratio must be finite and > 0");
    if (!(std::isfinite(gp[i]) && gp[i] > 0.0)) throw py::value_error("gamma: decay rate must be finite and > 0 (1/s)");
    if (!(tp[i] >= 0.0)) throw py::value_error("t: arc length must be >= 0 (s)");
  }
  Array out = new_rows(count, 6);
  const double *xp = x0.data(), *ap = a.data();
  double* op = out.mutable_data();
  batch_for(count, [=, &m](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i)
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::exponential_mass_propagate(
          cw::Vec6<double>(Eigen::Map<const cw::Vec6<double>>(xp + 6 * i)), tp[i], m, cp[i], gp[i],
          cw::Vec3<double>(Eigen::Map<const cw::Vec3<double>>(ap + 3 * i)));
    return 0;
  });
  return out;
}

}  // namespace

void wrap_schweighart_sedwick(py::module_& m) {
  py::class_<Model>(m, "SchweighartSedwick",
                    "Schweighart-Sedwick J2 relative model of a circular reference orbit "
                    "(cw/schweighart_sedwick.hpp).")
      .def(py::init([](double radius, double inclination, double j2, double r_earth, double mu) {
             return value_or_raise(cw::make_schweighart_sedwick(radius, inclination, j2, r_earth, mu));
           }),
           py::arg("radius"), py::arg("inclination"), py::arg("j2") = cw::kJ2Earth,
           py::arg("r_earth") = cw::kEarthRadiusWgs84, py::arg("mu") = cw::kMuEarth)
      .def_readonly("radius", &Model::radius)
      .def_readonly("inclination", &Model::inclination)
      .def_readonly("j2_ratio", &Model::j2_ratio)
      .def_readonly("n", &Model::n)
      .def_readonly("s", &Model::s)
      .def_readonly("c", &Model::c)
      .def_readonly("in_plane_frequency", &Model::in_plane_frequency)
      .def_readonly("coupling", &Model::coupling)
      .def_readonly("radial_gain", &Model::radial_gain)
      .def_readonly("cross_track_frequency", &Model::cross_track_frequency)
      .def_readonly("nodal_rate", &Model::nodal_rate)
      .def_readonly("nodal_rate_per_inclination", &Model::nodal_rate_per_inclination)
      .def_readonly("inv_in_plane_frequency", &Model::inv_in_plane_frequency)
      .def_readonly("inv_cross_track_frequency", &Model::inv_cross_track_frequency)
      .def("__repr__", [](const Model& s) {
        return "SchweighartSedwick(radius=" + std::to_string(s.radius) +
               ", inclination=" + std::to_string(s.inclination) + ")";
      });
  m.attr("J2_EARTH") = cw::kJ2Earth;
  m.def("ss_stm_batch", &ss_stm_batch, py::arg("model"), py::arg("t"));
  m.def("ss_propagate_batch", &ss_propagate_batch, py::arg("model"), py::arg("x0"), py::arg("t"));
  m.def("ss_cross_track_batch", &ss_cross_track_batch, py::arg("model"), py::arg("t"), py::arg("di"),
        py::arg("d_node"), py::arg("u0"));
  m.def("ss_constant_acceleration_batch", &ss_constant_acceleration_batch, py::arg("model"), py::arg("t"),
        py::arg("a"));
  m.def("ss_linear_mass_batch", &ss_linear_mass_batch, py::arg("model"), py::arg("x0"), py::arg("t"),
        py::arg("m0"), py::arg("mdot"), py::arg("accel_dir_ve"));
  m.def("ss_exponential_mass_batch", &ss_exponential_mass_batch, py::arg("model"), py::arg("x0"),
        py::arg("t"), py::arg("chi"), py::arg("gamma"), py::arg("accel_dir_ve"));
}

}  // namespace cwpy
