// Navigation cost as path length on the cleaned merged map: a grid Dijkstra from the robot through
// free cells (8-connected; a diagonal step needs both side cells free), and a per-robot cache that
// recomputes only when the map or the robot's start cell changed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Shortest free-space path lengths [m] from one start to every free cell of a map.
class PathCostField {
 public:
  PathCostField() = default;
  /// Run Dijkstra on `map` from `start` [m]. When the start cell is not free (the map cleanup can
  /// erode the free cells under a robot), the search starts from every free cell within
  /// `start_search_radius` [m], each seeded with its straight-line distance to the start.
  PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                double start_search_radius = 1.0);

  /// Path length [m] from the start to `goal`: the goal cell's cost if free and reached, otherwise
  /// the best reached free cell within `goal_tolerance` [m] plus the straight remainder (a frontier
  /// centre may lie in an unknown cell just past the free border); +inf when unreachable.
  double cost(const Eigen::Vector2d& goal, double goal_tolerance = 0.5) const;
  bool valid() const { return !dist_.empty(); }

 private:
  map2d::GridInfo info_;
  std::vector<float> dist_;  ///< [m], +inf where not reached; row-major as the map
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
