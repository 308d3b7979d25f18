// cwpy._core binding of cw/monte_carlo_truth.hpp: a Monte Carlo subsample flown in the two-body
// CVODE truth (only when the extension is built with SUNDIALS). Returns, per sample, the linear
// decision, the truth's minimum range and its time; python/cwpy/monte_carlo.py counts the flips.
#include "common.hpp"

#if CW_HAS_CVODE
#include <cstdint>
#include <string>
#include <vector>

#include "cw/monte_carlo.hpp"
#include "cw/monte_carlo_eccentric.hpp"
#include "cw/monte_carlo_truth.hpp"
#include "interrupt.hpp"
#include "reference_common.hpp"
#endif

namespace cwpy {

#if CW_HAS_CVODE
namespace {

namespace ref = cw::reference;

template <typename EncounterT>
py::tuple truth_samples(const EncounterT& enc, const Array& chief,
                        std::uint64_t seed, std::uint64_t first, std::uint64_t count,
                        unsigned threads, double rtol, double atol_position,
                        double atol_velocity) {
  const cw::Vec6<double> x1 = vec6(chief, "chief");
  check_output_size("truth_samples: " + std::to_string(count) + " samples", double(count),
                    3.0 * sizeof(double));
  ref::EncounterOptions opt;
  const ref::Options common = reference_options(rtol, atol_position, atol_velocity, 1e-12,
                                                py::str("adams"));
  opt.tol = common.tol;
  std::vector<ref::TruthSample> out(count);
  const cw::Error e = run_interruptible([&](cw::Cancellation* cancel) {
    return ref::monte_carlo_truth(enc, x1, enc.t0, enc.t1, seed, first, std::size_t(count),
                                  out.data(), threads, opt, cancel);
  });
  raise_if(e);
  py::array_t<std::uint8_t> hit(std::vector<py::ssize_t>{py::ssize_t(count)});
  Array miss(std::vector<py::ssize_t>{py::ssize_t(count)});
  Array time(std::vector<py::ssize_t>{py::ssize_t(count)});
  std::uint64_t retried = 0;
  for (std::size_t i = 0; i < count; ++i) {
    hit.mutable_data()[i] = out[i].linear_hit ? 1u : 0u;
    miss.mutable_data()[i] = out[i].truth_miss;
    time.mutable_data()[i] = out[i].truth_time;
    retried += out[i].retried ? 1u : 0u;
  }
  return py::make_tuple(hit, miss, time, retried);
}

}  // namespace
#endif

void wrap_monte_carlo_truth(py::module_& m) {
#if CW_HAS_CVODE
  const char* doc = "Samples [first, first + count) of a Monte Carlo encounter flown in the "
                    "two-body CVODE truth from the chief's inertial state "
                    "(cw/monte_carlo_truth.hpp): (linear_hit, truth_miss km, truth_time s) arrays.";
  m.def("monte_carlo_truth", &truth_samples<cw::MonteCarloEncounter<double>>, py::arg("encounter"),
        py::arg("chief"), py::arg("seed"), py::arg("first"), py::arg("count"),
        py::arg("threads") = 0u, py::arg("rtol") = 1e-12, py::arg("atol_position") = 1e-15,
        py::arg("atol_velocity") = 1e-18, doc);
  m.def("monte_carlo_truth", &truth_samples<cw::EccentricMonteCarloEncounter<double>>,
        py::arg("encounter"), py::arg("chief"), py::arg("seed"), py::arg("first"),
        py::arg("count"), py::arg("threads") = 0u, py::arg("rtol") = 1e-12,
        py::arg("atol_position") = 1e-15, py::arg("atol_velocity") = 1e-18, doc);
#else
  (void)m;
#endif
}

}  // namespace cwpy
