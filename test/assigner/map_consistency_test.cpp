// compareMaps and alignFlips on hand-made maps: what counts as a flip and a contradiction, and
// which pose corrections explain a re-observed wall.
#include "tmrrt/assigner/map_consistency.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_util.h"

namespace tmrrt::assigner {
namespace {

using map2d::Cell;
using test::fillRect;
using test::makeMap;

constexpr double kRes = 0.05;  // [m/cell]

using test::copyMap;
using test::roomMap;

TEST(CompareMaps, AWallMovedByACellFlipsCellsButContradictsNothing) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  // Drift: the top wall (row y = 5.0 m) is seen one cell lower.
  fillRect(*after, 1.0, 4.95, 9.0, 5.0, Cell::Occupied);
  fillRect(*after, 1.0, 5.0, 9.0, 5.05, Cell::Free);
  const MapDiff d = compareMaps(*before, *after, 2);
  EXPECT_EQ(d.free_to_occupied, 160u);
  EXPECT_EQ(d.occupied_to_free, 160u);
  EXPECT_EQ(d.flips(), 320u);
  EXPECT_EQ(d.contradictions, 0u);
  EXPECT_TRUE(d.comparable);
}

TEST(CompareMaps, AWallInOpenFloorAndAnErasedWallContradict) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  fillRect(*after, 3.0, 3.0, 5.0, 3.05, Cell::Occupied);  // 40 cells, 2 m from every wall
  fillRect(*after, 0.95, 2.0, 1.0, 3.0, Cell::Free);      // 20 cells of the left wall erased
  const MapDiff d = compareMaps(*before, *after, 2);
  EXPECT_EQ(d.free_to_occupied, 40u);
  EXPECT_EQ(d.occupied_to_free, 20u);
  // The 2 cells at either end of the erased piece are within 2 cells of the wall that stays.
  EXPECT_EQ(d.contradictions, 40u + 16u);
  EXPECT_EQ(compareMaps(*before, *after, 0).contradictions, 60u);  // every flip
  EXPECT_EQ(compareMaps(*before, *after, 100).contradictions, 0u);
  EXPECT_THROW(compareMaps(*before, *after, -1), std::invalid_argument);
}

TEST(CompareMaps, NewlyMappedCellsAreNoConflict) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  fillRect(*after, 9.05, 1.0, 9.5, 5.0, Cell::Free);  // beyond the right wall, was unknown
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_EQ(d.newly_known, 9u * 80u);
  EXPECT_EQ(d.flips(), 0u);
  EXPECT_EQ(d.contradictions, 0u);
}

TEST(CompareMaps, ReadsOnlyTheTilesWrittenSinceTheMapsParted) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  after->set(100, 60, Cell::Occupied);  // one cell, in tile (1, 0)
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_EQ(d.compared,
            static_cast<std::size_t>(map2d::Map2D::kTileSize * map2d::Map2D::kTileSize));
  EXPECT_EQ(d.free_to_occupied, 1u);
  EXPECT_EQ(d.contradictions, 1u);
  EXPECT_EQ(compareMaps(*before, *copyMap(*before)).compared, 0u);
}

TEST(CompareMaps, GridsOfDifferentExtentAreComparedOnTheirOverlap) {
  const auto before = roomMap();
  // The same room in a grid that starts 1 m further right and is larger (a SLAM map that grew).
  map2d::GridInfo info = before->info();
  info.origin_x = 1.0;
  info.width = 300;
  auto after = std::make_shared<map2d::Map2D>(info, Cell::Unknown);
  fillRect(*after, 0.95, 0.95, 9.05, 5.05, Cell::Occupied);
  fillRect(*after, 1.0, 1.0, 9.0, 5.0, Cell::Free);
  fillRect(*after, 3.0, 3.0, 5.0, 3.05, Cell::Occupied);
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_TRUE(d.comparable);
  EXPECT_EQ(d.compared, 180u * 120u);  // the overlap: x in [1, 10) m
  EXPECT_EQ(d.contradictions, 40u);
  EXPECT_EQ(d.newly_known, 0u);

  info.origin_x = 1.0 + 0.5 * kRes;  // half a cell: not aligned
  EXPECT_FALSE(compareMaps(*before, map2d::Map2D(info)).comparable);
  map2d::GridInfo coarse = before->info();
  coarse.resolution = 0.1;
  EXPECT_FALSE(compareMaps(*before, map2d::Map2D(coarse)).comparable);
}

/// The top wall's piece x in [3, 7] m seen again turned by `yaw` [rad] about `pivot` (drift): the
/// old cells read free, the turned ones occupied where the room was free or unknown.
std::shared_ptr<map2d::Map2D> turnedTopWall(const map2d::Map2D& before, double yaw,
                                            const Eigen::Vector2d& pivot) {
  auto after = copyMap(before);
  fillRect(*after, 3.0, 5.0, 7.0, 5.05, Cell::Free);
  for (double x = 3.0; x < 7.0; x += 0.01) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, 5.025) - pivot;
    const Eigen::Vector2d q(pivot.x() + std::cos(yaw) * d.x() - std::sin(yaw) * d.y(),
                            pivot.y() + std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
    if (const auto c = after->worldToCell(q.x(), q.y())) after->set(*c, Cell::Occupied);
  }
  return after;
}

