#include "tmrrt/plugins/sim/clicked_points.h"

#include <geometry_msgs/PointStamped.h>

namespace tmrrt::plugins::sim {

ClickedPoints::ClickedPoints(ros::NodeHandle& nh, const std::string& topic,
                             const std::string& frame, const map2d::GridInfo& world,
                             const assigner::Pose2D& start)
    : pub_(nh.advertise<geometry_msgs::PointStamped>(topic, 10)),
      frame_(frame),
      x0_(world.origin_x),
      y0_(world.origin_y),
      x1_(world.origin_x + world.width * world.resolution),
      y1_(world.origin_y + world.height * world.resolution),
      start_(start) {}

void ClickedPoints::update(const ros::Time& stamp) {
  const std::uint32_t n = pub_.getNumSubscribers();
  if (n > subscribers_) {
    pending_ = true;
    due_ = ros::WallTime::now() + ros::WallDuration(1.);
  }
  subscribers_ = n;
  if (!pending_ || ros::WallTime::now() < due_) return;
  pending_ = false;
  const double points[5][2] = {
      {x0_, y1_}, {x0_, y0_}, {x1_, y0_}, {x1_, y1_}, {start_.x, start_.y}};
  for (const auto& p : points) {
    geometry_msgs::PointStamped m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_;
    m.point.x = p[0];
    m.point.y = p[1];
    pub_.publish(m);
  }
}

}  // namespace tmrrt::plugins::sim
