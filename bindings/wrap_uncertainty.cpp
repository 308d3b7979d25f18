#include <cmath>

#include "common.hpp"
#include "cw/orbit.hpp"
#include "cw/uncertainty.hpp"

namespace cwpy {

namespace {

/// Raises the documented ValueError unless every row of the (N, 3) bounds is finite and >= 0.
void require_bounds(const Array& a, const char* rule) {
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!(std::isfinite(p[i]) && p[i] >= 0)) throw py::value_error(rule);
  }
}

/// (N, 3) position and velocity error bounds, (N,) times -> (N, 6) worst-case deviations.
Array worst_case_deviation_batch(const Array& dr, const Array& dv, const Array& t, double n) {
  raise_if(cw::check_mean_motion(n));
  require_shape(dr, "dr", 2, 3);
  require_shape(dv, "dv", 2, 3);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = t.shape(0);
  if (dr.shape(0) != count) throw py::value_error("dr: must have one bound per time in t");
  if (dv.shape(0) != count) throw py::value_error("dv: must have one bound per time in t");
  require_finite(t, kTimeFinite);
  require_bounds(dr, "dr: position error bounds must be finite and >= 0 (km)");
  require_bounds(dv, "dv: velocity error bounds must be finite and >= 0 (km/s)");
  Array out({count, py::ssize_t(6)});
  const double* rp = dr.data();
  const double* vp = dv.data();
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) {
      Eigen::Map<cw::Vec6<double>>(op + 6 * i) = cw::worst_case_deviation<double>(
          Eigen::Map<const cw::Vec3<double>>(rp + 3 * i), Eigen::Map<const cw::Vec3<double>>(vp + 3 * i),
          tp[i], cw::MeanMotion<double>(n));
    }
    return overflow_flag(op + 6 * begin, std::size_t(6 * (end - begin)));
  });
  raise_batch_flags(flags, "dr, dv, t, n", "the worst-case deviation");
  return out;
}

}  // namespace

void wrap_uncertainty(py::module_& m) {
  m.def("worst_case_deviation_batch", &worst_case_deviation_batch, py::arg("dr"), py::arg("dv"),
        py::arg("t"), py::arg("n"));
}

}  // namespace cwpy
