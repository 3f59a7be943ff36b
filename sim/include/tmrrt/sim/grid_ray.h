// Exact traversal of the grid cells a ray crosses (Amanatides & Woo 1987), in cell units.
#pragma once

#include <cmath>
#include <limits>

namespace tmrrt::sim {

/// floor(x) as an int, for |x| < 2^31 (what std::floor gives, in fewer instructions without
/// SSE4.1).
inline int floorToInt(double x) {
  const int i = static_cast<int>(x);  // truncation toward zero
  return i - (x < static_cast<double>(i));
}

/// Visit the cells a ray from (ox, oy) along the unit direction (dx, dy) crosses, up to length
/// `max_t`; all in cell units (a cell is [i, i+1) x [j, j+1)). `visit(ix, iy, t_enter)` gets each
/// cell with the ray parameter where the ray enters it (0 for the first) and returns false to stop.
/// Returns true if the ray reached max_t without being stopped.
template <typename Visit>
bool traverseGrid(double ox, double oy, double dx, double dy, double max_t, Visit&& visit) {
  int ix = floorToInt(ox);
  int iy = floorToInt(oy);
  const int sx = dx > 0 ? 1 : -1;
  const int sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0. ? std::abs(1. / dx) : kInf;
  const double tdy = dy != 0. ? std::abs(1. / dy) : kInf;
  double tx = dx != 0. ? ((dx > 0 ? (ix + 1 - ox) : (ox - ix)) * tdx) : kInf;
  double ty = dy != 0. ? ((dy > 0 ? (iy + 1 - oy) : (oy - iy)) * tdy) : kInf;
  double t = 0.;
  while (t <= max_t) {
    if (!visit(ix, iy, t)) return false;
    if (tx < ty) {
      t = tx;
      tx += tdx;
      ix += sx;
    } else {
      t = ty;
      ty += tdy;
      iy += sy;
    }
  }
  return true;
}

}  // namespace tmrrt::sim
