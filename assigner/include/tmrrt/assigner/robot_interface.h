// The interface an exploration system drives: one fleet of robots, each with its own map, pose,
// navigator (move_base semantics) and a shared clock. The simulator (sim/) implements it, and so
// does the ROS wrapper (plugins/) over topics, tf2 and actionlib; the exploration pipeline uses
// nothing else, so the same classes run in both.
//
// Frames: every robot maps in its own frame `<robot>/map` whose origin is the robot's start pose
// (as gmapping does). Poses and goals at this interface are in that frame. The transform from a
// robot's map frame to the shared world frame is its initial pose in the world, when known;
// otherwise the map merger estimates it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// A planar pose: position [m] and heading [rad].
struct Pose2D {
  double x{0.};
  double y{0.};
  double yaw{0.};
};

/// Navigator status, numbered as actionlib_msgs/GoalStatus; `NoGoal` before the first goal.
enum class GoalStatus : std::int8_t {
  NoGoal = -1,
  Pending = 0,
  Active = 1,
  Preempted = 2,
  Succeeded = 3,
  Aborted = 4,
  Rejected = 5,
  Preempting = 6,
  Recalling = 7,
  Recalled = 8,
  Lost = 9,
};

/// True while the navigator works on a goal (PENDING, ACTIVE, or a cancel in progress).
inline bool isBusy(GoalStatus s) {
  return s == GoalStatus::Pending || s == GoalStatus::Active || s == GoalStatus::Preempting ||
         s == GoalStatus::Recalling;
}
/// True for the terminal states move_base reports on failure (ABORTED, REJECTED, LOST).
inline bool isFailure(GoalStatus s) {
  return s == GoalStatus::Aborted || s == GoalStatus::Rejected || s == GoalStatus::Lost;
}
const char* toString(GoalStatus s);

/// A robot's map as last received, with the time it arrived [s, interface clock].
struct MapSnapshot {
  std::shared_ptr<const map2d::Map2D> map;  ///< null until the first map arrived
  double stamp{-1.};
};

/// A robot's pose in its own map frame, with the time it was measured [s].
struct PoseStamped2D {
  Pose2D pose;
  double stamp{-1.};
};

/// The navigator status with the time it was last reported [s].
struct StatusStamped {
  GoalStatus status{GoalStatus::NoGoal};
  double stamp{-1.};
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  /// Current time [s] of the interface's clock (simulated time or ros::Time); never a wall clock.
  virtual double now() const = 0;
  virtual std::size_t robotCount() const = 0;
  /// Robot name as in its namespace, e.g. "robot_1" (robots are numbered from 1).
  virtual std::string robotName(std::size_t i) const = 0;

  /// The robot's start pose in the world frame, when known (nullopt: to be estimated).
  virtual std::optional<Pose2D> initialPose(std::size_t i) const = 0;
  /// The robot's latest map, in its own map frame.
  virtual MapSnapshot map(std::size_t i) const = 0;
  /// The robot's latest pose in its own map frame; nullopt when none is available.
  virtual std::optional<PoseStamped2D> pose(std::size_t i) const = 0;
  /// The robot's navigator status as last reported.
  virtual StatusStamped goalStatus(std::size_t i) const = 0;

  /// Send a navigation goal in the robot's own map frame; replaces the current goal. Returns false
  /// when the goal could not be sent at all (no navigator connected).
  virtual bool sendGoal(std::size_t i, const Pose2D& goal) = 0;
  /// Cancel the robot's current goal (a real cancel: the navigator reports PREEMPTED).
  virtual void cancelGoal(std::size_t i) = 0;
  /// Is a navigator reachable for this robot (e.g. the move_base action server is connected)?
  virtual bool navigatorAvailable(std::size_t i) const = 0;
};

}  // namespace tmrrt::assigner
