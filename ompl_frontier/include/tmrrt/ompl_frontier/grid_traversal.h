// Exact traversal of the grid cells a segment crosses (Amanatides & Woo, "A Fast Voxel Traversal
// Algorithm for Ray Tracing", Eurographics 1987), used by the motion classifier and the tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

namespace detail {

/// Liang-Barsky clip of p + t d, t in [t0, t1], to the box [lo, hi]; false when nothing is left.
inline bool clipToBox(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double& t0, double& t1) {
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.) {
      if (p[i] < lo[i] || p[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - p[i]) / d[i];
    double tb = (hi[i] - p[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace detail

/// Two grid lines crossed within this fraction of the segment count as one corner crossing.
constexpr double kCornerTolerance = 1e-9;

/// \brief Visit, in order from `a` to `b` [m], every cell of the grid `g` that the segment crosses.
///
/// `visit(map2d::CellIndex cell, double t)` gets each cell with the fraction t in [0, 1] of the
/// segment at which it enters the cell, and returns false to stop. Consecutive cells share a side;
/// where the segment passes exactly through a grid corner, both side cells are visited (at the same
/// t) before the diagonal one, so a segment cannot slip between two diagonal neighbours. Cells
/// outside the map are visited only in the one-cell ring around it (what lies farther out is the
/// same "outside" for every caller), so a long segment far outside costs nothing. Throws
/// std::invalid_argument for a non-finite end point.
template <class Visit>
void traverseSegment(const map2d::GridInfo& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     Visit&& visit) {
  if (!a.allFinite() || !b.allFinite())
    throw std::invalid_argument("traverseSegment: segment end point is not finite");
  const Eigen::Vector2d o(g.origin_x, g.origin_y);
  const Eigen::Vector2d pa = (a - o) / g.resolution;  // [cells]
  const Eigen::Vector2d pb = (b - o) / g.resolution;
  const Eigen::Vector2d d = pb - pa;
  double t0 = 0., t1 = 1.;
  if (!detail::clipToBox(pa, d, Eigen::Vector2d(-1., -1.),
                         Eigen::Vector2d(g.width + 1., g.height + 1.), t0, t1))
    return;
  const Eigen::Vector2d p0 = pa + t0 * d;
  const Eigen::Vector2d p1 = pa + t1 * d;
  auto cellOf = [&](double v, int size) {
    return std::clamp(static_cast<int>(std::floor(v)), -1, size);
  };
  int cx = cellOf(p0.x(), g.width), cy = cellOf(p0.y(), g.height);
  const int ex = cellOf(p1.x(), g.width), ey = cellOf(p1.y(), g.height);
  const int sx = ex > cx ? 1 : (ex < cx ? -1 : 0);
  const int sy = ey > cy ? 1 : (ey < cy ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // t at which the segment crosses the next vertical / horizontal grid line, and the t per cell.
  double tmx = sx > 0 ? (cx + 1 - pa.x()) / d.x() : (sx < 0 ? (cx - pa.x()) / d.x() : kInf);
  double tmy = sy > 0 ? (cy + 1 - pa.y()) / d.y() : (sy < 0 ? (cy - pa.y()) / d.y() : kInf);
  const double tdx = sx != 0 ? 1. / std::abs(d.x()) : kInf;
  const double tdy = sy != 0 ? 1. / std::abs(d.y()) : kInf;
  if (!visit(map2d::CellIndex{cx, cy}, t0)) return;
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
      t = std::clamp(std::min(tmx, tmy), t0, t1);
      if (!visit(map2d::CellIndex{cx + sx, cy}, t)) return;
      if (!visit(map2d::CellIndex{cx, cy + sy}, t)) return;
      cx += sx;
      cy += sy;
      tmx += tdx;
      tmy += tdy;
      --nx;
      --ny;
    } else if (step_x) {
      t = std::clamp(tmx, t0, t1);
      cx += sx;
      tmx += tdx;
      --nx;
    } else {
      t = std::clamp(tmy, t0, t1);
      cy += sy;
      tmy += tdy;
      --ny;
    }
    if (!visit(map2d::CellIndex{cx, cy}, t)) return;
  }
}

}  // namespace tmrrt::ompl_frontier
