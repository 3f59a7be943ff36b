// Simulated robot maps for the benchmark: what a robot walking through a ground-truth map sees
// (ray-cast visibility), expressed in the robot's own rotated / translated map frame.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::octomap_merge::bench {

/// \brief A ground-truth map as a state image plus the clearance of each free cell.
struct GroundTruth {
  std::string name;
  cv::Mat state;  ///< warp.h states
  map2d::GridInfo grid;
  cv::Mat clearance;  ///< CV_32F [m] distance of a free cell to the nearest non-free cell
};

GroundTruth makeGroundTruth(const std::string& name, const map2d::Map2D& map);

/// A random free point with at least `clearance_m` [m] clearance (world frame of the map).
Eigen::Vector2d randomFreePoint(const GroundTruth& gt, double clearance_m, std::mt19937& rng);

/// A random walk of `steps` steps of `step_m` [m] that keeps `clearance_m` [m] from obstacles.
std::vector<Eigen::Vector2d> randomWalk(const GroundTruth& gt, Eigen::Vector2d start, int steps,
                                        double step_m, double clearance_m, std::mt19937& rng);

/// The path with extra points so that consecutive points are at most `spacing_m` [m] apart.
std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& path, double spacing_m);

/// Cells seen from the poses (CV_8U 255 = seen): `beams` rays of `range_m` [m] per pose; a ray
/// stops at the first occupied or unknown cell, which it sees. As in the simulator (sim/World,
/// sim/Lidar), unknown ground truth (e.g. the grey outside the walls of a SLAM-built map such as
/// willow-full) is opaque: the beam returns a hit there.
cv::Mat visibleMask(const GroundTruth& gt, const std::vector<Eigen::Vector2d>& poses,
                    double range_m, int beams);

/// The robot's map: the seen ground-truth cells resampled into the robot's frame, where
/// `gt_from_robot` is the pose of the robot map frame in the ground-truth frame. A seen unknown
/// ground-truth cell is a beam's hit and is mapped occupied (as the simulator's mapper does).
map2d::Map2D robotMap(const GroundTruth& gt, const cv::Mat& visible, const Pose2D& gt_from_robot,
                      double resolution);

}  // namespace tmrrt::octomap_merge::bench
