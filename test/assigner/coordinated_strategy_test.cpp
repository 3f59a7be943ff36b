// The coordinated strategy: frontier targets and their visible gain, robots decided together, goals
// kept until their frontier is seen, a frontier another robot had comes back once it left.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/coordinated_strategy.h"
#include "tmrrt/assigner/frontier_targets.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;
using test::idleRobot;
using test::ofType;
using V = Eigen::Vector2d;

/// 20 x 2 m at 0.1 m: a corridor free for 2 < x < 18 m between walls at y < 0.2 and y > 1.8 m,
/// unknown past both ends (frontiers at x = 2 and x = 18).
std::shared_ptr<map2d::Map2D> corridor() {
  auto m = test::makeMap(200, 20, 0.1, Cell::Unknown);
  fillRect(*m, 2., 0., 18., 2., Cell::Free);
  fillRect(*m, 0., 0., 20., 0.2, Cell::Occupied);
  fillRect(*m, 0., 1.8, 20., 2., Cell::Occupied);
  return m;
}

struct Fixture {
  ExplorationParams params;
  CoordinatedStrategy s;
  std::mt19937 rng{1};
  AssignmentInput in;
  explicit Fixture(CoordinatedAssignment mode = CoordinatedAssignment::MinPos) {
    params.strategy = "coordinated";
    params.coordinated.assignment = mode;
    s.configure(params);
    in.rng = &rng;
    in.map = corridor();
  }
  /// Goals sent in this step, by robot.
  std::vector<Decision> step() { return ofType(s.step(in), Decision::Type::SendGoal); }
  /// Mark robot i as working on its last sent goal.
  void drive(const std::vector<Decision>& sent) {
    for (const Decision& d : sent)
      in.robots[d.robot] =
          test::busyRobot(in.robots[d.robot].pose.x, in.robots[d.robot].pose.y, d.point, in.now);
  }
};

TEST(FrontierTargets, VisibleGainStopsAtWalls) {
  auto m = test::makeMap(100, 100, 0.1, Cell::Unknown);
  // Unknown all around: a disc of 1 m radius is seen, pi m^2 (and the cells its rim cuts).
  const double open = visibleUnknownArea(*m, {5., 5.}, 1.0, 360);
  EXPECT_NEAR(open, M_PI, 0.4);
  // A wall 0.5 m east of the point hides the disc's segment past it: acos(0.5) - 0.5 sin(60 deg).
  fillRect(*m, 5.5, 0., 5.6, 10., Cell::Occupied);
  const double segment = std::acos(0.5) - 0.5 * std::sqrt(0.75);
  EXPECT_NEAR(open - visibleUnknownArea(*m, {5., 5.}, 1.0, 360), segment, 0.2);
}

TEST(FrontierTargets, TheUnknownInsideAWallWithGapsInItsFaceIsNoGain) {
  // A room (x < 4 m, 0.05 m per cell) and a corridor 1 m wide east of it, all walls mapped; the
  // wall between them is 0.2 m thick, its west face was mapped with gaps and its inside stayed
  // unknown.
  auto m = test::makeMap(140, 100, 0.05, Cell::Occupied);
  fillRect(*m, 0.5, 0.5, 4.0, 4.5, Cell::Free);
  fillRect(*m, 4.25, 0.5, 5.25, 4.5, Cell::Free);
  fillRect(*m, 4.0, 0.5, 4.2, 4.5, Cell::Unknown);  // the wall's inside
  for (double y = 0.5; y < 4.5; y += 0.4) fillRect(*m, 4.0, y, 4.05, y + 0.2, Cell::Occupied);
  TargetParams p;
  p.min_cells = 1;
  ASSERT_FALSE(frontierTargets(*m, p).empty());
  for (const auto& t : frontierTargets(*m, p)) EXPECT_LT(t.gain, 0.01) << t.position.transpose();
  p.unknown_depth = 0.;  // every unknown cell counted: the wall's inside looks like a frontier
  double most = 0.;
  for (const auto& t : frontierTargets(*m, p)) most = std::max(most, t.gain);
  EXPECT_GT(most, 0.05);
  // A real unknown area, a room past the corridor's east wall and a doorway: it keeps its gain.
  fillRect(*m, 5.25, 0.5, 6.5, 4.5, Cell::Unknown);
  fillRect(*m, 5.25, 2.0, 5.3, 3.0, Cell::Free);
  p.unknown_depth = TargetParams{}.unknown_depth;
  most = 0.;
  for (const auto& t : frontierTargets(*m, p)) most = std::max(most, t.gain);
  EXPECT_GT(most, 2.);
}

