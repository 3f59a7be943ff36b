// The TM-RRT strategy: revenue, monitor (Algorithm 1) and assigner (Algorithm 2).
#include <gtest/gtest.h>

#include <set>

#include "test_util.h"
#include "tmrrt/assigner/tmrrt_strategy.h"

namespace tmrrt::assigner {
namespace {

using test::busyRobot;
using test::Cell;
using test::fillRect;
using test::frontier;
using test::idleRobot;
using test::ofType;
using V = Eigen::Vector2d;

struct Fixture {
  ExplorationParams params;
  TmrrtStrategy s;
  std::mt19937 rng{1};
  AssignmentInput in;
  Fixture() {
    s.configure(params);
    in.rng = &rng;
  }
  void reconfigure() { s.configure(params); }
};

TEST(TmrrtStrategy, RevenueAgainstHandComputedValues) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.), busyRobot(5., 0., V(9., 0.), 0.)};
  f.in.frontiers = {frontier(2., 0., 1.5), frontier(0., 20., 2.)};
  const std::vector<V> goals{V(0., 0.), V(9., 0.)};
  const auto R = f.s.revenues(f.in, 0, goals);
  // (2, 0): d = 2 <= h_rad -> h = 3; f = |(9,0) - (2,0)| / 18 = 7/18; C = 2
  EXPECT_NEAR(R[0], 3. * 3. * 1.5 * (7. / 18.) - 2., 1e-12);
  // (0, 20): h = 1; f = min(1, 21.93 / 18) = 1; C = 20
  EXPECT_NEAR(R[1], 3. * 1. * 2. * 1. - 20., 1e-12);
  // robot 1 sees robot 0's goal (its position (0, 0)): f = 2 / 18 for (2, 0), C = 3, h = 3
  const auto R1 = f.s.revenues(f.in, 1, goals);
  EXPECT_NEAR(R1[0], 3. * 3. * 1.5 * (2. / 18.) - 3., 1e-12);
}

TEST(TmrrtStrategy, DeadlineIsRealValuedAdaptiveDuration) {
  Fixture f;
  f.in.now = 12.3;
  f.in.robots = {idleRobot(0., 0.)};
  f.in.frontiers = {frontier(4.25, 0., 5.)};
  auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].type, Decision::Type::SendGoal);
  EXPECT_DOUBLE_EQ(d[0].deadline, 12.3 + 8. * 4.25);  // t_ge = t_gs + t_pm d
  Fixture g;
  g.in.now = 12.3;
  g.in.robots = {idleRobot(0., 0.)};
  g.in.frontiers = {frontier(1., 0., 5.)};
  EXPECT_DOUBLE_EQ(g.s.assign(g.in).at(0).deadline, 12.3 + 8.);  // d < h_rad -> t_pm
}

TEST(TmrrtStrategy, MonitorCancelsAndBlacklistsOnTimeout) {
  Fixture f;
  f.in.robots = {busyRobot(0., 0., V(4., 0.), 0., 100.)};
  f.in.now = 99.9;
  EXPECT_TRUE(f.s.monitor(f.in).empty());
  f.in.now = 100.0;
  const auto d = f.s.monitor(f.in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].type, Decision::Type::MarkInvalid);
  EXPECT_EQ(d[0].point, V(4., 0.));
  EXPECT_EQ(d[0].reason, DecisionReason::Timeout);
  EXPECT_EQ(d[1].type, Decision::Type::Cancel);
  EXPECT_EQ(d[1].robot, 0u);
  EXPECT_EQ(d[1].reason, DecisionReason::Timeout);
  // a goal that SUCCEEDED is not timed out
  f.in.robots[0].status = GoalStatus::Succeeded;
  f.in.robots[0].status_stamp = 50.;
  EXPECT_TRUE(f.s.monitor(f.in).empty());
}

