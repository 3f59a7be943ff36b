// tmrrt_sim_node: the simulator of sim/ under ROS 1, so the pipeline nodelets explore it exactly as
// they would explore real robots.
//
// Publishes /clock (the simulated time; run everything else with /use_sim_time true) and per robot
// <r> = robot_1 .. robot_N:
//   /<r>/map                                   nav_msgs/OccupancyGrid, its own map in <r>/map
//   /<r>/scan                                  sensor_msgs/LaserScan in <r>/base_link
//   /<r>/odom                                  nav_msgs/Odometry, <r>/map -> <r>/base_link
//   tf <r>/map -> <r>/base_link                the pose the robot believes (its localisation)
//   /<r>/move_base_node/global_costmap/costmap nav_msgs/OccupancyGrid, the navigator's planning
//                                              grid in costmap_2d's values (-1 unknown, 0 free,
//                                              1-98 inflation, 99 inscribed, 100 lethal)
//   action /<r>/move_base                      move_base_msgs/MoveBaseAction: the navigator's
//                                              statuses, feedback (base_position) and results;
//                                              goals in any frame tf transforms into <r>/map
//   services /<r>/move_base_node/NavfnROS/make_plan and /<r>/move_base/make_plan
//                                              nav_msgs/GetPlan, planned by the navigator
//   params /<r>/map_merge/init_pose_{x,y,yaw}  the start pose in the world (set before anything
//                                              is advertised)
// and ~metrics (std_msgs/String, EpisodeMetrics::toJson once per simulated second).
// The episode ends when exploration_status (the Assigner nodelet's YAML status) says done, when
// ~done_topic (std_msgs/Bool) says true, with ~stop_at_99 at 99 % coverage plus ~settle [s], or at
// the time limit; then it writes ~result_file (tmrrt_explore's summary.json format, one run) and
// ~coverage_file (its coverage.csv) from its own measurements - coverage, T_90 / T_99, distances,
// the goals its action servers received - and, with ~shutdown_on_done, exits 0.
//
// Private parameters: map (name in maps_dir or a map_server YAML; map_b), maps_dir, robots (3),
// starts (close | far), seed (1), speed (1: real time; k: k times faster; 0: as fast as possible),
// config (a combined YAML config; only its `sim:` section is used), time_limit [s] (1800),
// result_file (""), coverage_file (""), stop_at_99 (false), settle [s] (0), done_topic (""),
// shutdown_on_done (false), strategy and config_name (recorded in the result),
// no_move_base (robot names without an action server, to test a missing move_base),
// costmap_rate [Hz] (1), cost_scaling_factor [1/m] (10, the published inflation's decay),
// cache_dir (observable-area cache), publish_merged_map (false: with true the robots' maps merged
// at their start poses on merged_map_topic, "/map" or a list such as "/map,/map_merge/map", in
// merged_map_frame "map", at merged_map_rate [Hz] (1), and the static tf map -> <r>/map),
// publish_clicked_points (false: with true rrt_exploration's five clicked points - the world's
// corners and robot_1's start, in merged_map_frame - on clicked_point_topic "/clicked_point" to
// every new subscriber).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include "tmrrt/explore/episode.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/sim/clicked_points.h"
#include "tmrrt/plugins/sim/costmap_grid.h"
#include "tmrrt/plugins/sim/episode_judge.h"
#include "tmrrt/plugins/sim/frame_resolver.h"
#include "tmrrt/plugins/sim/merged_map.h"
#include "tmrrt/plugins/sim/plan_services.h"
#include "tmrrt/sim/scenario.h"
#include "tmrrt/sim/simulation.h"

