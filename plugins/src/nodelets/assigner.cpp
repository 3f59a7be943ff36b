// tmrrt_exploration/Assigner: the whole exploration pipeline of tmrrt_explore in one nodelet.
//
// It owns a tmrrt::assigner::ExplorationSystem (merge -> cleanup -> global + local RRT detectors ->
// frontier filter -> assignment strategy -> goals) driven through RosRobotInterface, cycles it at
// exploration.cycle_rate on ROS time (sim time works) and publishes what the system exposes:
//   map, map_cleaned (nav_msgs/OccupancyGrid, frame `world_frame`), tf world_frame -> <robot>/map,
//   detected_points (geometry_msgs/PointStamped, one message per point), frontiers,
//   invalid_frontiers, current_goals (geometry_msgs/PoseArray), exploration_markers
//   (visualization_msgs/MarkerArray: RRT trees, frontiers, invalid frontiers, goals) and
//   exploration_status (std_msgs/String, a YAML mapping: started, done, done_time, counters).
// Services: ~start and ~reset (std_srvs/Trigger); the same from TM-RRT's topics start_topic
// (/explore_start) and reset_topic (/explore_reset), std_msgs/Bool true ("" = not subscribed).
// With autostart (default) it starts once every robot's map topic is advertised (or after
// start_timeout), without any RViz click. The parameter names of rrt_exploration's and TM-RRT's
// assigners are accepted as aliases (anchor_aliases.h), each with one log line.
// The strategy comes from pluginlib by the `strategy` parameter (strategy_loader.h).
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include "common.h"
#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"
#include "tmrrt/plugins/anchor_aliases.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/markers.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"
#include "tmrrt/plugins/ros_robot_interface.h"
#include "tmrrt/plugins/strategy_loader.h"

namespace tmrrt::plugins {

/// \brief The exploration pipeline nodelet (see file comment).
class AssignerNodelet : public nodelet::Nodelet {
 public:
  ~AssignerNodelet() override {
    cycle_timer_.stop();
    system_.reset();  // before the strategy loader and the robots it uses
    robots_.reset();
  }

 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ros::NodeHandle& nh = getNodeHandle();
    try {
      YAML::Node params = readNamespace(pnh);
      for (const auto& line : applyAnchorAliases(params, pnh.getNamespace()))
        NODELET_INFO("%s", line.c_str());
      ParamReader reader(params, pnh.getNamespace());
      robot_params_ = RosRobotInterfaceParams::read(reader);
      reader.get("autostart", autostart_);
      reader.get("start_topic", start_topic_);
      reader.get("reset_topic", reset_topic_);
      reader.get("seed", seed_,
                 [](const int& v) { return v >= 0 ? std::string() : std::string("must be >= 0"); });
      reader.get("world_frame", world_frame_, [](const std::string& v) {
        return v.empty() ? std::string("must not be empty") : std::string();
      });
      reader.get("marker_rate", marker_rate_, detail::positive);
      reader.get("start_timeout", start_timeout_, detail::nonNegative);
      reader.get("publish_tf", publish_tf_);
      RosPipelineConfig rc = readPipelineConfig(reader.remaining(), pnh.getNamespace());
      for (const auto& name : rc.unknown)
        NODELET_WARN("unknown parameter '%s' ignored (not a key of the exploration config)",
                     name.c_str());
      config_ = rc.config;
      strategy_name_ = rc.strategy;
      strategy_param_ = rosParamName(pnh.getNamespace(), "strategy");
      strategies_ = std::make_unique<StrategyLoader>();
      // Load and configure once now, so a bad strategy or strategy parameter fails at load.
      auto probe = strategies_->create(strategy_name_, strategy_param_);
      try {
        probe->configure(config_.exploration);
      } catch (const assigner::ParamError& e) {
        throw ParamError(rosParamName(pnh.getNamespace(), e.key()), e.what());
      }
    } catch (const std::exception& e) {
      TMRRT_NODELET_FAIL(e.what());
      return;
    }

