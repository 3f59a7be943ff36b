#include "tmrrt/ompl_frontier/motion_classifier.h"

#include "tmrrt/ompl_frontier/grid_traversal.h"

namespace tmrrt::ompl_frontier {

using map2d::Cell;
using map2d::CellIndex;

MotionClass classifyMotion(const map2d::Map2D& map, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  MotionClass out;
  bool unknown_seen = false;
  bool any_cell = false;
  double t_last = -1.;   // entry t of the most recently visited cell
  double t_lower = -1.;  // largest entry t strictly below t_last (-1: none)
  traverseSegment(map.info(), a, b, [&](const CellIndex& c, double t) {
    any_cell = true;
    if (t > t_last) {
      t_lower = t_last;
      t_last = t;
    }
    const Cell state = map.get(c);
    if (state == Cell::Occupied) {
      out.type = EdgeClass::Obstacle;
      return false;
    }
    if (state == Cell::Unknown && !unknown_seen) {
      unknown_seen = true;
      out.type = EdgeClass::Frontier;
      out.frontier = map.cellToWorld(c);
      out.t_frontier = t;
      if (t_lower >= 0.) {
        out.has_last_free = true;
        out.last_free = a + 0.5 * (t_lower + t) * (b - a);
      }
    }
    return true;
  });
  if (!any_cell) {
    // The whole segment lies more than one cell outside the map: it starts in unknown space.
    out.type = EdgeClass::Frontier;
    out.frontier = a;
    out.t_frontier = 0.;
  }
  return out;
}

}  // namespace tmrrt::ompl_frontier
