#include <cmath>
#include <cstring>
#include <optional>

#include "burn_plan.hpp"
#include "common.hpp"
#include "cw/orbit.hpp"
#include "cw/relative_model.hpp"
#include "cw/stm.hpp"
#include "propagate_rows.hpp"
#include "simd_dispatch.hpp"

namespace cwpy {

namespace {

/// (N,) times -> (N, 6, 6) matrices.
Array stm_batch(double n, const Array& t) {
  raise_if(cw::check_mean_motion(n));
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = t.shape(0);
  require_finite(t, kTimeFinite);
  check_output_size("t: " + std::to_string(count) + " STMs", double(count), 36.0 * sizeof(double));
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) {
      // Eigen is column-major, numpy row-major: write the transpose's storage.
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) = cw::stm(tp[i], cw::MeanMotion(n));
    }
    return overflow_flag(op + 36 * begin, std::size_t(36 * (end - begin)));
  });
  raise_batch_flags(flags, "t, n", "the state-transition matrix");
  return out;
}

/// True if the values of the float64 C-contiguous arrays a and b overlap in memory. (Their sizes
/// are counted in doubles: pybind11 2.10's itemsize() misreads NumPy 2's descriptor.)
bool overlaps(const py::array& a, const py::array& b) {
  const auto* pa = static_cast<const double*>(a.data());
  const auto* pb = static_cast<const double*>(b.data());
  return pa < pb + b.size() && pb < pa + a.size();
}

/// The caller's output array of propagate(..., out=): float64, C-contiguous, writeable, count x 6
/// values (any shape), sharing no memory with the inputs (the kernel reads x0 again for the
/// rare states it redoes, so even an exact alias is refused). None: nullopt (a fresh output).
std::optional<Array> output_for(const py::object& out, const Array& x0, const Array& t, py::ssize_t count) {
  if (out.is_none()) return std::nullopt;
  if (!py::isinstance<py::array>(out)) throw py::type_error("out: expected a numpy.ndarray of float64");
  const auto a = py::reinterpret_borrow<py::array>(out);
  if (!a.dtype().is(py::dtype::of<double>())) throw py::type_error("out: expected dtype float64");
  if (!(a.flags() & py::array::c_style)) throw py::value_error("out: must be C-contiguous");
  if (!a.writeable()) throw py::value_error("out: must be writeable");
  if (a.size() != 6 * count) {
    throw py::value_error("out: must have " + std::to_string(6 * count) + " elements (one state per time), got " +
                          std::to_string(a.size()));
  }
  if (overlaps(a, x0) || overlaps(a, t)) throw py::value_error("out: must not share memory with x0 or t");
  return py::reinterpret_borrow<Array>(out);
}

/// (N, 6) states and (N,) times -> (N, 6) states (into `out` when given); threaded above
/// kParallelMin states.
Array propagate_batch(const Array& x0, const Array& t, double n, const py::object& out_obj) {
  raise_if(cw::check_mean_motion(n));
  require_shape(x0, "x0", 2, 6);
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = x0.shape(0);
  if (t.shape(0) != count) throw py::value_error("t: must have one time per state in x0");
  auto kernel = [n](const double* x, const double* tt, double* o, std::size_t m, cw::simd::Stores stores) {
    // cw::propagate per state, vectorized (src/simd), which also tells whether every output is finite
    return cw::simd::propagate_batch(x, tt, n, o, m, stores);
  };
  return propagate_rows(x0, t, count, output_for(out_obj, x0, t, count), "x0, t, n", kernel);
}

/// True for a plain numpy.ndarray, not a subclass: an astropy Quantity (an ndarray subclass that
/// carries a unit) must go through the Python path, which converts or rejects its unit.
bool exact_ndarray(py::handle x) {
  static PyTypeObject* const ndarray =
      reinterpret_cast<PyTypeObject*>(py::module_::import("numpy").attr("ndarray").ptr());
  return Py_TYPE(x.ptr()) == ndarray;
}

/// The one state of propagate_one: x0 a float64 ndarray of shape (6,) (any strides) or a list of
/// 6 floats, all finite. False for any other x0 (the Python path converts it and raises).
bool read_one_state(py::handle x0, cw::Vec6<double>& x) {
  if (PyList_CheckExact(x0.ptr())) {
    if (PyList_GET_SIZE(x0.ptr()) != 6) return false;
    for (Py_ssize_t i = 0; i < 6; ++i) {
      PyObject* item = PyList_GET_ITEM(x0.ptr(), i);
      if (!PyFloat_Check(item)) return false;
      x(i) = PyFloat_AS_DOUBLE(item);
    }
  } else if (exact_ndarray(x0) && py::array_t<double>::check_(x0)) {
    const auto a = py::reinterpret_borrow<py::array_t<double>>(x0);
    if (a.ndim() != 1 || a.shape(0) != 6) return false;
    const char* base = reinterpret_cast<const char*>(a.data());
    const py::ssize_t stride = a.strides(0);
    for (int i = 0; i < 6; ++i) std::memcpy(&x(i), base + stride * i, sizeof(double));
  } else {
    return false;
  }
  return x.allFinite();
}

/// A new (6,) float64 array holding x, made straight through the numpy C API: py::array's
/// constructor builds shape and stride vectors on the heap, a third of a scalar call's budget.
py::object state_array(const cw::Vec6<double>& x) {
  auto& api = py::detail::npy_api::get();
  Py_intptr_t size = 6;
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_),
                                          1, &size, nullptr, nullptr, 0, nullptr);
  if (a == nullptr) throw py::error_already_set();
  auto out = py::reinterpret_steal<py::array_t<double>>(a);
  Eigen::Map<cw::Vec6<double>>(out.mutable_data()) = x;
  return std::move(out);
}

