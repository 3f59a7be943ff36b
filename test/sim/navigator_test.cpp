#include <gtest/gtest.h>

#include <cmath>

#include "test_worlds.h"
#include "tmrrt/sim/simulation.h"

using namespace tmrrt::sim;
using tmrrt::assigner::GoalStatus;

namespace {
// Room of 6 x 3 m (free x in [0.5, 6.5), y in [0.5, 3.5)) with a wall block in the middle
// (x in [3.0, 3.5), y in [0.5, 2.5)) that forces a detour, and a sealed room to the east.
std::shared_ptr<const World> world() {
  test::Builder b(200, 80);
  b.room(10, 10, 130, 70).fill(60, 10, 70, 50, tmrrt::map2d::Cell::Occupied).room(150, 10, 190, 70);
  return b.world();
}
SimConfig config() {
  SimConfig c;
  c.starts = {{1.5, 1.5, 0.}};
  return c;
}
GoalStatus runUntilDone(Simulation& sim, double cap) {
  auto& io = sim.interface();
  while (sim.time() < cap && tmrrt::assigner::isBusy(io.goalStatus(0).status)) sim.step();
  return io.goalStatus(0).status;
}
}  // namespace

TEST(Navigator, ReachesAReachableGoalAroundAnObstacle) {
  Simulation sim(world(), config());
  auto& io = sim.interface();
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::NoGoal);
  ASSERT_TRUE(io.sendGoal(0, {4.0, 0.0, 0.}));  // map frame: world (5.5, 1.5), behind the block
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Pending);
  sim.step();
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Active);
  EXPECT_EQ(runUntilDone(sim, 120.), GoalStatus::Succeeded);
  const auto p = io.pose(0)->pose;
  EXPECT_LE(std::hypot(p.x - 4.0, p.y - 0.0), 0.3);
  EXPECT_GT(sim.robot(0).distance, 4.0);  // it went around the block
  EXPECT_EQ(sim.metrics().goals_succeeded, 1u);
}

TEST(Navigator, AbortsAnUnreachableGoal) {
  Simulation sim(world(), config());
  sim.runFor(1.);
  auto& io = sim.interface();
  io.sendGoal(0, {7.0, 0.0, 0.});  // world (8.5, 1.5): inside the sealed room
  const auto status = runUntilDone(sim, 200.);
  EXPECT_EQ(status, GoalStatus::Aborted);
  EXPECT_EQ(sim.robot(0).navigator.abortCause(), AbortCause::NoPlan);
  EXPECT_EQ(sim.metrics().goals_aborted, 1u);
  EXPECT_EQ(sim.metrics().goals_aborted_no_plan, 1u);
  ASSERT_EQ(sim.robot(0).aborts.size(), 1u);
  EXPECT_NEAR(sim.robot(0).aborts[0].goal.x, 7.0, 1e-9);
}

TEST(Navigator, AbortsAGoalInsideAWall) {
  SimConfig c = config();
  c.navigator.plan_tolerance = 0.;  // the goal or nothing
  Simulation sim(world(), c);
  auto& io = sim.interface();
  io.sendGoal(0, {1.75, -0.5, 0.});  // world (3.25, 1.0): inside the block, seen from the start
  const auto status = runUntilDone(sim, 60.);
  EXPECT_EQ(status, GoalStatus::Aborted);
  // After planner_patience (5 s) of failed plans, and another after each recovery, without moving.
  const auto& nav = sim.config().navigator;
  EXPECT_NEAR(io.goalStatus(0).stamp, nav.planner_patience * (1 + nav.recovery_behaviors), 0.2);
  EXPECT_LT(sim.robot(0).distance, 0.05);
}

