#include "tmrrt/plugins/conversions.h"

#include <cmath>
#include <sstream>

#include "tmrrt/map2d/map_io.h"

namespace tmrrt::plugins {

namespace {

constexpr double kTiltTolerance = 1e-2;  ///< [rad] largest roll/pitch accepted for a 2D frame

bool finite3(double a, double b, double c) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

InputError::InputError(const std::string& source, const std::string& field,
                       const std::string& message)
    : std::invalid_argument(source + ": field '" + field + "' " + message),
      source_(source),
      field_(field) {}

double yawOf(const geometry_msgs::Quaternion& q, const std::string& source,
             const std::string& field) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
    throw InputError(
        source, field,
        "is not finite (" + num(q.x) + ", " + num(q.y) + ", " + num(q.z) + ", " + num(q.w) + ")");
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (norm < 1e-6) throw InputError(source, field, "is a zero quaternion");
  const double x = q.x / norm, y = q.y / norm, z = q.z / norm, w = q.w / norm;
  return std::atan2(2. * (w * z + x * y), 1. - 2. * (y * y + z * z));
}

map2d::Map2D fromMsg(const nav_msgs::OccupancyGrid& msg, const std::string& source,
                     const GridConversionOptions& options) {
  const auto& info = msg.info;
  const double res = info.resolution;
  if (!std::isfinite(res) || res <= 0.)
    throw InputError(source, "info.resolution", "must be finite and > 0 (got " + num(res) + ")");
  if (res < options.min_resolution || res > options.max_resolution)
    throw InputError(source, "info.resolution",
                     "is " + num(res) + " m/cell, outside the accepted [" +
                         num(options.min_resolution) + ", " + num(options.max_resolution) + "]");
  if (info.width > static_cast<std::uint32_t>(map2d::kMaxGridSide))
    throw InputError(
        source, "info.width",
        std::to_string(info.width) + " exceeds " + std::to_string(map2d::kMaxGridSide) + " cells");
  if (info.height > static_cast<std::uint32_t>(map2d::kMaxGridSide))
    throw InputError(
        source, "info.height",
        std::to_string(info.height) + " exceeds " + std::to_string(map2d::kMaxGridSide) + " cells");
  if (info.width == 0 || info.height == 0)
    throw InputError(source, "info.width/info.height",
                     "is " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                         ": an empty grid");
  const std::uint64_t cells = std::uint64_t{info.width} * info.height;
  if (cells > options.max_cells)
    throw InputError(source, "info.width*info.height",
                     std::to_string(info.width) + " x " + std::to_string(info.height) + " = " +
                         std::to_string(cells) + " cells exceeds the limit of " +
                         std::to_string(options.max_cells));
  const double extent = std::max(info.width, info.height) * res;
  if (extent > options.max_extent_m)
    throw InputError(source, "info.width/info.height",
                     "maps " + num(extent) + " m, more than the " + num(options.max_extent_m) +
                         " m the merged map can hold");
  if (msg.data.size() != cells)
    throw InputError(source, "data",
                     "has " + std::to_string(msg.data.size()) +
                         " values, info.width * info.height is " + std::to_string(cells));
  const auto& p = info.origin.position;
  if (!finite3(p.x, p.y, p.z))
    throw InputError(source, "info.origin.position",
                     "is not finite (" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + ")");
  const auto& q = info.origin.orientation;
  const double yaw = yawOf(q, source, "info.origin.orientation");
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  // Angle between the grid's z axis and the frame's z axis: 2 asin(|(qx, qy)|).
  const double tilt = 2. * std::asin(std::min(1., std::hypot(q.x, q.y) / norm));
  if (tilt > kTiltTolerance)
    throw InputError(source, "info.origin.orientation",
                     "tilts the grid out of the plane by " + num(tilt) + " rad");
  // A yaw that moves the farthest cell corner by less than half a cell is rounding noise.
  const double diagonal_cells = std::hypot(double(info.width), double(info.height));
  if (std::abs(yaw) * std::max(1., diagonal_cells) > 0.5)
    throw InputError(source, "info.origin.orientation",
                     "has yaw " + num(yaw) +
                         " rad; rotated map origins are not supported (publish the grid with an "
                         "identity orientation)");
  if (options.free_threshold < 0 || options.occupied_threshold > 100 ||
      options.free_threshold >= options.occupied_threshold)
    throw InputError(source, "occupied_threshold/free_threshold",
                     "must satisfy 0 <= free < occupied <= 100");
  for (std::size_t i = 0; i < msg.data.size(); ++i) {
    const int v = msg.data[i];
    if (v < -1 || v > 100)
      throw InputError(source, "data[" + std::to_string(i) + "]",
                       "is " + std::to_string(v) + ", outside [-1, 100]");
  }
  map2d::GridInfo grid;
  grid.width = static_cast<int>(info.width);
  grid.height = static_cast<int>(info.height);
  grid.resolution = res;
  grid.origin_x = p.x;
  grid.origin_y = p.y;
  try {
    return map2d::fromOccupancyGrid(grid, msg.data, options.occupied_threshold,
                                    options.free_threshold);
  } catch (const std::invalid_argument& e) {
    // What is left for map2d to refuse is the OcTree key range of the origin.
    throw InputError(source, "info", e.what());
  }
}

nav_msgs::OccupancyGrid toMsg(const map2d::Map2D& map, const std::string& frame_id,
                              const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(map.resolution());
  msg.info.width = static_cast<std::uint32_t>(map.width());
  msg.info.height = static_cast<std::uint32_t>(map.height());
  msg.info.origin.position.x = map.origin().x();
  msg.info.origin.position.y = map.origin().y();
  msg.info.origin.orientation.w = 1.;
  msg.data = map2d::toOccupancyGrid(map);
  return msg;
}

assigner::Pose2D fromMsg(const geometry_msgs::Pose& pose, const std::string& source) {
  const auto& p = pose.position;
  if (!finite3(p.x, p.y, p.z))
    throw InputError(source, "position",
                     "is not finite (" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + ")");
  return {p.x, p.y, yawOf(pose.orientation, source, "orientation")};
}

assigner::Pose2D fromMsg(const geometry_msgs::Transform& tf, const std::string& source) {
  const auto& t = tf.translation;
  if (!finite3(t.x, t.y, t.z))
    throw InputError(source, "translation",
                     "is not finite (" + num(t.x) + ", " + num(t.y) + ", " + num(t.z) + ")");
  return {t.x, t.y, yawOf(tf.rotation, source, "rotation")};
}

geometry_msgs::Pose toMsg(const assigner::Pose2D& pose) {
  geometry_msgs::Pose msg;
  msg.position.x = pose.x;
  msg.position.y = pose.y;
  msg.orientation.z = std::sin(pose.yaw / 2.);
  msg.orientation.w = std::cos(pose.yaw / 2.);
  return msg;
}

}  // namespace tmrrt::plugins
