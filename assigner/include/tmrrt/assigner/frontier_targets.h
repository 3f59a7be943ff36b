// Frontier targets straight from the map: every frontier cluster of the cleaned merged map, cut
// into segments a robot can take on its own, each with a goal point clear of obstacles and the
// unknown area a LiDAR would see from there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief One frontier segment.
struct FrontierTarget {
  Eigen::Vector2d position{0., 0.};  ///< [m] goal point: a free cell of the segment
  double gain{0.};                   ///< [m^2] unknown area visible from `position`
  std::size_t cells{0};              ///< frontier cells in the segment
};

/// \brief How targets are cut and scored.
struct TargetParams {
  int min_cells{4};            ///< smaller clusters are specks, not targets
  double segment_length{2.0};  ///< [m] clusters are cut into squares of this side
  double clearance{0.3};       ///< [m] preferred distance of a goal from occupied cells
  double sensor_range{3.5};    ///< [m] range of the visible-gain ray cast
  int gain_rays{72};           ///< rays of the visible-gain ray cast (>= 8)
  bool visible_gain{true};     ///< false: gain = unknown area in a disc of sensor_range
  /// [m] the visible gain counts only unknown cells with no known cell within this (square
  /// window): the unknown inside a wall whose face was mapped with gaps, or a sliver along a wall,
  /// is nothing a LiDAR can map; 0 counts every unknown cell.
  double unknown_depth{0.1};
};

/// Frontier cells (free cells with an unknown 8-neighbour) in 8-connected clusters of at least
/// min_cells, each cut by a grid of segment_length squares into segments; per segment the goal is
/// the cell, among those with clearance (none: all), nearest to the segment's mean, and the gain
/// the unknown area seen from there (visibleUnknownArea, or the disc count). Deterministic order.
std::vector<FrontierTarget> frontierTargets(const map2d::Map2D& map, const TargetParams& p);

/// Unknown area [m^2] a LiDAR at `p` would see: `rays` rays within `range` [m], each stopped by the
/// first occupied cell (unknown cells are taken as transparent: what lies behind them is unknown
/// too); every unknown cell counted once. With `counted` (row-major as the map, non-zero where an
/// unknown cell counts), only those unknown cells are counted.
double visibleUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p, double range, int rays,
                          const std::vector<std::uint8_t>* counted = nullptr);

/// visibleUnknownArea counting only the unknown cells with no known cell within `depth` [m] (a
/// square window, tested per cell: for a few points, where deepUnknownCells' whole-map mask would
/// cost more).
double visibleDeepUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p, double range,
                              int rays, double depth);

/// Row-major mask of the unknown cells with no known cell (free or occupied) within `depth` [m]
/// (a square window; cells outside the map count as unknown).
std::vector<std::uint8_t> deepUnknownCells(const map2d::Map2D& map, double depth);

}  // namespace tmrrt::assigner
