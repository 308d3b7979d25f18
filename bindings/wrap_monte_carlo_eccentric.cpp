// cwpy._core bindings of cw/monte_carlo_eccentric.hpp: the eccentric-chief (Yamanaka-Ankersen)
// Monte Carlo encounter as a bound class and the hit count of a block of samples (GIL released,
// Ctrl-C between blocks). The chunking, Dask and the interval live in
// python/cwpy/monte_carlo_eccentric.py.
#include <cstdint>

#include "common.hpp"
#include "cw/monte_carlo_eccentric.hpp"
#include "interrupt.hpp"

namespace cwpy {

namespace {

using Eccentric = cw::EccentricMonteCarloEncounter<double>;

Eccentric make_eccentric(const Array& x0, const Array& covariance, double t0, double t1, double n,
                         double e, double nu0, double hbr) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const cw::Mat6<double> p = mat6(covariance, "covariance");
  // Bounded (at most 4097 + 2^14 STM evaluations, ~20 ms): run with the GIL held.
  return value_or_raise(
      cw::eccentric_monte_carlo_encounter(x, p, t0, t1, cw::MeanMotion<double>(n), e, nu0, hbr));
}

std::uint64_t count_eccentric(const Eccentric& enc, std::uint64_t seed, std::uint64_t first,
                              std::uint64_t count, unsigned threads) {
  const cw::Result<cw::MonteCarloCount> r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::monte_carlo_count(enc, seed, first, count, threads, cancel);
  });
  return value_or_raise(r).hits;
}

}  // namespace

void wrap_monte_carlo_eccentric(py::module_& m) {
  py::class_<Eccentric>(m, "EccentricMonteCarloEncounter",
                        "A validated eccentric-chief Monte Carlo encounter "
                        "(cw/monte_carlo_eccentric.hpp): mean state, covariance factor, window, "
                        "chief (n, e, nu0), hard-body radius.")
      .def_property_readonly("window", [](const Eccentric& e) { return py::make_tuple(e.t0, e.t1); })
      .def_property_readonly("n", [](const Eccentric& e) { return e.n; })
      .def_property_readonly("e", [](const Eccentric& e) { return e.e; })
      .def_property_readonly("nu0", [](const Eccentric& e) { return e.nu0; })
      .def_property_readonly("hbr", [](const Eccentric& e) { return e.hbr; })
      .def_property_readonly("pieces", [](const Eccentric& e) { return e.phi.size(); });
  m.def("eccentric_monte_carlo_encounter", &make_eccentric, py::arg("x0"), py::arg("covariance"),
        py::arg("t0"), py::arg("t1"), py::arg("n"), py::arg("e"), py::arg("nu0"), py::arg("hbr"));
  m.def("eccentric_monte_carlo_count", &count_eccentric, py::arg("encounter"), py::arg("seed"),
        py::arg("first"), py::arg("count"), py::arg("threads") = 1u);
}

}  // namespace cwpy
