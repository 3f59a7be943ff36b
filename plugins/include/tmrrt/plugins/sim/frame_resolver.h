// Poses in any frame tf can transform, brought into a robot's map frame (what move_base does with
// a goal in another frame than its global frame).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::plugins::sim {

/// A frame id without its leading '/' (tf1 style "/map" names the tf2 frame "map").
std::string bareFrame(const std::string& frame);

/// \brief A tf2 buffer filled by its own listener thread, asked for the newest transforms.
class FrameResolver {
 public:
  FrameResolver();

  /// `pose` as a planar pose in `target` [m, rad] (z, roll and pitch dropped). An empty frame id
  /// means `target` (as before any frame was required). nullopt, with `error` naming the frames
  /// and tf's reason, when tf cannot transform now; `source` (e.g. the topic) starts the message.
  /// Non-finite fields are refused the same way.
  std::optional<assigner::Pose2D> toFrame(const geometry_msgs::PoseStamped& pose,
                                          const std::string& target, const std::string& source,
                                          std::string& error) const;

 private:
  std::unique_ptr<tf2_ros::Buffer> buffer_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
};

}  // namespace tmrrt::plugins::sim
