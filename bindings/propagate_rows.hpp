#pragma once
// The one output path of the state batches (cwpy.propagate's CW coast, _core.propagate_batch, and
// the Schweighart-Sedwick coast, _core.ss_propagate_batch): (N, 6) states x0 [x, y, z, vx, vy,
// vz] (RSW, km, km/s) at (N,) times t (s) -> (N, 6) states, into the caller's array or a fresh
// one (fresh_output.hpp), threaded (batch_for), with the problem flags of common.hpp.

#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

#include "common.hpp"
#include "fresh_output.hpp"
#include "simd_dispatch.hpp"

namespace cwpy {

/// The problem flags of states [begin, end) whose output is not all finite (see common.hpp).
inline int batch_problem(const double* xp, const double* tp, py::ssize_t begin, py::ssize_t end) {
  int bad = 0;
  for (py::ssize_t i = begin; i < end; ++i) {
    if (!std::isfinite(tp[i])) bad |= kBadTime;
    if (!all_finite(xp + 6 * i, 6)) bad |= kBadState;
  }
  return bad != 0 ? bad : kOverflow;  // finite inputs: the state is beyond float64
}

/// How a chunk writes rows into memory that is already faulted in (the caller's out=, a reused
/// output): a batch too large for the caches streams them to memory (no read for ownership).
inline cw::simd::Stores stores_for(py::ssize_t count) {
  return std::size_t(count) * 6 * sizeof(double) >= cw::simd::kStreamingBytes ? cw::simd::Stores::kStreaming
                                                                               : cw::simd::Stores::kCached;
}

/// The `count` states of x0 at t (checked by the caller: shapes (count, 6) and (count,)) into
/// `out` (count x 6 values; None: a fresh array), `kernel(x, t, out, m, stores)` computing m rows
/// and returning whether they are all finite. Non-finite inputs and outputs raise ValueError in
/// raise_batch_flags' order, `inputs` naming what sets an overflow ("x0, t, n").
template <typename Kernel>
Array propagate_rows(const Array& x0, const Array& t, py::ssize_t count, std::optional<Array> out,
                     const char* inputs, const Kernel& kernel) {
  cw::simd::Stores stores = stores_for(count);
  if (!out) {
    FreshRows fresh = fresh_rows(count, 6);
    // new pages have just been zeroed by the fault handler, through the cache: ordinary stores
    // measure cheaper on them than streaming ones (docs/performance.md)
    if (!fresh.reused) stores = cw::simd::Stores::kCached;
    out = std::move(fresh.array);
  }
  const double* xp = x0.data();
  const double* tp = t.data();
  double* op = out->mutable_data();
  const int flags = batch_for(count, [=, &kernel](py::ssize_t begin, py::ssize_t end) {
    // a non-finite input gives a non-finite output, so the inputs are checked only then
    if (kernel(xp + 6 * begin, tp + begin, op + 6 * begin, std::size_t(end - begin), stores)) return 0;
    return batch_problem(xp, tp, begin, end);
  });
  raise_batch_flags(flags, inputs, "the propagated state");
  return std::move(*out);
}

}  // namespace cwpy
