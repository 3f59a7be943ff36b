// A deterministic "explored so far" version of a ground-truth map, for the demo, the benchmark and
// the tests.
#pragma once

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// A start cell: in the largest 4-connected free region, among its cells whose clearance (distance
/// to the nearest cell that is not free) is at least min(1 m, half the region's largest clearance),
/// the one nearest to the map centre (ties: lowest row, then column). Throws
/// std::invalid_argument if the map has no free cell.
map2d::CellIndex defaultStart(const map2d::Map2D& truth);

/// 0.3 x the longer side [m] of the bounding box of the free cells (0 when there is none).
double defaultKnownRadius(const map2d::Map2D& truth);

/// \brief The map a robot at `start` would know after seeing everything within `radius` [m].
///
/// Known free: the free cells reachable from `start` through free cells (4-connected breadth-first
/// search) whose centres lie within `radius` of the start cell centre. Known occupied: the occupied
/// cells 8-adjacent to a known free cell (the walls seen). Everything else is unknown. Same
/// geometry as `truth`. Throws std::invalid_argument naming `start` (not a free cell of the map) or
/// `radius` (negative or not finite).
map2d::Map2D partiallyExplored(const map2d::Map2D& truth, const map2d::CellIndex& start,
                               double radius);

}  // namespace tmrrt::ompl_frontier
