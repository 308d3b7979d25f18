#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "cw/collision_batch.hpp"
#include "cw/maneuver.hpp"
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

namespace {

struct PollCount {
  int calls = 0;
  int cancel_at = -1;  // the poll that asks to cancel (-1: never)
};

bool count_polls(void* context) noexcept {
  auto* p = static_cast<PollCount*>(context);
  return ++p->calls == p->cancel_at;
}

}  // namespace

TEST_CASE("parallel_for with a Cancellation: without a request every item runs once, in blocks",
          "[parallel]") {
  for (unsigned threads = 1; threads <= 5; ++threads) {
    const std::size_t count = 1000;
    std::vector<int> hits(count, 0);
    std::vector<std::size_t> block_sizes(count, 0);
    PollCount polls;
    cw::Cancellation cancel(&count_polls, &polls, std::chrono::nanoseconds(0));
    const int flags = cw::parallel_for(count, threads, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        ++hits[i];
        block_sizes[i] = e - b;
      }
      return 2;
    }, &cancel, 64);
    INFO("threads " << threads);
    CHECK(flags == 2);
    CHECK_FALSE(cancel.cancelled());
    for (std::size_t i = 0; i < count; ++i) {
      CHECK(hits[i] == 1);
      CHECK(block_sizes[i] <= 64);
    }
    CHECK(polls.calls >= 1);  // the calling thread polled (period 0: before every block)
  }
}

TEST_CASE("parallel_for with a Cancellation: a request stops every thread at its next block",
          "[parallel]") {
  for (unsigned threads = 1; threads <= 4; ++threads) {
    const std::size_t count = 100000, grain = 10;
    std::vector<int> hits(count, 0);
    PollCount polls;
    polls.cancel_at = 3;  // the third poll of the calling thread cancels
    cw::Cancellation cancel(&count_polls, &polls, std::chrono::nanoseconds(0));
    cw::parallel_for(count, threads, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) ++hits[i];
      std::this_thread::sleep_for(std::chrono::microseconds(50));  // blocks take time
      return 0;
    }, &cancel, grain);
    INFO("threads " << threads);
    CHECK(cancel.cancelled());
    std::size_t done = 0;
    for (int h : hits) {
      CHECK(h <= 1);
      done += std::size_t(h);
    }
    // the caller ran 2 blocks before the cancelling poll; each worker stopped within a few blocks
    // of the request (it sleeps 50 us a block while the caller polls and cancels)
    CHECK(done < count / 10);
  }
}

TEST_CASE("Cancellation: cancel() is seen by cancelled() and check(); a null poll never cancels",
          "[parallel]") {
  cw::Cancellation quiet;
  CHECK_FALSE(quiet.check());
  CHECK_FALSE(cw::stop_requested(nullptr, true));
  quiet.cancel();
  CHECK(quiet.cancelled());
  CHECK(quiet.check());
  CHECK(cw::stop_requested(&quiet, false));
  // a period longer than the test: the poll is never due
  PollCount polls;
  polls.cancel_at = 1;
  cw::Cancellation slow(&count_polls, &polls, std::chrono::hours(1));
  CHECK_FALSE(slow.check());
  CHECK(polls.calls == 0);
}

TEMPLATE_TEST_CASE("the long calls return Status::kCancelled when their Cancellation is set", "[parallel]",
                   float, double) {
  using S = TestType;
  const double n = std::sqrt(398600.4418 / std::pow(6378.0 + 220.0, 3));
  cw::Cancellation cancel;
  cancel.cancel();
  // collision_map: no case is computed
  const S theta[2] = {S(0), S(90)}, phi[2] = {S(30), S(60)}, tc[2] = {S(1500), S(2000)};
  std::uint8_t status[8] = {255, 255, 255, 255, 255, 255, 255, 255};
  const cw::CollisionGrid<S> grid{theta, 2, phi, 2, tc, 2, S(3), S(n)};
  cw::CollisionMapOutput<S> out;
  out.status = status;
  const cw::Error e = cw::collision_map(grid, out, 2, &cancel);
  CHECK(e.status == cw::Status::kCancelled);
  for (std::uint8_t st : status) CHECK(st == 255);
  // the design search and the direction search
  const cw::Vec3<S> r0 = cw::sphere_point_rsw(S(3), S(27), S(84));
  cw::Encounter<S> enc;
  enc.x0 << r0, cw::collision_velocity<S>(r0, S(2000), cw::MeanMotion<S>(S(n))).value;
  enc.n = S(n);
  enc.tc = S(2000);
  const cw::ManeuverVehicle<S> veh{S(780), S(650), S(0.01), S(0.1), S(0.5), cw::Thruster::kChief};
  cw::DesignOptions<S> opt;
  opt.metric = cw::MissMetric::kAtTc;
  opt.cancel = &cancel;
  CHECK(cw::design_min_propellant<S>(enc, veh, S(1), opt).status == cw::Status::kCancelled);
  opt.metric = cw::MissMetric::kClosestApproach;
  CHECK(cw::design_min_propellant<S>(enc, veh, S(1), opt).status == cw::Status::kCancelled);
  CHECK(cw::max_min_direction<S>(enc, veh, S(0), S(100), S(0.05), S(1900), S(2100), 64, &cancel)
            .status == cw::Status::kCancelled);
  // not cancelled: the same calls succeed
  cw::Cancellation idle;
  opt.cancel = &idle;
  opt.metric = cw::MissMetric::kAtTc;
  CHECK(cw::design_min_propellant<S>(enc, veh, S(1), opt).ok());
  CHECK(cw::collision_map(grid, out, 2, &idle).ok());
}
