// One simulated robot: true pose, drive, LiDAR, its own map, costmap and navigator.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/costmap.h"
#include "tmrrt/sim/kinematics.h"
#include "tmrrt/sim/lidar.h"
#include "tmrrt/sim/navigator.h"
#include "tmrrt/sim/occupancy_mapper.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {

/// \brief Faults a scenario may inject into a robot (all off by default). The simulation reads them
/// every step: speed_factor scales the velocity limits, stopped holds the robot still, map_muted
/// stops map publication, status_muted freezes the status the interface reports, pose_muted makes
/// the interface's pose(i) keep returning the last pose with its old stamp, navigator_down makes
/// navigatorAvailable(i) false and sendGoal refuse goals (cancel does nothing; a goal already
/// running goes on), abort_goals makes the navigator abort its current goal and every new goal at
/// once (ABORTED).
struct RobotFaults {
  double speed_factor{1.};
  bool stopped{false};
  bool map_muted{false};
  bool status_muted{false};
  bool pose_muted{false};
  bool navigator_down{false};
  bool abort_goals{false};
};

/// \brief One aborted goal: when, where (map frame), why, and where the robot was (world frame).
struct AbortRecord {
  double time{0.};  ///< [s]
  Pose2D goal;      ///< map frame
  AbortCause cause{AbortCause::None};
  Pose2D truth;  ///< the robot's true pose at the abort, world frame
};

/// \brief A robot's state. Its map frame is its start pose; `truth` is in the world frame and
/// `believed()` (what the navigator and the mapper use) in the map frame, off by the localisation
/// drift.
class SimRobot {
 public:
  SimRobot(std::size_t index, const Pose2D& start, const World& world, const SimConfig& config,
           std::uint64_t seed);

  /// The map frame grid covering the world's bounding box seen from `start`, plus a margin.
  static map2d::GridInfo mapGeometry(const World& world, const Pose2D& start, double resolution);

  Pose2D believed() const;
  /// Add localisation drift for a motion of `ds` [m] and `dyaw` [rad] (no-op when disabled).
  void drift(double ds, double dyaw);

  std::size_t index;
  Pose2D start;        ///< world frame
  Pose2D truth;        ///< world frame
  Twist twist;         ///< current body velocity
  Pose2D drift_error;  ///< believed - true, map frame
  std::mt19937_64 rng;
  OccupancyMapper mapper;
  Costmap costmap;
  Navigator navigator;
  MapPublisher publisher;
  Scan scan;
  std::vector<CellChange> changes;     ///< scratch of the last integration
  std::vector<Eigen::Vector2d> trace;  ///< world-frame path samples
  std::vector<Pose2D> goals;           ///< goals received (map frame)
  std::vector<AbortRecord> aborts;     ///< goals the navigator aborted, in order
  double distance{0.};                 ///< travelled [m]
  double yield_until{-1.};             ///< [s] backing off to let a robot with right of way pass
  RobotFaults faults;
  GoalStatus reported_status{GoalStatus::NoGoal};
  double reported_stamp{-1.};
  Pose2D reported_pose;            ///< last pose the interface handed out (map frame)
  double reported_pose_stamp{0.};  ///< its stamp [s]
  std::size_t kidnaps{0};          ///< times kidnapped

 private:
  LocalisationNoiseParams noise_;
};

}  // namespace tmrrt::sim
