#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_worlds.h"
#include "tmrrt/sim/costmap.h"
#include "tmrrt/sim/navigator.h"
#include "tmrrt/sim/simulation.h"

using namespace tmrrt::sim;
using tmrrt::assigner::GoalStatus;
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

// Other robots raise the planning costs as if their discs were occupied: lethal within the robot's
// radius + the lethal radius (radius + inflation_margin) of the centre, caution beyond, out to the
// caution radius; the pop gives every planning cost back exactly.
TEST(Costmap, TemporaryObstaclesRaiseThePlanningCostsUntilPopped) {
  NavigatorParams nav;
  RobotParams robot;
  Costmap cm = thinWallCostmap(nav, robot.radius);
  const std::vector<float> before(cm.planCosts(),
                                  cm.planCosts() + cm.planWidth() * cm.planHeight());
  const Eigen::Vector2d c(1.0, 1.0);  // 1 m from the wall
  cm.pushTemporaryObstacles({c}, robot.radius);
  const double lethal = 2. * robot.radius + nav.inflation_margin;
  for (double d : {0., 0.5 * lethal, lethal - 0.08})
    EXPECT_GE(cm.planCost(cm.planCellOf(c.x() - d, c.y())), Costmap::kLethal) << d;
  const float caution = cm.planCost(cm.planCellOf(c.x() - lethal - 0.1, c.y()));
  EXPECT_LT(caution, Costmap::kLethal);
  EXPECT_FLOAT_EQ(caution, 1.f + static_cast<float>(nav.caution_cost));
  EXPECT_FLOAT_EQ(
      cm.planCost(cm.planCellOf(c.x() - robot.radius - nav.caution_radius - 0.15, c.y())), 1.f);
  cm.popTemporaryObstacles();
  for (std::size_t i = 0; i < before.size(); ++i) ASSERT_EQ(cm.planCosts()[i], before[i]) << i;
}

// Two rooms joined by a short corridor, where robot 1 stands (stopped, as a robot that is done
// does), and by a long way round over the top. Robot 0 sees robot 1 from its room and takes the
// way round; up there, robot 1 is out of sight. Without the memory the short corridor came back
// into every plan out of sight and went again in sight: robot 0 turned back and forth for good.
TEST(Navigator, TakesTheWayRoundARobotParkedInACorridorOnceOutOfSight) {
  test::Builder b(200, 130);
  b.room(10, 10, 70, 70)         // room A: x in [0.5, 3.5), y in [0.5, 3.5)
      .room(130, 10, 190, 70)    // room B: x in [6.5, 9.5)
      .room(70, 30, 130, 50)     // the short corridor, 1 m wide
      .room(20, 70, 40, 100)     // up from room A
      .room(10, 100, 190, 120)   // the way round, y in [5, 6)
      .room(160, 70, 180, 100);  // down into room B
  SimConfig c;
  c.starts = {{2.0, 2.0, 0.}, {5.0, 2.0, M_PI}};
  Simulation sim(b.world(), c);
  sim.faults(1).stopped = true;
  auto& io = sim.interface();
  io.sendGoal(0, {6.0, 0.0, 0.});  // map frame: world (8.0, 2.0), in room B
  double t = 0.;
  while (sim.time() < 200. && tmrrt::assigner::isBusy(io.goalStatus(0).status)) {
    sim.step();
    t = sim.time();
  }
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Succeeded) << "at " << t << " s";
  EXPECT_GT(sim.robot(0).distance, 10.);  // the way round
}

// move_base's recoveries before an abort: a robot standing in the only corridor, in sight, blocks
// every plan; it leaves after 8 s. With navigator.recovery_behaviors 2 (conservative and
// aggressive reset, each followed by another planner_patience) the other robot is still waiting
// and gets through; with 0 it aborts after the first planner_patience (5 s).

TEST(Navigator, WaitsThroughItsRecoveriesForARobotInTheOnlyCorridor) {
  for (int recoveries : {2, 0}) {
    SCOPED_TRACE("recovery_behaviors " + std::to_string(recoveries));
    test::Builder b(200, 80);
    b.room(10, 10, 70, 70)       // room A: x in [0.5, 3.5), y in [0.5, 3.5)
        .room(130, 10, 190, 70)  // room B: x in [6.5, 9.5)
        .room(70, 30, 130, 50);  // the only corridor, 1 m wide, y in [1.5, 2.5)
    SimConfig c;
    c.navigator.recovery_behaviors = recoveries;
    c.starts = {{2.0, 2.0, 0.}, {5.0, 2.0, M_PI}};
    Simulation sim(b.world(), c);
    sim.faults(1).stopped = true;
    auto& io = sim.interface();
    io.sendGoal(0, {5.5, -1.0, 0.});  // map frame: world (7.5, 1.0), in room B
    bool released = false;
    while (sim.time() < 120. && tmrrt::assigner::isBusy(io.goalStatus(0).status)) {
      if (!released && sim.time() >= 8.) {
        released = true;
        sim.faults(1).stopped = false;
        io.sendGoal(1, {-4.0, -1.2, 0.});  // robot 1's frame: world (9.0, 3.2), out of the way
      }
      sim.step();
    }
    if (recoveries > 0) {
      EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Succeeded) << "at " << sim.time() << " s";
    } else {
      EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Aborted);
      EXPECT_LT(sim.time(), 8.);
    }
  }
}

// The no-progress clock runs only while a path is followed: a robot that waited longer than
// progress_timeout for a plan (planner_patience 30 s, no recovery) is not aborted as "no progress"
// the moment a path appears. Before, the clock ran from the goal's start and the abort came at
// once.
TEST(Navigator, WaitingForAPlanDoesNotCountAsNoProgress) {
  test::Builder b(200, 80);
  b.room(10, 10, 70, 70).room(130, 10, 190, 70).room(70, 30, 130, 50);  // as above
  SimConfig c;
  c.navigator.recovery_behaviors = 0;
  c.navigator.planner_patience = 30.;
  c.starts = {{2.0, 2.0, 0.}, {5.0, 2.0, M_PI}};
  ASSERT_LT(c.navigator.progress_timeout, 16.);
  Simulation sim(b.world(), c);
  sim.faults(1).stopped = true;
  auto& io = sim.interface();
  io.sendGoal(0, {5.5, -1.0, 0.});
  bool released = false;
  while (sim.time() < 120. && tmrrt::assigner::isBusy(io.goalStatus(0).status)) {
    if (!released && sim.time() >= 16.) {
      released = true;
      sim.faults(1).stopped = false;
      io.sendGoal(1, {-4.0, -1.2, 0.});
    }
    sim.step();
  }
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Succeeded) << "at " << sim.time() << " s";
  EXPECT_GT(sim.time(), 16.);
}
