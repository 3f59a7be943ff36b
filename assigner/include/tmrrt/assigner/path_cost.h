// Navigation cost as path length on the cleaned merged map: a grid Dijkstra from the robot through
// free cells (8-connected; a diagonal step needs both side cells free), and a per-robot cache that
// recomputes only when the map or the robot's start cell changed. The search is lazy: it settles
// cells only as far as the queries so far needed, and resumes where it stopped for the next query
// (the answers are those of the whole search, bit for bit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Shortest free-space path lengths [m] from one start to every free cell of a map.
class PathCostField {
 public:
  PathCostField() = default;
  /// Dijkstra on `map` (copied: the map may change afterwards) from `start` [m], on blocks of map
  /// cells at least `min_cell_size` [m] wide (0.05 m maps: 2 x 2 cells, a quarter of the work for
  /// path lengths within a block of the fine ones), a block free when all its cells are. When the
  /// start block is not free (the map cleanup can erode the free cells under a robot, a robot
  /// stands next to a wall), the search starts from every free block within
  /// `start_search_radius` [m], each seeded with its straight-line distance to the start.
  PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                double start_search_radius = 1.0, double min_cell_size = 0.1);

  /// Path length [m] from the start to `goal`: the goal cell's cost if free and reached, otherwise
  /// the best reached free cell within `goal_tolerance` [m] plus the straight remainder (a frontier
  /// centre may lie in an unknown cell just past the free border); +inf when unreachable. Settles
  /// the cells this needs (const: the answers do not depend on the order of the queries).
  double cost(const Eigen::Vector2d& goal, double goal_tolerance = 0.5) const;
  bool valid() const { return !dist_.empty(); }

 private:
  using Item = std::pair<float, std::uint32_t>;  ///< tentative cost [m], padded cell index
  /// Settle the cells whose cost is below `bound` [m], or up to cell `until` (padded index).
  void settle(double bound, std::size_t until = static_cast<std::size_t>(-1)) const;
  /// Padded index of search cell (x, y): the grid has a border of one non-free cell on every side.
  std::size_t padded(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * stride_ + static_cast<std::size_t>(x + 1);
  }

  map2d::GridInfo info_;             ///< the search grid (blocks of map cells)
  std::size_t stride_{0};            ///< padded row length [cells]
  float straight_{0.f};              ///< [m] one axis step
  float diagonal_{0.f};              ///< [m] one diagonal step
  std::vector<std::uint8_t> free_;   ///< 1 where free; padded
  mutable std::vector<float> dist_;  ///< [m] tentative, final once below open_'s top; +inf: none
  mutable std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open_;
};

/// \brief One cached PathCostField per robot.
class PathCostCache {
 public:
  /// The field for robot `i` on `map` from `start`; recomputed when the map object, its revision or
  /// the start cell changed.
  const PathCostField& field(std::size_t i, const std::shared_ptr<const map2d::Map2D>& map,
                             const Eigen::Vector2d& start);
  void clear() { entries_.clear(); }
  /// Number of Dijkstra runs so far (for tests of the cache).
  std::size_t computations() const { return computations_; }

 private:
  struct Entry {
    std::shared_ptr<const map2d::Map2D> map;  ///< held, so its address cannot be reused
    std::uint64_t revision{0};
    map2d::CellIndex start{};
    PathCostField field;
  };
  std::vector<Entry> entries_;
  std::size_t computations_{0};
};

/// \brief The navigation cost C of the strategies: straight-line distance (CostMode::Euclidean) or
/// path length on the map (CostMode::Path, one cached Dijkstra per robot).
class NavigationCost {
 public:
  void setMode(CostMode mode) { mode_ = mode; }
  CostMode mode() const { return mode_; }
  /// Cost [m] for robot `i` at `from` to reach `to` on `map`; +inf when unreachable (path mode). In
  /// path mode without a map, falls back to the straight line.
  double cost(std::size_t i, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
              const std::shared_ptr<const map2d::Map2D>& map);
  void reset() { cache_.clear(); }
  const PathCostCache& cache() const { return cache_; }

 private:
  CostMode mode_{CostMode::Euclidean};
  PathCostCache cache_;
};

}  // namespace tmrrt::assigner
