// Small read-only queries on the cleaned merged map used by the filter and the strategies:
// information gain (unknown area in a disc), the discount area of rrt_exploration, and window
// tests. A cell belongs to a disc of radius r around p when its centre is within r of p. Cells
// outside the map count as unknown (Map2D::get), so a frontier at the edge of a growing map keeps
// its gain.
#pragma once

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// Information gain I(p): unknown area within `radius` of p [m^2] = count * resolution^2.
double informationGain(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius);

/// Unknown area within `radius` of both p and q [m^2] (rrt_exploration's `discount`, in m^2).
double sharedUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& q, double radius);

/// Number of cells in `state` within `radius` of p (cells outside the map read as unknown).
int countCells(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius, map2d::Cell state);

/// Is any cell in `state` within `radius` of p? (the cell containing p is always tested)
bool anyCellWithin(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
                   map2d::Cell state);

/// The state of the cell containing p (unknown outside the map).
map2d::Cell cellAt(const map2d::Map2D& map, const Eigen::Vector2d& p);

}  // namespace tmrrt::assigner