TEST(TmrrtStrategy, MonitorBlacklistsOnAbortAndStepReassigns) {
  Fixture f;
  f.in.now = 20.;
  f.in.robots = {busyRobot(0., 0., V(4., 0.), 10., 1000.)};
  f.in.robots[0].status = GoalStatus::Aborted;
  f.in.robots[0].status_stamp = 19.;
  f.in.frontiers = {frontier(4., 0., 5.), frontier(-6., 0., 5.)};
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].type, Decision::Type::MarkInvalid);
  EXPECT_EQ(d[0].reason, DecisionReason::NavigatorFailure);
  EXPECT_EQ(d[1].type, Decision::Type::Cancel);
  EXPECT_EQ(d[2].type, Decision::Type::SendGoal);  // not the invalid (4, 0)
  EXPECT_EQ(d[2].point, V(-6., 0.));
  ASSERT_EQ(f.in.invalid.size(), 1u);
  EXPECT_TRUE(f.in.robots[0].has_goal);
  EXPECT_EQ(f.in.robots[0].goal, V(-6., 0.));
  // REJECTED and LOST are failures too; a stale ABORTED from before the goal is not
  for (GoalStatus st : {GoalStatus::Rejected, GoalStatus::Lost}) {
    Fixture g;
    g.in.robots = {busyRobot(0., 0., V(4., 0.), 10.)};
    g.in.robots[0].status = st;
    g.in.robots[0].status_stamp = 11.;
    EXPECT_EQ(ofType(g.s.monitor(g.in), Decision::Type::MarkInvalid).size(), 1u);
  }
  Fixture h;
  h.in.robots = {busyRobot(0., 0., V(4., 0.), 10.)};
  h.in.robots[0].status = GoalStatus::Aborted;
  h.in.robots[0].status_stamp = 9.;
  EXPECT_TRUE(h.s.monitor(h.in).empty());
  EXPECT_TRUE(h.in.robots[0].busy());
}

TEST(TmrrtStrategy, MemoryChecksRefuseInvalidOwnAndOtherGoals) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.), idleRobot(0., 1.)};
  f.in.invalid = {V(5., 0.)};
  EXPECT_FALSE(f.s.passesMemory(f.in, 0, V(5.3, 0.)));  // within invalid_distance 0.5
  EXPECT_TRUE(f.s.passesMemory(f.in, 0, V(5.6, 0.)));
  f.in.frontiers = {frontier(3., 0., 5.)};
  ASSERT_EQ(f.s.assign(f.in).size(), 1u);  // someone gets (3, 0) and keeps it in its history
  const std::size_t owner = f.s.histories()[0].empty() ? 1 : 0;
  const std::size_t other = 1 - owner;
  EXPECT_FALSE(f.s.passesMemory(f.in, owner, V(3.05, 0.)));  // own history, 0.1 m
  EXPECT_TRUE(f.s.passesMemory(f.in, owner, V(3.2, 0.)));
  EXPECT_FALSE(f.s.passesMemory(f.in, other, V(3.2, 0.)));  // other's history, 0.3 m
  EXPECT_TRUE(f.s.passesMemory(f.in, other, V(3.4, 0.)));
}

TEST(TmrrtStrategy, OpenFrontiersLeaveOutThoseEveryRobotRefuses) {
  Fixture f;
  f.params.tmrrt.memory = TmrrtMemory::Paper;
  f.reconfigure();
  f.in.robots = {idleRobot(0., 0.), idleRobot(0., 1.)};
  f.in.frontiers = {frontier(3., 0., 5.), frontier(-3., 0., 5.), frontier(0., 8., 5.)};
  f.in.invalid = {V(0., 8.)};
  EXPECT_EQ(f.s.openFrontiers(f.in), 2u);
  ASSERT_EQ(f.s.step(f.in).size(), 2u);  // both remaining frontiers go into the histories
  EXPECT_EQ(f.s.openFrontiers(f.in), 0u);
}

TEST(TmrrtStrategy, RankedFallbackSkipsRefusedCandidates) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.)};
  f.in.frontiers = {frontier(2., 0., 5.), frontier(-2.5, 0., 4.)};  // (2, 0) ranks first
  f.in.invalid = {V(2.2, 0.)};
  const auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].point, V(-2.5, 0.));
  // nothing passes: no goal
  Fixture g;
  g.in.robots = {idleRobot(0., 0.)};
  g.in.frontiers = {frontier(2., 0., 5.)};
  g.in.invalid = {V(2., 0.)};
  EXPECT_TRUE(g.s.assign(g.in).empty());
}

