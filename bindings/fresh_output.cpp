// The mapped output arrays of the batch calls (fresh_output.hpp). No frame, state or units.
#include "fresh_output.hpp"

#include <cstdint>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cwpy {

namespace {

#if defined(__linux__)

constexpr std::size_t kHugePage = std::size_t(2) << 20;

/// One anonymous mapping, kHugePage aligned, of `bytes` (a multiple of kHugePage).
struct Mapping {
  void* base = nullptr;
  std::size_t bytes = 0;
};

/// A new mapping of `bytes`, advised for huge pages; {} when the system refuses. Mapped one huge
/// page larger, then trimmed to an aligned start, so that every 2 MiB of it can be a huge page.
Mapping map_aligned(std::size_t bytes) {
  void* raw = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return {};
  auto* lo = static_cast<char*>(raw);
  auto* start = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(lo) + kHugePage - 1) & ~(kHugePage - 1));
  if (start > lo) munmap(lo, std::size_t(start - lo));
  char* end = start + bytes;
  if (lo + bytes + kHugePage > end) munmap(end, std::size_t(lo + bytes + kHugePage - end));
  // advice only: where THP is "never" it is ignored, and the buffer is 4 KiB pages
  madvise(start, bytes, MADV_HUGEPAGE);
  return {start, bytes};
}

/// The reuse slot: at most one freed mapping of at most kReuseMaxBytes. A mutex, not the GIL,
/// guards it: a capsule may be destroyed on any thread that holds the GIL, but the slot must not
/// depend on that.
std::mutex slot_mutex;
Mapping slot;

/// The slot's mapping if it is `bytes` long (then the slot is emptied), else {} (and a mapping of
/// another size is unmapped: it would not serve the next call either).
Mapping take_from_slot(std::size_t bytes) {
  Mapping stale;
  {
    const std::lock_guard<std::mutex> lock(slot_mutex);
    if (slot.base == nullptr) return {};
    if (slot.bytes == bytes) return std::exchange(slot, Mapping{});
    stale = std::exchange(slot, Mapping{});
  }
  munmap(stale.base, stale.bytes);
  return {};
}

/// Keeps `m` in the slot (replacing what was there: the newest output is the likeliest size of
/// the next call), or unmaps it when it is larger than kReuseMaxBytes.
void give_back(Mapping m) {
  if (m.bytes > kReuseMaxBytes) {
    munmap(m.base, m.bytes);
    return;
  }
  Mapping old;
  {
    const std::lock_guard<std::mutex> lock(slot_mutex);
    old = std::exchange(slot, m);
  }
  if (old.base != nullptr) munmap(old.base, old.bytes);
}

void release_mapping(void* owner) noexcept {
  auto* m = static_cast<Mapping*>(owner);
  give_back(*m);
  delete m;
}

#endif  // __linux__

Array numpy_rows(py::ssize_t rows, py::ssize_t width) { return Array(std::vector<py::ssize_t>{rows, width}); }

}  // namespace

std::size_t release_output_slot() {
#if defined(__linux__)
  Mapping m;
  {
    const std::lock_guard<std::mutex> lock(slot_mutex);
    m = std::exchange(slot, Mapping{});
  }
  if (m.base != nullptr) munmap(m.base, m.bytes);
  return m.bytes;
#else
  return 0;
#endif
}

FreshRows fresh_rows(py::ssize_t rows, py::ssize_t width) {
  const std::size_t need = std::size_t(rows) * std::size_t(width) * sizeof(double);
#if defined(__linux__)
  if (need >= kFreshMapMinBytes) {
    const std::size_t bytes = (need + kHugePage - 1) & ~(kHugePage - 1);
    Mapping m = take_from_slot(bytes);
    const bool reused = m.base != nullptr;
    if (!reused) m = map_aligned(bytes);
    if (m.base != nullptr) {
      auto* owner = new Mapping(m);
      py::capsule base(owner, &release_mapping);
      auto* data = static_cast<double*>(m.base);
      const std::vector<py::ssize_t> shape{rows, width};
      const std::vector<py::ssize_t> strides{width * py::ssize_t(sizeof(double)), py::ssize_t(sizeof(double))};
      return {Array(shape, strides, data, base), reused};
    }
  }
#endif
  return {numpy_rows(rows, width), false};
}

}  // namespace cwpy
