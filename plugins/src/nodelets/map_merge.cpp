// tmrrt_exploration/MapMerge: octomap_merge::MapMerger on topics - the robots' maps (and known
// start poses) of robot_namelist in through RosRobotInterface, the merged map `map`, the cleaned
// map `map_cleaned` (frame world_frame) and tf world_frame -> <robot>/map out, at
// pipeline.merge_rate on ROS time. The same parameters as the Assigner (merge.*, pipeline.*,
// robot_*); for the distributed layout of the reference stack. The Assigner nodelet merges by
// itself (ExplorationSystem), so a fleet runs either this or the Assigner's own merge.
#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <pluginlib/class_list_macros.hpp>

#include "common.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/plugins/conversions.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"
#include "tmrrt/plugins/ros_robot_interface.h"

namespace tmrrt::plugins {

/// \brief Map merging nodelet (see file comment).
class MapMergeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ros::NodeHandle& nh = getNodeHandle();
    try {
      ParamReader reader(readNamespace(pnh), pnh.getNamespace());
      robot_params_ = RosRobotInterfaceParams::read(reader);
      reader.get("world_frame", world_frame_);
      reader.get("start_delay", start_delay_, detail::nonNegative);
      const RosPipelineConfig rc = readPipelineConfig(reader.remaining(), pnh.getNamespace());
      for (const auto& name : rc.unknown)
        NODELET_WARN("unknown parameter '%s' ignored", name.c_str());
      config_ = rc.config;
      merger_ = std::make_unique<octomap_merge::MapMerger>(config_.merge);
    } catch (const std::exception& e) {
      TMRRT_NODELET_FAIL(e.what());
      return;
    }
    map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    cleaned_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map_cleaned", 1, true);
    // The start poses are read when the robot interface is built: give drivers start_delay.
    start_timer_ = nh.createWallTimer(
        ros::WallDuration(std::max(1e-3, start_delay_)),
        [this](const ros::WallTimerEvent&) { start(); }, true);
  }

  void start() {
    try {
      robots_ = std::make_unique<RosRobotInterface>(getNodeHandle(), robot_params_);
    } catch (const std::exception& e) {
      TMRRT_NODELET_FAIL(e.what());
      return;
    }
    fed_.assign(robots_->robotCount(), nullptr);
    timer_ = getNodeHandle().createTimer(ros::Duration(1. / config_.pipeline.merge_rate),
                                         [this](const ros::TimerEvent&) { merge(); });
  }

  void merge() {
    for (std::size_t i = 0; i < robots_->robotCount(); ++i) {
      const auto snap = robots_->map(i);
      if (snap.map && snap.map.get() == fed_[i]) continue;
      std::optional<octomap_merge::Pose2D> init;
      if (config_.pipeline.poses == assigner::PoseMode::Known)
        if (const auto p = robots_->initialPose(i))
          init = octomap_merge::Pose2D{p->x, p->y, p->yaw};
      merger_->setRobot(i, snap.map, init);
      fed_[i] = snap.map.get();
    }
    const ros::Time now = ros::Time::now();
    const auto& result = merger_->merge(now.toSec());
    if (result.map && !result.map->empty()) {
      map_pub_.publish(toMsg(*result.map, world_frame_, now));
      cleaned_pub_.publish(
          toMsg(result.cleaned ? *result.cleaned : *result.map, world_frame_, now));
    }
    std::vector<geometry_msgs::TransformStamped> tfs;
    for (const auto& r : result.robots)
      if (r.world_from_map)
        tfs.push_back(
            detail::transform({r.world_from_map->x, r.world_from_map->y, r.world_from_map->yaw},
                              world_frame_, robots_->mapFrame(r.robot), now));
    if (!tfs.empty()) tf_.sendTransform(tfs);
  }

  RosRobotInterfaceParams robot_params_;
  assigner::PipelineConfig config_;
  std::string world_frame_{"map"};
  double start_delay_{1.};  ///< [s, wall]
  std::unique_ptr<RosRobotInterface> robots_;
  std::unique_ptr<octomap_merge::MapMerger> merger_;
  std::vector<const map2d::Map2D*> fed_;
  ros::Publisher map_pub_, cleaned_pub_;
  ros::WallTimer start_timer_;
  ros::Timer timer_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace tmrrt::plugins

PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::MapMergeNodelet, nodelet::Nodelet)
