// What move_base does for one robot: goal state machine (actionlib statuses), global planning on
// the robot's own costmap, path following within the velocity limits, and the abort rules.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/costmap.h"
#include "tmrrt/sim/grid_planner.h"
#include "tmrrt/sim/kinematics.h"

namespace tmrrt::sim {

using assigner::GoalStatus;

/// Why the navigator aborted its last goal.
enum class AbortCause {
  None,        ///< the last goal was not aborted
  NoPlan,      ///< no plan to the goal for planner_patience (goal unreachable on the costmap)
  NoProgress,  ///< a plan, but the robot did not move progress_distance within progress_timeout
  Fault,       ///< abort() from outside (a fault schedule)
};
const char* toString(AbortCause c);

/// \brief move_base-like navigator. A new goal is PENDING until the next update(), then ACTIVE; it
/// ends SUCCEEDED within goal_tolerance (xy only), ABORTED when no plan was found for
/// planner_patience or the robot did not move progress_distance within progress_timeout,
/// PREEMPTED on cancel(), REJECTED when the goal is not finite or lies outside the map. Replans at
/// planner_frequency and whenever the current path crosses a lethal cell. A goal in an obstacle's
/// inflation or cut off from the robot is replaced by the reachable planning cell nearest to it
/// within plan_tolerance (navfn's default_tolerance); reaching that cell succeeds, and once chosen
/// it stays the target while it is reachable.
class Navigator {
 public:
  Navigator(const NavigatorParams& nav, const RobotParams& robot, Costmap& costmap);

  void setGoal(const Pose2D& goal, double now);
  void cancel(double now);
  /// Abort the current goal now (a fault: the navigator gives up), if it is PENDING or ACTIVE.
  void abort(double now);
  /// One control step at the robot's believed pose (map frame); returns the velocity command.
  Twist update(const Pose2D& pose, double now);
  /// Other robots the LiDAR sees now (`seen`, centres in the map frame [m]) and whether a map-frame
  /// point is in the LiDAR's range and line of sight now. The plans avoid the robots like the map's
  /// obstacles, without entering the map (a costmap's obstacle layer): a robot stays where it was
  /// last seen until that spot is in sight without a robot (clearing by raytracing) or, once per
  /// goal, a plan fails with robots out of sight in the costmap (move_base's clear-costmap
  /// recovery). Without the
  /// memory, a robot parked in a corridor that went in and out of sight turned the others back and
  /// forth between the corridor and a detour for good.
  void observeRobots(const std::vector<Eigen::Vector2d>& seen,
                     const std::function<bool(const Eigen::Vector2d&)>& in_sight);
  /// The costmap changed: check the path ahead for lethal cells (replan at the next update).
  void checkPathBlocked();

  /// Other robots the plans avoid: those in sight now, then those remembered (map frame [m]).
  const std::vector<Eigen::Vector2d>& robotsInCostmap() const { return robots_; }
  GoalStatus status() const { return status_; }
  /// Why the last goal was aborted (None unless status() is ABORTED).
  AbortCause abortCause() const { return abort_cause_; }
  /// A plan to the current goal exists (false while planning fails).
  bool hasPath() const { return have_path_; }
  double statusStamp() const { return status_stamp_; }
  const Pose2D& goal() const { return goal_; }
  /// Current path, map frame [m].
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  std::size_t plans() const { return plans_; }
  std::size_t expanded() const { return expanded_; }

 private:
  void finish(GoalStatus s, double now, AbortCause cause = AbortCause::None);
  bool replan(const Pose2D& pose);
  /// Recovery `step` of recovery_behaviors at `position` [m, map frame]: 0 forgets the remembered
  /// robots farther than 3 m, 1 every remembered robot out of sight.
  void recover(const Eigen::Vector2d& position, int step);
  Twist follow(const Pose2D& pose);

  NavigatorParams nav_;
  RobotParams robot_;
  Costmap& costmap_;
  GridPlanner planner_;
  GoalStatus status_{GoalStatus::NoGoal};
  AbortCause abort_cause_{AbortCause::None};
  double status_stamp_{-1.};
  Pose2D goal_;
  std::vector<int> cells_;
  std::vector<Eigen::Vector2d> robots_;  ///< other robots where last seen (map frame [m])
  std::size_t robots_seen_{0};           ///< the first robots_seen_ of them are in sight now
  bool robots_cleared_{false};  ///< the recovery forgot the robots out of sight (this goal)
  std::vector<Eigen::Vector2d>
      failed_robots_;               ///< the robots in the costmap at the last failed plan
  Eigen::Vector2d target_{0., 0.};  ///< where the path ends: the goal or its substitute [m]
  int substitute_{-1};  ///< planning cell that replaced the goal (plan_tolerance), -1 none yet
  std::vector<Eigen::Vector2d> path_;
  std::vector<int> path_cells_;  ///< planning cell of each path point (-1 off the grid)
  std::size_t path_index_{0};
  bool have_path_{false};
  bool replan_now_{false};
  double next_plan_{0.};
  double fail_since_{-1.};
  int recoveries_{0};                    ///< recoveries run for this goal (recovery_behaviors)
  std::uint64_t failed_version_{~0ull};  ///< costmap version of the last failed plan
  int failed_start_{-1};                 ///< its start cell
  Eigen::Vector2d progress_pos_{0., 0.};
  double progress_time_{0.};   ///< [s] last progress, shifted by the time spent without a path
  double progress_stamp_{0.};  ///< [s] previous update()
  std::size_t plans_{0}, expanded_{0};
};

}  // namespace tmrrt::sim