/// Fast path of cwpy.propagate for one state: x0 as read_one_state takes it, t and n floats
/// (np.float64 included), t finite, n > 0; `burns` anything plan_from() takes (None: coast). Any
/// other x0, t, n returns None, and the general Python path converts the input and raises the
/// documented errors; so this changes only the cost of a call, never its result or error (with
/// valid x0, t, n a bad plan is the only error left to report).
py::object propagate_one(py::handle x0, py::handle t, py::handle n, py::handle burns) {
  if (!PyFloat_Check(t.ptr()) || !PyFloat_Check(n.ptr())) return py::none();
  const double tv = PyFloat_AS_DOUBLE(t.ptr());
  const double nv = PyFloat_AS_DOUBLE(n.ptr());
  if (!std::isfinite(tv) || !cw::check_mean_motion(nv).ok()) return py::none();
  cw::Vec6<double> x;
  if (!read_one_state(x0, x)) return py::none();
  const bool coast = burns.is_none();
  const cw::Vec6<double> xt = coast ? cw::propagate(x, tv, cw::MeanMotion(nv))
                                    : cw::propagate(x, tv, cw::MeanMotion(nv), plan_from(burns));
  if (!xt.allFinite()) {
    throw py::value_error(overflow_message(coast ? "x0, t, n" : "x0, t, n, burns", "the propagated state"));
  }
  return state_array(xt);
}

/// propagate_one(x0, t, n[, burns]) as a METH_FASTCALL function: pybind11's dispatcher (argument
/// vectors, overload and keyword handling) costs about 0.1 us a call, a quarter of the scalar
/// call's 0.4 us budget (issue 14). C++ exceptions become the Python error they stand for.
PyObject* propagate_one_fastcall(PyObject* /*self*/, PyObject* const* args, Py_ssize_t nargs) noexcept {
  if (nargs != 3 && nargs != 4) {
    PyErr_SetString(PyExc_TypeError, "propagate_one: expected (x0, t, n[, burns]) positionally");
    return nullptr;
  }
  try {
    return propagate_one(args[0], args[1], args[2], nargs == 4 ? args[3] : Py_None).release().ptr();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
  return nullptr;
}

/// The first line is the signature in pybind11's form (tests/python/test_core_stub.py reads it).
constexpr const char* kPropagateOneDoc =
    "propagate_one(x0: handle, t: handle, n: handle, burns: handle = None) -> object\n\n"
    "One state of cwpy.propagate in C++, or None when the input needs the general path.";

/// The core's model argument: the CW mean motion as cw::MeanMotion, a bound model as it is.
cw::MeanMotion<double> core_model(double n) { return cw::MeanMotion(n); }
const cw::SchweighartSedwick<double>& core_model(const cw::SchweighartSedwick<double>& model) { return model; }

/// (6, 6) covariance, (N,) times -> (N, 6, 6) under the CW mean motion n or a Schweighart-Sedwick
/// model; `inputs` names them in the overflow message ("P0, t, n" or "P0, t, model").
template <typename Model>
Array covariance_batch(const Array& p0, const Array& t, const Model& model_argument, const char* inputs) {
  const auto model = core_model(model_argument);
  raise_if(cw::check_model(model));
  const cw::Mat6<double> p = mat6(p0, "P0");
  if (!p.allFinite()) throw py::value_error("P0: covariance must be finite");
  if (!(p - p.transpose()).isZero(1e-12 * p.cwiseAbs().maxCoeff())) {
    throw py::value_error("P0: covariance must be symmetric");
  }
  require_shape(t, "t", 1, -1);
  const py::ssize_t count = t.shape(0);
  require_finite(t, kTimeFinite);
  check_output_size("t: " + std::to_string(count) + " covariances", double(count), 36.0 * sizeof(double));
  Array out({count, py::ssize_t(6), py::ssize_t(6)});
  const double* tp = t.data();
  double* op = out.mutable_data();
  const int flags = batch_for(count, [=, &p, &model](py::ssize_t begin, py::ssize_t end) {
    for (py::ssize_t i = begin; i < end; ++i) {
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(op + 36 * i) = cw::propagate_covariance(p, tp[i], model);
    }
    return overflow_flag(op + 36 * begin, std::size_t(36 * (end - begin)));
  });
  raise_batch_flags(flags, inputs, "the propagated covariance");
  return out;
}

}  // namespace

void wrap_stm(py::module_& m) {
  m.def("stm_batch", &stm_batch, py::arg("n"), py::arg("t"));
  m.def("propagate_batch", &propagate_batch, py::arg("x0"), py::arg("t"), py::arg("n"),
        py::arg("out") = py::none());
  m.def("release_output_slot", &release_output_slot,
        "Unmaps the freed batch output kept for reuse (docs/performance.md); returns its bytes (0: none).");
  static PyMethodDef propagate_one_def = {
      "propagate_one", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&propagate_one_fastcall)),
      METH_FASTCALL, kPropagateOneDoc};
  m.add_object("propagate_one",
               py::reinterpret_steal<py::object>(PyCFunction_NewEx(&propagate_one_def, nullptr, m.attr("__name__").ptr())));
  m.def(
      "propagate_covariance_batch",
      [](const Array& p0, const Array& t, double n) { return covariance_batch(p0, t, n, "P0, t, n"); },
      py::arg("P0"), py::arg("t"), py::arg("n"));
  m.def(
      "propagate_covariance_batch",
      [](const Array& p0, const Array& t, const cw::SchweighartSedwick<double>& model) {
        return covariance_batch(p0, t, model, "P0, t, model");
      },
      py::arg("P0"), py::arg("t"), py::arg("model"));
}

}  // namespace cwpy
