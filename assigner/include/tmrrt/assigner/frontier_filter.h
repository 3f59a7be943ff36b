// The frontier filter: accumulates the points the RRT detectors report, clusters them with mean
// shift and keeps the cluster centres that are still frontiers of the cleaned merged map.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief A filtered frontier: a cluster centre [m, world frame] and its information gain I, the
/// unknown area within `info_radius` [m^2].
struct Frontier {
  Eigen::Vector2d position{0., 0.};
  double info_gain{0.};
};

/// Why the filter dropped a centre (counted per update, for logs and tests).
enum class DropReason : int {
  Explored = 0,  ///< known free and no unknown cell within window_radius
  Obstacle,      ///< an occupied cell within inflation_radius (the inflated obstacle zone)
  Isolated,  ///< no free cell within window_radius (all unknown: not reachable from known space)
  Invalid,   ///< within invalid_distance of a point of the invalid list
  LowGain,   ///< unknown area within gain_radius below min_info_gain
  Count
};
const char* toString(DropReason r);

/// \brief Stateful frontier filter (rrt_exploration's filter node as a class, with TM-RRT's map
/// checks): update() adds the newly detected points to the kept centres, re-clusters everything,
/// drops centres that are no longer frontiers and keeps the survivors as the state.
///
/// Drop rules, applied in this order to each centre c on the cleaned merged map:
///  1. Obstacle: an occupied cell within filter.inflation_radius of c (or c's own cell occupied).
///  2. Explored: no unknown cell within filter.window_radius of c (c's own cell included); the
///     paper's "known free" - a frontier centre lies on the free/unknown border, so only a centre
///     with no unknown space around it is explored.
///  3. Isolated: no free cell within filter.window_radius (TM-RRT's "window all unknown").
///  4. Invalid: within invalid_distance of a point of the invalid list.
///  5. LowGain: informationGain(c, filter.gain_radius) < filter.min_info_gain.
class FrontierFilter {
 public:
  FrontierFilter() = default;
  explicit FrontierFilter(const ExplorationParams& params) { configure(params); }
  /// Takes filter.*, info_radius and invalid_distance. Throws ParamError (validates the params).
  void configure(const ExplorationParams& params);

  /// Add `points` [m, world frame] detected since the last call, cluster, filter against `map` (the
  /// cleaned merged map) and the invalid list; returns the surviving centres with I computed within
  /// info_radius. `now` [s] is recorded (lastUpdate()). Non-finite points are ignored (counted in
  /// rejectedPoints()).
  std::vector<Frontier> update(const std::vector<Eigen::Vector2d>& points, const map2d::Map2D& map,
                               double now, const std::vector<Eigen::Vector2d>& invalid = {});

  /// Forget all accumulated points.
  void reset();

  /// The kept centres (the state carried to the next update).
  const std::vector<Eigen::Vector2d>& centres() const { return centres_; }
  /// How many centres the last update dropped for the given reason.
  std::size_t dropped(DropReason r) const { return dropped_[static_cast<int>(r)]; }
  std::size_t rejectedPoints() const { return rejected_points_; }
  double lastUpdate() const { return last_update_; }

  /// The drop test of one point (nullopt-like: DropReason::Count = kept).
  DropReason classify(const Eigen::Vector2d& c, const map2d::Map2D& map,
                      const std::vector<Eigen::Vector2d>& invalid) const;

 private:
  FilterParams p_;
  double info_radius_{1.0};       ///< [m]
  double invalid_distance_{0.5};  ///< [m]
  std::vector<Eigen::Vector2d> centres_;
  std::size_t dropped_[static_cast<int>(DropReason::Count)]{};
  std::size_t rejected_points_{0};
  double last_update_{-1.};  ///< [s]
};

}  // namespace tmrrt::assigner
