#include "tmrrt/plugins/ros_robot_interface.h"

#include <cmath>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/names.h>
#include <ros/ros.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace tmrrt::plugins {

namespace {

using assigner::GoalStatus;
using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

GoalStatus fromClientState(const actionlib::SimpleClientGoalState& s) {
  using S = actionlib::SimpleClientGoalState;
  switch (s.state_) {
    case S::PENDING:
      return GoalStatus::Pending;
    case S::ACTIVE:
      return GoalStatus::Active;
    case S::RECALLED:
      return GoalStatus::Recalled;
    case S::REJECTED:
      return GoalStatus::Rejected;
    case S::PREEMPTED:
      return GoalStatus::Preempted;
    case S::ABORTED:
      return GoalStatus::Aborted;
    case S::SUCCEEDED:
      return GoalStatus::Succeeded;
    case S::LOST:
      return GoalStatus::Lost;
  }
  return GoalStatus::Lost;
}

std::string stripSlash(std::string s) {
  while (!s.empty() && s.front() == '/') s.erase(s.begin());
  return s;
}

std::string fmt(double x, double y) {
  std::ostringstream s;
  s << "(" << x << ", " << y << ")";
  return s.str();
}

/// One warning per robot and period (ROS_WARN_THROTTLE throttles per call site, which would hide
/// every robot but the first).
bool throttle(ros::SteadyTime& last, double period) {
  const auto t = ros::SteadyTime::now();
  if (!last.isZero() && (t - last).toSec() < period) return false;
  last = t;
  return true;
}

}  // namespace

// --- parameters ---------------------------------------------------------------------------------

std::vector<std::string> RosRobotInterfaceParams::keys() {
  return {"robot_namelist",         "robot_map_topic",        "robot_map_frame",
          "robot_base_frame",       "robot_move_base_action", "robot_init_pose_param",
          "map_occupied_threshold", "map_free_threshold",     "max_map_cells",
          "check_goal_in_map",      "navigator_check_period", "navigator_warn_period"};
}

std::string RosRobotInterfaceParams::expand(const std::string& pattern, const std::string& robot) {
  static const std::string kKey = "{robot}";
  std::string out = pattern;
  for (auto pos = out.find(kKey); pos != std::string::npos;
       pos = out.find(kKey, pos + robot.size()))
    out.replace(pos, kKey.size(), robot);
  return out;
}

RosRobotInterfaceParams RosRobotInterfaceParams::read(ParamReader& r) {
  RosRobotInterfaceParams p;
  r.getNameList("robot_namelist", p.robot_namelist);
  if (p.robot_namelist.empty())
    throw ParamError(r.qualified("robot_namelist"), "must name at least one robot");
  std::set<std::string> seen;
  for (const auto& name : p.robot_namelist) {
    std::string error;
    if (!ros::names::validate(name, error))
      throw ParamError(r.qualified("robot_namelist"),
                       "has an invalid robot name '" + name + "': " + error);
    if (!seen.insert(name).second)
      throw ParamError(r.qualified("robot_namelist"), "names robot '" + name + "' twice");
  }
  const bool many = p.robot_namelist.size() > 1;
  auto pattern = [&](const std::string& key, std::string& value) {
    r.get(key, value, [&](const std::string& v) -> std::string {
      if (v.empty()) return "must not be empty";
      if (many && v.find("{robot}") == std::string::npos)
        return "must contain {robot} with several robots (else they would share '" + v + "')";
      return "";
    });
  };
  pattern("robot_map_topic", p.robot_map_topic);
  pattern("robot_map_frame", p.robot_map_frame);
  pattern("robot_base_frame", p.robot_base_frame);
  pattern("robot_move_base_action", p.robot_move_base_action);
  pattern("robot_init_pose_param", p.robot_init_pose_param);
  auto percent = [](const int& v) {
    return v < 0 || v > 100 ? std::string("must be in [0, 100]") : std::string();
  };
  r.get("map_occupied_threshold", p.map_occupied_threshold, percent);
  r.get("map_free_threshold", p.map_free_threshold, [&](const int& v) {
    if (v < 0 || v > 100) return std::string("must be in [0, 100]");
    if (v >= p.map_occupied_threshold)
      return "must be < map_occupied_threshold (" + std::to_string(p.map_occupied_threshold) + ")";
    return std::string();
  });
  r.get("max_map_cells", p.max_map_cells,
        [](const int& v) { return v <= 0 ? std::string("must be > 0") : std::string(); });
  r.get("check_goal_in_map", p.check_goal_in_map);
  auto positive = [](const double& v) {
    return !std::isfinite(v) || v <= 0. ? std::string("must be finite and > 0 [s]") : std::string();
  };
  r.get("navigator_check_period", p.navigator_check_period, positive);
  r.get("navigator_warn_period", p.navigator_warn_period, positive);
  return p;
}

