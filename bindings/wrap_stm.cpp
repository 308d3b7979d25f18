#include "common.hpp"
#include "cw/orbit.hpp"
#include "cw/stm.hpp"

namespace cwpy {

namespace {

/// (N,) times -> (N, 6, 6) matrices.
Array stm_batch(double n, const Array& t) {
  raise_if(cw::check_mean_motion(n));
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = t.shape(0);
  require_finite(t, kTimeFinite);
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      // Eigen is column-major, numpy row-major: write the transpose's storage.
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) = cw::stm(n, tp[i]);
    }
  }
  return out;
}

/// (N, 6) states and (N,) times -> (N, 6) states.
Array propagate_batch(const Array& x0, const Array& t, double n) {
  raise_if(cw::check_mean_motion(n));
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
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      const cw::Vec6<double> x = Eigen::Map<const cw::Vec6<double>>(xp + 6 * i);
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::propagate(x, n, tp[i]);
    }
  }
  return out;
}

/// (6, 6) covariance, (N,) times -> (N, 6, 6).
Array covariance_batch(const Array& p0, const Array& t, double n) {
  raise_if(cw::check_mean_motion(n));
  const cw::Mat6<double> p = mat6(p0, "P0");
  if (!p.allFinite()) throw py::value_error("P0: covariance must be finite");
  if (!(p - p.transpose()).isZero(1e-12 * p.cwiseAbs().maxCoeff())) {
    throw py::value_error("P0: covariance must be symmetric");
  }
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = t.shape(0);
  require_finite(t, kTimeFinite);
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) =
          cw::propagate_covariance(p, n, tp[i]);
    }
  }
  return out;
}

}  // namespace

void wrap_stm(py::module_& m) {
  m.def("stm_batch", &stm_batch, py::arg("n"), py::arg("t"));
  m.def("propagate_batch", &propagate_batch, py::arg("x0"), py::arg("t"), py::arg("n"));
  m.def("propagate_covariance_batch", &covariance_batch, py::arg("P0"), py::arg("t"),
        py::arg("n"));
}

}  // namespace cwpy
