#include <catch2/catch.hpp>

#include <thread>
#include <vector>

#include "cw/parallel.hpp"

TEST_CASE("resolve_threads: 0 is the hardware, capped at kMaxThreads and the item count", "[parallel]") {
  const unsigned hw = std::thread::hardware_concurrency();
  const unsigned expect = hw == 0 ? 1u : (hw > cw::kMaxThreads ? cw::kMaxThreads : hw);
  CHECK(cw::resolve_threads(0, 1000000) == expect);
  CHECK(cw::resolve_threads(3, 1000000) == 3u);
  CHECK(cw::resolve_threads(1000, 1000000) == cw::kMaxThreads);
  CHECK(cw::resolve_threads(8, 5) == 5u);
  CHECK(cw::resolve_threads(8, 0) == 1u);
}

TEST_CASE("parallel_for: every item exactly once, flags OR-ed, for any thread count", "[parallel]") {
  for (unsigned threads = 1; threads <= 9; ++threads) {
    for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(8),
                              std::size_t(63), std::size_t(1000)}) {
      std::vector<int> hits(count, 0);
      std::vector<int> chunk_of(count, -1);
      const int flags = cw::parallel_for(count, threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
          ++hits[i];
          chunk_of[i] = int(b);
        }
        return (b <= 7 && 7 < e) ? 4 : 1;
      });
      INFO("threads " << threads << " count " << count);
      for (std::size_t i = 0; i < count; ++i) CHECK(hits[i] == 1);
      CHECK(flags == (count == 0 ? 0 : (count > 7 ? (threads == 1 ? 4 : 5) : 1)));
      // Chunks are contiguous, cover [0, count), and their sizes differ by at most one (the first
      // ones longer); item i ran in the chunk that contains it.
      const std::size_t chunks = cw::resolve_threads(threads, count);
      CHECK(cw::detail::chunk_begin(count, chunks, chunks) == count);
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::size_t b = cw::detail::chunk_begin(count, chunks, c);
        const std::size_t e = cw::detail::chunk_begin(count, chunks, c + 1);
        CHECK((e - b == count / chunks || e - b == count / chunks + 1));
        for (std::size_t i = b; i < e; ++i) CHECK(chunk_of[i] == int(b));
      }
    }
  }
}
