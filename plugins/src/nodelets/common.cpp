#include "common.h"

#include <cmath>

#include <tf2/LinearMath/Quaternion.h>

namespace tmrrt::plugins::detail {

geometry_msgs::PoseArray poseArray(const std::vector<Eigen::Vector2d>& points,
                                   const std::string& frame, const ros::Time& stamp) {
  geometry_msgs::PoseArray out;
  out.header.frame_id = frame;
  out.header.stamp = stamp;
  out.poses.reserve(points.size());
  for (const auto& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    geometry_msgs::Pose pose;
    pose.position.x = p.x();
    pose.position.y = p.y();
    pose.orientation.w = 1.;
    out.poses.push_back(pose);
  }
  return out;
}

geometry_msgs::TransformStamped transform(const assigner::Pose2D& pose, const std::string& parent,
                                          const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = pose.x;
  t.transform.translation.y = pose.y;
  tf2::Quaternion q;
  q.setRPY(0., 0., pose.yaw);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

std::string positive(const double& v) {
  return std::isfinite(v) && v > 0. ? std::string() : std::string("must be finite and > 0");
}
std::string nonNegative(const double& v) {
  return std::isfinite(v) && v >= 0. ? std::string() : std::string("must be finite and >= 0");
}

}  // namespace tmrrt::plugins::detail