// --- per-robot state ----------------------------------------------------------------------------

struct RosRobotInterface::Robot {
  std::string name, map_topic, map_frame, base_frame, action;
  std::optional<assigner::Pose2D> initial_pose;
  ros::Subscriber map_sub;
  std::unique_ptr<MoveBaseClient> client;

  std::mutex command_mutex;  ///< serialises sendGoal / cancelGoal (held while calling actionlib)
  mutable std::mutex mutex;  ///< guards the fields below (never held while calling actionlib)
  assigner::MapSnapshot map;
  std::size_t rejected_maps{0};
  std::string map_error, goal_error;
  mutable std::string pose_error;
  assigner::StatusStamped status;
  std::optional<assigner::Pose2D> goal;
  std::uint64_t generation{0};  ///< incremented per goal; callbacks of older goals are ignored
  bool connected{false};
  ros::SteadyTime last_map_warn, last_goal_warn, last_nav_warn;
  mutable ros::SteadyTime last_pose_warn;
};

RosRobotInterface::Robot& RosRobotInterface::robot(std::size_t i) const {
  if (i >= robots_.size())
    throw std::out_of_range("RosRobotInterface: robot index " + std::to_string(i) +
                            " >= " + std::to_string(robots_.size()) + " robots");
  return *robots_[i];
}

RosRobotInterface::RosRobotInterface(ros::NodeHandle nh, RosRobotInterfaceParams params,
                                     std::shared_ptr<tf2_ros::Buffer> tf)
    : params_(std::move(params)), nh_(std::move(nh)), tf_(std::move(tf)) {
  if (params_.robot_namelist.empty())
    throw ParamError("robot_namelist", "must name at least one robot");
  if (!tf_) {
    tf_ = std::make_shared<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh_);
  }
  for (std::size_t i = 0; i < params_.robot_namelist.size(); ++i) {
    auto r = std::make_unique<Robot>();
    const auto& name = params_.robot_namelist[i];
    r->name = name;
    r->map_topic = RosRobotInterfaceParams::expand(params_.robot_map_topic, name);
    r->map_frame = stripSlash(RosRobotInterfaceParams::expand(params_.robot_map_frame, name));
    r->base_frame = stripSlash(RosRobotInterfaceParams::expand(params_.robot_base_frame, name));
    r->action = RosRobotInterfaceParams::expand(params_.robot_move_base_action, name);

    // Known start pose: all of x, y, yaw present, numeric and finite, or unknown.
    const std::string prefix = RosRobotInterfaceParams::expand(params_.robot_init_pose_param, name);
    double v[3];
    int found = 0;
    std::string problem;
    const char* suffix[3] = {"x", "y", "yaw"};
    for (int k = 0; k < 3; ++k) {
      XmlRpc::XmlRpcValue x;
      if (!nh_.getParam(prefix + suffix[k], x)) {
        problem += " " + prefix + suffix[k] + " missing;";
        continue;
      }
      ++found;
      if (x.getType() == XmlRpc::XmlRpcValue::TypeInt)
        v[k] = static_cast<int>(x);
      else if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble)
        v[k] = static_cast<double>(x);
      else {
        problem += " " + prefix + suffix[k] + " is not a number;";
        v[k] = NAN;
      }
      if (!std::isfinite(v[k])) problem += " " + prefix + suffix[k] + " is not finite;";
    }
    if (problem.empty()) {
      r->initial_pose = assigner::Pose2D{v[0], v[1], v[2]};
      ROS_INFO("%s: known start pose (%g, %g, %g rad) from %s{x,y,yaw}", name.c_str(), v[0], v[1],
               v[2], prefix.c_str());
    } else if (found > 0) {
      ROS_WARN("%s: start pose unknown (to be estimated):%s", name.c_str(), problem.c_str());
    } else {
      ROS_INFO("%s: no %s{x,y,yaw}; start pose to be estimated", name.c_str(), prefix.c_str());
    }

    Robot* rp = r.get();
    boost::function<void(const nav_msgs::OccupancyGrid::ConstPtr&)> on_map =
        [this, rp](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
          std::string error;
          std::shared_ptr<const map2d::Map2D> map;
          try {
            const std::string frame = stripSlash(msg->header.frame_id);
            if (!frame.empty() && frame != rp->map_frame)
              throw InputError(rp->map_topic, "header.frame_id",
                               "is '" + frame + "', expected '" + rp->map_frame +
                                   "' (parameter robot_map_frame)");
            GridConversionOptions opt;
            opt.occupied_threshold = params_.map_occupied_threshold;
            opt.free_threshold = params_.map_free_threshold;
            opt.max_cells = static_cast<std::uint64_t>(params_.max_map_cells);
            map = std::make_shared<const map2d::Map2D>(fromMsg(*msg, rp->map_topic, opt));
          } catch (const std::exception& e) {
            error = e.what();
          }
          std::lock_guard<std::mutex> lock(rp->mutex);
          if (map) {
            rp->map.map = std::move(map);
            rp->map.stamp = now();
            rp->map_error.clear();
          } else {
            ++rp->rejected_maps;
            rp->map_error = error;
            if (throttle(rp->last_map_warn, 5.))
              ROS_WARN("%s: map refused, keeping the previous one (%zu refused so far): %s",
                       rp->name.c_str(), rp->rejected_maps, error.c_str());
          }
        };
    r->map_sub = nh_.subscribe<nav_msgs::OccupancyGrid>(r->map_topic, 1, on_map);
    r->client = std::make_unique<MoveBaseClient>(nh_, r->action, true);
    robots_.push_back(std::move(r));
  }
  navigator_timer_ =
      nh_.createSteadyTimer(ros::WallDuration(params_.navigator_check_period),
                            [this](const ros::SteadyTimerEvent&) { checkNavigators(); });
}

