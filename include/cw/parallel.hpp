#pragma once
/// @file parallel.hpp
/// The one threading engine of the batch paths (cw/collision_batch.hpp, the Python bindings'
/// batch kernels): a static split of [0, count) into contiguous chunks, one per thread, with
/// std::thread. No frame, state or units (indices only).
///
/// Determinism: each item must be computed from its own inputs only (no shared accumulator), so the
/// results are bit-identical for any thread count; only the chunk boundaries depend on it.
/// Chunks: with T threads, chunk i is [b(i), b(i + 1)), b(i) = (count / T) i + min(i, count % T)
/// (the first count % T chunks one item longer); the calling thread runs chunk 0. No heap: at most
/// kMaxThreads threads, held in a fixed array.
///
/// Thread start failures: when exceptions are enabled (the Python extension), a thread that cannot
/// be started (std::system_error) has its chunk run on the calling thread instead; in a build with
/// -fno-exceptions (the core's flight-software mode) the failure ends the program, as std::thread
/// has no other way to report it.

#include <cstddef>
#include <thread>
#if defined(__cpp_exceptions)
#include <system_error>
#endif

namespace cw {

/// Most threads a batch uses (and the cap on a requested thread count).
inline constexpr unsigned kMaxThreads = 64;

/// The thread count for `count` items: `requested`, or the hardware concurrency when 0 (1 if
/// unknown), capped at kMaxThreads and at `count` (at least 1).
inline unsigned resolve_threads(unsigned requested, std::size_t count) noexcept {
  unsigned t = requested != 0 ? requested : std::thread::hardware_concurrency();
  if (t == 0) t = 1;
  if (t > kMaxThreads) t = kMaxThreads;
  if (std::size_t(t) > count) t = count > 0 ? unsigned(count) : 1u;
  return t;
}

namespace detail {

/// Start of chunk i of `chunks` over [0, count) (file comment).
inline std::size_t chunk_begin(std::size_t count, std::size_t chunks, std::size_t i) noexcept {
  const std::size_t extra = count % chunks;
  return count / chunks * i + (i < extra ? i : extra);
}

}  // namespace detail

/// Runs `body(begin, end)` (returning an int of problem flags) over [0, count) in
/// resolve_threads(threads, count) contiguous chunks, the calling thread taking the first, and
/// returns the flags OR-ed. `body` must be safe to call concurrently on disjoint ranges.
template <typename Body>
int parallel_for(std::size_t count, unsigned threads, const Body& body) {
  if (count == 0) return 0;
  const std::size_t chunks = resolve_threads(threads, count);
  if (chunks == 1) return body(std::size_t(0), count);
  std::thread pool[kMaxThreads];
  int flags[kMaxThreads] = {};
  for (std::size_t i = 1; i < chunks; ++i) {
    const std::size_t b = detail::chunk_begin(count, chunks, i);
    const std::size_t e = detail::chunk_begin(count, chunks, i + 1);
    int* f = &flags[i];
#if defined(__cpp_exceptions)
    try {
      pool[i] = std::thread([&body, f, b, e] { *f = body(b, e); });
    } catch (const std::system_error&) {
      *f = body(b, e);
    }
#else
    pool[i] = std::thread([&body, f, b, e] { *f = body(b, e); });
#endif
  }
  flags[0] = body(std::size_t(0), detail::chunk_begin(count, chunks, 1));
  int all = flags[0];
  for (std::size_t i = 1; i < chunks; ++i) {
    if (pool[i].joinable()) pool[i].join();
    all |= flags[i];
  }
  return all;
}

}  // namespace cw
