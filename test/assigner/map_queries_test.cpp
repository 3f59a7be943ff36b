// The disc queries (row spans over the raster) against their definition: every cell whose centre
// is within the radius, tested one by one, cells outside the map unknown.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tmrrt/assigner/map_queries.h"

namespace tmrrt::assigner {
namespace {

using map2d::Cell;
using V = Eigen::Vector2d;

/// The cells of the disc, one by one, as the definition states it.
template <typename F>
void forEachCellByDefinition(const map2d::Map2D& map, const V& p, double radius, F&& f) {
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  const int n = static_cast<int>(std::ceil(radius / map.resolution())) + 1;
  for (int y = c.y - n; y <= c.y + n; ++y)
    for (int x = c.x - n; x <= c.x + n; ++x) {
      const V w = map.cellToWorld(x, y);
      if ((w - p).squaredNorm() <= radius * radius) f(map.get(x, y), w);
    }
}

int countByDefinition(const map2d::Map2D& map, const V& p, double radius, Cell state) {
  int n = 0;
  forEachCellByDefinition(map, p, radius, [&](Cell s, const V&) { n += s == state; });
  return n;
}

double sharedByDefinition(const map2d::Map2D& map, const V& p, const V& q, double radius) {
  if ((p - q).norm() > 2. * radius + map.resolution()) return 0.;
  int n = 0;
  forEachCellByDefinition(map, p, radius, [&](Cell s, const V& w) {
    n += s == Cell::Unknown && (w - q).squaredNorm() <= radius * radius;
  });
  return n * map.resolution() * map.resolution();
}

/// A 60 x 50 map at `res` with an origin off the resolution's multiples and random cells.
map2d::Map2D randomMap(double res, std::mt19937& rng) {
  map2d::Map2D map(map2d::GridInfo{60, 50, res, -0.731, 0.417});
  std::uniform_int_distribution<int> state(0, 2);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      map.set(x, y,
              state(rng) == 0 ? Cell::Free : (state(rng) == 0 ? Cell::Occupied : Cell::Unknown));
  return map;
}

/// Random points over and around the map, half of them on cell borders or centres.
V randomPoint(const map2d::Map2D& map, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  V p(map.info().origin_x + u(rng) * map.width() * map.resolution(),
      map.info().origin_y + u(rng) * map.height() * map.resolution());
  std::uniform_int_distribution<int> snap(0, 3);
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  switch (snap(rng)) {
    case 0:
      p.x() = map.info().origin_x + c.x * map.resolution();  // on a column border
      break;
    case 1:
      p = map.cellToWorld(c);  // on a cell centre
      break;
    default:
      break;
  }
  return p;
}

TEST(MapQueries, DiscCountsEqualTheCellByCellDefinition) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> radius(0., 1.6);
  for (double res : {0.05, 0.1, 0.15}) {
    const map2d::Map2D map = randomMap(res, rng);
    for (int k = 0; k < 3000; ++k) {
      const V p = randomPoint(map, rng);
      // Radii of whole and half cells put cell centres exactly on the circle.
      const double r = k % 3 == 0 ? res * (1 + k % 13) * 0.5 : radius(rng);
      for (Cell s : {Cell::Unknown, Cell::Free, Cell::Occupied}) {
        const int expected = countByDefinition(map, p, r, s);
        ASSERT_EQ(countCells(map, p, r, s), expected) << p.transpose() << " r " << r;
        ASSERT_EQ(anyCellWithin(map, p, r, s), expected > 0 || cellAt(map, p) == s);
      }
      const V q = randomPoint(map, rng);
      const V near_q = p + (q - p) * 0.1;
      ASSERT_EQ(sharedUnknownArea(map, p, q, r), sharedByDefinition(map, p, q, r));
      ASSERT_EQ(sharedUnknownArea(map, p, near_q, r), sharedByDefinition(map, p, near_q, r));
    }
  }
}

TEST(MapQueries, RememberedAnswersFollowWritesAndCopies) {
  // The same queries again and again while the map changes under them (writes, a copy written
  // apart from the original, a fill, another map of the same grid): always the definition.
  std::mt19937 rng(8);
  map2d::Map2D map = randomMap(0.05, rng);
  map2d::Map2D other = randomMap(0.05, rng);
  std::vector<V> points;
  for (int k = 0; k < 40; ++k) points.push_back(randomPoint(map, rng));
  std::uniform_int_distribution<int> x(0, map.width() - 1), y(0, map.height() - 1), st(0, 2);
  const Cell states[] = {Cell::Unknown, Cell::Free, Cell::Occupied};
  auto expectDefinition = [&](const map2d::Map2D& m) {
    for (const V& p : points)
      for (Cell s : states) {
        const int expected = countByDefinition(m, p, 0.6, s);
        ASSERT_EQ(countCells(m, p, 0.6, s), expected) << p.transpose();
        ASSERT_EQ(anyCellWithin(m, p, 0.3, s),
                  countByDefinition(m, p, 0.3, s) > 0 || cellAt(m, p) == s);
      }
  };
  for (int step = 0; step < 30; ++step) {
    expectDefinition(map);
    for (int k = 0; k < 20; ++k) map.set(x(rng), y(rng), states[st(rng)]);
    if (step % 7 == 3) {
      map2d::Map2D copy = map;
      expectDefinition(copy);
      copy.set(x(rng), y(rng), states[st(rng)]);
      expectDefinition(copy);
      expectDefinition(map);
    }
    if (step % 11 == 5) expectDefinition(other);
    if (step == 20) map.fill(Cell::Free);
  }
}

}  // namespace
}  // namespace tmrrt::assigner
