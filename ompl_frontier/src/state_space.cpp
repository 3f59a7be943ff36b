#include "tmrrt/ompl_frontier/state_space.h"

#include <algorithm>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace tmrrt::ompl_frontier {

namespace ob = ompl::base;

Box2 mapBox(const map2d::Map2D& map) {
  Box2 b;
  b.lo = map.origin();
  b.hi = b.lo + Eigen::Vector2d(map.width(), map.height()) * map.resolution();
  return b;
}

std::optional<Box2> knownBox(const map2d::Map2D& map) {
  // Every detector of a pipeline asks for the same map in a cycle: remember the last answer of
  // this thread, keyed by the map's contents (identity, revision).
  struct Cached {
    std::uint64_t identity{0}, revision{0};
    std::optional<Box2> box;
  };
  thread_local Cached cache;
  if (cache.identity == map.identity() && cache.revision == map.revision()) return cache.box;
  cache.identity = map.identity();
  cache.revision = map.revision();
  cache.box = scanKnownBox(map);
  return cache.box;
}

std::optional<Box2> scanKnownBox(const map2d::Map2D& map) {
  int x0 = map.width(), y0 = map.height(), x1 = -1, y1 = -1;
  const auto& r = map.raster();
  for (int y = 0; y < map.height(); ++y) {
    const std::int8_t* row = r.data() + static_cast<std::size_t>(y) * map.width();
    for (int x = 0; x < map.width(); ++x) {
      if (row[x] == static_cast<std::int8_t>(map2d::Cell::Unknown)) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return std::nullopt;
  Box2 b;
  b.lo = map.origin() + Eigen::Vector2d(x0, y0) * map.resolution();
  b.hi = map.origin() + Eigen::Vector2d(x1 + 1, y1 + 1) * map.resolution();
  return b;
}

Eigen::Vector2d toVector(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

void fromVector(const Eigen::Vector2d& p, ob::State* state) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  s->values[0] = p.x();
  s->values[1] = p.y();
}

ob::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const map2d::Map2D> map,
                                             const Box2& bounds, double robot_radius,
                                             CheckerBackend backend) {
  if (!map || map->empty()) throw std::invalid_argument("makeSpaceInformation: the map is empty");
  if (!(bounds.hi.x() > bounds.lo.x()) || !(bounds.hi.y() > bounds.lo.y()))
    throw std::invalid_argument("makeSpaceInformation: the bounds are empty");
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.lo.x());
  b.setLow(1, bounds.lo.y());
  b.setHigh(0, bounds.hi.x());
  b.setHigh(1, bounds.hi.y());
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const double resolution = map->resolution();
  si->setStateValidityChecker(makeValidityChecker(si, std::move(map), robot_radius, backend));
  // Check motions every half cell (the fraction is relative to the space's extent).
  si->setStateValidityCheckingResolution(
      std::min(0.5 * resolution / space->getMaximumExtent(), 0.5));
  si->setup();
  return si;
}

}  // namespace tmrrt::ompl_frontier
