// tmrrt::assigner::RobotInterface over ROS 1: the pipeline's view of a fleet of real (or Stage /
// Gazebo / tmrrt_sim_node) robots.
//
// Per robot <r> (defaults follow the reference stack; every name is a template in which "{robot}"
// is replaced by the robot's name):
//   map     /<r>/map (nav_msgs/OccupancyGrid) in frame <r>/map; a bad message is logged with the
//           robot and the field and dropped, the previous map is kept
//   pose    tf2 lookup <r>/map -> <r>/base_link (latest); a missing frame is logged, pose nullopt
//   goals   actionlib SimpleActionClient<move_base_msgs::MoveBaseAction> on /<r>/move_base; status
//           from the client's own callbacks (never a stale status list), cancel = cancelGoal()
//   start   /<r>/map_merge/init_pose_{x,y,yaw} [m, m, rad] (the reference merger's convention)
//   time    ros::Time (sim time works)
//
// Threads: map callbacks run on the callback queue of the NodeHandle given to the constructor (spin
// it: a nodelet manager does, a standalone node needs a spinner); each action client spins its own
// thread; the pipeline may call every method from any thread. Internal locks are never held while
// calling into actionlib, so its callbacks cannot deadlock against the pipeline's calls.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/param_reader.h"

namespace tf2_ros {
class Buffer;
class TransformListener;
}  // namespace tf2_ros

namespace tmrrt::plugins {

/// \brief Parameters of RosRobotInterface, read from the private namespace with these names.
struct RosRobotInterfaceParams {
  std::vector<std::string> robot_namelist;            ///< list or "robot_1,robot_2"
  std::string robot_map_topic{"/{robot}/map"};        ///< nav_msgs/OccupancyGrid per robot
  std::string robot_map_frame{"{robot}/map"};         ///< frame of the robot's own map
  std::string robot_base_frame{"{robot}/base_link"};  ///< the robot's body frame
  std::string robot_move_base_action{"/{robot}/move_base"};
  /// Prefix of the known start pose parameters (+ "x", "y", "yaw").
  std::string robot_init_pose_param{"/{robot}/map_merge/init_pose_"};
  int map_occupied_threshold{65};      ///< OccupancyGrid value >= this: occupied
  int map_free_threshold{19};          ///< OccupancyGrid value in [0, this]: free
  int max_map_cells{8192 * 8192};      ///< larger robot maps are refused [cells]
  bool check_goal_in_map{true};        ///< refuse goals outside the robot's map
  double navigator_check_period{1.0};  ///< [s, wall] how often action servers are checked
  double navigator_warn_period{10.0};  ///< [s, wall] repeat of the "no move_base" warning

  /// The parameter names above (for warnUnknownParams).
  static std::vector<std::string> keys();
  /// Reads and validates the parameters; throws ParamError naming the parameter.
  static RosRobotInterfaceParams read(ParamReader& reader);
  /// "{robot}" replaced by `robot` in `pattern`.
  static std::string expand(const std::string& pattern, const std::string& robot);
};

/// \brief RobotInterface implemented over topics, tf2 and actionlib for the robots of
/// `robot_namelist`; every robot is independent, so one missing navigator or map leaves the others
/// working.
class RosRobotInterface : public assigner::RobotInterface {
 public:
  /// Subscribes the maps, creates the action clients and reads the start poses. `tf` may be shared
  /// with the caller; when null, the interface owns a buffer and a listener.
  RosRobotInterface(ros::NodeHandle nh, RosRobotInterfaceParams params,
                    std::shared_ptr<tf2_ros::Buffer> tf = nullptr);
  ~RosRobotInterface() override;
  RosRobotInterface(const RosRobotInterface&) = delete;
  RosRobotInterface& operator=(const RosRobotInterface&) = delete;

  // --- RobotInterface -------------------------------------------------------------------------
  double now() const override;
  std::size_t robotCount() const override;
  std::string robotName(std::size_t i) const override;
  std::optional<assigner::Pose2D> initialPose(std::size_t i) const override;
  assigner::MapSnapshot map(std::size_t i) const override;
  std::optional<assigner::PoseStamped2D> pose(std::size_t i) const override;
  assigner::StatusStamped goalStatus(std::size_t i) const override;
  /// Refuses (false, logged with the robot) a non-finite goal, a goal outside the robot's current
  /// map (or before its first map) when check_goal_in_map, and a robot without a connected server.
  bool sendGoal(std::size_t i, const assigner::Pose2D& goal) override;
  void cancelGoal(std::size_t i) override;
  bool navigatorAvailable(std::size_t i) const override;

  // --- diagnostics ----------------------------------------------------------------------------
  /// The goal last sent to robot i while it is busy, else nullopt (for goal markers).
  std::optional<assigner::Pose2D> currentGoal(std::size_t i) const;
  /// Number of map messages refused for robot i, and the reason of the last one ("" if none).
  std::size_t rejectedMaps(std::size_t i) const;
  std::string lastMapError(std::size_t i) const;
  /// Why the last pose lookup of robot i failed ("" after a successful one).
  std::string lastPoseError(std::size_t i) const;
  /// Why the last sendGoal of robot i was refused ("" after a successful one).
  std::string lastGoalError(std::size_t i) const;
  const std::string& mapFrame(std::size_t i) const;
  const std::string& baseFrame(std::size_t i) const;
  const RosRobotInterfaceParams& params() const { return params_; }

 private:
  struct Robot;
  Robot& robot(std::size_t i) const;
  void checkNavigators();

  RosRobotInterfaceParams params_;
  ros::NodeHandle nh_;
  std::shared_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<std::unique_ptr<Robot>> robots_;
  ros::SteadyTimer navigator_timer_;
};

}  // namespace tmrrt::plugins
