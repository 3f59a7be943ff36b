// RViz marker helpers (visualization_msgs) for the exploration pipeline: point sets (detected and
// filtered frontiers, invalid points), RRT trees (LINE_LIST) and the robots' current goals.
// Non-finite coordinates are skipped (RViz refuses a whole marker holding a NaN).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ros/time.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>
#include <Eigen/Core>

#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::plugins {

/// \brief Frame, namespace, id, colour and size shared by the marker helpers.
struct MarkerStyle {
  std::string frame_id{"map"};
  std::string ns{"tmrrt"};
  int id{0};
  float r{1.f}, g{0.f}, b{0.f}, a{1.f};  ///< colour, each in [0, 1]
  double scale{0.1};                     ///< [m] point size or line width
  ros::Time stamp;
};

/// A POINTS marker with one square of side `style.scale` per finite point (z = 0).
visualization_msgs::Marker pointsMarker(const std::vector<Eigen::Vector2d>& points,
                                        const MarkerStyle& style);

/// One tree edge (parent, child) [m].
using Edge2D = std::pair<Eigen::Vector2d, Eigen::Vector2d>;
/// A LINE_LIST marker, two points per edge whose ends are both finite; line width `style.scale`.
visualization_msgs::Marker treeMarker(const std::vector<Edge2D>& edges, const MarkerStyle& style);

/// Per robot i an ARROW (id = style.id + 2i) at its goal and a TEXT with its name (id + 2i + 1);
/// a robot without a goal (nullopt, or a non-finite one) gets DELETE actions for both ids, so a
/// reached goal disappears. `names` must have the size of `goals` (missing names are left blank).
visualization_msgs::MarkerArray goalMarkers(
    const std::vector<std::optional<assigner::Pose2D>>& goals,
    const std::vector<std::string>& names, const MarkerStyle& style);

/// A DELETEALL marker for `style.ns` (clears the namespace, e.g. on reset).
visualization_msgs::Marker deleteAllMarker(const MarkerStyle& style);

}  // namespace tmrrt::plugins
