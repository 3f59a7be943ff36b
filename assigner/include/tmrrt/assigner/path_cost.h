// Navigation cost as path length on the cleaned merged map: a grid Dijkstra from the robot through
// free cells (8-connected; a diagonal step needs both side cells free), and a per-robot cache that
// recomputes only when the map or the robot's start cell changed. The search is lazy: it settles
// cells only as far as the queries so far needed, and resumes where it stopped for the next query
// (the answers are those of the whole search, bit for bit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief The search grid of PathCostField: blocks of f x f map cells, f the largest whole number
/// with f * resolution <= min_cell_size (at least 1), a block free when all its cells are; with a
/// border of one non-free block on every side. One per map revision, shared by every robot's field.
struct PathCostGrid {
  PathCostGrid() = default;
  PathCostGrid(const map2d::Map2D& map, double min_cell_size = 0.1);
  /// Padded index of block (x, y).
  std::size_t padded(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * stride + static_cast<std::size_t>(x + 1);
  }
  bool isFree(int x, int y) const {
    return x >= 0 && y >= 0 && x < info.width && y < info.height && free[padded(x, y)];
  }
  map2d::GridInfo info;            ///< the blocks: width, height, resolution [m], origin [m]
  std::size_t stride{0};           ///< padded row length [blocks]
  std::vector<std::uint8_t> free;  ///< 1 where free; padded
};

/// \brief Shortest free-space path lengths [m] from one start to every free cell of a map.
class PathCostField {
 public:
  PathCostField() = default;
  /// Dijkstra on `map` (copied: the map may change afterwards) from `start` [m], on blocks of map
  /// cells at least `min_cell_size` [m] wide (PathCostGrid; 0.05 m maps: 2 x 2 cells, a quarter
  /// of the work for path lengths within a block of the fine ones). When the start block is not
  /// free (the map cleanup can erode the free cells under a robot, a robot stands next to a wall),
  /// the search starts from every free block within `start_search_radius` [m], each seeded with
  /// its straight-line distance to the start.
  PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                double start_search_radius = 1.0, double min_cell_size = 0.1);
  /// The same search on a grid made already; the field's buffers are reused.
  void start(std::shared_ptr<const PathCostGrid> grid, const Eigen::Vector2d& start,
             double start_search_radius = 1.0);

  /// Path length [m] from the start to `goal`: the goal cell's cost if free and reached, otherwise
  /// the best reached free cell within `goal_tolerance` [m] plus the straight remainder (a frontier
  /// centre may lie in an unknown cell just past the free border); +inf when unreachable. Settles
  /// the cells this needs (const: the answers do not depend on the order of the queries).
  double cost(const Eigen::Vector2d& goal, double goal_tolerance = 0.5) const;
  bool valid() const { return grid_ && !dist_.empty(); }

 private:
  using Item = std::pair<float, std::uint32_t>;  ///< tentative cost [m], padded cell index
  /// Settle the cells whose cost is below `bound` [m], or up to cell `until` (padded index).
  void settle(double bound, std::size_t until = static_cast<std::size_t>(-1)) const;
  void push(float d, std::size_t i) const;

  std::shared_ptr<const PathCostGrid> grid_;
  float straight_{0.f};              ///< [m] one axis step
  float diagonal_{0.f};              ///< [m] one diagonal step
  mutable std::vector<float> dist_;  ///< [m] tentative, final once below the heap's top; +inf: none
  mutable std::vector<Item> open_;   ///< min-heap (std::push_heap with std::greater)
};

/// \brief One cached PathCostField per robot.
class PathCostCache {
 public:
  /// The field for robot `i` on `map` from `start`; recomputed when the map object, its revision or
  /// the start cell changed.
  const PathCostField& field(std::size_t i, const std::shared_ptr<const map2d::Map2D>& map,
                             const Eigen::Vector2d& start);
  void clear() {
    entries_.clear();
    grid_map_.reset();
    grid_.reset();
  }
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
  std::shared_ptr<const map2d::Map2D> grid_map_;  ///< the map grid_ was made from
  std::uint64_t grid_revision_{0};
  std::shared_ptr<const PathCostGrid> grid_;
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
