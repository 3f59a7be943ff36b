// tmrrt_exploration/RobotMonitor: connects to every robot of `robot_namelist` through
// RosRobotInterface and publishes their poses and current goals as RViz markers on
// `exploration_markers`. It sends no goals: it checks a fleet's wiring (maps, tf, move_base
// servers) before exploring, and is the ROS side the assigner nodelet will build on.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include "tmrrt/plugins/markers.h"
#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/ros_robot_interface.h"

namespace tmrrt::plugins {

/// \brief Nodelet publishing every robot's pose and goal as markers (see file comment).
class RobotMonitorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    ros::NodeHandle& nh = getNodeHandle();
    double rate = 2.0;  // [Hz]
    try {
      ParamReader reader(readNamespace(pnh), pnh.getNamespace());
      auto params = RosRobotInterfaceParams::read(reader);
      reader.get("monitor_rate", rate, [](const double& v) {
        return std::isfinite(v) && v > 0. ? std::string() : std::string("must be > 0 [Hz]");
      });
      auto known = RosRobotInterfaceParams::keys();
      known.push_back("monitor_rate");
      warnUnknownParams(pnh, known);
      robots_ = std::make_unique<RosRobotInterface>(nh, std::move(params));
    } catch (const std::exception& e) {
      NODELET_FATAL("%s; the monitor stays idle", e.what());
      return;
    }
    pub_ = nh.advertise<visualization_msgs::MarkerArray>("exploration_markers", 1);
    timer_ =
        nh.createTimer(ros::Duration(1. / rate), [this](const ros::TimerEvent&) { publish(); });
    NODELET_INFO("monitoring %zu robots at %.1f Hz", robots_->robotCount(), rate);
  }

  void publish() {
    visualization_msgs::MarkerArray out;
    for (std::size_t i = 0; i < robots_->robotCount(); ++i) {
      MarkerStyle style;
      style.frame_id = robots_->mapFrame(i);
      style.stamp = ros::Time::now();
      style.ns = "goals";
      style.id = 2 * static_cast<int>(i);
      style.r = 0.f;
      style.g = 0.8f;
      style.b = 0.f;
      style.scale = 0.15;
      const auto goals = goalMarkers({robots_->currentGoal(i)}, {robots_->robotName(i)}, style);
      out.markers.insert(out.markers.end(), goals.markers.begin(), goals.markers.end());

      style.ns = "robots";
      style.id = static_cast<int>(i);
      style.r = robots_->navigatorAvailable(i) ? 0.2f : 1.f;  // red: no move_base
      style.g = 0.4f;
      style.b = robots_->navigatorAvailable(i) ? 1.f : 0.f;
      style.scale = 0.3;
      std::vector<Eigen::Vector2d> at;
      if (const auto p = robots_->pose(i)) at.emplace_back(p->pose.x, p->pose.y);
      out.markers.push_back(pointsMarker(at, style));
    }
    pub_.publish(out);
  }

  std::unique_ptr<RosRobotInterface> robots_;
  ros::Publisher pub_;
  ros::Timer timer_;
};

}  // namespace tmrrt::plugins

PLUGINLIB_EXPORT_CLASS(tmrrt::plugins::RobotMonitorNodelet, nodelet::Nodelet)