namespace {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;
using tmrrt::assigner::GoalStatus;
using tmrrt::plugins::ParamError;

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0., 0., yaw);
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParamError("config", "cannot open '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// \brief The ROS side of one simulated robot.
struct RobotIo {
  std::string name, map_frame, base_frame;
  ros::Publisher map_pub, scan_pub, odom_pub, costmap_pub;
  std::unique_ptr<MoveBaseServer> server;
  double last_map_stamp{-2.};
  std::uint64_t costmap_version{~std::uint64_t{0}};
  bool in_flight{false};  ///< the server's current goal was handed to the simulated navigator
};

/// \brief The node (see file comment).
class SimNode {
 public:
  SimNode() : nh_(), pnh_("~") {}

  /// Reads the parameters and builds the simulation; throws ParamError naming the parameter.
  void init() {
    tmrrt::plugins::ParamReader reader(tmrrt::plugins::readNamespace(pnh_), pnh_.getNamespace());
    std::string map = "map_b", maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps", starts = "close";
    std::string config_path, cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
    int robots = 3, seed = 1;
    reader.get("map", map);
    reader.get("maps_dir", maps_dir);
    reader.get("robots", robots, [](const int& v) {
      return v >= 1 && v <= 100 ? std::string() : std::string("must be in [1, 100]");
    });
    reader.get("starts", starts, [](const std::string& v) {
      return v == "close" || v == "far" ? std::string() : std::string("must be close or far");
    });
    reader.get("seed", seed,
               [](const int& v) { return v >= 0 ? std::string() : std::string("must be >= 0"); });
    reader.get("speed", speed_, [](const double& v) {
      return std::isfinite(v) && v >= 0. ? std::string()
                                         : std::string("must be >= 0 (0 = unthrottled)");
    });
    reader.get("config", config_path);
    reader.get("time_limit", time_limit_, [](const double& v) {
      return std::isfinite(v) && v > 0. ? std::string() : std::string("must be > 0 [s]");
    });
    tmrrt::plugins::sim::JudgeParams judge;
    reader.get("result_file", judge.result_file);
    reader.get("coverage_file", judge.coverage_file);
    reader.get("stop_at_99", judge.stop_at_99);
    reader.get("settle", judge.settle, [](const double& v) {
      return std::isfinite(v) && v >= 0. ? std::string() : std::string("must be >= 0 [s]");
    });
    reader.get("done_topic", judge.done_topic);
    reader.get("shutdown_on_done", shutdown_on_done_);
    reader.get("strategy", strategy_);
    reader.get("config_name", config_name_);
    reader.get("costmap_rate", costmap_rate_, [](const double& v) {
      return std::isfinite(v) && v > 0. ? std::string() : std::string("must be > 0 [Hz]");
    });
    reader.get("cost_scaling_factor", costmap_values_.cost_scaling_factor, [](const double& v) {
      return std::isfinite(v) && v > 0. ? std::string() : std::string("must be > 0 [1/m]");
    });
    reader.get("cache_dir", cache_dir);
    bool merged = false;
    tmrrt::plugins::sim::MergedMapParams merged_params;
    reader.get("publish_merged_map", merged);
    reader.getNameList("merged_map_topic", merged_params.topics);
    if (merged_params.topics.empty())
      throw ParamError(reader.qualified("merged_map_topic"), "must name at least one topic");
    reader.get("merged_map_frame", merged_params.frame, [](const std::string& v) {
      return tmrrt::plugins::sim::bareFrame(v).empty() ? std::string("must not be empty")
                                                       : std::string();
    });
    merged_params.frame = tmrrt::plugins::sim::bareFrame(merged_params.frame);
    reader.get("merged_map_rate", merged_params.rate, [](const double& v) {
      return std::isfinite(v) && v > 0. ? std::string() : std::string("must be > 0 [Hz]");
    });
    bool clicked = false;
    std::string clicked_topic = "/clicked_point";
    reader.get("publish_clicked_points", clicked);
    reader.get("clicked_point_topic", clicked_topic, [](const std::string& v) {
      return v.empty() ? std::string("must not be empty") : std::string();
    });
    std::vector<std::string> no_move_base;
    reader.getNameList("no_move_base", no_move_base);
    for (const auto& key :
         tmrrt::plugins::unknownParams(tmrrt::plugins::paramNamesIn(pnh_), reader.consumed()))
      ROS_WARN("unknown parameter '%s' ignored", reader.qualified(key).c_str());

    tmrrt::sim::SimConfig base;
    if (!config_path.empty()) {
      tmrrt::assigner::PipelineConfig unused;
      tmrrt::explore::splitConfig(readFile(config_path), config_path, unused, base);
      if (config_name_.empty()) config_name_ = config_path;
    }
    base.time_cap = time_limit_;
    if (base.cache_dir.empty()) base.cache_dir = cache_dir;
    tmrrt::sim::Scenario scenario =
        tmrrt::sim::makeScenario(map, maps_dir, static_cast<std::size_t>(robots), starts, base);
    sim_ = std::make_unique<tmrrt::sim::Simulation>(scenario.world, scenario.config,
                                                    static_cast<std::uint64_t>(seed));
    info_.map = map;
    info_.strategy = strategy_;
    info_.robots = static_cast<std::size_t>(robots);
    info_.config = config_name_;
    info_.starts = starts;
    info_.noise = scenario.config.localisation_noise.enabled;
    info_.time_limit = time_limit_;
    seed_ = static_cast<std::uint64_t>(seed);

    const auto& cfg = sim_->config();
    costmap_values_.inscribed_radius = cfg.robot.radius;
    costmap_values_.inflation_radius =
        std::max(cfg.navigator.caution_radius, cfg.robot.radius + cfg.navigator.inflation_margin);
    lidar_period_ = std::max(1, static_cast<int>(std::lround(1. / (cfg.lidar.rate * cfg.step))));
    costmap_period_ = std::max(1, static_cast<int>(std::lround(1. / (costmap_rate_ * cfg.step))));
    metrics_period_ = std::max(1, static_cast<int>(std::lround(1. / cfg.step)));

    // Start poses first, so a pipeline that sees the map topics also finds its known poses.
    auto& iface = sim_->interface();
    for (std::size_t i = 0; i < sim_->robotCount(); ++i) {
      const std::string name = iface.robotName(i);
      const auto start = *iface.initialPose(i);
      nh_.setParam("/" + name + "/map_merge/init_pose_x", start.x);
      nh_.setParam("/" + name + "/map_merge/init_pose_y", start.y);
      nh_.setParam("/" + name + "/map_merge/init_pose_z", 0.);
      nh_.setParam("/" + name + "/map_merge/init_pose_yaw", start.yaw);
    }
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    metrics_pub_ = pnh_.advertise<std_msgs::String>("metrics", 1, true);
    judge_ = std::make_unique<tmrrt::plugins::sim::EpisodeJudge>(nh_, judge, info_, seed_);
    frames_ = std::make_unique<tmrrt::plugins::sim::FrameResolver>();
    plans_ = std::make_unique<tmrrt::plugins::sim::PlanServices>(nh_, *sim_, *frames_);
    for (std::size_t i = 0; i < sim_->robotCount(); ++i) {
      auto io = std::make_unique<RobotIo>();
      io->name = iface.robotName(i);
      io->map_frame = io->name + "/map";
      io->base_frame = io->name + "/base_link";
      const std::string ns = "/" + io->name;
      io->map_pub = nh_.advertise<nav_msgs::OccupancyGrid>(ns + "/map", 1, true);
      io->scan_pub = nh_.advertise<sensor_msgs::LaserScan>(ns + "/scan", 5);
      io->odom_pub = nh_.advertise<nav_msgs::Odometry>(ns + "/odom", 5);
      io->costmap_pub = nh_.advertise<nav_msgs::OccupancyGrid>(
          ns + "/move_base_node/global_costmap/costmap", 1, true);
      if (std::find(no_move_base.begin(), no_move_base.end(), io->name) == no_move_base.end()) {
        io->server = std::make_unique<MoveBaseServer>(nh_, ns + "/move_base", false);
        io->server->registerGoalCallback([this, i] { onGoal(i); });
        io->server->registerPreemptCallback([this, i] { onPreempt(i); });
        io->server->start();
        plans_->add(i, io->name);
      } else {
        ROS_WARN("%s: no move_base action server (parameter no_move_base)", io->name.c_str());
      }
      robots_.push_back(std::move(io));
    }
    if (clicked)
      clicked_ = std::make_unique<tmrrt::plugins::sim::ClickedPoints>(
          nh_, clicked_topic, merged_params.frame, sim_->world().info(), sim_->robot(0).start);
    if (merged) {
      std::vector<std::string> names;
      for (const auto& io : robots_) names.push_back(io->name);
      merged_map_ = std::make_unique<tmrrt::plugins::sim::MergedMapPublisher>(nh_, merged_params,
                                                                              *sim_, names);
    }
    ROS_INFO("simulating %s with %zu robots (%s starts, seed %d) at %s", map.c_str(),
             sim_->robotCount(), starts.c_str(), seed,
             speed_ > 0. ? (std::to_string(speed_) + "x real time").c_str() : "full speed");
  }

  /// Steps the simulation until ROS shuts down (or the episode ends with shutdown_on_done).
  void run() {
    sim_->step();  // never publish time 0 (tf and ros::Time treat it as "unset")
    using Clock = std::chrono::steady_clock;
    const auto wall0 = Clock::now();
    const double sim0 = sim_->time();
    const double step = sim_->config().step;
    while (ros::ok()) {
      const bool stepping = !finished_;
      if (stepping) publishStep();
      ros::spinOnce();
      if (stepping) updateServers();
      if (!finished_) {
        const std::string why = judge_->over(*sim_);
        if (!why.empty()) finish(why, wall0);
      }
      if (finished_ && shutdown_on_done_) break;
      if (finished_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (speed_ > 0.) {
        const auto due =
            wall0 + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>((sim_->time() + step - sim0) / speed_));
        std::this_thread::sleep_until(due);
      }
      sim_->step();
    }
  }

 private:
  ros::Time stamp() const { return ros::Time(sim_->time()); }

  void publishStep() {
    const ros::Time t = stamp();
    rosgraph_msgs::Clock clock;
    clock.clock = t;
    clock_pub_.publish(clock);
    auto& iface = sim_->interface();
    const std::uint64_t k = sim_->steps();
    std::vector<geometry_msgs::TransformStamped> tfs;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      RobotIo& io = *robots_[i];
      const tmrrt::sim::SimRobot& robot = sim_->robot(i);
      const auto pose = iface.pose(i);
      if (pose) {
        geometry_msgs::TransformStamped tf;
        tf.header.stamp = t;
        tf.header.frame_id = io.map_frame;
        tf.child_frame_id = io.base_frame;
        tf.transform.translation.x = pose->pose.x;
        tf.transform.translation.y = pose->pose.y;
        tf.transform.rotation = yawQuaternion(pose->pose.yaw);
        tfs.push_back(tf);
        nav_msgs::Odometry odom;
        odom.header = tf.header;
        odom.child_frame_id = io.base_frame;
        odom.pose.pose.position.x = pose->pose.x;
        odom.pose.pose.position.y = pose->pose.y;
        odom.pose.pose.orientation = tf.transform.rotation;
        odom.twist.twist.linear.x = robot.twist.v;
        odom.twist.twist.angular.z = robot.twist.w;
        io.odom_pub.publish(odom);
      }
      if (k % static_cast<std::uint64_t>(lidar_period_) == 0 && io.scan_pub.getNumSubscribers() > 0)
        publishScan(io, robot, t);
      const auto snap = iface.map(i);
      if (snap.map && snap.stamp != io.last_map_stamp && !snap.map->empty()) {
        io.last_map_stamp = snap.stamp;
        io.map_pub.publish(tmrrt::plugins::toMsg(*snap.map, io.map_frame, ros::Time(snap.stamp)));
      }
      if (k % static_cast<std::uint64_t>(costmap_period_) == 0 &&
          robot.costmap.version() != io.costmap_version) {
        io.costmap_version = robot.costmap.version();
        io.costmap_pub.publish(tmrrt::plugins::sim::costmapGrid(
            robot.costmap, robot.mapper.states(), costmap_values_, io.map_frame, t));
      }
    }
    if (!tfs.empty()) tf_.sendTransform(tfs);
    if (merged_map_) merged_map_->update(*sim_);
    if (clicked_) clicked_->update(t);
    if (k % static_cast<std::uint64_t>(metrics_period_) == 0) {
      std_msgs::String m;
      m.data = sim_->metrics().toJson();
      metrics_pub_.publish(m);
    }
  }

  void publishScan(RobotIo& io, const tmrrt::sim::SimRobot& robot, const ros::Time& t) {
    const auto& cfg = sim_->config().lidar;
    sensor_msgs::LaserScan scan;
    scan.header.stamp = t;
    scan.header.frame_id = io.base_frame;
    scan.angle_min = 0.f;
    scan.angle_increment = static_cast<float>(robot.scan.angle_increment);
    scan.angle_max = static_cast<float>(
        robot.scan.angle_increment * std::max<double>(0., double(robot.scan.ranges.size()) - 1.));
    scan.scan_time = static_cast<float>(1. / cfg.rate);
    scan.range_min = static_cast<float>(cfg.range_min);
    scan.range_max = static_cast<float>(cfg.range_max);
    scan.ranges = robot.scan.ranges;
    for (std::size_t j = 0; j < scan.ranges.size() && j < robot.scan.hit.size(); ++j)
      if (!robot.scan.hit[j]) scan.ranges[j] = std::numeric_limits<float>::infinity();  // REP 117
    io.scan_pub.publish(scan);
  }

  // --- move_base action servers ------------------------------------------------------------
  void onGoal(std::size_t i) {
    RobotIo& io = *robots_[i];
    const auto goal = io.server->acceptNewGoal();  // preempts the previous goal, if any
    io.in_flight = false;
    if (!goal) return;
    judge_->countGoal();
    const std::string source = "/" + io.name + "/move_base goal";
    std::string error;
    const auto pose = frames_->toFrame(goal->target_pose, io.map_frame, source, error);
    if (!pose) {
      move_base_msgs::MoveBaseResult r;
      io.server->setAborted(r, error);
      ROS_WARN("%s", error.c_str());
      return;
    }
    try {
      sim_->interface().sendGoal(i, *pose);
      io.in_flight = true;
    } catch (const std::exception& e) {
      move_base_msgs::MoveBaseResult r;
      io.server->setAborted(r, e.what());
      ROS_WARN("%s", e.what());
    }
  }

  void onPreempt(std::size_t i) {
    RobotIo& io = *robots_[i];
    // A new goal preempts through acceptNewGoal(); only a plain cancel stops the navigator.
    if (io.server->isNewGoalAvailable()) return;
    if (io.in_flight && tmrrt::assigner::isBusy(sim_->interface().goalStatus(i).status))
      sim_->interface().cancelGoal(i);
    if (io.server->isActive()) io.server->setPreempted();
    io.in_flight = false;
  }

  void updateServers() {
    auto& iface = sim_->interface();
    const bool feedback = sim_->steps() % static_cast<std::uint64_t>(lidar_period_) == 0;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      RobotIo& io = *robots_[i];
      if (!io.server || !io.server->isActive() || !io.in_flight) continue;
      const GoalStatus s = iface.goalStatus(i).status;
      move_base_msgs::MoveBaseResult r;
      switch (s) {
        case GoalStatus::Succeeded:
          io.server->setSucceeded(r, "goal reached");
          io.in_flight = false;
          break;
        case GoalStatus::Aborted:
        case GoalStatus::Rejected:
        case GoalStatus::Lost:
          io.server->setAborted(r, std::string("navigator: ") + tmrrt::assigner::toString(s));
          io.in_flight = false;
          break;
        case GoalStatus::Preempted:
        case GoalStatus::Recalled:
          io.server->setPreempted(r, "navigator preempted");
          io.in_flight = false;
          break;
        default:
          if (feedback) {
            if (const auto p = iface.pose(i)) {
              move_base_msgs::MoveBaseFeedback f;
              f.base_position.header.stamp = stamp();
              f.base_position.header.frame_id = io.map_frame;
              f.base_position.pose.position.x = p->pose.x;
              f.base_position.pose.position.y = p->pose.y;
              f.base_position.pose.orientation = yawQuaternion(p->pose.yaw);
              io.server->publishFeedback(f);
            }
          }
      }
    }
  }

  // --- the end of an episode ---------------------------------------------------------------
  void finish(const std::string& why, std::chrono::steady_clock::time_point wall0) {
    finished_ = true;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const auto r = judge_->finish(*sim_, why, wall);
    std_msgs::String m;
    m.data = r.metrics.toJson();
    metrics_pub_.publish(m);
  }

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<tmrrt::sim::Simulation> sim_;
  std::vector<std::unique_ptr<RobotIo>> robots_;
  ros::Publisher clock_pub_, metrics_pub_;
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<tmrrt::plugins::sim::FrameResolver> frames_;
  std::unique_ptr<tmrrt::plugins::sim::PlanServices> plans_;
  std::unique_ptr<tmrrt::plugins::sim::MergedMapPublisher> merged_map_;
  std::unique_ptr<tmrrt::plugins::sim::ClickedPoints> clicked_;
  tmrrt::plugins::sim::CostmapValueParams costmap_values_;
  tmrrt::explore::BatchInfo info_;
  std::uint64_t seed_{1};
  double speed_{1.}, time_limit_{1800.}, costmap_rate_{1.};
  std::string strategy_{"tmrrt"}, config_name_;
  bool shutdown_on_done_{false};
  int lidar_period_{4}, costmap_period_{20}, metrics_period_{20};
  bool finished_{false};
  std::unique_ptr<tmrrt::plugins::sim::EpisodeJudge> judge_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "tmrrt_sim");
  SimNode node;
  try {
    node.init();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  node.run();
  return 0;
}
