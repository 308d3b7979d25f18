#include "common.hpp"
#include "cw/sici.hpp"
#include "simd_dispatch.hpp"

namespace cwpy {

void wrap_sici(py::module_& m) {
  // Flat (N,) in, two (N,) out; the Python layer restores the shape. Each thread's chunk goes to
  // the vectorized kernel in one call (no per-element work here).
  m.def(
      "sici_batch",
      [](const Array& x) {
        const py::ssize_t count = x.size();
        Array si(std::vector<py::ssize_t>{count}), ci(std::vector<py::ssize_t>{count});
        const double* xp = x.data();
        double* sp = si.mutable_data();
        double* cp = ci.mutable_data();
        batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
          cw::simd::sici_batch(xp + begin, sp + begin, cp + begin, std::size_t(end - begin));
          return 0;
        });
        return py::make_tuple(si, ci);
      },
      py::arg("x"));
}

}  // namespace cwpy