    map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    cleaned_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map_cleaned", 1, true);
    points_pub_ = nh.advertise<geometry_msgs::PointStamped>("detected_points", 100);
    frontiers_pub_ = nh.advertise<geometry_msgs::PoseArray>("frontiers", 1, true);
    invalid_pub_ = nh.advertise<geometry_msgs::PoseArray>("invalid_frontiers", 1, true);
    goals_pub_ = nh.advertise<geometry_msgs::PoseArray>("current_goals", 1, true);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("exploration_markers", 1);
    status_pub_ = nh.advertise<std_msgs::String>("exploration_status", 1, true);
    start_srv_ = pnh.advertiseService("start", &AssignerNodelet::onStart, this);
    reset_srv_ = pnh.advertiseService("reset", &AssignerNodelet::onReset, this);
    if (!start_topic_.empty())
      start_sub_ = nh.subscribe(start_topic_, 10, &AssignerNodelet::onStartTopic, this);
    if (!reset_topic_.empty())
      reset_sub_ = nh.subscribe(reset_topic_, 10, &AssignerNodelet::onResetTopic, this);
    started_wall_ = ros::WallTime::now();
    wait_timer_ = nh.createWallTimer(ros::WallDuration(0.5),
                                     [this](const ros::WallTimerEvent&) { maybeStart(); });
    marker_timer_ = nh.createTimer(ros::Duration(1. / marker_rate_),
                                   [this](const ros::TimerEvent&) { publishViews(); });
    status_timer_ = nh.createWallTimer(ros::WallDuration(1.),
                                       [this](const ros::WallTimerEvent&) { publishStatus(); });
    NODELET_INFO("strategy '%s', %zu robots, cycle %.1f Hz, merge %.1f Hz, autostart %s",
                 strategy_name_.c_str(), robot_params_.robot_namelist.size(),
                 config_.exploration.cycle_rate, config_.pipeline.merge_rate,
                 autostart_ ? "on" : "off");
    publishStatus();
  }

  // --- start / reset ---------------------------------------------------------------------------
  bool robotsAdvertised() const {
    ros::master::V_TopicInfo topics;
    if (!ros::master::getTopics(topics)) return false;
    for (const auto& name : robot_params_.robot_namelist) {
      const std::string topic =
          ros::names::resolve(RosRobotInterfaceParams::expand(robot_params_.robot_map_topic, name));
      bool found = false;
      for (const auto& t : topics) found = found || t.name == topic;
      if (!found) return false;
    }
    return true;
  }

  void maybeStart() {
    if (system_ || !(autostart_ || start_requested_)) return;
    const bool timed_out = (ros::WallTime::now() - started_wall_).toSec() >= start_timeout_;
    if (!robotsAdvertised() && !timed_out) return;
    if (!robotsAdvertised())
      NODELET_WARN("not every robot map topic is advertised after %.0f s; starting anyway",
                   start_timeout_);
    try {
      // Created here, not in onInit: the start poses (init_pose parameters) are read now, after
      // the robots' drivers (e.g. tmrrt_sim_node) had the time to set them.
      robots_ = std::make_unique<RosRobotInterface>(getNodeHandle(), robot_params_);
      system_ = std::make_unique<assigner::ExplorationSystem>(
          *robots_, config_, static_cast<std::uint32_t>(seed_),
          strategies_->create(strategy_name_, strategy_param_));
    } catch (const std::exception& e) {
      system_.reset();
      robots_.reset();
      TMRRT_NODELET_FAIL(e.what());
      wait_timer_.stop();
      return;
    }
    wait_timer_.stop();
    running_ = true;
    cycle_timer_ = getNodeHandle().createTimer(ros::Duration(1. / config_.exploration.cycle_rate),
                                               [this](const ros::TimerEvent&) { cycle(); });
    NODELET_INFO("exploration started with %zu robots", robots_->robotCount());
    publishStatus();
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    if (!strategies_) {
      res.success = false;
      res.message = "the nodelet refused its configuration (see the log)";
      return true;
    }
    start_requested_ = true;
    if (!system_) {
      // No waiting: start now (WallTime() - 1e6 s would be negative, which ros::Time refuses).
      started_wall_ = ros::WallTime::now() - ros::WallDuration(start_timeout_ + 1.);
      maybeStart();
    } else {
      running_ = true;
    }
    res.success = system_ != nullptr;
    res.message = system_ ? "exploring" : "could not start (see the log)";
    return true;
  }

