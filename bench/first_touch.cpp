// First-touch cost of a fresh output buffer (issue 14, the Python batch with a fresh output).
// No frame, state or units: bytes and nanoseconds only.
//
// A (1e6, 6) float64 output is 48 MB. This measures what writing it costs when its pages are new
// (every page faults on first touch) against memory already faulted in, with 1 and 2 threads
// each writing its own contiguous half (how the batch kernels split the output), for:
//   4k        mmap'd anonymous memory, 4 KiB pages (MADV_NOHUGEPAGE)
//   huge      the same with MADV_HUGEPAGE (2 MiB pages: 512x fewer faults, each zeroing 2 MiB)
//   populate  MAP_POPULATE (the kernel faults everything in inside mmap, one thread), then written
//   hpwrite   MADV_HUGEPAGE, then MADV_POPULATE_WRITE by each writing thread on its own half (the
//             faults taken in one system call per thread, not one trap per page), then written
//   kept      as huge, but every buffer of the run is kept mapped until its end (a caller that
//             keeps every output: the kernel cannot recycle the pages just freed, which on a VM
//             whose host takes free guest pages back may each cost a host fault as well)
//   retouch   one buffer faulted in once, written again (the floor without faults)
// Each sample maps, writes and unmaps a buffer; wall and process CPU time are both reported (the
// CPU time summed over the threads tells whether the faults serialize: wall ~ CPU means they do).
// Stores are ordinary or non-temporal (the kernel streams outputs >= 8 MiB).
//
// Build and run (not part of the CMake build: a one-off experiment, kept to re-measure):
//   g++ -O2 -march=native -std=c++17 -pthread bench/first_touch.cpp -o /tmp/first_touch
//   /tmp/first_touch [repetitions]
#include <immintrin.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <thread>
#include <vector>

namespace {

constexpr std::size_t kBytes = std::size_t(1000000) * 6 * sizeof(double);

double now_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}

/// Writes [b, e) doubles of p with the value v (a stand-in for the kernel's states).
void write_range(double* p, std::size_t b, std::size_t e, bool streaming) {
  if (streaming) {
    const __m256d v = _mm256_set1_pd(1.0);
    for (std::size_t i = b; i < e; i += 4) _mm256_stream_pd(p + i, v);
    _mm_sfence();
  } else {
    for (std::size_t i = b; i < e; ++i) p[i] = 1.0;
  }
}

/// write_range, after faulting the range in with MADV_POPULATE_WRITE when `populate`.
void fill_range(double* p, std::size_t b, std::size_t e, bool streaming, bool populate) {
  if (populate) {
    // page-align inwards: a page shared with the other half is populated by either
    const auto lo = (reinterpret_cast<std::uintptr_t>(p + b) + 4095) & ~std::uintptr_t(4095);
    const auto hi = reinterpret_cast<std::uintptr_t>(p + e) & ~std::uintptr_t(4095);
    if (hi > lo && madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE) != 0) std::abort();
  }
  write_range(p, b, e, streaming);
}

void write_all(double* p, unsigned threads, bool streaming, bool populate = false) {
  const std::size_t n = kBytes / sizeof(double);
  if (threads == 1) return fill_range(p, 0, n, streaming, populate);
  const std::size_t half = n / 2;
  std::thread worker(fill_range, p, half, n, streaming, populate);
  fill_range(p, 0, half, streaming, populate);
  worker.join();
}

enum class Kind { k4k, kHuge, kPopulate, kHugePopulateWrite, kKept, kRetouch };

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif

double* map_buffer(Kind kind) {
  const int flags = MAP_PRIVATE | MAP_ANONYMOUS | (kind == Kind::kPopulate ? MAP_POPULATE : 0);
  // 2 MiB aligned so that huge pages can back all of it: map 2 MiB more and trim
  const std::size_t align = std::size_t(2) << 20;
  auto* raw = static_cast<char*>(mmap(nullptr, kBytes + align, PROT_READ | PROT_WRITE, flags, -1, 0));
  if (raw == MAP_FAILED) std::abort();
  char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(raw) + align - 1) & ~(align - 1));
  if (p > raw) munmap(raw, std::size_t(p - raw));
  munmap(p + kBytes, std::size_t(raw + kBytes + align - p - kBytes));
  madvise(p, kBytes, kind == Kind::kHuge || kind == Kind::kHugePopulateWrite || kind == Kind::kKept ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  return reinterpret_cast<double*>(p);
}

struct Sample {
  double wall = 1e300, cpu = 1e300, unmap = 1e300;
};

Sample measure(Kind kind, unsigned threads, bool streaming, int reps) {
  Sample best;
  std::vector<double*> kept_all;
  double* kept = kind == Kind::kRetouch ? map_buffer(Kind::kHuge) : nullptr;
  if (kept != nullptr) write_all(kept, 2, false);
  for (int r = 0; r < reps; ++r) {
    const double w0 = now_ns(CLOCK_MONOTONIC), c0 = now_ns(CLOCK_PROCESS_CPUTIME_ID);
    double* p = kept != nullptr ? kept : map_buffer(kind);
    write_all(p, threads, streaming, kind == Kind::kHugePopulateWrite);
    const double w1 = now_ns(CLOCK_MONOTONIC), c1 = now_ns(CLOCK_PROCESS_CPUTIME_ID);
    if (kind == Kind::kKept) {
      kept_all.push_back(p);
    } else if (kept == nullptr) {
      munmap(p, kBytes);
    }
    const double w2 = now_ns(CLOCK_MONOTONIC);
    best.wall = std::min(best.wall, w1 - w0);
    best.cpu = std::min(best.cpu, c1 - c0);
    best.unmap = std::min(best.unmap, w2 - w1);
  }
  if (kept != nullptr) munmap(kept, kBytes);
  for (double* p : kept_all) munmap(p, kBytes);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 15;
  const struct {
    const char* name;
    Kind kind;
  } kinds[] = {{"4k", Kind::k4k}, {"huge", Kind::kHuge}, {"populate", Kind::kPopulate}, {"hpwrite", Kind::kHugePopulateWrite}, {"kept", Kind::kKept}, {"retouch", Kind::kRetouch}};
  std::printf("48 MB output, min of %d; ns per state (48 B) = ns / 1e6\n", reps);
  std::printf("%-9s %-6s %3s %10s %10s %10s\n", "pages", "stores", "thr", "wall", "cpu", "munmap");
  for (const auto& k : kinds) {
    for (const bool streaming : {false, true}) {
      for (const unsigned threads : {1u, 2u}) {
        const Sample s = measure(k.kind, threads, streaming, reps);
        std::printf("%-9s %-6s %3u %10.2f %10.2f %10.2f\n", k.name, streaming ? "nt" : "plain", threads, s.wall / 1e6,
                    s.cpu / 1e6, s.unmap / 1e6);
      }
    }
  }
}
