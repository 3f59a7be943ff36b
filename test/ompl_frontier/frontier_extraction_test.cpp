#include "tmrrt/ompl_frontier/frontier_extraction.h"

#include <gtest/gtest.h>

#include "tmrrt/ompl_frontier/partial_map.h"

namespace tmrrt::ompl_frontier {
namespace {

using map2d::Cell;
using map2d::CellIndex;
using map2d::Map2D;

/// 20 x 10 free room (walls on the border) with two 3 x 3 unknown blocks.
Map2D twoHoles() {
  Map2D m(map2d::GridInfo{20, 10, 0.1, 0., 0.}, Cell::Free);
  for (int x = 0; x < 20; ++x) {
    m.set(x, 0, Cell::Occupied);
    m.set(x, 9, Cell::Occupied);
  }
  for (int y = 0; y < 10; ++y) {
    m.set(0, y, Cell::Occupied);
    m.set(19, y, Cell::Occupied);
  }
  for (int y = 3; y <= 5; ++y)
    for (int x = 3; x <= 5; ++x) {
      m.set(x, y, Cell::Unknown);
      m.set(x + 9, y, Cell::Unknown);
    }
  return m;
}

TEST(FrontierExtraction, TwoClustersAroundTwoHoles) {
  const Map2D m = twoHoles();
  const auto clusters = extractFrontiers(m, 1);
  ASSERT_EQ(clusters.size(), 2u);
  for (const auto& c : clusters) {
    EXPECT_EQ(c.size(), 16u);  // the 5 x 5 ring around a 3 x 3 hole
    for (const CellIndex& cell : c.cells) EXPECT_EQ(m.at(cell.x, cell.y), Cell::Free);
  }
  const Eigen::Vector2d a = clusters[0].centroid, b = clusters[1].centroid;
  const Eigen::Vector2d left = a.x() < b.x() ? a : b, right = a.x() < b.x() ? b : a;
  EXPECT_NEAR(left.x(), 0.45, 1e-9);  // centre of cell (4, 4)
  EXPECT_NEAR(left.y(), 0.45, 1e-9);
  EXPECT_NEAR(right.x(), 1.35, 1e-9);
  EXPECT_TRUE(extractFrontiers(m, 17).empty());
  EXPECT_THROW(extractFrontiers(m, 0), std::invalid_argument);
}

TEST(FrontierExtraction, MapBorderCountsAsUnknown) {
  const Map2D m(map2d::GridInfo{6, 4, 0.1, 0., 0.}, Cell::Free);
  const auto clusters = extractFrontiers(m, 1);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size(), 6u * 4u - 4u * 2u);  // the border ring
}

TEST(FrontierExtraction, RecallCountsClustersNearDetectedPoints) {
  const Map2D m = twoHoles();
  const auto clusters = extractFrontiers(m, 1);
  const ClusterRecall score(m, clusters, 0.2);  // 2 cells
  EXPECT_EQ(score.clusterCount(), 2u);
  EXPECT_EQ(score.recalled({}), 0u);
  EXPECT_EQ(score.recalled({{0.45, 0.45}}), 1u);  // centre of hole 1: ring is 2 cells away
  EXPECT_DOUBLE_EQ(score.recall({{0.45, 0.45}, {1.35, 0.45}}), 1.0);
  EXPECT_EQ(score.recalled({{0.95, 0.75}}), 0u);  // between the holes, 3+ cells from both rings
  EXPECT_EQ(score.recalled({{1e9, -1e9}, {std::nan(""), 0.}}), 0u);
}

TEST(PartiallyExplored, RevealsReachableFreeCellsWithinTheRadiusAndTheirWalls) {
  // 30 x 10 room, a wall at x = 15 with a door at y = 5.
  Map2D truth(map2d::GridInfo{30, 10, 0.1, 0., 0.}, Cell::Free);
  for (int y = 0; y < 10; ++y)
    if (y != 5) truth.set(15, y, Cell::Occupied);
  const Map2D all = partiallyExplored(truth, {2, 5}, 100.);
  EXPECT_EQ(all.count(Cell::Free), truth.count(Cell::Free));
  EXPECT_EQ(all.count(Cell::Occupied), truth.count(Cell::Occupied));
  const Map2D near = partiallyExplored(truth, {2, 5}, 0.5);  // 5 cells
  EXPECT_EQ(near.at(7, 5), Cell::Free);
  EXPECT_EQ(near.at(8, 5), Cell::Unknown);
  EXPECT_EQ(near.at(2, 0), Cell::Free);
  EXPECT_EQ(near.at(20, 5), Cell::Unknown);
  EXPECT_TRUE(near.treeAndRasterAgree());
  // Behind the wall: not seen through it; reached only through the door when it is in range.
  const Map2D wall = partiallyExplored(truth, {14, 1}, 0.35);  // door (15, 5) is 4.1 cells away
  EXPECT_EQ(wall.at(15, 1), Cell::Occupied);                   // seen wall
  EXPECT_EQ(wall.at(16, 1), Cell::Unknown);                    // 2 cells away, behind the wall
  EXPECT_EQ(wall.at(15, 5), Cell::Unknown);
  const Map2D door = partiallyExplored(truth, {14, 1}, 0.45);
  EXPECT_EQ(door.at(15, 5), Cell::Free);
  EXPECT_EQ(door.at(16, 1), Cell::Free);  // around through the door
  EXPECT_THROW(partiallyExplored(truth, {15, 0}, 1.), std::invalid_argument);
  EXPECT_THROW(partiallyExplored(truth, {-1, 0}, 1.), std::invalid_argument);
  EXPECT_THROW(partiallyExplored(truth, {2, 5}, -1.), std::invalid_argument);
  const CellIndex s = defaultStart(truth);
  EXPECT_EQ(truth.at(s.x, s.y), Cell::Free);
  EXPECT_NEAR(defaultKnownRadius(truth), 0.3 * 30 * 0.1, 1e-9);
}

}  // namespace
}  // namespace tmrrt::ompl_frontier