// navfn's default_tolerance: a goal in the block's inflation is replaced by the reachable cell
// nearest to it within plan_tolerance (0.5 m); one deeper inside than that still fails.
TEST(Navigator, PlansToTheNearestReachableCellWithinTolerance) {
  Simulation sim(world(), config());
  auto& io = sim.interface();
  io.sendGoal(0, {1.35, 0.5, 0.});  // world (2.85, 2.0): 0.15 m from the block, in its inflation
  EXPECT_EQ(runUntilDone(sim, 60.), GoalStatus::Succeeded);
  const auto p = io.pose(0)->pose;
  const double d = std::hypot(p.x - 1.35, p.y - 0.5);
  EXPECT_LE(d, sim.config().navigator.plan_tolerance + sim.config().navigator.goal_tolerance);
  EXPECT_GT(d, 0.1);  // it stopped short of the goal, outside the inflation
  Simulation sealed(world(), config());
  sealed.interface().sendGoal(0, {7.0, 0.0, 0.});  // inside the sealed room, 1 m past its wall
  EXPECT_EQ(runUntilDone(sealed, 200.), GoalStatus::Aborted);
  EXPECT_EQ(sealed.robot(0).navigator.abortCause(), AbortCause::NoPlan);
}

TEST(Navigator, AbortsWithoutProgress) {
  Simulation sim(world(), config());
  auto& io = sim.interface();
  sim.faults(0).stopped = true;  // the wheels do not turn: a path exists, no progress
  io.sendGoal(0, {1.0, 1.0, 0.});
  const auto status = runUntilDone(sim, 60.);
  EXPECT_EQ(status, GoalStatus::Aborted);
  EXPECT_EQ(sim.robot(0).navigator.abortCause(), AbortCause::NoProgress);
  EXPECT_EQ(sim.metrics().goals_aborted_no_progress, 1u);
  EXPECT_NEAR(io.goalStatus(0).stamp, sim.config().navigator.progress_timeout, 0.2);
}

TEST(Navigator, CancelPreemptsAndRejectsBadGoals) {
  Simulation sim(world(), config());
  auto& io = sim.interface();
  io.sendGoal(0, {4.0, 0.0, 0.});
  sim.runFor(2.);
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Active);
  io.cancelGoal(0);
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Preempted);
  sim.runFor(1.);
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Preempted);
  EXPECT_NEAR(sim.robot(0).twist.v, 0., 1e-12);  // it stops
  io.sendGoal(0, {NAN, 0., 0.});
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Rejected);
  io.sendGoal(0, {1000., 0., 0.});
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Rejected);
  const auto m = sim.metrics();
  EXPECT_EQ(m.goals_sent, 3u);
  EXPECT_EQ(m.goals_preempted, 1u);
  EXPECT_EQ(m.goals_rejected, 2u);
}

// A robot pressed against a wall corner that its path cuts (pure pursuit cuts inside corners):
// the corner of the block (world (3.0, 2.5)) touches the robot's disc up-right of it, and the goal
// lies past the corner along the block's top. Sliding along the contact gets it there; without it
// the robot pushes into the corner until the navigator gives up for lack of progress.
GoalStatus cornerEpisode(bool slide) {
  SimConfig c = config();
  const double r = c.robot.radius + 0.001;
  c.starts = {{3.0 - r * std::cos(0.79), 2.5 + r * std::sin(0.79), 0.22}};
  c.navigator.slide_on_contact = slide;
  Simulation sim(world(), c);
  sim.interface().sendGoal(0, {1.5, 0.1, 0.});  // map frame: world ~(4.36, 2.99), past the corner
  return runUntilDone(sim, 60.);
}

TEST(Navigator, SlidesAlongAWallCornerItTouches) {
  EXPECT_EQ(cornerEpisode(true), GoalStatus::Succeeded);
  EXPECT_EQ(cornerEpisode(false), GoalStatus::Aborted);
}

// A robot in a niche 0.55 m wide (clearance 0.275 m: it fits, but every cell there is inside the
// walls' 0.30 m lethal inflation): the plan crosses the inflation around the robot to get out.
TEST(Navigator, LeavesAnInflatedNicheItStandsIn) {
  test::Builder b(200, 80);
  b.room(10, 10, 130, 70).fill(130, 34, 141, 45, tmrrt::map2d::Cell::Free);
  SimConfig c;
  c.starts = {{6.775, 1.975, M_PI}};
  Simulation sim(b.world(), c);
  sim.runFor(1.);
  sim.interface().sendGoal(0, {3.0, 0.0, 0.});  // map frame (facing west): world (3.775, 1.975)
  EXPECT_EQ(runUntilDone(sim, 60.), GoalStatus::Succeeded);
}
