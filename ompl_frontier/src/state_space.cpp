#include "tmrrt/ompl_frontier/state_space.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace tmrrt::ompl_frontier {

namespace ob = ompl::base;

Box2 mapBox(const map2d::Map2D& map) {
  Box2 b;
  b.lo = map.origin();
  b.hi = b.lo + Eigen::Vector2d(map.width(), map.height()) * map.resolution();
  return b;
}

namespace {

/// Bounding box of the known cells of a rectangle of cells [cells, inclusive]; empty when x1 < 0.
struct CellBox {
  int x0{0}, y0{0}, x1{-1}, y1{-1};
  bool empty() const { return x1 < 0; }
  void add(const CellBox& o) {
    if (o.empty()) return;
    if (empty()) {
      *this = o;
      return;
    }
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
  }
};

/// The known cells' box of cells [x0, x1) x [y0, y1) (x1, y1 clipped to the map).
CellBox scanCells(const map2d::Map2D& map, int x0, int y0, int x1, int y1) {
  CellBox b{map.width(), map.height(), -1, -1};
  x1 = std::min(x1, map.width());
  y1 = std::min(y1, map.height());
  const auto& r = map.raster();
  for (int y = y0; y < y1; ++y) {
    const std::int8_t* row = r.data() + static_cast<std::size_t>(y) * map.width();
    for (int x = x0; x < x1; ++x) {
      if (row[x] == static_cast<std::int8_t>(map2d::Cell::Unknown)) continue;
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y);
      b.y1 = std::max(b.y1, y);
    }
  }
  return b;
}

std::optional<Box2> toBox(const map2d::Map2D& map, const CellBox& c) {
  if (c.empty()) return std::nullopt;
  Box2 b;
  b.lo = map.origin() + Eigen::Vector2d(c.x0, c.y0) * map.resolution();
  b.hi = map.origin() + Eigen::Vector2d(c.x1 + 1, c.y1 + 1) * map.resolution();
  return b;
}

bool sameGrid(const map2d::GridInfo& a, const map2d::GridInfo& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y;
}

}  // namespace

std::optional<Box2> knownBox(const map2d::Map2D& map) {
  // Every detector of a pipeline asks for the same map in a cycle, and from cycle to cycle the
  // merged map changes in a few tiles: remember, per thread, the last map's contents (identity,
  // revision), its tile stamps and the known box of every tile, and rescan only the tiles whose
  // stamp changed (equal stamps mean equal cells, see map2d::TileStamp).
  struct Cached {
    std::uint64_t identity{0}, revision{0};
    map2d::GridInfo info;
    std::vector<map2d::TileStamp> stamps;
    std::vector<CellBox> tiles;  ///< known box of each tile, row-major
    std::optional<Box2> box;
  };
  thread_local Cached cache;
  if (cache.identity == map.identity() && cache.revision == map.revision()) return cache.box;
  const std::vector<map2d::TileStamp>& stamps = map.tileStamps();
  const bool same = sameGrid(cache.info, map.info()) && cache.stamps.size() == stamps.size();
  if (!same) {
    cache.info = map.info();
    cache.stamps.assign(stamps.size(), map2d::TileStamp{});
    cache.tiles.assign(stamps.size(), CellBox{});
  }
  constexpr int kSide = map2d::Map2D::kTileSize;  // [cells]
  CellBox all;
  for (int ty = 0; ty < map.tilesY(); ++ty)
    for (int tx = 0; tx < map.tilesX(); ++tx) {
      const std::size_t i = static_cast<std::size_t>(ty) * map.tilesX() + tx;
      if (!same || cache.stamps[i] != stamps[i]) {
        cache.tiles[i] = scanCells(map, tx * kSide, ty * kSide, (tx + 1) * kSide, (ty + 1) * kSide);
        cache.stamps[i] = stamps[i];
      }
      all.add(cache.tiles[i]);
    }
  cache.identity = map.identity();
  cache.revision = map.revision();
  cache.box = toBox(map, all);
  return cache.box;
}

std::optional<Box2> scanKnownBox(const map2d::Map2D& map) {
  return toBox(map, scanCells(map, 0, 0, map.width(), map.height()));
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