TEST(AlignFlips, ATurnedWallIsExplainedByTheTurn) {
  const auto before = roomMap();
  const Eigen::Vector2d robot(5., 3.);
  const auto after = turnedTopWall(*before, 0.1, robot);
  const MapDiff d = compareMaps(*before, *after, 2, true);
  ASSERT_GT(d.flips(), 100u);
  EXPECT_EQ(d.free_to_occupied_cells.size(), d.free_to_occupied);
  EXPECT_EQ(d.occupied_to_free_cells.size(), d.occupied_to_free);
  const Alignment a = alignFlips(*before, *after, d, robot);
  EXPECT_EQ(a.cells, d.flips());
  EXPECT_GE(a.fraction(), 0.9);
  EXPECT_GE(a.identityFraction(), 0.1);  // near the pivot the wall moved by a cell only
  EXPECT_GT(a.yaw, 0.04);                // a turn the same way (within a cell, several turns fit)
  // Without corrections, only the flips next to the old or new wall are explained.
  AlignmentParams none;
  none.max_yaw = 0.;
  none.max_shift = 0.;
  const Alignment id = alignFlips(*before, *after, d, robot, none);
  EXPECT_LT(id.fraction(), 0.6);
  EXPECT_DOUBLE_EQ(id.yaw, 0.);
  // A turn beyond max_yaw is not found.
  AlignmentParams small;
  small.max_yaw = 0.03;
  small.max_shift = 0.;
  EXPECT_LT(alignFlips(*before, *after, d, robot, small).fraction(), 0.75);
}

TEST(AlignFlips, AShiftedWallIsExplainedByTheShift) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  fillRect(*after, 3.0, 5.0, 7.0, 5.05, Cell::Free);
  fillRect(*after, 3.0, 4.7, 7.0, 4.75, Cell::Occupied);  // 0.3 m lower
  const MapDiff d = compareMaps(*before, *after, 2, true);
  EXPECT_EQ(d.flips(), 160u);
  EXPECT_EQ(d.contradictions, 156u);  // 2 cells at either end are next to the wall that stays
  const Alignment a = alignFlips(*before, *after, d, Eigen::Vector2d(5., 3.));
  EXPECT_GE(a.fraction(), 0.95);
  EXPECT_NEAR(a.shift.y(), -0.3, 0.051);
}

TEST(AlignFlips, WallsWrittenAtAWrongPoseAreNot) {
  const auto before = roomMap();
  auto after = copyMap(*before);
  fillRect(*after, 1.5, 2.5, 3.0, 2.55, Cell::Occupied);  // in the open floor
  fillRect(*after, 1.2, 4.0, 2.1, 4.05, Cell::Occupied);
  fillRect(*after, 0.95, 2.0, 1.0, 3.0, Cell::Free);  // a piece of wall erased
  const MapDiff d = compareMaps(*before, *after, 2, true);
  EXPECT_EQ(d.flips(), 68u);
  const Alignment a = alignFlips(*before, *after, d, Eigen::Vector2d(2., 3.));
  EXPECT_LT(a.fraction(), 0.3);
  EXPECT_LT(a.identityFraction(), 0.1);  // no flip next to a wall without a correction
}

TEST(AlignFlips, SubsamplesManyFlipsAndStopsWhenEnoughIsExplained) {
  const auto before = roomMap();
  const Eigen::Vector2d robot(5., 3.);
  const auto after = turnedTopWall(*before, 0.1, robot);
  const MapDiff d = compareMaps(*before, *after, 2, true);
  AlignmentParams p;
  p.max_cells = 40;
  const Alignment a = alignFlips(*before, *after, d, robot, p);
  EXPECT_LE(a.cells, 40u);
  EXPECT_GE(a.fraction(), 0.85);
  p.enough = 0.;  // the identity already is enough
  const Alignment first = alignFlips(*before, *after, d, robot, p);
  EXPECT_DOUBLE_EQ(first.yaw, 0.);
  EXPECT_EQ(first.shift, Eigen::Vector2d::Zero());
}

TEST(AlignFlips, NoFlipsNothingToExplainAndBadInputIsRefused) {
  const auto before = roomMap();
  const MapDiff d = compareMaps(*before, *copyMap(*before), 2, true);
  EXPECT_DOUBLE_EQ(alignFlips(*before, *before, d, Eigen::Vector2d(5., 3.)).fraction(), 1.);
  EXPECT_THROW(alignFlips(*before, *before, d, Eigen::Vector2d(std::nan(""), 3.)),
               std::invalid_argument);
  AlignmentParams bad;
  bad.yaw_step = 0.;
  EXPECT_THROW(alignFlips(*before, *before, d, Eigen::Vector2d(5., 3.), bad),
               std::invalid_argument);
  bad = {};
  bad.enough = 1.5;
  EXPECT_THROW(alignFlips(*before, *before, d, Eigen::Vector2d(5., 3.), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::assigner
