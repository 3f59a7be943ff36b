#include "tmrrt/ompl_frontier/motion_classifier.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tmrrt/ompl_frontier/grid_traversal.h"

namespace tmrrt::ompl_frontier {
namespace {

using map2d::Cell;
using map2d::CellIndex;
using map2d::Map2D;

/// 10 x 10 free map, 1 m cells, origin (0, 0): world coordinates are cell coordinates.
Map2D freeMap() {
  return Map2D(map2d::GridInfo{10, 10, 1.0, 0., 0.}, Cell::Free);
}

std::vector<CellIndex> cellsOf(const map2d::GridInfo& g, Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<CellIndex> out;
  traverseSegment(g, a, b, [&](const CellIndex& c, double) {
    out.push_back(c);
    return true;
  });
  return out;
}

TEST(MotionClassifier, FreeSegment) {
  const Map2D m = freeMap();
  EXPECT_EQ(classifyMotion(m, {0.5, 0.5}, {8.5, 3.5}).type, EdgeClass::Free);
  EXPECT_EQ(classifyMotion(m, {4.2, 4.2}, {4.2, 4.2}).type, EdgeClass::Free);  // zero length
}

TEST(MotionClassifier, ObstacleBeatsUnknownWhereverItIs) {
  Map2D m = freeMap();
  m.set(5, 0, Cell::Unknown);
  m.set(7, 0, Cell::Occupied);  // behind the unknown cell
  EXPECT_EQ(classifyMotion(m, {0.5, 0.5}, {9.5, 0.5}).type, EdgeClass::Obstacle);
  EXPECT_EQ(classifyMotion(m, {9.5, 0.5}, {0.5, 0.5}).type, EdgeClass::Obstacle);  // before it
  // Stopping short of the occupied cell: frontier.
  EXPECT_EQ(classifyMotion(m, {0.5, 0.5}, {6.5, 0.5}).type, EdgeClass::Frontier);
}

TEST(MotionClassifier, FirstUnknownCellEndsTheEdge) {
  Map2D m = freeMap();
  m.set(4, 0, Cell::Unknown);
  m.set(6, 0, Cell::Unknown);
  const MotionClass r = classifyMotion(m, {0.5, 0.5}, {9.5, 0.5});
  ASSERT_EQ(r.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(r.frontier.x(), 4.5);
  EXPECT_DOUBLE_EQ(r.frontier.y(), 0.5);
  EXPECT_NEAR(r.t_frontier, 3.5 / 9., 1e-12);
  ASSERT_TRUE(r.has_last_free);
  EXPECT_EQ(m.worldToCell(r.last_free.x(), r.last_free.y())->x, 3);
  // Starting in the unknown cell: the frontier is that cell, no free stretch before it.
  const MotionClass s = classifyMotion(m, {4.5, 0.5}, {2.5, 0.5});
  ASSERT_EQ(s.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(s.frontier.x(), 4.5);
  EXPECT_FALSE(s.has_last_free);
}

TEST(MotionClassifier, AxisAlignedSegmentsVisitExactlyTheirCells) {
  const Map2D m = freeMap();
  const auto v = cellsOf(m.info(), {2.5, 0.5}, {2.5, 7.5});
  ASSERT_EQ(v.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(v[static_cast<std::size_t>(i)], (CellIndex{2, i}));
  const auto h = cellsOf(m.info(), {7.9, 3.1}, {1.2, 3.1});
  ASSERT_EQ(h.size(), 7u);
  EXPECT_EQ(h.front(), (CellIndex{7, 3}));
  EXPECT_EQ(h.back(), (CellIndex{1, 3}));
}

TEST(MotionClassifier, DiagonalSegmentsMatchDenseSampling) {
  // Every cell the traversal reports intersects the segment, and every cell a dense sampling of
  // the segment touches is reported, in order.
  const Map2D m(map2d::GridInfo{50, 50, 0.1, -2.0, 1.0});
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ux(-2.0, 3.0), uy(1.0, 6.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d a(ux(gen), uy(gen)), b(ux(gen), uy(gen));
    const auto cells = cellsOf(m.info(), a, b);
    std::vector<CellIndex> sampled;
    const int n = 5000;
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      const CellIndex c = m.worldToCellUnchecked(p.x(), p.y());
      if (sampled.empty() || sampled.back() != c) sampled.push_back(c);
    }
    // Order-preserving subsequence: sampled cells appear in the traversal in the same order.
    std::size_t k = 0;
    for (const CellIndex& c : cells)
      if (k < sampled.size() && c == sampled[k]) ++k;
    EXPECT_EQ(k, sampled.size()) << "trial " << trial;
    // Consecutive traversal cells share a side (no corner crossing in random segments).
    for (std::size_t i = 1; i < cells.size(); ++i)
      EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
    // And nothing the segment does not touch: each reported cell's box meets the segment.
    for (const CellIndex& c : cells) {
      const Eigen::Vector2d lo = m.origin() + Eigen::Vector2d(c.x, c.y) * m.resolution();
      const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(m.resolution());
      double t0 = 0., t1 = 1.;
      EXPECT_TRUE(detail::clipToBox(a, b - a, lo, hi, t0, t1)) << "trial " << trial;
    }
    EXPECT_EQ(cells.front(), sampled.front());
    EXPECT_EQ(cells.back(), sampled.back());
  }
}

TEST(MotionClassifier, SegmentThroughACornerVisitsBothSideCells) {
  const Map2D m0 = freeMap();
  const auto c = cellsOf(m0.info(), {0.5, 0.5}, {2.5, 2.5});
  const std::vector<CellIndex> expected{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 1}, {1, 2}, {2, 2}};
  EXPECT_EQ(c, expected);
  Map2D m = freeMap();
  m.set(1, 0, Cell::Occupied);  // the diagonal slips between (1, 0) and (0, 1) otherwise
  EXPECT_EQ(classifyMotion(m, {0.5, 0.5}, {2.5, 2.5}).type, EdgeClass::Obstacle);
  Map2D u = freeMap();
  u.set(0, 1, Cell::Unknown);
  const MotionClass r = classifyMotion(u, {0.5, 0.5}, {2.5, 2.5});
  ASSERT_EQ(r.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(r.frontier.x(), 0.5);
  EXPECT_DOUBLE_EQ(r.frontier.y(), 1.5);
  EXPECT_TRUE(r.has_last_free);
  EXPECT_EQ(*u.worldToCell(r.last_free.x(), r.last_free.y()), (CellIndex{0, 0}));
}

TEST(MotionClassifier, SegmentsLeavingTheMapMeetUnknown) {
  const Map2D m = freeMap();
  const MotionClass out = classifyMotion(m, {8.5, 5.5}, {12.5, 5.5});
  ASSERT_EQ(out.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(out.frontier.x(), 10.5);  // the first cell outside
  EXPECT_DOUBLE_EQ(out.frontier.y(), 5.5);
  EXPECT_TRUE(out.has_last_free);
  // Entering from far outside: the first cell (in the ring around the map) is unknown.
  const MotionClass in = classifyMotion(m, {-30.0, 5.5}, {2.5, 5.5});
  ASSERT_EQ(in.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(in.frontier.x(), -0.5);
  EXPECT_FALSE(in.has_last_free);
  // An obstacle inside still wins.
  Map2D w = freeMap();
  w.set(3, 5, Cell::Occupied);
  EXPECT_EQ(classifyMotion(w, {-30.0, 5.5}, {5.5, 5.5}).type, EdgeClass::Obstacle);
  // Entirely outside.
  const MotionClass far = classifyMotion(m, {20., 20.}, {21., 25.});
  ASSERT_EQ(far.type, EdgeClass::Frontier);
  EXPECT_DOUBLE_EQ(far.frontier.x(), 20.);
  // A huge segment costs only the cells near the map.
  EXPECT_LE(cellsOf(m.info(), {-1e12, 0.5}, {1e12, 0.5}).size(), 12u);
  EXPECT_THROW(classifyMotion(m, {std::nan(""), 0.}, {1., 1.}), std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::ompl_frontier
