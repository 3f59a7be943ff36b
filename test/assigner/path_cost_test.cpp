#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_util.h"
#include "tmrrt/assigner/path_cost.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;
using test::makeMap;

TEST(PathCost, GoesAroundWallsAndReportsUnreachable) {
  auto m = makeMap(100, 60, 0.1, Cell::Free);        // 10 x 6 m
  fillRect(*m, 5.0, 0.0, 5.1, 5.0, Cell::Occupied);  // wall at x = 5 with a gap above y = 5
  const PathCostField f(*m, {2.55, 2.55});
  const double straight = (Eigen::Vector2d(7.55, 2.55) - Eigen::Vector2d(2.55, 2.55)).norm();
  const double around = f.cost({7.55, 2.55});
  // up to the gap at y = 5 and back down: about 2 * 3.5 m on the 8-connected grid
  EXPECT_GT(around, straight + 1.5);
  EXPECT_LT(around, 8.5);
  // free straight line: within the 8-connected grid's error
  EXPECT_NEAR(f.cost({2.55, 0.55}), 2.0, 1e-5);
  // a closed room is unreachable
  fillRect(*m, 7.0, 1.0, 9.0, 1.1, Cell::Occupied);
  fillRect(*m, 7.0, 3.0, 9.0, 3.1, Cell::Occupied);
  fillRect(*m, 7.0, 1.0, 7.1, 3.1, Cell::Occupied);
  fillRect(*m, 8.9, 1.0, 9.0, 3.1, Cell::Occupied);
  const PathCostField g(*m, {2.55, 2.55});
  EXPECT_TRUE(std::isinf(g.cost({8.05, 2.05})));
}

TEST(PathCost, GoalInUnknownNextToFreeSpace) {
  auto m = makeMap(50, 50, 0.1, Cell::Unknown);
  fillRect(*m, 0., 0., 2.5, 5., Cell::Free);
  const PathCostField f(*m, {0.55, 2.55});
  // goal 0.05 m into the unknown: cost of the last free cell + the straight remainder
  EXPECT_NEAR(f.cost({2.55, 2.55}), 2.0, 0.11);
  EXPECT_TRUE(std::isinf(f.cost({4.5, 2.55})));  // far into the unknown
}

TEST(PathCost, StartOnANonFreeCellSearchesNearby) {
  auto m = makeMap(50, 50, 0.1, Cell::Free);
  fillRect(*m, 1.0, 1.0, 1.3, 1.3, Cell::Unknown);
  const PathCostField f(*m, {1.15, 1.15});
  EXPECT_TRUE(std::isfinite(f.cost({3.05, 1.15})));
}

TEST(PathCost, AnswersDoNotDependOnTheOrderOfTheQueries) {
  auto m = makeMap(120, 80, 0.05, Cell::Unknown);
  fillRect(*m, 0.0, 0.0, 5.0, 4.0, Cell::Free);
  fillRect(*m, 2.0, 0.5, 2.1, 4.0, Cell::Occupied);  // a wall with a gap below y = 0.5
  fillRect(*m, 3.5, 0.0, 3.6, 3.0, Cell::Occupied);  // and one with a gap above y = 3
  const std::vector<Eigen::Vector2d> goals = {{0.5, 0.5},   {1.9, 3.9}, {2.5, 2.0}, {4.9, 0.2},
                                              {5.02, 2.0},  {5.6, 2.0}, {3.0, 3.9}, {0.1, 3.9},
                                              {4.0, 0.025}, {2.05, 2.0}};
  const PathCostField forward(*m, {0.3, 2.0});
  const PathCostField backward(*m, {0.3, 2.0});
  const PathCostField whole(*m, {0.3, 2.0});
  EXPECT_TRUE(std::isinf(whole.cost({5.9, 3.9})));  // unreachable: the search runs to its end
  std::vector<double> a, b(goals.size());
  for (const auto& g : goals) a.push_back(forward.cost(g));
  for (std::size_t k = goals.size(); k-- > 0;) b[k] = backward.cost(goals[k]);
  for (std::size_t k = 0; k < goals.size(); ++k) {
    EXPECT_EQ(a[k], whole.cost(goals[k])) << "goal " << k;  // bit for bit
    EXPECT_EQ(b[k], a[k]) << "goal " << k;
  }
  EXPECT_TRUE(std::isfinite(a[4]));  // 0.02 m into the unknown, next to free cells
  EXPECT_TRUE(std::isinf(a[5]));     // 0.6 m into the unknown: past the 0.5 m tolerance
}

TEST(PathCost, CacheRecomputesOnlyWhenNeeded) {
  auto m = makeMap(50, 50, 0.1, Cell::Free);
  PathCostCache cache;
  cache.field(0, m, {1.0, 1.0});
  cache.field(0, m, {1.01, 1.01});  // same cell
  EXPECT_EQ(cache.computations(), 1u);
  cache.field(1, m, {1.0, 1.0});  // another robot
  EXPECT_EQ(cache.computations(), 2u);
  m->set(40, 40, Cell::Occupied);  // new revision
  cache.field(0, m, {1.0, 1.0});
  EXPECT_EQ(cache.computations(), 3u);
  cache.field(0, m, {2.0, 1.0});  // moved
  EXPECT_EQ(cache.computations(), 4u);
}

}  // namespace
}  // namespace tmrrt::assigner
