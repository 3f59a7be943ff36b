// Conversions between ROS messages and the ROS-free types of the cores, with full validation of
// every incoming field. Every error is an InputError naming the source (usually the topic) and the
// field, so a caller can log it and keep its previous data.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::plugins {

/// \brief A refused ROS input: names where it came from (topic, frame) and the bad field.
class InputError : public std::invalid_argument {
 public:
  InputError(const std::string& source, const std::string& field, const std::string& message);
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  std::string source_;
  std::string field_;
};

/// \brief Limits and thresholds applied when an OccupancyGrid becomes a Map2D.
struct GridConversionOptions {
  int occupied_threshold{65};  ///< values >= this are occupied (map_server / gmapping convention)
  int free_threshold{19};      ///< values in [0, this] are free; between the two: unknown
  /// Largest accepted map [cells]: refuses absurd sizes before allocating (default 8192^2, e.g.
  /// 410 x 410 m at 0.05 m/cell). Each side is also limited to map2d::kMaxGridSide.
  std::uint64_t max_cells{std::uint64_t{8192} * 8192};
  /// Accepted resolutions [m/cell]. The merger resamples every robot map to the merged resolution
  /// (merge.resolution, 0.05 m by default), with work and memory growing with the square of the
  /// ratio: 1e-9 m would ask for petabytes in every cycle, 1e30 m for a merged grid beyond any
  /// size. 1 mm to 1 m covers every mapping resolution in use.
  double min_resolution{0.001};
  double max_resolution{1.0};
  /// Largest side of the mapped area [m]: the merged grid holds at most map2d::kMaxGridSide cells
  /// a side, 1638.4 m at 0.05 m/cell.
  double max_extent_m{1638.4};
};

/// nav_msgs/OccupancyGrid -> Map2D. Refuses (InputError naming `source` and the field) a data size
/// != width * height, an empty (0-cell) grid, a resolution outside [min_resolution,
/// max_resolution] or a mapped area wider than max_extent_m, a non-finite origin, an origin
/// quaternion that is not finite, not normalisable, not a pure yaw rotation, or whose yaw would
/// move some cell by more than half a cell (the shared map type has no rotated origin), sizes
/// beyond `max_cells` / kMaxGridSide, and data values outside [-1, 100]. Never crashes on any
/// message.
map2d::Map2D fromMsg(const nav_msgs::OccupancyGrid& msg, const std::string& source,
                     const GridConversionOptions& options = {});

/// Map2D -> nav_msgs/OccupancyGrid (values -1 / 0 / 100, identity origin orientation).
nav_msgs::OccupancyGrid toMsg(const map2d::Map2D& map, const std::string& frame_id,
                              const ros::Time& stamp);

/// Yaw [rad] of a quaternion. Refuses (InputError naming `source` and `field`) a non-finite or
/// near-zero quaternion; a non-unit one is normalised.
double yawOf(const geometry_msgs::Quaternion& q, const std::string& source,
             const std::string& field);

/// geometry_msgs/Pose -> Pose2D (x, y, yaw; z, roll, pitch dropped). Refuses NaN/inf fields.
assigner::Pose2D fromMsg(const geometry_msgs::Pose& pose, const std::string& source);
/// geometry_msgs/Transform (a tf lookup) -> Pose2D. Refuses NaN/inf fields.
assigner::Pose2D fromMsg(const geometry_msgs::Transform& tf, const std::string& source);
/// Pose2D -> geometry_msgs/Pose (z = 0, rotation about z only).
geometry_msgs::Pose toMsg(const assigner::Pose2D& pose);

}  // namespace tmrrt::plugins
