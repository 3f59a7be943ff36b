// explore_lite's frontier search (m-explore, Hörner 2016) on a Map2D: a breadth-first search from
// the robot through free cells; an unknown cell with a free 4-neighbour is a frontier cell, and
// 8-connected frontier cells form one frontier.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief One frontier of explore_lite.
struct GridFrontier {
  Eigen::Vector2d centroid{0., 0.};  ///< mean of the frontier cells' centres [m] (the goal)
  Eigen::Vector2d nearest{0., 0.};   ///< the frontier cell nearest to the robot [m]
  double min_distance{0.};           ///< straight-line distance robot -> nearest cell [m]
  double size{0.};                   ///< number of cells * resolution [m]
  std::size_t cells{0};
  std::vector<Eigen::Vector2d> points;  ///< the frontier cells' centres [m], in search order
};

/// All frontiers reachable from `robot` [m] through free cells, of size >= min_size [m]. The BFS
/// starts from the free cell nearest to the robot (within 1 m; else from the robot's own cell), as
/// explore_lite's nearestCell. Frontiers come in BFS discovery order.
std::vector<GridFrontier> searchFrontiers(const map2d::Map2D& map, const Eigen::Vector2d& robot,
                                          double min_size);

}  // namespace tmrrt::assigner
