// Livelock guard of the pipeline: a goal spot that robots keep being sent to without the map
// around it changing (the navigator aborts it, or the robot reaches it and the frontier stays) is
// put on the invalid list, so that every strategy moves on; a goal the robot drives to without
// ever getting nearer (a route that a drifting map closes and opens again) is given up. Not in the
// paper or the reference code; the invalid list's lifetimes (pipeline.invalid_ttl, invalid_retries)
// decide when such a spot is tried again.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/strategy.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief What the guard counts.
struct GoalProgressParams {
  /// Goals that ended without progress at one spot before the spot is listed invalid; 0 = off.
  int strikes{3};
  /// A goal made progress when the unknown area within `info_radius` of its spot fell between its
  /// start and its end, by at least this share or to below `min_info_gain` [m^2].
  double min_progress{0.1};
  double info_radius{1.0};    ///< [m] (exploration.info_radius)
  double min_info_gain{0.2};  ///< [m^2] (filter.min_info_gain)
  double spot_radius{0.5};    ///< [m] goals this close count as one spot (invalid_distance)
  /// [m] a goal ended with its robot this close to it counts as reached; a goal abandoned farther
  /// away (an interruption, a timeout on the way) is no strike unless the navigator failed it.
  double reach_radius{1.0};
  /// [s] a goal whose robot came no `approach_step` nearer to it (straight line) for this long is
  /// stalled: the caller cancels it; 0 = off.
  double approach_timeout{120.0};
  double approach_step{0.5};  ///< [m]
};

/// \brief Watches each robot's goals across cycles (from the strategy's RobotState bookkeeping).
class GoalProgressMonitor {
 public:
  explicit GoalProgressMonitor(const GoalProgressParams& params = {}, std::size_t robots = 0);

  /// After a decision cycle: `robots` is the bookkeeping the strategy left (has_goal, goal,
  /// goal_start, pose, the navigator's status), `map` the cleaned merged map. A goal ended when
  /// the robot has no open goal any more, its navigator reported it succeeded or failed, or it was
  /// sent one farther than spot_radius from it; a new goal within spot_radius of a goal still
  /// running is its continuation. An end is a strike when the unknown
  /// area at the spot did not shrink and the navigator failed the goal or the robot stood within
  /// reach_radius of it. Spots whose strikes reach params.strikes are appended to `invalid` (and
  /// their count starts again). Returns how many were appended.
  std::size_t update(const std::vector<RobotState>& robots, const map2d::Map2D& map,
                     std::vector<Eigen::Vector2d>& invalid);

  /// After update(): the robots whose open goal is stalled at `now` [s] (see approach_timeout),
  /// in index order. Each such goal is ended here - a strike on its spot unless the unknown area
  /// there shrank, appended to `invalid` as update() does - and the caller cancels it. `listed`
  /// is increased by the spots appended.
  std::vector<std::size_t> stalled(const std::vector<RobotState>& robots, const map2d::Map2D& map,
                                   double now, std::vector<Eigen::Vector2d>& invalid,
                                   std::size_t& listed);

  /// Spots listed so far (for logs and tests).
  std::size_t listed() const { return listed_; }
  void reset(std::size_t robots);

 private:
  struct Active {
    bool open{false};
    Eigen::Vector2d spot{0., 0.};  ///< [m] world frame
    double gain_at_start{0.};      ///< [m^2]
    /// [s] goal_start of the goal (kept after it ended: the same goal is not opened twice)
    double start{-1e300};
    /// [m] the robot's straight-line distance to the spot when it last came approach_step nearer
    /// (infinite until stalled() first sees the goal)
    double closest{std::numeric_limits<double>::infinity()};
    double closest_time{0.};  ///< [s] when that was (stalled()'s clock)
  };
  struct Spot {
    Eigen::Vector2d position{0., 0.};
    int strikes{0};
  };
  /// Did the goal at `a` make progress by now?
  bool progressed(const Active& a, const map2d::Map2D& map) const;
  void strike(const Eigen::Vector2d& spot, std::vector<Eigen::Vector2d>& invalid,
              std::size_t& appended);

  GoalProgressParams p_;
  std::vector<Active> active_;
  std::vector<Spot> spots_;
  std::size_t listed_{0};
};

}  // namespace tmrrt::assigner
