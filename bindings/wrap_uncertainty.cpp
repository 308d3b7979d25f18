#include <cmath>

#include "common.hpp"
#include "cw/orbit.hpp"
#include "cw/uncertainty.hpp"

namespace cwpy {

void wrap_uncertainty(py::module_& m) {
  m.def(
      "worst_case_deviation",
      [](double t, double n, const Array& dr, const Array& dv) {
        raise_if(cw::check_mean_motion(n));
        raise_if(cw::check_time(t));
        const cw::Vec3<double> r = vec3(dr, "dr"), v = vec3(dv, "dv");
        if (!(r.allFinite() && (r.array() >= 0).all())) {
          throw py::value_error("dr: position error bounds must be finite and >= 0 (km)");
        }
        if (!(v.allFinite() && (v.array() >= 0).all())) {
          throw py::value_error("dv: velocity error bounds must be finite and >= 0 (km/s)");
        }
        const cw::Vec6<double> d = cw::worst_case_deviation(t, n, r, v);
        Array out(std::vector<py::ssize_t>{6});
        for (int i = 0; i < 6; ++i) out.mutable_data()[i] = d(i);
        return out;
      },
      py::arg("t"), py::arg("n"), py::arg("dr"), py::arg("dv"));
}

}  // namespace cwpy
