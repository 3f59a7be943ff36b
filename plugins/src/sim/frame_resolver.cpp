#include "tmrrt/plugins/sim/frame_resolver.h"

#include <cmath>

#include "tmrrt/plugins/conversions.h"

namespace tmrrt::plugins::sim {

std::string bareFrame(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

FrameResolver::FrameResolver()
    : buffer_(std::make_unique<tf2_ros::Buffer>()),
      listener_(std::make_unique<tf2_ros::TransformListener>(*buffer_)) {}

std::optional<assigner::Pose2D> FrameResolver::toFrame(const geometry_msgs::PoseStamped& pose,
                                                       const std::string& target,
                                                       const std::string& source,
                                                       std::string& error) const {
  try {
    const assigner::Pose2D p = fromMsg(pose.pose, source);
    const std::string frame = bareFrame(pose.header.frame_id), to = bareFrame(target);
    if (frame.empty() || frame == to) return p;
    // The newest transform (time 0): goals are stamped when sent, and the frames between the
    // global frame and a robot's map frame are static or move only with the robot itself.
    const auto tf = buffer_->lookupTransform(to, frame, ros::Time(0));
    const assigner::Pose2D t = fromMsg(tf.transform, source + " (tf " + to + " <- " + frame + ")");
    const double c = std::cos(t.yaw), s = std::sin(t.yaw);
    return assigner::Pose2D{t.x + c * p.x - s * p.y, t.y + s * p.x + c * p.y,
                            std::remainder(t.yaw + p.yaw, 2. * M_PI)};
  } catch (const tf2::TransformException& e) {
    error = source + ": cannot transform frame '" + pose.header.frame_id + "' into '" + target +
            "': " + e.what();
  } catch (const std::exception& e) {
    error = e.what();
  }
  return std::nullopt;
}

}  // namespace tmrrt::plugins::sim
