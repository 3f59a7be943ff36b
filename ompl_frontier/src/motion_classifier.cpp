#include "tmrrt/ompl_frontier/motion_classifier.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "tmrrt/ompl_frontier/grid_traversal.h"

namespace tmrrt::ompl_frontier {

using map2d::Cell;
using map2d::CellIndex;

namespace {

/// \brief What the walk along an edge has seen so far; visit() is the classification rule.
struct EdgeWalk {
  const map2d::Map2D& map;
  const Eigen::Vector2d& a;
  const Eigen::Vector2d& b;
  MotionClass out{};
  bool unknown_seen{false};
  bool any_cell{false};
  double t_last{-1.};   ///< entry t of the most recently visited cell
  double t_lower{-1.};  ///< largest entry t strictly below t_last (-1: none)

  /// The cell (x, y) in `state`, entered at fraction t of the edge; false ends the walk.
  bool visit(Cell state, int x, int y, double t) {
    any_cell = true;
    if (t > t_last) {
      t_lower = t_last;
      t_last = t;
    }
    if (state == Cell::Occupied) {
      out.type = EdgeClass::Obstacle;
      return false;
    }
    if (state == Cell::Unknown && !unknown_seen) {
      unknown_seen = true;
      out.type = EdgeClass::Frontier;
      out.frontier = map.cellToWorld(x, y);
      out.t_frontier = t;
      if (t_lower >= 0.) {
        out.has_last_free = true;
        out.last_free = a + 0.5 * (t_lower + t) * (b - a);
      }
    }
    return true;
  }
};

/// Cell index of a coordinate [cells] when it lies in [0, size), else -1.
int insideCell(double v, int size) {
  return v >= 0. && v < static_cast<double>(size) ? static_cast<int>(v) : -1;
}

/// \brief The walk of traverseSegment() for a segment whose end cells both lie in the map (so all
/// its cells do), reading the raster directly: the same cells, the same entry fractions t.
///
/// Returns false, having visited nothing, when an end cell lies outside the map.
bool walkInside(EdgeWalk& walk) {
  const map2d::GridInfo& g = walk.map.info();
  const Eigen::Vector2d o(g.origin_x, g.origin_y);
  const Eigen::Vector2d pa = (walk.a - o) / g.resolution;  // [cells]
  const Eigen::Vector2d pb = (walk.b - o) / g.resolution;
  const Eigen::Vector2d d = pb - pa;
  const Eigen::Vector2d p1 = pa + 1. * d;  // traverseSegment's end point with t1 = 1
  int cx = insideCell(pa.x(), g.width), cy = insideCell(pa.y(), g.height);
  const int ex = insideCell(p1.x(), g.width), ey = insideCell(p1.y(), g.height);
  if (cx < 0 || cy < 0 || ex < 0 || ey < 0) return false;
  const std::int8_t* raster = walk.map.raster().data();
  const std::ptrdiff_t row = g.width;
  std::ptrdiff_t at = cy * row + cx;
  const int sx = ex > cx ? 1 : (ex < cx ? -1 : 0);
  const int sy = ey > cy ? 1 : (ey < cy ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // t at which the segment crosses the next vertical / horizontal grid line, and the t per cell.
  double tmx = sx > 0 ? (cx + 1 - pa.x()) / d.x() : (sx < 0 ? (cx - pa.x()) / d.x() : kInf);
  double tmy = sy > 0 ? (cy + 1 - pa.y()) / d.y() : (sy < 0 ? (cy - pa.y()) / d.y() : kInf);
  const double tdx = sx != 0 ? 1. / std::abs(d.x()) : kInf;
  const double tdy = sy != 0 ? 1. / std::abs(d.y()) : kInf;
  auto visit = [&](std::ptrdiff_t i, int x, int y, double t) {
    return walk.visit(static_cast<Cell>(raster[i]), x, y, t);
  };
  if (!visit(at, cx, cy, 0.)) return true;
  int nx = std::abs(ex - cx), ny = std::abs(ey - cy);
  while (nx > 0 || ny > 0) {
    bool step_x = ny == 0;
    bool step_y = nx == 0;
    if (nx > 0 && ny > 0) {
      if (std::abs(tmx - tmy) <= kCornerTolerance) {
        step_x = step_y = true;
      } else {
        step_x = tmx < tmy;
        step_y = !step_x;
      }
    }
    double t = 0.;
    if (step_x && step_y) {
      // Through a corner: both side cells, then the diagonal one.
      t = std::clamp(std::min(tmx, tmy), 0., 1.);
      if (!visit(at + sx, cx + sx, cy, t)) return true;
      if (!visit(at + sy * row, cx, cy + sy, t)) return true;
      cx += sx;
      cy += sy;
      at += sx + sy * row;
      tmx += tdx;
      tmy += tdy;
      --nx;
      --ny;
    } else if (step_x) {
      t = std::clamp(tmx, 0., 1.);
      cx += sx;
      at += sx;
      tmx += tdx;
      --nx;
    } else {
      t = std::clamp(tmy, 0., 1.);
      cy += sy;
      at += sy * row;
      tmy += tdy;
      --ny;
    }
    if (!visit(at, cx, cy, t)) return true;
  }
  return true;
}

}  // namespace

MotionClass classifyMotion(const map2d::Map2D& map, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  if (!a.allFinite() || !b.allFinite())
    throw std::invalid_argument("classifyMotion: segment end point is not finite");
  EdgeWalk walk{map, a, b};
  if (!walkInside(walk)) {
    // An end outside the map: the general traversal, with the ring of outside cells.
    traverseSegment(map.info(), a, b, [&](const CellIndex& c, double t) {
      return walk.visit(map.get(c), c.x, c.y, t);
    });
  }
  if (!walk.any_cell) {
    // The whole segment lies more than one cell outside the map: it starts in unknown space.
    walk.out.type = EdgeClass::Frontier;
    walk.out.frontier = a;
    walk.out.t_frontier = 0.;
  }
  return walk.out;
}

}  // namespace tmrrt::ompl_frontier
