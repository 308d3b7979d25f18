#pragma once
// Long calls of cwpy._core: Ctrl-C and the bounds on their work and memory.
//
// Every batch loop and every search runs through one of the helpers below. They release the GIL,
// run the C++ loop with a cw::Cancellation (cw/parallel.hpp) whose poll re-acquires the GIL every
// kSignalPollPeriod and calls PyErr_CheckSignals, and, once the loop has stopped, raise the pending
// exception (KeyboardInterrupt on Ctrl-C) before anything is returned: a cancelled call never
// returns partial output. The C++ loops stay exception-free; they see only the atomic flag.
//
// Limits (docs/contract.md, "Work and memory bounds"): max_output_bytes bounds the memory a call
// allocates for its outputs, checked before the first allocation; max_design_evaluations and
// max_integration_phase bound the work of the design search and of the CVODE reference. They are
// process-wide, read by every call, and set from Python with cwpy.limits.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>

#include "cw/parallel.hpp"
#include "cw/status.hpp"

namespace cwpy {

namespace py = pybind11;

/// How often a long call checks for signals (Ctrl-C answers within a few of these).
inline constexpr std::chrono::milliseconds kSignalPollPeriod{10};

/// Items of a cheap batch (a propagation, an STM) between two stop checks: ~0.1 ms of work.
inline constexpr std::size_t kBatchGrain = 2048;

/// The process-wide bounds (defaults in docs/contract.md).
struct Limits {
  std::atomic<double> max_output_bytes{4.0 * 1024 * 1024 * 1024};  // 4 GiB
  std::atomic<double> max_design_evaluations{1.0e6};  // ~120 default grids
  std::atomic<double> max_integration_phase{2.0e4};  // rad of n |t - t0|, ~3200 orbits
  // samples of one Monte Carlo call: 2^31 - 1, ~10 min of one core (a cluster run raises it)
  std::atomic<double> max_monte_carlo_samples{2147483647.0};
};

inline Limits& limits() {
  static Limits l;
  return l;
}

/// Poll of the Python bindings' cw::Cancellation: runs the Python signal handlers on this thread
/// (the main thread; elsewhere it is a no-op) with the GIL held. True when one raised (Ctrl-C:
/// KeyboardInterrupt, left pending for raise_if_interrupted).
inline bool poll_python_signals(void* /*context*/) noexcept {
  const PyGILState_STATE state = PyGILState_Ensure();
  const bool raised = PyErr_CheckSignals() != 0;
  PyGILState_Release(state);
  return raised;
}

/// A cancellation that stops on a pending Python signal.
class Interrupt {
 public:
  Interrupt() noexcept : cancel_(&poll_python_signals, nullptr, kSignalPollPeriod) {}
  cw::Cancellation* get() noexcept { return &cancel_; }
  /// With the GIL held: raises the pending exception if the call was interrupted.
  void raise_if_interrupted() const {
    if (cancel_.cancelled()) throw py::error_already_set();  // only a raising poll cancels
  }

 private:
  cw::Cancellation cancel_;
};

/// Runs `call(cancel)` (a C++ long call taking a cw::Cancellation*) with the GIL released, then
/// raises KeyboardInterrupt (or whatever a signal handler raised) if it was interrupted; else
/// returns its result.
template <typename Call>
auto run_interruptible(const Call& call) {
  Interrupt stop;
  decltype(call(stop.get())) result;
  {
    py::gil_scoped_release release;
    result = call(stop.get());
  }
  stop.raise_if_interrupted();
  return result;
}

/// Runs `body(begin, end)` (returning an int of problem flags) over [0, count) on `threads` threads
/// (cw::resolve_threads; common.hpp's batch_for picks them by size) in blocks of `grain` items,
/// with the GIL released and Ctrl-C checked between blocks; returns the flags OR-ed. Call it with
/// the GIL held; `body` must not touch Python.
template <typename Body>
int interruptible_for(py::ssize_t count, unsigned threads, const Body& body,
                      std::size_t grain = kBatchGrain) {
  return run_interruptible([&](cw::Cancellation* cancel) {
    return cw::parallel_for(std::size_t(count), threads,
                            [&body](std::size_t b, std::size_t e) {
                              return body(py::ssize_t(b), py::ssize_t(e));
                            },
                            cancel, grain);
  });
}

/// The same on the calling thread only, in order (for loops that stop at their first failure).
template <typename Body>
int serial_for(py::ssize_t count, const Body& body, std::size_t grain = kBatchGrain) {
  return interruptible_for(count, 1u, body, grain);
}

/// A count in 3 significant digits ("8.06e+03").
inline std::string format_count(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Raises ValueError when the design grid (start x mdot x duration samples) is above the work bound
/// max_design_evaluations (interrupt.hpp), before the search starts.
inline void check_design_work(int start_samples, int mdot_samples, int duration_samples) {
  const double evaluations = double(start_samples) * double(mdot_samples) * double(duration_samples);
  const double bound = limits().max_design_evaluations.load();
  if (evaluations > bound) {
    throw py::value_error("start_samples, mdot_samples, duration_samples: " +
                          std::to_string(start_samples) + " x " + std::to_string(mdot_samples) +
                          " x " + std::to_string(duration_samples) + " = " + format_count(evaluations) +
                          " grid evaluations, above max_design_evaluations = " + format_count(bound) +
                          " (raise it with cwpy.limits.set(max_design_evaluations=...))");
  }
}

/// Human-readable bytes ("57.0 GB").
inline std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

/// Raises MemoryError before anything is allocated when `items` outputs of `bytes_per_item` bytes
/// exceed max_output_bytes; `what` names the parameters that set the size (e.g.
/// "theta_deg, phi_deg, tc: 73 x 37 x 360 = 972360 cases").
inline void check_output_size(const std::string& what, double items, double bytes_per_item) {
  const double bytes = items * bytes_per_item;
  const double bound = limits().max_output_bytes.load();
  if (!(bytes <= bound)) {
    const std::string message = what + " need " + format_bytes(bytes) +
                                " of output, above max_output_bytes = " + format_bytes(bound) +
                                " (raise it with cwpy.limits.set(max_output_bytes=...))";
    PyErr_SetString(PyExc_MemoryError, message.c_str());
    throw py::error_already_set();
  }
}

/// _core.get_limits() -> dict and _core.set_limit(name, value): the bounds above (cwpy.limits is
/// the public interface).
inline void bind_limits(py::module_& m) {
  m.def("get_limits", [] {
    py::dict d;
    d["max_output_bytes"] = limits().max_output_bytes.load();
    d["max_design_evaluations"] = limits().max_design_evaluations.load();
    d["max_integration_phase"] = limits().max_integration_phase.load();
    d["max_monte_carlo_samples"] = limits().max_monte_carlo_samples.load();
    return d;
  });
  m.def("set_limit", [](const std::string& name, double value) {
    if (!(value > 0.0)) throw py::value_error(name + ": a bound must be > 0 (inf: no bound)");
    if (name == "max_output_bytes") {
      limits().max_output_bytes = value;
    } else if (name == "max_design_evaluations") {
      limits().max_design_evaluations = value;
    } else if (name == "max_integration_phase") {
      limits().max_integration_phase = value;
    } else if (name == "max_monte_carlo_samples") {
      limits().max_monte_carlo_samples = value;
    } else {
      throw py::value_error(name + ": unknown limit (max_output_bytes, max_design_evaluations, "
                                   "max_integration_phase, max_monte_carlo_samples)");
    }
  }, py::arg("name"), py::arg("value"));
}

}  // namespace cwpy
