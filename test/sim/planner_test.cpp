#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tmrrt/sim/costmap.h"
#include "tmrrt/sim/grid_planner.h"
#include "tmrrt/sim/navigator.h"

using namespace tmrrt::sim;
using tmrrt::map2d::Cell;

namespace {
// 4 x 2 m of known free space at 0.05 m with a wall 0.1 m thick at x in [2.0, 2.1) m from y = 0
// to y = 1.6 m (open above it): both sides are known free, the way around is over the top.
Costmap thinWallCostmap(const NavigatorParams& nav, double robot_radius) {
  tmrrt::map2d::GridInfo info;
  info.resolution = 0.05;
  info.width = 80;
  info.height = 40;
  Costmap cm(info, nav, robot_radius);
  std::vector<CellChange> changes;
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      const bool wall = x >= 40 && x < 42 && y < 32;
      changes.push_back({y * info.width + x, Cell::Unknown, wall ? Cell::Occupied : Cell::Free});
    }
  cm.apply(changes);
  cm.refresh();
  return cm;
}
}  // namespace

// A goal in the far side's inflation of a thin wall (0.08 m behind it): the cell nearest to it is
// behind the wall too, 3 m around the wall's end; the plan ends on the robot's side, at the
// known-free cell nearest to the goal there (the wall's inflation edge, x = 1.75 m).
TEST(GridPlanner, ALethalGoalIsReplacedByTheNearestKnownFreeCellOnTheRobotsSide) {
  NavigatorParams nav;
  const double radius = 0.17;  // lethal radius 0.25 m
  Costmap cm = thinWallCostmap(nav, radius);
  const int start = cm.planCellOf(1.0, 0.4), goal = cm.planCellOf(2.18, 0.4);
  ASSERT_GE(cm.planCost(goal), Costmap::kLethal);
  GridPlanner planner;
  std::vector<int> path;
  ASSERT_TRUE(planner.plan(cm, start, goal, path, 0.5 / cm.planResolution()));
  double x, y, gx, gy;
  cm.planCellCentre(path.back(), x, y);
  cm.planCellCentre(goal, gx, gy);
  EXPECT_LT(x, 2.0);  // on the robot's side of the wall
  EXPECT_NEAR(x, 1.75, 1e-9);  // as close to the goal as the inflation lets it
  EXPECT_LE(std::hypot(x - gx, y - gy), 0.5 + 1e-9);  // within the tolerance of the goal's cell
  EXPECT_LT(path.size(), 12u);              // straight there (0.1 m cells), not around the wall
  EXPECT_FALSE(planner.plan(cm, start, goal, path, 0.));  // without tolerance: no plan
}

// The navigator's memory of other robots (a costmap's obstacle layer): a robot out of sight stays
// where it was last seen; a sighting near a remembered spot replaces it; a spot in sight without
// a robot is cleared.
TEST(Navigator, RemembersRobotsOutOfSightUntilTheirSpotIsSeenFree) {
  NavigatorParams nav;
  RobotParams robot;
  Costmap cm = thinWallCostmap(nav, robot.radius);
  Navigator navigator(nav, robot, cm);
  const auto never = [](const Eigen::Vector2d&) { return false; };
  const auto always = [](const Eigen::Vector2d&) { return true; };
  const Eigen::Vector2d a(1.0, 1.0), b(3.0, 1.0);
  navigator.observeRobots({a, b}, never);
  EXPECT_EQ(navigator.robotsInCostmap().size(), 2u);
  navigator.observeRobots({}, never);  // both out of sight: kept
  EXPECT_EQ(navigator.robotsInCostmap().size(), 2u);
  navigator.observeRobots({a + Eigen::Vector2d(0.1, 0.)}, never);  // a moved a little: replaced
  ASSERT_EQ(navigator.robotsInCostmap().size(), 2u);
  EXPECT_NEAR(navigator.robotsInCostmap()[0].x(), 1.1, 1e-12);
  EXPECT_NEAR(navigator.robotsInCostmap()[1].x(), 3.0, 1e-12);
  navigator.observeRobots({}, [&](const Eigen::Vector2d& q) { return (q - b).norm() < 1e-9; });
  ASSERT_EQ(navigator.robotsInCostmap().size(), 1u);  // b's spot seen free: cleared
  navigator.observeRobots({}, always);
  EXPECT_TRUE(navigator.robotsInCostmap().empty());
}
