// tmrrt_exploration/GlobalDetector and tmrrt_exploration/LocalDetector: one
// ompl_frontier::RRTFrontier on topics (the reference's global_rrt_detector / local_rrt_detector).
//   in:  map_topic (default map_cleaned, nav_msgs/OccupancyGrid, the merged frame) and the root
//        pose from tf world_frame -> root frame (global: ~root_frame, default robot_1/base_link;
//        local: ~robot's <robot>/base_link, re-rooted after every detection)
//   out: detected_points (geometry_msgs/PointStamped, one per point, shared by all detectors) and
//        ~tree (visualization_msgs/Marker LINE_LIST, once per second)
// Iterations per second: pipeline.global_iterations_per_s / pipeline.local_iterations_per_s; the
// steering step: detector.global_eta / detector.local_eta; the same keys as the YAML configs.
#include <memory>
#include <string>

#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/Marker.h>
#include <pluginlib/class_list_macros.hpp>

#include "common.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/markers.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"

namespace tmrrt::plugins {

/// \brief Shared implementation of the global and local detector nodelets.
class RrtDetectorNodelet : public nodelet::Nodelet {
 protected:
  explicit RrtDetectorNodelet(bool local) : local_(local) {}

 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ros::NodeHandle& nh = getNodeHandle();
    std::string map_topic = "map_cleaned";
    try {
      ParamReader reader(readNamespace(pnh), pnh.getNamespace());
      reader.get("map_topic", map_topic);
      reader.get("world_frame", world_frame_);
      reader.get("detect_rate", detect_rate_, detail::positive);
      reader.get("seed", seed_);
      if (local_) {
        std::string robot;
        reader.get("robot", robot);
        if (robot.empty())
          throw ParamError(reader.qualified("robot"), "is required (the robot's name)");
        root_frame_ = robot + "/base_link";
      } else {
        root_frame_ = "robot_1/base_link";
        reader.get("root_frame", root_frame_);
      }
      const RosPipelineConfig rc = readPipelineConfig(reader.remaining(), pnh.getNamespace());
      for (const auto& name : rc.unknown)
        NODELET_WARN("unknown parameter '%s' ignored", name.c_str());
      eta_ = local_ ? rc.config.exploration.detector.local_eta
                    : rc.config.exploration.detector.global_eta;
      rate_ = local_ ? rc.config.pipeline.local_iterations_per_s
                     : rc.config.pipeline.global_iterations_per_s;
    } catch (const std::exception& e) {
      TMRRT_NODELET_FAIL(e.what());
      return;
    }
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    points_pub_ = nh.advertise<geometry_msgs::PointStamped>("detected_points", 100);
    tree_pub_ = pnh.advertise<visualization_msgs::Marker>("tree", 1);
    map_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>(
        map_topic, 1, [this, map_topic](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
          try {
            map_ = std::make_shared<const map2d::Map2D>(fromMsg(*msg, map_topic));
          } catch (const std::exception& e) {
            NODELET_WARN_THROTTLE(5., "%s", e.what());
          }
        });
    timer_ = nh.createTimer(ros::Duration(1. / detect_rate_),
                            [this](const ros::TimerEvent&) { detect(); });
    tree_timer_ =
        nh.createTimer(ros::Duration(1.), [this](const ros::TimerEvent&) { publishTree(); });
  }

  std::optional<Eigen::Vector2d> root() {
    try {
      const auto t = tf_->lookupTransform(world_frame_, root_frame_, ros::Time(0));
      return Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y);
    } catch (const std::exception& e) {
      NODELET_WARN_THROTTLE(10., "no root pose %s -> %s: %s", world_frame_.c_str(),
                            root_frame_.c_str(), e.what());
      return std::nullopt;
    }
  }

  void detect() {
    if (!map_) return;
    const auto r = root();
    const auto& g = map_->info();
    const bool geometry_changed = !detector_ || g.width != info_.width ||
                                  g.height != info_.height || g.origin_x != info_.origin_x ||
                                  g.origin_y != info_.origin_y || g.resolution != info_.resolution;
    if (geometry_changed && !r) return;  // a new tree needs a root
    if (geometry_changed) {
      detector_ = std::make_unique<ompl_frontier::RRTFrontier>(map_);
      detector_->setRange(eta_);
      detector_->setLocal(local_);
      detector_->setMaxFrontiers(0);
      detector_->setSeed(static_cast<std::uint_fast32_t>(seed_));
      detector_->setRobotPose(*r);
      info_ = g;
    } else {
      detector_->setMap(map_);
      if (local_ && r) detector_->setRobotPose(*r);
    }
    budget_ += rate_ / detect_rate_;
    const auto iterations = static_cast<std::size_t>(budget_);
    budget_ -= static_cast<double>(iterations);
    if (iterations == 0) return;
    geometry_msgs::PointStamped p;
    p.header.frame_id = world_frame_;
    p.header.stamp = ros::Time::now();
    for (const auto& f : detector_->detect(iterations)) {
      p.point.x = f.x();
      p.point.y = f.y();
      points_pub_.publish(p);
    }
  }

  void publishTree() {
    if (!detector_ || tree_pub_.getNumSubscribers() == 0) return;
    MarkerStyle style;
    style.frame_id = world_frame_;
    style.stamp = ros::Time::now();
    style.ns = local_ ? "local_tree" : "global_tree";
    style.scale = 0.02;
    style.r = local_ ? 0.9f : 0.1f, style.g = local_ ? 0.5f : 0.6f, style.b = local_ ? 0.1f : 1.f;
    tree_pub_.publish(treeMarker(detector_->treeEdges(), style));
  }

  bool local_;
  std::string world_frame_{"map"}, root_frame_;
  double detect_rate_{10.};  ///< [Hz, ROS time] detector calls per second
  int seed_{1};
  double eta_{1.2}, rate_{100.};  ///< [m], [iterations/s]
  double budget_{0.};
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  std::shared_ptr<const map2d::Map2D> map_;
  map2d::GridInfo info_;
  std::unique_ptr<ompl_frontier::RRTFrontier> detector_;
  ros::Publisher points_pub_, tree_pub_;
  ros::Subscriber map_sub_;
  ros::Timer timer_, tree_timer_;
};

/// \brief The global detector (one tree over the whole merged map).
class GlobalDetectorNodelet : public RrtDetectorNodelet {
 public:
  GlobalDetectorNodelet() : RrtDetectorNodelet(false) {}
};
/// \brief A local detector (one per robot, re-rooted at the robot after every detection).
class LocalDetectorNodelet : public RrtDetectorNodelet {
 public:
  LocalDetectorNodelet() : RrtDetectorNodelet(true) {}
};

}  // namespace tmrrt::plugins

PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::GlobalDetectorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::LocalDetectorNodelet, nodelet::Nodelet)