TEST(TmrrtStrategy, MemoryFallbackTakesARefusedFrontierButNeverAnInvalidOne) {
  for (bool fallback : {false, true}) {
    Fixture f;
    f.params.tmrrt.memory = fallback ? TmrrtMemory::Fallback : TmrrtMemory::Paper;
    f.reconfigure();
    f.in.robots = {idleRobot(0., 0.), idleRobot(0., 1.)};
    f.in.frontiers = {frontier(3., 0., 5.)};
    ASSERT_EQ(f.s.assign(f.in).size(), 1u);  // one robot takes (3, 0): now in its history
    const std::size_t owner = f.s.histories()[0].empty() ? 1 : 0;
    f.in.robots[owner] = idleRobot(0., owner);  // both idle again, the frontier still there
    f.in.robots[1 - owner] = idleRobot(0., 1 - owner);
    const auto d = f.s.assign(f.in);
    EXPECT_EQ(d.size(), fallback ? 1u : 0u) << "fallback " << fallback;
    EXPECT_EQ(f.s.openFrontiers(f.in), fallback ? 1u : 0u);
    f.in.invalid = {V(3., 0.)};
    EXPECT_TRUE(f.s.assign(f.in).empty());
    EXPECT_EQ(f.s.openFrontiers(f.in), 0u);
  }
}

TEST(TmrrtStrategy, FallbackMemoryIsTheDefaultAndLetsInvalidEntriesExpire) {
  Fixture f;
  EXPECT_EQ(f.params.tmrrt.memory, TmrrtMemory::Fallback);
  EXPECT_TRUE(f.s.invalidEntriesExpire());
  Fixture paper;
  paper.params.tmrrt.memory = TmrrtMemory::Paper;
  paper.reconfigure();
  EXPECT_FALSE(paper.s.invalidEntriesExpire());
}

TEST(TmrrtStrategy, TwoIdleRobotsNeverGetTheSameFrontier) {
  for (double radius : {0.3, 0.0}) {
    for (unsigned seed = 0; seed < 50; ++seed) {
      Fixture f;
      f.params.tmrrt.other_history_radius = radius;
      f.params.tmrrt.own_history_radius = radius;
      f.params.invalid_distance = radius;
      f.reconfigure();
      f.rng.seed(seed);
      f.in.robots = {idleRobot(0., 0.), idleRobot(0.1, 0.), idleRobot(0., 0.1)};
      f.in.frontiers = {frontier(2., 0., 5.), frontier(2.1, 0., 5.), frontier(-30., 0., 0.1)};
      const auto d = f.s.assign(f.in);
      std::set<std::pair<double, double>> points;
      for (const auto& x : d) points.insert({x.point.x(), x.point.y()});
      EXPECT_EQ(points.size(), d.size()) << "seed " << seed;
      EXPECT_EQ(d.size(), radius > 0. ? 2u : 3u)
          << "seed " << seed;  // (2.1, 0) is 0.1 m from (2, 0)
    }
  }
  Fixture one;
  one.in.robots = {idleRobot(0., 0.), idleRobot(1., 0.)};
  one.in.frontiers = {frontier(3., 0., 5.)};
  EXPECT_EQ(one.s.assign(one.in).size(), 1u);
}

TEST(TmrrtStrategy, RevenueUsesGoalsAssignedEarlierInTheCycle) {
  // Both robots at the origin. Robot A (first in the shuffled order) takes F1 = (5, 0). For robot
  // B, F2 = (5.5, 0) is 0.5 m from A's new goal: f = 0.5 / 18, R = -5.26, while F3 = (-10, 0) has
  // f = 15 / 18, R = -2.5. With A's old goal (its position) instead, F2 would win (-2.84 vs -5).
  std::set<int> first_robot;
  for (unsigned seed = 0; seed < 20; ++seed) {
    Fixture f;
    f.rng.seed(seed);
    f.in.robots = {idleRobot(0., 0.), idleRobot(0., 0.)};
    f.in.frontiers = {frontier(5., 0., 3.), frontier(5.5, 0., 2.9), frontier(-10., 0., 3.)};
    const auto d = f.s.assign(f.in);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].point, V(5., 0.));
    EXPECT_EQ(d[1].point, V(-10., 0.));
    first_robot.insert(static_cast<int>(d[0].robot));
  }
  EXPECT_EQ(first_robot.size(), 2u);  // the shuffle lets either robot go first
}