TEST(FrontierTargets, VisibleDeepUnknownLeavesOutTheSliverBetweenWallsMappedTwice) {
  // A room mapped twice, the second time 0.1 m off: its north wall appears twice with a sliver of
  // unknown between, and the inner copy has a 0.4 m gap - a frontier a drifting map makes.
  auto m = test::roomMap();
  fillRect(*m, 1.0, 4.85, 9.0, 4.9, Cell::Occupied);  // the inner copy of the north wall
  fillRect(*m, 1.0, 4.9, 9.0, 5.0, Cell::Unknown);    // the sliver, 0.1 m
  fillRect(*m, 4.0, 4.85, 4.4, 4.9, Cell::Free);      // the gap
  const Eigen::Vector2d gap(4.2, 4.87);
  const double depth = TargetParams{}.unknown_depth;
  EXPECT_GT(visibleUnknownArea(*m, gap, 1.0, 72), 0.05);  // the sliver is seen through the gap
  EXPECT_EQ(visibleDeepUnknownArea(*m, gap, 1.0, 72, depth), 0.);
  // A doorway in the east wall to the unknown outside: what lies past it counts.
  fillRect(*m, 9.0, 2.5, 9.05, 3.5, Cell::Free);
  EXPECT_GT(visibleDeepUnknownArea(*m, {9.0, 3.0}, 1.0, 72, depth), 0.5);
  // The same count as the whole-map mask gives.
  const auto deep = deepUnknownCells(*m, depth);
  EXPECT_DOUBLE_EQ(visibleDeepUnknownArea(*m, {9.0, 3.0}, 1.0, 72, depth),
                   visibleUnknownArea(*m, {9.0, 3.0}, 1.0, 72, &deep));
}

TEST(FrontierTargets, CorridorEndsAreTwoTargetsWithTheirGoalOnTheFrontier) {
  const auto targets = frontierTargets(*corridor(), TargetParams{});
  ASSERT_EQ(targets.size(), 2u);
  const V left = targets[0].position.x() < 10. ? targets[0].position : targets[1].position;
  const V right = targets[0].position.x() < 10. ? targets[1].position : targets[0].position;
  EXPECT_NEAR(left.x(), 2.05, 1e-9);
  EXPECT_NEAR(right.x(), 17.95, 1e-9);
  for (const auto& t : targets) EXPECT_GT(t.gain, 2.);  // the unknown beyond the end
}

// Two robots nearer the left end than the right: on its own each would drive left; decided
// together, one takes each end.
TEST(CoordinatedStrategy, TwoRobotsInACorridorWithTwoFrontiersGetOneEach) {
  for (const auto mode : {CoordinatedAssignment::Joint, CoordinatedAssignment::MinPos}) {
    Fixture f(mode);
    f.in.robots = {idleRobot(6.0, 1.0), idleRobot(7.0, 1.0)};
    const auto d = f.step();
    ASSERT_EQ(d.size(), 2u) << toString(mode);
    const double x0 = d[0].robot == 0 ? d[0].point.x() : d[1].point.x();
    const double x1 = d[0].robot == 1 ? d[0].point.x() : d[1].point.x();
    EXPECT_LT(x0, 3.) << toString(mode);
    EXPECT_GT(x1, 17.) << toString(mode);
  }
  Fixture alone(CoordinatedAssignment::Independent);
  alone.in.robots = {idleRobot(6.0, 1.0), idleRobot(7.0, 1.0)};
  const auto d = alone.step();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_LT(d[0].point.x(), 3.);
  EXPECT_LT(d[1].point.x(), 3.);
}