  // TM-RRT's start / reset topics: true does what the services do.
  void onStartTopic(const std_msgs::Bool::ConstPtr& m) {
    if (!m->data) return;
    std_srvs::Trigger::Request req;
    std_srvs::Trigger::Response res;
    onStart(req, res);
    NODELET_INFO("%s: %s", start_topic_.c_str(), res.message.c_str());
  }
  void onResetTopic(const std_msgs::Bool::ConstPtr& m) {
    if (!m->data) return;
    std_srvs::Trigger::Request req;
    std_srvs::Trigger::Response res;
    onReset(req, res);
    if (!res.success) NODELET_WARN("%s: %s", reset_topic_.c_str(), res.message.c_str());
  }

  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    if (!system_) {
      res.success = false;
      res.message = "not started";
      return true;
    }
    for (std::size_t i = 0; i < robots_->robotCount(); ++i)
      if (assigner::isBusy(robots_->goalStatus(i).status)) robots_->cancelGoal(i);
    system_->reset();
    done_reported_ = false;
    running_ = true;
    MarkerStyle style;
    style.frame_id = world_frame_;
    visualization_msgs::MarkerArray clear;
    for (const char* ns : {"global_tree", "local_trees", "frontiers", "invalid", "goals"}) {
      style.ns = ns;
      clear.markers.push_back(deleteAllMarker(style));
    }
    markers_pub_.publish(clear);
    res.success = true;
    res.message = "reset: maps, trees, frontiers and memories forgotten";
    NODELET_INFO("%s", res.message.c_str());
    publishStatus();
    return true;
  }

  // --- the cycle -------------------------------------------------------------------------------
  void cycle() {
    if (!system_ || !running_) return;
    assigner::CycleReport report;
    try {
      report = system_->cycle();
    } catch (const std::exception& e) {
      // Never seen in the tests; keep the node alive and say what happened.
      NODELET_ERROR("pipeline cycle failed: %s", e.what());
      return;
    }
    const ros::Time stamp = ros::Time::now();
    if (report.detected > 0 && points_pub_.getNumSubscribers() > 0) {
      geometry_msgs::PointStamped p;
      p.header.frame_id = world_frame_;
      p.header.stamp = stamp;
      for (const auto& d : system_->lastDetections()) {
        p.point.x = d.x();
        p.point.y = d.y();
        points_pub_.publish(p);
      }
    }
    if (report.merged) publishMaps(stamp);
    if (system_->done() && !done_reported_) {
      done_reported_ = true;
      running_ = false;
      NODELET_INFO("exploration done at t = %.1f s (%zu goals sent)", system_->doneTime(),
                   system_->counters().goals_sent);
      publishViews();
      publishStatus();
    }
  }

  void publishMaps(const ros::Time& stamp) {
    if (system_->mergedMap().empty()) return;
    if (map_pub_.getNumSubscribers() > 0 || !map_published_)
      map_pub_.publish(toMsg(system_->mergedMap(), world_frame_, stamp));
    if (cleaned_pub_.getNumSubscribers() > 0 || !map_published_)
      cleaned_pub_.publish(toMsg(system_->cleanedMap(), world_frame_, stamp));
    map_published_ = true;
    publishTf(stamp);
  }

  void publishTf(const ros::Time& stamp) {
    if (!publish_tf_ || !system_ || stamp == last_tf_stamp_) return;  // tf2 drops repeated stamps
    last_tf_stamp_ = stamp;
    std::vector<geometry_msgs::TransformStamped> out;
    for (const auto& r : system_->mergeResult().robots) {
      if (!r.world_from_map || r.robot >= robots_->robotCount()) continue;
      const auto& w = *r.world_from_map;
      out.push_back(
          detail::transform({w.x, w.y, w.yaw}, world_frame_, robots_->mapFrame(r.robot), stamp));
    }
    if (!out.empty()) tf_broadcaster_.sendTransform(out);
  }

  void publishViews() {
    if (!system_) return;
    const ros::Time stamp = ros::Time::now();
    std::vector<Eigen::Vector2d> frontiers;
    for (const auto& f : system_->frontiers()) frontiers.push_back(f.position);
    std::vector<Eigen::Vector2d> goals;
    std::vector<std::optional<assigner::Pose2D>> goal_poses;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < robots_->robotCount(); ++i) {
      const auto g = system_->currentGoal(i);
      names.push_back(robots_->robotName(i));
      goal_poses.push_back(g ? std::optional<assigner::Pose2D>(assigner::Pose2D{g->x(), g->y(), 0.})
                             : std::nullopt);
      if (g) goals.push_back(*g);
    }
    frontiers_pub_.publish(detail::poseArray(frontiers, world_frame_, stamp));
    invalid_pub_.publish(detail::poseArray(system_->invalidFrontiers(), world_frame_, stamp));
    goals_pub_.publish(detail::poseArray(goals, world_frame_, stamp));
    if (running_) publishTf(stamp);  // keep the tree alive between merges
    if (markers_pub_.getNumSubscribers() == 0) return;

    visualization_msgs::MarkerArray out;
    // RViz flags an empty POINTS / LINE_LIST marker as an error: delete it instead.
    auto add = [&out](visualization_msgs::Marker m) {
      if (m.points.empty()) m.action = visualization_msgs::Marker::DELETE;
      out.markers.push_back(std::move(m));
    };
    MarkerStyle style;
    style.frame_id = world_frame_;
    style.stamp = stamp;
    style.scale = 0.02;
    style.ns = "global_tree";
    style.r = 0.1f, style.g = 0.6f, style.b = 1.f, style.a = 0.6f;
    if (const auto* g = system_->globalDetector()) add(treeMarker(g->treeEdges(), style));
    style.ns = "local_trees";
    style.r = 0.9f, style.g = 0.5f, style.b = 0.1f;
    for (std::size_t i = 0; i < robots_->robotCount(); ++i) {
      style.id = static_cast<int>(i);
      if (const auto* l = system_->localDetector(i)) add(treeMarker(l->treeEdges(), style));
    }
    style.id = 0;
    style.a = 1.f;
    style.scale = 0.2;
    style.ns = "frontiers";
    style.r = 0.f, style.g = 1.f, style.b = 0.f;
    add(pointsMarker(frontiers, style));
    style.ns = "invalid";
    style.r = 1.f, style.g = 0.f, style.b = 0.f;
    add(pointsMarker(system_->invalidFrontiers(), style));
    style.ns = "goals";
    style.r = 1.f, style.g = 0.f, style.b = 1.f;
    style.scale = 0.3;
    const auto gm = goalMarkers(goal_poses, names, style);
    out.markers.insert(out.markers.end(), gm.markers.begin(), gm.markers.end());
    markers_pub_.publish(out);
  }

  void publishStatus() {
    std::ostringstream s;
    s.precision(10);
    s << "{started: " << (system_ ? "true" : "false")
      << ", running: " << (running_ ? "true" : "false") << ", strategy: '" << strategy_name_ << "'";
    if (system_) {
      const auto& c = system_->counters();
      s << ", done: " << (system_->done() ? "true" : "false")
        << ", done_time: " << system_->doneTime() << ", time: " << robots_->now()
        << ", cycles: " << c.cycles << ", merges: " << c.merges << ", goals_sent: " << c.goals_sent
        << ", reassignments: " << c.reassignments << ", timeouts: " << c.timeouts
        << ", navigator_failures: " << c.navigator_failures
        << ", send_failures: " << c.send_failures << ", robots_lost: " << c.robots_lost
        << ", robots_recovered: " << c.robots_recovered
        << ", frontiers: " << system_->frontiers().size() << ", lost: [";
      bool first = true;
      for (const auto& r : system_->robots()) {
        if (!r.lost) continue;
        s << (first ? "" : ", ") << r.name;
        first = false;
      }
      // Where each robot's map frame stands in the merge (known / reference / estimated /
      // pending, and whether a background estimation attempt runs).
      s << "], placements: [";
      const auto& merged = system_->mergeResult().robots;
      for (std::size_t i = 0; i < merged.size(); ++i)
        s << (i ? ", " : "") << "{robot: '" << robots_->robotName(i)
          << "', source: " << octomap_merge::toString(merged[i].source)
          << ", merged: " << (merged[i].merged ? "true" : "false")
          << ", attempts: " << merged[i].attempts
          << ", estimating: " << (merged[i].estimating ? "true" : "false") << "}";
      s << "]";
    } else {
      s << ", done: false";
    }
    s << "}";
    std_msgs::String msg;
    msg.data = s.str();
    status_pub_.publish(msg);
  }

  // parameters
  RosRobotInterfaceParams robot_params_;
  assigner::PipelineConfig config_;
  std::string strategy_name_{"tmrrt"}, strategy_param_;
  bool autostart_{true};
  int seed_{1};
  std::string world_frame_{"map"};
  double marker_rate_{2.};     ///< [Hz, ROS time]
  double start_timeout_{30.};  ///< [s, wall] wait for the robots' map topics at most this long
  bool publish_tf_{true};
  std::string start_topic_{"/explore_start"}, reset_topic_{"/explore_reset"};

  // state (all callbacks run on this nodelet's single-threaded queue)
  std::unique_ptr<StrategyLoader> strategies_;  // outlives system_ (declared before it)
  std::unique_ptr<RosRobotInterface> robots_;
  std::unique_ptr<assigner::ExplorationSystem> system_;
  bool start_requested_{false}, running_{false}, done_reported_{false}, map_published_{false};
  ros::WallTime started_wall_;
  ros::Time last_tf_stamp_;

  ros::Publisher map_pub_, cleaned_pub_, points_pub_, frontiers_pub_, invalid_pub_, goals_pub_,
      markers_pub_, status_pub_;
  ros::ServiceServer start_srv_, reset_srv_;
  ros::Subscriber start_sub_, reset_sub_;
  ros::WallTimer wait_timer_, status_timer_;
  ros::Timer cycle_timer_, marker_timer_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
};

}  // namespace tmrrt::plugins

PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::AssignerNodelet, nodelet::Nodelet)
