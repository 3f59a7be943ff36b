// tmrrt_exploration/FrontierFilter: assigner::FrontierFilter on topics (the reference's filter).
//   in:  detected_points (geometry_msgs/PointStamped, from the detector nodelets) and map_topic
//        (default map_cleaned, the merged frame)
//   out: frontiers (geometry_msgs/PoseArray, the filtered centres) and ~markers (POINTS)
// Filtered at exploration.cycle_rate with filter.*, info_radius and invalid_distance (the same keys
// as the YAML configs). Without an assigner on topics the invalid list is empty here.
#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <visualization_msgs/Marker.h>
#include <pluginlib/class_list_macros.hpp>

#include "common.h"
#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/markers.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"

namespace tmrrt::plugins {

/// \brief Frontier filter nodelet (see file comment).
class FrontierFilterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ros::NodeHandle& nh = getNodeHandle();
    std::string map_topic = "map_cleaned";
    double rate = 0.;
    try {
      ParamReader reader(readNamespace(pnh), pnh.getNamespace());
      reader.get("map_topic", map_topic);
      reader.get("world_frame", world_frame_);
      const RosPipelineConfig rc = readPipelineConfig(reader.remaining(), pnh.getNamespace());
      for (const auto& name : rc.unknown)
        NODELET_WARN("unknown parameter '%s' ignored", name.c_str());
      filter_.configure(rc.config.exploration);
      rate = rc.config.exploration.cycle_rate;
    } catch (const std::exception& e) {
      TMRRT_NODELET_FAIL(e.what());
      return;
    }
    frontiers_pub_ = nh.advertise<geometry_msgs::PoseArray>("frontiers", 1, true);
    markers_pub_ = pnh.advertise<visualization_msgs::Marker>("markers", 1);
    points_sub_ = nh.subscribe<geometry_msgs::PointStamped>(
        "detected_points", 1000, [this](const geometry_msgs::PointStamped::ConstPtr& p) {
          if (!p->header.frame_id.empty() && p->header.frame_id != world_frame_) {
            NODELET_WARN_THROTTLE(5., "detected point in frame '%s' ignored (expected %s)",
                                  p->header.frame_id.c_str(), world_frame_.c_str());
            return;
          }
          pending_.emplace_back(p->point.x, p->point.y);
        });
    map_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>(
        map_topic, 1, [this, map_topic](const nav_msgs::OccupancyGrid::ConstPtr& msg) {
          try {
            map_ = std::make_shared<const map2d::Map2D>(fromMsg(*msg, map_topic));
          } catch (const std::exception& e) {
            NODELET_WARN_THROTTLE(5., "%s", e.what());
          }
        });
    timer_ = nh.createTimer(ros::Duration(1. / rate), [this](const ros::TimerEvent&) { update(); });
  }

  void update() {
    if (!map_) return;
    const ros::Time now = ros::Time::now();
    const auto frontiers = filter_.update(pending_, *map_, now.toSec());
    pending_.clear();
    std::vector<Eigen::Vector2d> centres;
    for (const auto& f : frontiers) centres.push_back(f.position);
    frontiers_pub_.publish(detail::poseArray(centres, world_frame_, now));
    if (markers_pub_.getNumSubscribers() > 0) {
      MarkerStyle style;
      style.frame_id = world_frame_;
      style.stamp = now;
      style.ns = "frontiers";
      style.scale = 0.2;
      style.r = 0.f, style.g = 1.f, style.b = 0.f;
      markers_pub_.publish(pointsMarker(centres, style));
    }
  }

  std::string world_frame_{"map"};
  assigner::FrontierFilter filter_;
  std::vector<Eigen::Vector2d> pending_;
  std::shared_ptr<const map2d::Map2D> map_;
  ros::Publisher frontiers_pub_, markers_pub_;
  ros::Subscriber points_sub_, map_sub_;
  ros::Timer timer_;
};

}  // namespace tmrrt::plugins

PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::FrontierFilterNodelet, nodelet::Nodelet)
