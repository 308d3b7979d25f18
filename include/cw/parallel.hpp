#pragma once
/// @file parallel.hpp
/// The one threading engine of the batch paths (cw/collision_batch.hpp, the Python bindings'
/// batch kernels): a static split of [0, count) into contiguous chunks, one per thread, with
/// std::thread; and the cooperative cancellation every long call (batch or search) polls. No frame,
/// state or units (indices only).
///
/// Determinism: each item must be computed from its own inputs only (no shared accumulator), so the
/// results are bit-identical for any thread count; only the chunk boundaries depend on it.
/// Chunks: with T threads, chunk i is [b(i), b(i + 1)), b(i) = (count / T) i + min(i, count % T)
/// (the first count % T chunks one item longer); the calling thread runs chunk 0. No heap: at most
/// kMaxThreads threads, held in a fixed array.
///
/// Cancellation: with a cw::Cancellation, each chunk runs in blocks of `grain` items; between two
/// blocks a worker reads the flag (an atomic load) and the calling thread polls (Cancellation::check:
/// the owner's poll function, at most once per period, e.g. the Python bindings' signal check).
/// Once it is set every thread stops at its next block boundary, and the caller reports
/// Status::kCancelled; the outputs are then incomplete and must be discarded. After its own chunk
/// the calling thread keeps polling (every kCancelWaitStep) until the workers are done, so the
/// latency of a cancellation is one block plus one period, whatever the split.
///
/// Thread start failures: when exceptions are enabled (the Python extension), a thread that cannot
/// be started (std::system_error) has its chunk run on the calling thread instead; in a build with
/// -fno-exceptions (the core's flight-software mode) the failure ends the program, as std::thread
/// has no other way to report it.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#if defined(__cpp_exceptions)
#include <system_error>
#endif

namespace cw {

/// Most threads a batch uses (and the cap on a requested thread count).
inline constexpr unsigned kMaxThreads = 64;

/// How long the calling thread sleeps between two polls while it waits for the workers.
inline constexpr std::chrono::microseconds kCancelWaitStep{500};

/// The thread count for `count` items: `requested`, or the hardware concurrency when 0 (1 if
/// unknown), capped at kMaxThreads and at `count` (at least 1).
inline unsigned resolve_threads(unsigned requested, std::size_t count) noexcept {
  unsigned t = requested != 0 ? requested : std::thread::hardware_concurrency();
  if (t == 0) t = 1;
  if (t > kMaxThreads) t = kMaxThreads;
  if (std::size_t(t) > count) t = count > 0 ? unsigned(count) : 1u;
  return t;
}

/// Cooperative cancellation of one long call. The thread that owns the call (the one that made it)
/// calls check(), which runs the owner's poll function at most once per `period` and sets the flag
/// when it returns true; any thread may call cancel() and cancelled(). No heap, no exceptions.
class Cancellation {
 public:
  /// Returns true to cancel. Called on the owning thread only.
  using Poll = bool (*)(void* context) noexcept;

  Cancellation() noexcept = default;
  Cancellation(Poll poll, void* context, std::chrono::steady_clock::duration period) noexcept
      : poll_(poll), context_(context), period_(period), next_(std::chrono::steady_clock::now() + period) {}
  Cancellation(const Cancellation&) = delete;
  Cancellation& operator=(const Cancellation&) = delete;

  void cancel() noexcept { flag_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const noexcept { return flag_.load(std::memory_order_relaxed); }

  /// On the owning thread: polls when the period has elapsed; returns cancelled().
  bool check() noexcept {
    if (cancelled()) return true;
    if (poll_ == nullptr) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + period_;
    if (poll_(context_)) cancel();
    return cancelled();
  }

 private:
  std::atomic<bool> flag_{false};
  Poll poll_ = nullptr;
  void* context_ = nullptr;
  std::chrono::steady_clock::duration period_{};
  std::chrono::steady_clock::time_point next_{};
};

/// True when `cancel` is given and set (polling first when `owner`, the calling thread).
inline bool stop_requested(Cancellation* cancel, bool owner) noexcept {
  if (cancel == nullptr) return false;
  return owner ? cancel->check() : cancel->cancelled();
}

namespace detail {

/// Start of chunk i of `chunks` over [0, count) (file comment).
inline std::size_t chunk_begin(std::size_t count, std::size_t chunks, std::size_t i) noexcept {
  const std::size_t extra = count % chunks;
  return count / chunks * i + (i < extra ? i : extra);
}

/// One chunk [b, e): in one call without cancellation, else in blocks of `grain` items with a stop
/// check before each.
template <typename Body>
int run_chunk(const Body& body, std::size_t b, std::size_t e, Cancellation* cancel,
              std::size_t grain, bool owner) {
  if (cancel == nullptr) return body(b, e);
  int flags = 0;
  for (std::size_t s = b; s < e; s += grain) {
    if (stop_requested(cancel, owner)) break;
    flags |= body(s, e - s < grain ? e : s + grain);
  }
  return flags;
}

}  // namespace detail

/// Runs `body(begin, end)` (returning an int of problem flags) over [0, count) in
/// resolve_threads(threads, count) contiguous chunks, the calling thread taking the first, and
/// returns the flags OR-ed. `body` must be safe to call concurrently on disjoint ranges.
/// With `cancel` (file comment) a chunk is run in blocks of `grain` (>= 1) items and the run stops
/// early once `cancel` is set: test cancel->cancelled() afterwards.
template <typename Body>
int parallel_for(std::size_t count, unsigned threads, const Body& body,
                 Cancellation* cancel = nullptr, std::size_t grain = 1) {
  if (count == 0) return 0;
  if (grain == 0) grain = 1;
  const std::size_t chunks = resolve_threads(threads, count);
  if (chunks == 1) return detail::run_chunk(body, 0, count, cancel, grain, true);
  std::thread pool[kMaxThreads];
  int flags[kMaxThreads] = {};
  std::atomic<std::size_t> running{0};
  for (std::size_t i = 1; i < chunks; ++i) {
    const std::size_t b = detail::chunk_begin(count, chunks, i);
    const std::size_t e = detail::chunk_begin(count, chunks, i + 1);
    int* f = &flags[i];
    auto work = [&body, &running, f, b, e, cancel, grain] {
      *f = detail::run_chunk(body, b, e, cancel, grain, false);
      running.fetch_sub(1, std::memory_order_release);
    };
    running.fetch_add(1, std::memory_order_relaxed);
#if defined(__cpp_exceptions)
    try {
      pool[i] = std::thread(work);
    } catch (const std::system_error&) {
      running.fetch_sub(1, std::memory_order_relaxed);
      *f = detail::run_chunk(body, b, e, cancel, grain, true);
    }
#else
    pool[i] = std::thread(work);
#endif
  }
  flags[0] = detail::run_chunk(body, 0, detail::chunk_begin(count, chunks, 1), cancel, grain, true);
  if (cancel != nullptr) {
    // Keep polling while the workers finish, so that a cancellation is still seen.
    while (running.load(std::memory_order_acquire) != 0) {
      cancel->check();
      std::this_thread::sleep_for(kCancelWaitStep);
    }
  }
  int all = flags[0];
  for (std::size_t i = 1; i < chunks; ++i) {
    if (pool[i].joinable()) pool[i].join();
    all |= flags[i];
  }
  return all;
}

}  // namespace cw