RosRobotInterface::~RosRobotInterface() {
  navigator_timer_.stop();
  for (auto& r : robots_) {
    r->map_sub.shutdown();
    r->client.reset();  // joins the client's spin thread: no callback after this
  }
}

void RosRobotInterface::checkNavigators() {
  for (auto& rp : robots_) {
    Robot& r = *rp;
    const bool connected = r.client->isServerConnected();
    std::lock_guard<std::mutex> lock(r.mutex);
    if (connected && !r.connected) {
      ROS_INFO("%s: move_base action server %s connected", r.name.c_str(), r.action.c_str());
      r.last_nav_warn = ros::SteadyTime();
    } else if (!connected && throttle(r.last_nav_warn, params_.navigator_warn_period)) {
      ROS_WARN(
          "%s: move_base action server %s is not connected: no goals for this robot (the "
          "others keep working)",
          r.name.c_str(), r.action.c_str());
    }
    r.connected = connected;
  }
}

// --- RobotInterface -----------------------------------------------------------------------------

double RosRobotInterface::now() const {
  return ros::Time::now().toSec();
}

std::size_t RosRobotInterface::robotCount() const {
  return robots_.size();
}

std::string RosRobotInterface::robotName(std::size_t i) const {
  return robot(i).name;
}

std::optional<assigner::Pose2D> RosRobotInterface::initialPose(std::size_t i) const {
  return robot(i).initial_pose;
}

assigner::MapSnapshot RosRobotInterface::map(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.map;
}

std::optional<assigner::PoseStamped2D> RosRobotInterface::pose(std::size_t i) const {
  Robot& r = robot(i);
  std::string error;
  try {
    const auto tf = tf_->lookupTransform(r.map_frame, r.base_frame, ros::Time(0));
    assigner::PoseStamped2D out;
    out.pose = fromMsg(tf.transform, "tf " + r.map_frame + " -> " + r.base_frame);
    out.stamp = tf.header.stamp.isZero() ? now() : tf.header.stamp.toSec();  // static: now
    std::lock_guard<std::mutex> lock(r.mutex);
    r.pose_error.clear();
    return out;
  } catch (const tf2::TransformException& e) {
    error = "tf " + r.map_frame + " -> " + r.base_frame + " unavailable: " + e.what();
  } catch (const InputError& e) {
    error = e.what();
  }
  std::lock_guard<std::mutex> lock(r.mutex);
  r.pose_error = error;
  if (throttle(r.last_pose_warn, 5.)) ROS_WARN("%s: no pose: %s", r.name.c_str(), error.c_str());
  return std::nullopt;
}

