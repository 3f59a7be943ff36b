// Fault injection: pose muted, navigator down, abort window, kidnap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "test_worlds.h"
#include "tmrrt/sim/simulation.h"

using namespace tmrrt::sim;
using tmrrt::assigner::GoalStatus;

namespace {
// 6 x 3 m room (free x in [0.5, 6.5), y in [0.5, 3.5)).
std::shared_ptr<const World> room() {
  return test::Builder(140, 80).room(10, 10, 130, 70).world();
}
SimConfig config() {
  SimConfig c;
  c.starts = {{1.5, 1.5, 0.}};
  return c;
}
}  // namespace

TEST(Faults, PoseMutedKeepsTheOldPoseAndStamp) {
  Simulation sim(room(), config());
  auto& io = sim.interface();
  ASSERT_TRUE(io.sendGoal(0, {3.0, 0.5, 0.}));
  sim.runFor(2.);
  const auto before = *io.pose(0);
  EXPECT_DOUBLE_EQ(before.stamp, sim.time());
  sim.faults(0).pose_muted = true;
  sim.runFor(3.);
  const auto muted = *io.pose(0);
  EXPECT_DOUBLE_EQ(muted.stamp, before.stamp);
  EXPECT_EQ(std::memcmp(&muted.pose, &before.pose, sizeof(Pose2D)), 0);
  EXPECT_GT(std::hypot(sim.robot(0).believed().x - before.pose.x,
                       sim.robot(0).believed().y - before.pose.y),
            0.2)
      << "the robot keeps moving";
  sim.faults(0).pose_muted = false;
  sim.step();
  EXPECT_DOUBLE_EQ(io.pose(0)->stamp, sim.time());
  EXPECT_DOUBLE_EQ(io.pose(0)->pose.x, sim.robot(0).believed().x);
}

TEST(Faults, NavigatorDownRefusesGoals) {
  Simulation sim(room(), config());
  auto& io = sim.interface();
  EXPECT_TRUE(io.navigatorAvailable(0));
  sim.faults(0).navigator_down = true;
  EXPECT_FALSE(io.navigatorAvailable(0));
  EXPECT_FALSE(io.sendGoal(0, {3.0, 0.5, 0.}));
  sim.runFor(1.);
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::NoGoal);
  EXPECT_EQ(sim.metrics().goals_sent, 0u);
  sim.faults(0).navigator_down = false;
  EXPECT_TRUE(io.sendGoal(0, {3.0, 0.5, 0.}));
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Pending);
}

TEST(Faults, AbortWindowAbortsCurrentAndNewGoals) {
  Simulation sim(room(), config());
  auto& io = sim.interface();
  ASSERT_TRUE(io.sendGoal(0, {4.0, 0.5, 0.}));
  sim.runFor(1.);
  ASSERT_EQ(io.goalStatus(0).status, GoalStatus::Active);
  sim.faults(0).abort_goals = true;
  sim.step();
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Aborted);
  EXPECT_TRUE(io.sendGoal(0, {2.0, 1.0, 0.}));  // accepted by the interface, aborted at once
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Aborted);
  sim.runFor(1.);
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Aborted);
  EXPECT_EQ(sim.metrics().goals_aborted, 2u);
  sim.faults(0).abort_goals = false;
  ASSERT_TRUE(io.sendGoal(0, {2.0, 1.0, 0.}));
  sim.step();
  EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Active);
}

TEST(Faults, KidnapMovesTheTruthButNotTheBelievedPose) {
  auto run = [](std::uint64_t seed) {
    auto sim = std::make_unique<Simulation>(room(), config(), seed);
    sim->interface().sendGoal(0, {4.0, 1.0, 0.});
    sim->runFor(1.);
    return sim;
  };
  auto sim = run(3);
  auto& io = sim->interface();
  const Pose2D believed = sim->robot(0).believed();
  const Pose2D truth = sim->robot(0).truth;
  const Pose2D goal = sim->robot(0).navigator.goal();
  ASSERT_TRUE(sim->kidnap(0));
  const Pose2D moved = sim->robot(0).truth;
  EXPECT_GT(std::hypot(moved.x - truth.x, moved.y - truth.y), 2.0);
  EXPECT_FALSE(sim->world().discCollides(moved.x, moved.y, sim->config().robot.radius));
  EXPECT_NEAR(sim->robot(0).believed().x, believed.x, 1e-12);
  EXPECT_NEAR(sim->robot(0).believed().y, believed.y, 1e-12);
  EXPECT_NEAR(sim->robot(0).believed().yaw, believed.yaw, 1e-12);
  EXPECT_TRUE(tmrrt::assigner::isBusy(io.goalStatus(0).status));
  EXPECT_EQ(sim->robot(0).navigator.goal().x, goal.x);
  // Odometry goes on from the old belief: believed and true motion agree after the jump.
  sim->runFor(2.);
  const Pose2D t2 = sim->robot(0).truth, b2 = sim->robot(0).believed();
  EXPECT_NEAR(std::hypot(b2.x - believed.x, b2.y - believed.y),
              std::hypot(t2.x - moved.x, t2.y - moved.y), 1e-9);
  // Deterministic for a seed.
  auto again = run(3);
  ASSERT_TRUE(again->kidnap(0));
  EXPECT_EQ(std::memcmp(&again->robot(0).truth, &moved, sizeof(Pose2D)), 0);
}
