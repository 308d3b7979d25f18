#pragma once
// The output arrays of the large batch calls (cwpy.propagate without out=, issue 14), allocated
// here rather than by numpy: on Linux a 2 MiB aligned anonymous mapping advised for huge pages,
// so that every page of it is a 2 MiB page (numpy's own allocation leaves its unaligned head and
// tail in 4 KiB pages), first touched by the worker threads that write it. The ndarray owns it
// through a capsule (its base), so it lives as long as any view of it; when the last reference
// goes, the mapping is kept in a one-buffer reuse slot (docs/performance.md) or unmapped.
// No frame, state or units: memory only.

#include <cstddef>

#include "common.hpp"

namespace cwpy {

/// A fresh C-contiguous float64 array of shape (rows, width), writeable, owning its memory. Its
/// values are uninitialized: the caller writes every element. `reused` tells whether its memory
/// came from the reuse slot (already faulted in) rather than from new pages.
struct FreshRows {
  Array array;
  bool reused = false;
};
FreshRows fresh_rows(py::ssize_t rows, py::ssize_t width);

/// Unmaps the output kept in the reuse slot, if any; returns its size in bytes (0: the slot was
/// empty). For a caller that wants the memory back, and for measuring calls without reuse.
std::size_t release_output_slot();

/// Outputs from this many bytes on take the mapped path; smaller ones are numpy's (their page
/// faults are few and the mapping's system calls would cost more than they save).
inline constexpr std::size_t kFreshMapMinBytes = std::size_t(4) << 20;

/// The reuse slot keeps at most one freed output mapping, of at most this many bytes.
inline constexpr std::size_t kReuseMaxBytes = std::size_t(256) << 20;

}  // namespace cwpy