TEST(CoordinatedStrategy, AGoalIsKeptUntilItsFrontierIsSeen) {
  Fixture f;
  f.in.robots = {idleRobot(11.0, 1.0)};  // the right end is nearer
  const auto first = f.step();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_GT(first[0].point.x(), 17.);
  f.drive(first);
  // Half-way there, turned around: the left end is now as near as the right, still no switch.
  for (double x : {12.0, 11.0, 10.5, 10.0}) {
    f.in.now += f.params.coordinated.replan_period;
    f.in.robots[0].pose.x = x;
    EXPECT_TRUE(f.step().empty()) << "at x = " << x;
  }
  // The right end is seen (walled off): the robot takes the other end.
  auto seen = test::copyMap(*f.in.map);
  fillRect(*seen, 18., 0., 20., 2., Cell::Occupied);
  f.in.map = seen;
  f.in.now += f.params.coordinated.replan_period;
  const auto next = f.step();
  ASSERT_EQ(next.size(), 1u);
  EXPECT_LT(next[0].point.x(), 3.);
  EXPECT_EQ(next[0].reason, DecisionReason::Reassigned);
}

// Robot 0 took the left end, so robot 1 - nearer the left end too - was sent right. Robot 0 is
// lost: at the next re-plan the left end is robot 1's again.
TEST(CoordinatedStrategy, AFrontierAnotherRobotHadComesBackWhenItLeft) {
  Fixture f;
  f.in.robots = {idleRobot(4.0, 1.0), idleRobot(5.0, 1.0)};
  const auto first = f.step();
  ASSERT_EQ(first.size(), 2u);
  f.drive(first);
  const Decision& to1 = first[0].robot == 1 ? first[0] : first[1];
  ASSERT_GT(to1.point.x(), 17.);
  f.in.robots[0].has_pose = false;
  f.in.robots[0].has_goal = false;
  f.in.now += f.params.coordinated.replan_period;
  const auto next = f.step();
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].robot, 1u);
  EXPECT_LT(next[0].point.x(), 3.);
}

TEST(CoordinatedStrategy, AGoalReachedWithItsFrontierStillThereIsRefused) {
  Fixture f;
  f.in.robots = {idleRobot(3.0, 1.0)};
  const auto first = f.step();
  ASSERT_EQ(first.size(), 1u);
  f.drive(first);
  f.in.now += 5.;
  f.in.robots[0].pose.x = first[0].point.x();
  f.in.robots[0].status = GoalStatus::Succeeded;
  f.in.robots[0].status_stamp = f.in.now;
  const auto d = f.s.step(f.in);
  const auto invalid = ofType(d, Decision::Type::MarkInvalid);
  ASSERT_EQ(invalid.size(), 1u);
  EXPECT_EQ(invalid[0].reason, DecisionReason::ReachedUnseen);
  ASSERT_EQ(f.in.invalid.size(), 1u);
  const auto sent = ofType(d, Decision::Type::SendGoal);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_GT(sent[0].point.x(), 17.);  // the other end
}

TEST(CoordinatedStrategy, ARobotWhoseAreaWasSeenWithNothingLeftStops) {
  Fixture f;
  auto m = test::copyMap(*f.in.map);
  fillRect(*m, 0., 0., 2., 2., Cell::Occupied);  // the left end closed
  f.in.map = m;
  f.in.robots = {idleRobot(11.0, 1.0)};
  const auto first = f.step();
  ASSERT_EQ(first.size(), 1u);
  f.drive(first);
  auto seen = test::copyMap(*m);
  fillRect(*seen, 18., 0., 20., 2., Cell::Occupied);  // and now the right end
  f.in.map = seen;
  f.in.now += f.params.coordinated.replan_period;
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].type, Decision::Type::Cancel);
  EXPECT_EQ(d[0].reason, DecisionReason::NoFrontier);
  EXPECT_EQ(f.s.openFrontiers(f.in), 0u);
}

TEST(CoordinatedStrategy, TargetsNoRobotCanReachAreNotOpen) {
  Fixture f;
  auto m = test::copyMap(*f.in.map);
  fillRect(*m, 9.9, 0., 10.1, 2., Cell::Occupied);  // the corridor cut in two
  f.in.map = m;
  f.in.robots = {idleRobot(5.0, 1.0)};
  const auto d = f.step();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_LT(d[0].point.x(), 3.);
  EXPECT_EQ(f.s.openFrontiers(f.in), 1u);
}

}  // namespace
}  // namespace tmrrt::assigner
