#include "tmrrt/assigner/map_queries.h"

#include <cmath>

namespace tmrrt::assigner {

namespace {

/// Call f(cell state, cell centre) for every cell whose centre is within `radius` of p; stops when
/// f returns true. Returns whether it stopped early.
template <typename F>
bool forEachCellInDisc(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius, F&& f) {
  const double res = map.resolution();
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  const int n = static_cast<int>(std::ceil(radius / res)) + 1;
  const double r2 = radius * radius;
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const Eigen::Vector2d w = map.cellToWorld(c.x + dx, c.y + dy);
      if ((w - p).squaredNorm() > r2) continue;
      if (f(map.get(c.x + dx, c.y + dy), w)) return true;
    }
  }
  return false;
}

}  // namespace

int countCells(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
               map2d::Cell state) {
  int count = 0;
  forEachCellInDisc(map, p, radius, [&](map2d::Cell s, const Eigen::Vector2d&) {
    count += s == state ? 1 : 0;
    return false;
  });
  return count;
}

double informationGain(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius) {
  const double res = map.resolution();
  return countCells(map, p, radius, map2d::Cell::Unknown) * res * res;
}

double sharedUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& q, double radius) {
  if ((p - q).norm() > 2. * radius + map.resolution()) return 0.;
  const double r2 = radius * radius;
  int count = 0;
  forEachCellInDisc(map, p, radius, [&](map2d::Cell s, const Eigen::Vector2d& w) {
    if (s == map2d::Cell::Unknown && (w - q).squaredNorm() <= r2) ++count;
    return false;
  });
  const double res = map.resolution();
  return count * res * res;
}

bool anyCellWithin(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
                   map2d::Cell state) {
  if (cellAt(map, p) == state) return true;
  return forEachCellInDisc(map, p, radius,
                           [&](map2d::Cell s, const Eigen::Vector2d&) { return s == state; });
}

map2d::Cell cellAt(const map2d::Map2D& map, const Eigen::Vector2d& p) {
  return map.get(map.worldToCellUnchecked(p.x(), p.y()));
}

}  // namespace tmrrt::assigner
