#include "tmrrt/ompl_frontier/validity_checker.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <octomap/OcTree.h>

#include "tmrrt/ompl_frontier/state_space.h"

namespace tmrrt::ompl_frontier {

using map2d::Cell;
using map2d::CellIndex;

std::vector<CellIndex> discOffsets(double radius, double resolution) {
  if (!std::isfinite(radius) || radius < 0.)
    throw std::invalid_argument("parameter 'robot_radius' must be finite and >= 0, got " +
                                std::to_string(radius));
  std::vector<CellIndex> out;
  const double r = radius / resolution;  // [cells]
  const int n = static_cast<int>(std::floor(r));
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx)
      if ((dx != 0 || dy != 0) && dx * dx + dy * dy <= r * r + 1e-9) out.push_back({dx, dy});
  return out;
}

MapValidityChecker::MapValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const map2d::Map2D> map, double robot_radius)
    : ompl::base::StateValidityChecker(si), map_(std::move(map)), robot_radius_(robot_radius) {
  if (!map_) throw std::invalid_argument("MapValidityChecker: map is null");
  offsets_ = discOffsets(robot_radius, map_->resolution());
}

namespace {

template <class Read>
bool cellValid(const map2d::Map2D& map, const std::vector<CellIndex>& offsets, int x, int y,
               Read&& read) {
  if (!map.inBounds(x, y) || read(x, y) != Cell::Free) return false;
  for (const CellIndex& o : offsets) {
    const int cx = x + o.x, cy = y + o.y;
    if (map.inBounds(cx, cy) && read(cx, cy) == Cell::Occupied) return false;
  }
  return true;
}

}  // namespace

bool RasterValidityChecker::isCellValid(int x, int y) const {
  const map2d::Map2D& m = *map_;
  return cellValid(m, offsets_, x, y, [&m](int cx, int cy) { return m.cellUnchecked(cx, cy); });
}

bool RasterValidityChecker::isValid(const ompl::base::State* state) const {
  const Eigen::Vector2d p = toVector(state);
  const auto c = map_->worldToCell(p.x(), p.y());
  return c && RasterValidityChecker::isCellValid(c->x, c->y);
}

bool OcTreeValidityChecker::isCellValid(int x, int y) const {
  const map2d::Map2D& m = *map_;
  const octomap::OcTree& tree = m.tree();
  return cellValid(m, offsets_, x, y,
                   [&](int cx, int cy) { return map2d::classifyNode(tree, m.keyOf(cx, cy)); });
}

bool OcTreeValidityChecker::isValid(const ompl::base::State* state) const {
  const Eigen::Vector2d p = toVector(state);
  const auto c = map_->worldToCell(p.x(), p.y());
  return c && OcTreeValidityChecker::isCellValid(c->x, c->y);
}

std::shared_ptr<MapValidityChecker> makeValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                        std::shared_ptr<const map2d::Map2D> map,
                                                        double robot_radius,
                                                        CheckerBackend backend) {
  switch (backend) {
    case CheckerBackend::OcTree:
      return std::make_shared<OcTreeValidityChecker>(si, std::move(map), robot_radius);
    case CheckerBackend::Raster:
      break;
  }
  return std::make_shared<RasterValidityChecker>(si, std::move(map), robot_radius);
}

}  // namespace tmrrt::ompl_frontier
