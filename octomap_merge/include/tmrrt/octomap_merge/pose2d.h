// A rigid 2D transform (x, y, yaw) and the frame conventions of the merger.
//
// `Pose2D` here always means "the pose of frame B expressed in frame A", i.e. the transform
// A <- B: p_A = R(yaw) * p_B + (x, y). For a robot, `world_from_map` is the pose of the robot's map
// frame in the merged world frame; for a robot whose SLAM starts at its map origin this is the
// robot's initial pose in the world.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tmrrt::octomap_merge {

/// \brief Rigid 2D transform A <- B: translation [m] and rotation [rad].
struct Pose2D {
  double x{0.};    ///< [m]
  double y{0.};    ///< [m]
  double yaw{0.};  ///< [rad], counter-clockwise

  /// Wrap an angle to (-pi, pi] [rad].
  static double wrapAngle(double a) {
    a = std::remainder(a, 2. * M_PI);
    return a <= -M_PI ? a + 2. * M_PI : a;
  }
  Eigen::Matrix2d rotation() const { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }
  Eigen::Vector2d translation() const { return {x, y}; }
  /// p_A = R p_B + t.
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return rotation() * p + translation(); }
  /// The transform B <- A.
  Pose2D inverse() const {
    const Eigen::Vector2d t = -(rotation().transpose() * translation());
    return {t.x(), t.y(), wrapAngle(-yaw)};
  }
  /// (A <- B) * (B <- C) = A <- C.
  Pose2D operator*(const Pose2D& o) const {
    const Eigen::Vector2d t = apply(o.translation());
    return {t.x(), t.y(), wrapAngle(yaw + o.yaw)};
  }
  Eigen::Isometry2d isometry() const {
    Eigen::Isometry2d iso = Eigen::Isometry2d::Identity();
    iso.linear() = rotation();
    iso.translation() = translation();
    return iso;
  }
  static Pose2D fromIsometry(const Eigen::Isometry2d& iso) {
    const Eigen::Matrix2d r = iso.linear();
    return {iso.translation().x(), iso.translation().y(), std::atan2(r(1, 0), r(0, 0))};
  }
  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }
};

}  // namespace tmrrt::octomap_merge
