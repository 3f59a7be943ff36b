// Small helpers shared by the pipeline nodelets (not installed): message builders for the outputs
// of the ROS-free classes and the fatal-error path of a nodelet.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <Eigen/Core>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/plugins/nodelet_status.h"

namespace tmrrt::plugins::detail {

/// Points [m] as a PoseArray (identity orientations), non-finite points skipped.
geometry_msgs::PoseArray poseArray(const std::vector<Eigen::Vector2d>& points,
                                   const std::string& frame, const ros::Time& stamp);

/// parent -> child transform of a planar pose [m, rad].
geometry_msgs::TransformStamped transform(const assigner::Pose2D& pose, const std::string& parent,
                                          const std::string& child, const ros::Time& stamp);

/// Positive and finite, for ParamReader checks.
std::string positive(const double& v);
/// Finite and >= 0.
std::string nonNegative(const double& v);

}  // namespace tmrrt::plugins::detail

/// Log, record for the standalone node (nodelet_status.h) and leave the nodelet idle.
#define TMRRT_NODELET_FAIL(why)                                       \
  do {                                                                \
    const std::string tmrrt_why_ = (why);                             \
    NODELET_FATAL("%s; this nodelet stays idle", tmrrt_why_.c_str()); \
    ::tmrrt::plugins::reportFatal(getName(), tmrrt_why_);             \
  } while (false)
