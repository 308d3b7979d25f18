#pragma once
// Shared helpers of the cwpy._core bindings: error translation and numpy array plumbing.
// Arrays come in as C-contiguous float64 (forcecast converts other dtypes and strides on entry,
// so the kernels never read out of bounds); shapes are checked here with TypeError/ValueError
// messages that name the parameter.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cw/parallel.hpp"
#include "interrupt.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cwpy {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
// Arrays are always built from an explicit shape vector: with Debian's pybind11 2.10, array_t(count)
// of this flavour produced a zero-stride array (every element aliasing the first).

/// Raises ValueError with the core's message when `e` is a failure.
inline void raise_if(const cw::Error& e) {
  if (!e.ok()) throw py::value_error(e.message);
}

template <typename T>
const T& value_or_raise(const cw::Result<T>& r) {
  if (!r.ok()) throw py::value_error(r.message);
  return r.value;
}

/// Requires `a` to have exactly `ndim` dimensions with trailing size `last` (or any when < 0).
inline void require_shape(const Array& a, const char* name, py::ssize_t ndim, py::ssize_t last) {
  if (a.ndim() != ndim || (last >= 0 && a.shape(ndim - 1) != last)) {
    std::string want = ndim == 1 ? "(N,)" : "(N, " + std::to_string(last) + ")";
    if (ndim == 1 && last >= 0) want = "(" + std::to_string(last) + ",)";
    throw py::type_error(std::string(name) + ": expected an array of shape " + want);
  }
}

/// Raises ValueError(`rule`) unless every element of `a` is finite; `rule` names the parameter.
inline void require_finite(const Array& a, const char* rule) {
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(p[i])) throw py::value_error(rule);
  }
}

/// Batches below this many items run on the calling thread: starting a thread (~50 us) would cost
/// more than the share of the work it takes over.
inline constexpr py::ssize_t kParallelMin = 16384;

/// Runs `body(begin, end)` (returning an int of problem flags) over [0, count) with cw::parallel_for
/// (cw/parallel.hpp): one chunk per hardware thread, but no more chunks than count / kParallelMin,
/// and returns the flags OR-ed. Items are independent, so the results do not depend on the thread
/// count. It releases the GIL itself and stops on Ctrl-C (interrupt.hpp: KeyboardInterrupt, no
/// output); call it with the GIL held. `body` must not touch Python objects. If a thread cannot
/// be started its chunk runs on the caller.
template <typename Body>
int batch_for(py::ssize_t count, const Body& body) {
  const py::ssize_t by_size = std::max<py::ssize_t>(1, count / kParallelMin);
  const unsigned threads = std::min(cw::resolve_threads(0, std::size_t(count)),
                                    unsigned(std::min<py::ssize_t>(by_size, cw::kMaxThreads)));
  return interruptible_for(count, threads, body);
}

/// Problem flags of the batch kernels (checked per item inside the threaded loop, raised after it
/// in this order: the same message and precedence as checking t, then x0, before the loop).
inline constexpr int kBadTime = 1;
inline constexpr int kBadState = 2;
/// Finite inputs gave a non-finite output: the true result is beyond float64 (issue 13, class 5).
inline constexpr int kOverflow = 4;

inline constexpr const char* kTimeFinite = "t: time must be finite (s)";
inline constexpr const char* kStateFinite = "x0: state must be finite";

// ---- the finite-output guard (issue 13, classes 4 and 5) ---------------------------------------
// A checked function never returns inf or NaN: where a result is representable the core computes
// it (scaled forms), and where finite inputs still give a non-finite output the true value is
// beyond float64, which every binding reports through the helpers below with one message,
// "<the inputs that set the result's scale>: <what> overflows float64 (|value| > 1.8e308)".

/// The ValueError text of an overflow of `what` (e.g. "the propagated state") set by `inputs`.
inline std::string overflow_message(const char* inputs, const char* what) {
  return std::string(inputs) + ": " + what + " overflows float64 (|value| > 1.8e308)";
}

/// True if none of the `count` values is inf or NaN (v * 0 is NaN exactly for those).
inline bool all_finite(const double* v, std::size_t count) noexcept {
  double acc = 0.0;
  for (std::size_t i = 0; i < count; ++i) acc += v[i] * 0.0;
  return acc == 0.0;
}

inline bool is_finite(double v) noexcept { return std::isfinite(v); }
template <typename Derived>
bool is_finite(const Eigen::DenseBase<Derived>& v) noexcept {
  return v.allFinite();
}

/// `v`, or ValueError(overflow_message(inputs, what)) when it is not finite.
template <typename T>
const T& finite_or_raise(const T& v, const char* inputs, const char* what) {
  if (!is_finite(v)) throw py::value_error(overflow_message(inputs, what));
  return v;
}

/// The value of a core result: its failure message, or the overflow of a non-finite value.
template <typename T>
const T& finite_value_or_raise(const cw::Result<T>& r, const char* inputs, const char* what) {
  return finite_or_raise(value_or_raise(r), inputs, what);
}

/// kOverflow unless the `count` outputs at `out` are finite (for the batch kernels' flags).
inline int overflow_flag(const double* out, std::size_t count) noexcept {
  return all_finite(out, count) ? 0 : kOverflow;
}

/// Raises the message of the first problem in `flags` (kBadTime, kBadState, then kOverflow with
/// overflow_message(inputs, what)).
inline void raise_batch_flags(int flags, const char* inputs = "x0, t, n",
                              const char* what = "the result") {
  if (flags & kBadTime) throw py::value_error(kTimeFinite);
  if (flags & kBadState) throw py::value_error(kStateFinite);
  if (flags & kOverflow) throw py::value_error(overflow_message(inputs, what));
}

inline cw::Vec3<double> vec3(const Array& a, const char* name) {
  require_shape(a, name, 1, 3);
  const double* p = a.data();
  return {p[0], p[1], p[2]};
}

inline cw::Vec6<double> vec6(const Array& a, const char* name) {
  require_shape(a, name, 1, 6);
  cw::Vec6<double> v;
  for (int i = 0; i < 6; ++i) v(i) = a.data()[i];
  return v;
}

inline cw::Mat6<double> mat6(const Array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(0) != 6 || a.shape(1) != 6) {
    throw py::type_error(std::string(name) + ": expected an array of shape (6, 6)");
  }
  cw::Mat6<double> m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = a.data()[6 * i + j];
  return m;
}

inline Array to_array(const cw::Vec3<double>& v) {
  Array a(std::vector<py::ssize_t>{3});
  for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v(i);
  return a;
}

inline Array to_array(const cw::Mat6<double>& m) {
  Array a({6, 6});
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a.mutable_data()[6 * i + j] = m(i, j);
  return a;
}

// One wrap function per concept (bindings/wrap_*.cpp).
void wrap_types(py::module_& m);
void wrap_orbit(py::module_& m);
void wrap_stm(py::module_& m);
void wrap_frames(py::module_& m);
void wrap_targeting(py::module_& m);
void wrap_uncertainty(py::module_& m);
void wrap_sici(py::module_& m);
void wrap_reference(py::module_& m);
void wrap_reference_encounter(py::module_& m);
void wrap_burns(py::module_& m);
void wrap_collision(py::module_& m);
void wrap_inertial(py::module_& m);
void wrap_eccentric(py::module_& m);
void wrap_collision_probability(py::module_& m);
void wrap_maneuver(py::module_& m);
void wrap_cam(py::module_& m);
void wrap_cam_trade(py::module_& m);
void wrap_monte_carlo(py::module_& m);
void wrap_schweighart_sedwick(py::module_& m);

}  // namespace cwpy
