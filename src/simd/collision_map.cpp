// The compiled Strategy II grid (collision_map.hpp): cw::collision_map's checks and shared t_c
// factors, then (direction block, t_c) items through collision_lanes_cases.
#include "collision_map.hpp"

#include <limits>
#include <vector>

#include "collision_lanes.hpp"

namespace cw::simd {

namespace {

/// The work items, item j -> (direction block j / n_tc, t_c index j % n_tc): each block runs every
/// t_c in turn (collision_map.hpp, "Order of work").
struct ItemOrder {
  std::size_t blocks = 0;  ///< direction blocks, ceil(n_theta n_phi / W)
  std::size_t n_tc = 0;

  [[nodiscard]] std::size_t count() const noexcept { return blocks * n_tc; }
};

/// What every thread reads: the grid, its outputs, the shared factors (null when over budget).
template <typename Scalar>
struct MapWork {
  static constexpr std::size_t kLanes = std::size_t(detail::kCollisionLanes<Scalar>);
  const CollisionGrid<Scalar>& grid;
  const CollisionMapOutput<Scalar>& out;
  Isa isa;
  ItemOrder order;
  const detail::CollisionTime<Scalar>* times;  ///< per t_c, or null
  const Vec3<Scalar>* r0;                      ///< per direction, or null
};

/// The sphere point of direction d = i_theta * n_phi + i_phi (collision_map_range's call).
template <typename Scalar>
Vec3<Scalar> direction(const CollisionGrid<Scalar>& g, std::size_t d) noexcept {
  return sphere_point_rsw(g.r0, g.theta_deg[d / g.n_phi], g.phi_deg[d % g.n_phi]);
}

/// The block's `count` cases (directions d0 ...) at t_c index i_tc into their places of `out`.
template <typename Scalar>
void store_block(const CollisionLaneCases<Scalar>& c, std::size_t count, std::size_t d0, std::size_t i_tc,
                 std::size_t n_tc, const CollisionMapOutput<Scalar>& out) noexcept {
  for (std::size_t l = 0; l < count; ++l) {
    const std::size_t k = (d0 + l) * n_tc + i_tc;
    out.status[k] = c.status[l];
    if (out.v0) {
      out.v0[3 * k] = c.v0x[l];
      out.v0[3 * k + 1] = c.v0y[l];
      out.v0[3 * k + 2] = c.v0z[l];
    }
    if (out.speed) out.speed[k] = c.speed[l];
    if (out.r_max) out.r_max[k] = c.r_max[l];
    if (out.t_r_max) out.t_r_max[k] = c.t_r_max[l];
    if (out.y_max) out.y_max[k] = c.y_max[l];
  }
}

/// Items [begin, end) of the work (one thread's share, or a cancellation grain of it).
template <typename Scalar>
void map_items(const MapWork<Scalar>& w, std::size_t begin, std::size_t end) noexcept {
  constexpr std::size_t kW = MapWork<Scalar>::kLanes;
  const CollisionGrid<Scalar>& g = w.grid;
  const std::size_t directions = g.n_theta * g.n_phi;
  const Scalar min_rcond = TargetingOptions<Scalar>{}.min_rcond;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  detail::CollisionTime<Scalar> local_time;  // when the shared factors were over budget
  Vec3<Scalar> local_r0[kW];
  std::size_t local_tc = kNone, local_block = kNone;
  CollisionLaneCases<Scalar> cases;
  for (std::size_t j = begin; j < end; ++j) {
    const std::size_t block = j / g.n_tc, i_tc = j % g.n_tc;
    const std::size_t d0 = block * kW;
    const std::size_t count = directions - d0 < kW ? directions - d0 : kW;
    const Vec3<Scalar>* r0 = w.r0 ? w.r0 + d0 : local_r0;
    if (!w.r0 && block != local_block) {
      local_block = block;
      for (std::size_t l = 0; l < count; ++l) local_r0[l] = direction(g, d0 + l);
    }
    if (!w.times && i_tc != local_tc) {
      local_tc = i_tc;
      detail::collision_time(local_time, g.tc[i_tc], g.n, min_rcond);
    }
    const detail::CollisionTime<Scalar>& ct = w.times ? w.times[i_tc] : local_time;
    collision_lanes_cases(w.isa, ct, r0, count, cases);  // (the level was checked: cannot fail)
    store_block(cases, count, d0, i_tc, g.n_tc, w.out);
  }
}

template <typename Scalar>
Error map(Isa isa, const CollisionGrid<Scalar>& grid, const CollisionMapOutput<Scalar>& out,
          unsigned threads, Cancellation* cancel) {
  if (const Error e = detail::check_collision_map(grid, out); !e.ok()) return e;
  if (!isa_available(isa)) {
    return {Status::kInvalidArgument, "isa: instruction set not available in this build or on this CPU"};
  }
  if (grid.size() == 0) return {};
  constexpr std::size_t kW = MapWork<Scalar>::kLanes;
  const std::vector<detail::CollisionTime<Scalar>> times = detail::collision_times(grid);
  const std::size_t directions = grid.n_theta * grid.n_phi;
  std::vector<Vec3<Scalar>> r0;
  if (directions <= kCollisionMapPointBudget / sizeof(Vec3<Scalar>)) {
    r0.resize(directions);
    for (std::size_t d = 0; d < directions; ++d) r0[d] = direction(grid, d);
  }
  const MapWork<Scalar> work{grid, out, isa, ItemOrder{(directions + kW - 1) / kW, grid.n_tc},
                             times.empty() ? nullptr : times.data(), r0.empty() ? nullptr : r0.data()};
  // A cancellation check every ~kCollisionMapGrain cases, as collision_map.
  const std::size_t grain = kCollisionMapGrain / kW > 0 ? kCollisionMapGrain / kW : 1;
  parallel_for(work.order.count(), threads, [&work](std::size_t begin, std::size_t end) {
    map_items(work, begin, end);
    return 0;
  }, cancel, grain);
  return detail::collision_map_end(cancel);
}

}  // namespace

Error collision_map(const CollisionGrid<double>& grid, const CollisionMapOutput<double>& out,
                    unsigned threads, Cancellation* cancel) {
  return map(active_isa(), grid, out, threads, cancel);
}

Error collision_map(const CollisionGrid<float>& grid, const CollisionMapOutput<float>& out,
                    unsigned threads, Cancellation* cancel) {
  return map(active_isa(), grid, out, threads, cancel);
}

Error collision_map(Isa isa, const CollisionGrid<double>& grid, const CollisionMapOutput<double>& out,
                    unsigned threads, Cancellation* cancel) {
  return map(isa, grid, out, threads, cancel);
}

Error collision_map(Isa isa, const CollisionGrid<float>& grid, const CollisionMapOutput<float>& out,
                    unsigned threads, Cancellation* cancel) {
  return map(isa, grid, out, threads, cancel);
}

}  // namespace cw::simd
