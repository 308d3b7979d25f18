#include "common.hpp"
#include "cw/sici.hpp"

namespace cwpy {

void wrap_sici(py::module_& m) {
  // Flat (N,) in, two (N,) out; the Python layer restores the shape.
  m.def(
      "sici_batch",
      [](const Array& x) {
        const py::ssize_t count = x.size();
        Array si(std::vector<py::ssize_t>{count}), ci(std::vector<py::ssize_t>{count});
        const double* xp = x.data();
        double* sp = si.mutable_data();
        double* cp = ci.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t i = 0; i < count; ++i) {
            const auto r = cw::sici(xp[i]);
            sp[i] = r.si;
            cp[i] = r.ci;
          }
        }
        return py::make_tuple(si, ci);
      },
      py::arg("x"));
}

}  // namespace cwpy
