// The five points rrt_exploration's detectors wait for on /clicked_point (clicked in RViz there):
// four corners of the area to explore, then where the tree starts.
#pragma once

#include <string>

#include <ros/ros.h>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::plugins::sim {

/// \brief Publishes geometry_msgs/PointStamped on `topic` in `frame` (the global frame): the
/// corners (x0, y1), (x0, y0), (x1, y0), (x1, y1) of the world's grid [m] (the first and the third
/// are opposite, as the detectors read them), then `start` - once per new subscriber, 1 s (wall)
/// after it appeared, so its connection is up. A detector that already has its five points
/// ignores more.
class ClickedPoints {
 public:
  ClickedPoints(ros::NodeHandle& nh, const std::string& topic, const std::string& frame,
                const map2d::GridInfo& world, const assigner::Pose2D& start);

  /// Call often (every simulation step).
  void update(const ros::Time& stamp);

 private:
  ros::Publisher pub_;
  std::string frame_;
  double x0_, y0_, x1_, y1_;
  assigner::Pose2D start_;
  std::uint32_t subscribers_{0};
  ros::WallTime due_;
  bool pending_{false};
};

}  // namespace tmrrt::plugins::sim
