// planPath (the make_plan services' planner): the navigator's costs, the tolerance, no plan into a
// sealed room, and a path from the start to the goal.
#include <gtest/gtest.h>

#include <vector>

#include "tmrrt/sim/path_query.h"

using namespace tmrrt::sim;
using tmrrt::map2d::Cell;

namespace {
/// 100 x 60 map cells at 0.05 m (5 x 3 m), planned at 0.1 m; a wall at x = 2.5 m with a door
/// (y 1.0 .. 2.0 m), and a sealed box around (4.25, 0.5) m.
Costmap roomWithDoor() {
  tmrrt::map2d::GridInfo info;
  info.width = 100;
  info.height = 60;
  info.resolution = 0.05;
  NavigatorParams nav;
  Costmap cm(info, nav, 0.22);
  std::vector<CellChange> changes;
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      bool wall = x == 50 && (y < 20 || y > 40);
      wall =
          wall || ((x == 75 || x == 95) && y <= 20) || ((y == 0 || y == 20) && x >= 75 && x <= 95);
      changes.push_back({y * info.width + x, Cell::Unknown, wall ? Cell::Occupied : Cell::Free});
    }
  cm.apply(changes);
  return cm;
}
}  // namespace

TEST(PathQuery, PlansThroughTheDoorFromStartToGoal) {
  Costmap cm = roomWithDoor();
  const auto q = planPath(cm, {}, 0.22, {1.0, 0.5}, {3.5, 2.5}, 0.);
  ASSERT_TRUE(q.found);
  EXPECT_FALSE(q.substituted);
  ASSERT_GE(q.path.size(), 3u);
  EXPECT_DOUBLE_EQ(q.path.front().x(), 1.0);
  EXPECT_DOUBLE_EQ(q.path.back().x(), 3.5);
  EXPECT_DOUBLE_EQ(q.path.back().y(), 2.5);
  // Through the door: some point near x = 2.5 m lies between y 1.0 and 2.0 m.
  bool door = false;
  for (const auto& p : q.path)
    door = door || (std::abs(p.x() - 2.5) < 0.1 && p.y() > 1.0 && p.y() < 2.0);
  EXPECT_TRUE(door);
  EXPECT_GT(q.length, 2.5);  // longer than the straight line through the wall
}

TEST(PathQuery, ToleranceReplacesAnUnreachableGoal) {
  Costmap cm = roomWithDoor();
  // A goal on the wall itself: none without tolerance, the nearest reachable cell with 0.5 m.
  EXPECT_FALSE(planPath(cm, {}, 0.22, {1.0, 2.5}, {2.5, 0.4}, 0.).found);
  const auto q = planPath(cm, {}, 0.22, {1.0, 2.5}, {2.5, 0.4}, 0.5);
  ASSERT_TRUE(q.found);
  EXPECT_TRUE(q.substituted);
  EXPECT_LE((q.path.back() - Eigen::Vector2d(2.5, 0.4)).norm(), 0.5 + 1e-9);
}

TEST(PathQuery, NoPlanIntoASealedBoxOrOffTheMap) {
  Costmap cm = roomWithDoor();
  EXPECT_FALSE(planPath(cm, {}, 0.22, {1.0, 0.5}, {4.25, 0.5}, 0.).found);
  EXPECT_FALSE(planPath(cm, {}, 0.22, {1.0, 0.5}, {40., 0.5}, 0.5).found);
  EXPECT_FALSE(planPath(cm, {}, 0.22, {1.0, 0.5}, {NAN, 0.5}, 0.5).found);
}

TEST(PathQuery, AvoidsTheOtherRobotsInTheCostmap) {
  Costmap cm = roomWithDoor();
  // A robot standing in the door closes it.
  EXPECT_FALSE(planPath(cm, {{2.5, 1.5}}, 0.22, {1.0, 0.5}, {3.5, 2.5}, 0.).found);
  EXPECT_TRUE(planPath(cm, {}, 0.22, {1.0, 0.5}, {3.5, 2.5}, 0.).found);
}