TEST(TmrrtStrategy, ThePapersRuleInterruptsBusyRobotsOnlyNearOrFarFromTheirGoal) {
  auto decide = [](double goal_x, double now) {
    Fixture f;
    f.params.tmrrt.interruption = Interruption::Paper;
    f.reconfigure();
    f.in.now = now;
    f.in.robots = {busyRobot(0., 0., V(goal_x, 0.), 0.)};
    f.in.frontiers = {frontier(-6., 0., 5.)};
    return f.s.assign(f.in);
  };
  const auto near = decide(1.0, 10.);  // 1 m < 1.5 h_rad = 4.5 m
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].reason, DecisionReason::Reassigned);
  EXPECT_TRUE(decide(10.0, 10.).empty());  // 4.5 < 10 <= 1.5 rp_dist = 27: keep going
  const auto far = decide(30.0, 10.);      // 30 m > 27 m
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].reason, DecisionReason::Reassigned);
  EXPECT_TRUE(decide(1.0, 1.0).empty());  // within non_interrupt_time (1.2 s) of the goal start
}

TEST(TmrrtStrategy, ByDefaultANearRobotKeepsItsGoalAsInThePublicCode) {
  auto decide = [](double goal_x, double now) {
    Fixture f;
    f.in.now = now;
    f.in.robots = {busyRobot(0., 0., V(goal_x, 0.), 0.)};
    f.in.frontiers = {frontier(-6., 0., 5.)};
    return f.s.assign(f.in);
  };
  EXPECT_TRUE(decide(1.0, 10.).empty());  // near, after non_interrupt_time: keeps its goal
  EXPECT_TRUE(decide(10.0, 10.).empty());
  EXPECT_TRUE(decide(30.0, 10.).empty());  // very far, but the new goal is not within 2 h_rad
}

TEST(TmrrtStrategy, SameSeedSameDecisions) {
  auto run = [](unsigned seed) {
    Fixture f;
    f.rng.seed(seed);
    f.in.robots = {idleRobot(0., 0.), idleRobot(1., 0.), idleRobot(2., 0.)};
    f.in.frontiers = {frontier(3., 0., 2.), frontier(-3., 1., 2.), frontier(0., 5., 2.),
                      frontier(8., 8., 4.)};
    std::vector<std::pair<std::size_t, V>> out;
    for (const auto& d : f.s.assign(f.in)) out.push_back({d.robot, d.point});
    return out;
  };
  EXPECT_EQ(run(42), run(42));
}

TEST(TmrrtStrategy, PathCostOptionUsesTheMap) {
  auto m = test::makeMap(100, 100, 0.1, Cell::Free);
  fillRect(*m, 2.0, 0.0, 2.1, 9.0, Cell::Occupied);  // a wall between the robot and A
  auto decide = [&](CostMode mode) {
    Fixture f;
    f.params.cost_mode = mode;
    f.reconfigure();
    f.in.map = m;
    f.in.robots = {idleRobot(1.05, 3.05)};
    f.in.frontiers = {frontier(3.05, 3.05, 1.), frontier(1.05, 7.05, 1.)};
    return f.s.assign(f.in).at(0).point;
  };
  EXPECT_EQ(decide(CostMode::Euclidean), V(3.05, 3.05));  // R = 9 - 2 vs 3 - 4
  EXPECT_EQ(decide(CostMode::Path), V(1.05, 7.05));       // A is ~12 m around the wall
}

TEST(TmrrtStrategy, RefusesBadInput) {
  Fixture f;
  f.in.robots = {idleRobot(std::nan(""), 0.)};
  EXPECT_THROW(f.s.assign(f.in), std::invalid_argument);
  f.in.robots = {idleRobot(0., 0.)};
  f.in.rng = nullptr;
  EXPECT_THROW(f.s.assign(f.in), std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::assigner
