#include "tmrrt/assigner/solo_explorer.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace tmrrt::assigner {
namespace {

using map2d::Cell;
using test::fillRect;
using test::makeMap;

/// A 10 x 6 m map at 0.05 m: free room [1, 9] x [1, 5] m with walls, and two gaps in its walls to
/// unknown space: a 1 m door on the right (x = 9, y in [2.5, 3.5]) and a 0.1 m crack at the top
/// left (2 cells: smaller than a frontier cluster).
std::shared_ptr<map2d::Map2D> roomWithDoor() {
  auto m = makeMap(200, 120, 0.05, Cell::Unknown);
  fillRect(*m, 0.95, 0.95, 9.05, 5.05, Cell::Occupied);
  fillRect(*m, 1.0, 1.0, 9.0, 5.0, Cell::Free);
  fillRect(*m, 8.95, 2.5, 9.05, 3.5, Cell::Free);  // door: its outer cells border unknown
  fillRect(*m, 1.5, 4.95, 1.6, 5.05, Cell::Free);  // crack
  return m;
}

TEST(SoloExplorer, FrontierTargetsAreClustersNearestFirst) {
  const auto m = roomWithDoor();
  const std::vector<Eigen::Vector2d> t = frontierTargets(*m, Eigen::Vector2d(2., 3.), 8);
  ASSERT_EQ(t.size(), 1u);  // the crack (2 cells) is below min_cells
  EXPECT_NEAR(t[0].x(), 9.025, 0.03);
  EXPECT_GE(t[0].y(), 2.5);
  EXPECT_LE(t[0].y(), 3.5);
  EXPECT_EQ(frontierTargets(*m, Eigen::Vector2d(2., 3.), 1).size(), 2u);
  EXPECT_TRUE(frontierTargets(map2d::Map2D(), Eigen::Vector2d::Zero(), 8).empty());
}

TEST(SoloExplorer, KeepsAGoalUntilItEndsAndSkipsFailedOnes) {
  const auto m = roomWithDoor();
  SoloParams p;
  p.min_frontier_cells = 1;  // the crack is a target too
  SoloExplorer solo(p, 1);
  const Eigen::Vector2d at(8., 3.);  // nearer the door
  auto g = solo.step(0, *m, at, GoalStatus::NoGoal, -1., 0.);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x(), 9.025, 0.03);
  EXPECT_TRUE(solo.active(0));
  EXPECT_FALSE(solo.step(0, *m, at, GoalStatus::Active, 1., 1.));  // on its way
  // A status from before the goal was sent does not end it.
  EXPECT_FALSE(solo.step(0, *m, at, GoalStatus::Aborted, 0., 2.));
  // Aborted: the door is blacklisted, the crack is next.
  g = solo.step(0, *m, at, GoalStatus::Aborted, 3., 3.);
  ASSERT_TRUE(g);
  EXPECT_LT(g->x(), 2.);
  EXPECT_GT(g->y(), 4.9);
  // Not reached within goal_timeout: blacklisted too, nothing left.
  EXPECT_FALSE(solo.step(0, *m, at, GoalStatus::Active, 4., 4. + p.goal_timeout + 1.));
  EXPECT_FALSE(solo.active(0));
  EXPECT_EQ(solo.goalsSent(), 2u);
}

TEST(SoloExplorer, NextTargetOnceReachedAndNoneTooClose) {
  const auto m = roomWithDoor();
  SoloParams p;
  p.min_frontier_cells = 1;
  SoloExplorer solo(p, 2);
  // Standing in the door: the door's frontier is too close, the crack is the target.
  auto g = solo.step(1, *m, Eigen::Vector2d(9.0, 3.0), GoalStatus::NoGoal, -1., 0.);
  ASSERT_TRUE(g);
  EXPECT_LT(g->x(), 2.);
  // Reached: the next step chooses again (here the door, now far enough).
  g = solo.step(1, *m, Eigen::Vector2d(1.55, 4.8), GoalStatus::Succeeded, 5., 5.);
  ASSERT_TRUE(g);
  EXPECT_GT(g->x(), 8.9);
  solo.release(1);
  EXPECT_FALSE(solo.active(1));
  EXPECT_FALSE(solo.active(0));
}

}  // namespace
}  // namespace tmrrt::assigner
