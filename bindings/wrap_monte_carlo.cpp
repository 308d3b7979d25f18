// cwpy._core bindings of cw/monte_carlo.hpp and cw/binomial_interval.hpp: the Monte Carlo
// encounter (CW, or Schweighart-Sedwick through an overload on the bound model) as a bound class,
// the hit count of a block of samples (the dispatched block kernel of src/simd; GIL released,
// Ctrl-C within a few ms), the sampled initial states (bounded by max_output_bytes) and the
// Clopper-Pearson interval. The chunking, the progress report and Dask live in
// python/cwpy/monte_carlo.py. (The 3D Pc: wrap_collision_probability_3d.cpp.)
#include <cstdint>
#include <string>

#include "burn_plan.hpp"
#include "common.hpp"
#include "cw/binomial_interval.hpp"
#include "cw/monte_carlo.hpp"
#include "interrupt.hpp"
#include "monte_carlo_dispatch.hpp"

namespace cwpy {

namespace {

using Encounter = cw::MonteCarloEncounter<double>;

/// The encounter under `model`: cw::MeanMotion (the `n` overload) or a bound SchweighartSedwick.
template <class Model>
Encounter make_encounter(const Array& x0, const Array& covariance, double t0, double t1,
                         const Model& model, double hbr, py::handle burns, double max_step) {
  const cw::BurnPlan<double> plan = plan_from(burns);
  return value_or_raise(cw::monte_carlo_encounter(vec6(x0, "x0"), mat6(covariance, "covariance"),
                                                  t0, t1, model, hbr, plan, max_step));
}

Encounter make_cw_encounter(const Array& x0, const Array& covariance, double t0, double t1,
                            double n, double hbr, py::handle burns, double max_step) {
  return make_encounter(x0, covariance, t0, t1, cw::MeanMotion<double>(n), hbr, burns, max_step);
}

std::uint64_t count_hits(const Encounter& enc, std::uint64_t seed, std::uint64_t first,
                         std::uint64_t count, unsigned threads) {
  const cw::Result<cw::MonteCarloCount> r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::simd::monte_carlo_count(enc, seed, first, count, threads, cancel);
  });
  return value_or_raise(r).hits;
}

Array initial_states(const Encounter& enc, std::uint64_t seed, std::uint64_t first, std::uint64_t count) {
  check_output_size("samples: " + std::to_string(count) + " states", double(count), 6.0 * sizeof(double));
  Array out(std::vector<py::ssize_t>{py::ssize_t(count), 6});
  double* p = out.mutable_data();
  interruptible_for(py::ssize_t(count), 0u, [&](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i) {
      const cw::Vec6<double> x = cw::monte_carlo_sample(enc, seed, first + std::uint64_t(i));
      for (int k = 0; k < 6; ++k) p[6 * i + k] = x(k);
    }
    return 0;
  });
  return out;
}

}  // namespace

void wrap_monte_carlo(py::module_& m) {
  py::class_<Encounter>(m, "MonteCarloEncounter",
                        "A validated Monte Carlo encounter (cw/monte_carlo.hpp): mean state at "
                        "t = 0, covariance factor, window, mean motion, hard-body radius, burns.")
      .def_property_readonly("x0", [](const Encounter& e) {
        Array a(std::vector<py::ssize_t>{6});
        for (int i = 0; i < 6; ++i) a.mutable_data()[i] = e.x0(i);
        return a;
      })
      .def_property_readonly("factor", [](const Encounter& e) { return to_array(e.factor); })
      .def_property_readonly("window", [](const Encounter& e) { return py::make_tuple(e.t0, e.t1); })
      .def_property_readonly("n", [](const Encounter& e) { return e.n; })
      .def_property_readonly("model", [](const Encounter& e) -> py::object {
        if (!e.model) return py::none();
        return py::cast(*e.model);
      })
      .def_property_readonly("hbr", [](const Encounter& e) { return e.hbr; });
  m.def("monte_carlo_encounter", &make_cw_encounter, py::arg("x0"), py::arg("covariance"),
        py::arg("t0"), py::arg("t1"), py::arg("n"), py::arg("hbr"), py::arg("burns") = py::none(),
        py::arg("max_step") = 1.0);
  m.def("monte_carlo_encounter", &make_encounter<cw::SchweighartSedwick<double>>, py::arg("x0"),
        py::arg("covariance"), py::arg("t0"), py::arg("t1"), py::arg("model"), py::arg("hbr"),
        py::arg("burns") = py::none(), py::arg("max_step") = 1.0);
  m.def("monte_carlo_count", &count_hits, py::arg("encounter"), py::arg("seed"), py::arg("first"),
        py::arg("count"), py::arg("threads") = 1u);
  m.def("monte_carlo_states", &initial_states, py::arg("encounter"), py::arg("seed"),
        py::arg("first"), py::arg("count"));
  m.def("clopper_pearson", [](std::uint64_t hits, std::uint64_t samples, double confidence) {
    const cw::BinomialInterval ci = value_or_raise(cw::clopper_pearson(hits, samples, confidence));
    return py::make_tuple(ci.low, ci.high);
  }, py::arg("hits"), py::arg("samples"), py::arg("confidence") = 0.999);
  m.def("samples_for_precision", [](double pc, double relative, double confidence) {
    return value_or_raise(cw::samples_for_precision(pc, relative, confidence));
  }, py::arg("pc"), py::arg("relative"), py::arg("confidence") = 0.999);
}

}  // namespace cwpy
