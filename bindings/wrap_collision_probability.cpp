// cwpy._core bindings of cw/collision_probability.hpp: batched short-encounter Pc. The Python layer
// (python/cwpy/probability.py) broadcasts the inputs to flat (N, ...) arrays; every loop runs
// without the GIL and reports the first failing element's message after reacquiring it.
#include <string>

#include "common.hpp"
#include "cw/collision_probability.hpp"
#include "cw/pc_dilution.hpp"
#include "enums.hpp"

namespace cwpy {

namespace {


void require_rows(const Array& a, const char* name, py::ssize_t count, py::ssize_t rows,
                  py::ssize_t cols) {
  const bool matrix = cols > 0;
  if (a.ndim() != (matrix ? 3 : 2) || a.shape(0) != count || a.shape(1) != rows ||
      (matrix && a.shape(2) != cols)) {
    throw py::type_error(std::string(name) + ": expected an array of shape (N, " +
                         std::to_string(rows) + (matrix ? ", " + std::to_string(cols) : "") + ")");
  }
}

/// Runs pc(i) for i < count without the GIL; raises the first failure's message.
template <typename F>
Array run_batch(py::ssize_t count, const F& pc) {
  Array out(std::vector<py::ssize_t>{count});
  double* op = out.mutable_data();
  const char* failure = nullptr;
  serial_for(count, [&](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end && failure == nullptr; ++i) {
      const cw::Result<double> r = pc(i);
      if (!r.ok()) failure = r.message;
      op[i] = r.value;
    }
    return 0;
  }, 64);
  if (failure != nullptr) throw py::value_error(failure);
  return out;
}

Array pc_batch(const Array& r, const Array& v, const Array& cov, const Array& hbr, py::handle method) {
  require_shape(hbr, "hbr", 1, -1);
  const py::ssize_t count = hbr.shape(0);
  require_rows(r, "r", count, 3, 0);
  require_rows(v, "v", count, 3, 0);
  require_rows(cov, "cov", count, 3, 3);
  const cw::PcMethod m = parse_pc_method(method);
  const double *rp = r.data(), *vp = v.data(), *cp = cov.data(), *hp = hbr.data();
  return run_batch(count, [&](py::ssize_t i) {
    const cw::Mat3<double> c = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(cp + 9 * i);
    return cw::collision_probability<double>(Eigen::Map<const cw::Vec3<double>>(rp + 3 * i),
                                             Eigen::Map<const cw::Vec3<double>>(vp + 3 * i), c,
                                             hp[i], m);
  });
}

Array pc_2d_batch(const Array& miss, const Array& cov, const Array& hbr, py::handle method) {
  require_shape(hbr, "hbr", 1, -1);
  const py::ssize_t count = hbr.shape(0);
  require_rows(miss, "miss", count, 2, 0);
  require_rows(cov, "cov", count, 2, 2);
  const cw::PcMethod m = parse_pc_method(method);
  const double *mp = miss.data(), *cp = cov.data(), *hp = hbr.data();
  return run_batch(count, [&](py::ssize_t i) {
    const cw::Mat2<double> c = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(cp + 4 * i);
    return cw::collision_probability_2d<double>(Eigen::Map<const cw::Vec2<double>>(mp + 2 * i), c,
                                                hp[i], m);
  });
}

Array pc_cw_batch(const Array& x0, const Array& p0, double n, const Array& t_ca, const Array& hbr,
                  py::handle method) {
  require_shape(hbr, "hbr", 1, -1);
  const py::ssize_t count = hbr.shape(0);
  require_rows(x0, "x0", count, 6, 0);
  require_rows(p0, "P0", count, 6, 6);
  require_shape(t_ca, "t_ca", 1, -1);
  if (t_ca.shape(0) != count) throw py::type_error("t_ca: expected an array of shape (N,)");
  const cw::PcMethod m = parse_pc_method(method);
  const double *xp = x0.data(), *pp = p0.data(), *tp = t_ca.data(), *hp = hbr.data();
  return run_batch(count, [&](py::ssize_t i) {
    const cw::Mat6<double> p = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(pp + 36 * i);
    return cw::collision_probability_cw<double>(Eigen::Map<const cw::Vec6<double>>(xp + 6 * i), p, tp[i], cw::MeanMotion<double>(n), hp[i], m);
  });
}

cw::PcDilution<double> pc_dilution_one(const Array& r, const Array& v, const Array& cov, double hbr,
                                       py::handle method) {
  require_shape(r, "r", 1, 3);
  require_shape(v, "v", 1, 3);
  if (cov.ndim() != 2 || cov.shape(0) != 3 || cov.shape(1) != 3) {
    throw py::type_error("cov: expected an array of shape (3, 3)");
  }
  const cw::PcMethod m = parse_pc_method(method);
  const cw::Mat3<double> c = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(cov.data());
  cw::Result<cw::PcDilution<double>> out;
  {
    py::gil_scoped_release release;
    out = cw::pc_dilution<double>(Eigen::Map<const cw::Vec3<double>>(r.data()),
                                  Eigen::Map<const cw::Vec3<double>>(v.data()), c, hbr, m);
  }
  if (!out.ok()) throw py::value_error(out.message);
  return out.value;
}

}  // namespace

void wrap_collision_probability(py::module_& m) {
  m.def("collision_probability_batch", &pc_batch, py::arg("r"), py::arg("v"), py::arg("cov"),
        py::arg("hbr"), py::arg("method"));
  m.def("collision_probability_2d_batch", &pc_2d_batch, py::arg("miss"), py::arg("cov"),
        py::arg("hbr"), py::arg("method"));
  m.def("collision_probability_cw_batch", &pc_cw_batch, py::arg("x0"), py::arg("P0"), py::arg("n"),
        py::arg("t_ca"), py::arg("hbr"), py::arg("method"));
  // cw/pc_dilution.hpp: the maximum Pc over covariance scaling (Alfano's dilution)
  py::class_<cw::PcDilution<double>>(m, "PcDilution")
      .def_readonly("pc_max", &cw::PcDilution<double>::pc_max)
      .def_readonly("scale", &cw::PcDilution<double>::scale)
      .def_readonly("diluted", &cw::PcDilution<double>::diluted)
      .def("__repr__", [](const cw::PcDilution<double>& d) {
        return "PcDilution(pc_max=" + std::to_string(d.pc_max) + ", scale=" +
               std::to_string(d.scale) + ", diluted=" + (d.diluted ? "True" : "False") + ")";
      });
  m.def("pc_dilution", &pc_dilution_one, py::arg("r"), py::arg("v"), py::arg("cov"),
        py::arg("hbr"), py::arg("method"));
}

}  // namespace cwpy
