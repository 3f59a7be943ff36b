// Classification of a straight motion on the map with the semantics of the reference RRT frontier
// detector (rrt_exploration's ObstacleFree), but walking every crossed cell exactly.
#pragma once

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// What a straight edge of the tree meets.
enum class EdgeClass {
  Free,      ///< every crossed cell is free
  Frontier,  ///< no occupied cell, but an unknown one: the edge ends at the first unknown cell
  Obstacle,  ///< an occupied cell lies anywhere on the edge (beats unknown)
};

/// \brief Result of classifyMotion().
struct MotionClass {
  EdgeClass type{EdgeClass::Free};
  /// Frontier only: centre [m] of the first unknown cell along the edge (may lie outside the map;
  /// `a` itself when the whole segment lies more than one cell outside the map).
  Eigen::Vector2d frontier{0., 0.};
  /// Frontier only: fraction of the edge at which it enters that cell.
  double t_frontier{0.};
  /// Frontier only: whether a free stretch precedes the unknown cell; then `last_free` [m] is a
  /// point on the edge inside the last free cell before it (an end state for a solution path).
  bool has_last_free{false};
  Eigen::Vector2d last_free{0., 0.};
};

/// \brief Walk from `a` to `b` [m] over every cell the segment crosses (traverseSegment).
///
/// An occupied cell anywhere on the segment makes it Obstacle, even beyond the first unknown cell
/// (the reference stops at the first unknown cell and so misses obstacles behind it). Otherwise
/// the first unknown cell makes it Frontier. Cells outside the map are unknown. Throws
/// std::invalid_argument for non-finite input.
MotionClass classifyMotion(const map2d::Map2D& map, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b);

}  // namespace tmrrt::ompl_frontier