assigner::StatusStamped RosRobotInterface::goalStatus(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.status;
}

bool RosRobotInterface::sendGoal(std::size_t i, const assigner::Pose2D& goal) {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> command(r.command_mutex);
  auto refuse = [&](const std::string& why) {
    std::lock_guard<std::mutex> lock(r.mutex);
    r.goal_error = why;
    if (throttle(r.last_goal_warn, 2.))
      ROS_WARN("%s: goal %s refused: %s", r.name.c_str(), fmt(goal.x, goal.y).c_str(), why.c_str());
    return false;
  };
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !std::isfinite(goal.yaw))
    return refuse("the goal is not finite");
  if (params_.check_goal_in_map) {
    std::shared_ptr<const map2d::Map2D> map;
    {
      std::lock_guard<std::mutex> lock(r.mutex);
      map = r.map.map;
    }
    if (!map) return refuse("no map received yet on " + r.map_topic);
    if (!map->containsWorld(goal.x, goal.y)) {
      const auto o = map->origin();
      return refuse("outside the robot's map [" + std::to_string(o.x()) + ", " +
                    std::to_string(o.x() + map->width() * map->resolution()) + "] x [" +
                    std::to_string(o.y()) + ", " +
                    std::to_string(o.y() + map->height() * map->resolution()) + "] m (frame " +
                    r.map_frame + ")");
    }
  }
  if (!r.client->isServerConnected())
    return refuse("move_base action server " + r.action + " is not connected");

  move_base_msgs::MoveBaseGoal msg;
  msg.target_pose.header.frame_id = r.map_frame;
  msg.target_pose.header.stamp = ros::Time::now();
  msg.target_pose.pose = toMsg(goal);
  std::uint64_t gen;
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    gen = ++r.generation;
    r.status = {GoalStatus::Pending, now()};
    r.goal = goal;
    r.goal_error.clear();
  }
  Robot* rp = &r;
  auto update = [this, rp, gen](GoalStatus s) {
    std::lock_guard<std::mutex> lock(rp->mutex);
    if (rp->generation != gen) return;  // a callback of a replaced goal
    rp->status = {s, now()};
    if (!assigner::isBusy(s)) rp->goal.reset();
  };
  r.client->sendGoal(
      msg,
      [update](const actionlib::SimpleClientGoalState& s,
               const move_base_msgs::MoveBaseResultConstPtr&) { update(fromClientState(s)); },
      [update] { update(GoalStatus::Active); },
      [update](const move_base_msgs::MoveBaseFeedbackConstPtr&) { update(GoalStatus::Active); });
  return true;
}

void RosRobotInterface::cancelGoal(std::size_t i) {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> command(r.command_mutex);
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    if (!assigner::isBusy(r.status.status)) return;  // nothing to cancel
  }
  // The server answers PREEMPTED (or RECALLED before it accepted the goal) through doneCb.
  r.client->cancelGoal();
}

bool RosRobotInterface::navigatorAvailable(std::size_t i) const {
  return robot(i).client->isServerConnected();
}

// --- diagnostics --------------------------------------------------------------------------------

std::optional<assigner::Pose2D> RosRobotInterface::currentGoal(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.goal;
}

std::size_t RosRobotInterface::rejectedMaps(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.rejected_maps;
}

std::string RosRobotInterface::lastMapError(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.map_error;
}

std::string RosRobotInterface::lastPoseError(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.pose_error;
}

std::string RosRobotInterface::lastGoalError(std::size_t i) const {
  Robot& r = robot(i);
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.goal_error;
}

const std::string& RosRobotInterface::mapFrame(std::size_t i) const {
  return robot(i).map_frame;
}
const std::string& RosRobotInterface::baseFrame(std::size_t i) const {
  return robot(i).base_frame;
}

}  // namespace tmrrt::plugins
