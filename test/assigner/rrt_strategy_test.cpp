// The rrt_exploration baseline.
#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/map_queries.h"
#include "tmrrt/assigner/rrt_strategy.h"

namespace tmrrt::assigner {
namespace {

using test::busyRobot;
using test::Cell;
using test::frontier;
using test::idleRobot;
using V = Eigen::Vector2d;

struct Fixture {
  ExplorationParams params;
  RrtStrategy s;
  std::mt19937 rng{1};
  AssignmentInput in;
  Fixture() {
    s.configure(params);
    in.rng = &rng;
  }
};

TEST(RrtStrategy, OneAssignmentPerCycleThenTheDelay) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.), idleRobot(10., 0.), idleRobot(20., 0.)};
  f.in.frontiers = {frontier(1., 0., 2.), frontier(11., 0., 2.), frontier(21., 0., 2.)};
  f.in.now = 0.;
  auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  // first maximum of the (robot, centroid) records wins ties: robot 0 -> (1, 0)
  EXPECT_EQ(d[0].robot, 0u);
  EXPECT_EQ(d[0].point, V(1., 0.));
  EXPECT_TRUE(std::isinf(d[0].deadline));  // no timeout
  f.in.now = 0.2;
  EXPECT_TRUE(f.s.step(f.in).empty());  // within delay_after_assignment = 0.5 s
  f.in.now = 0.49;
  EXPECT_TRUE(f.s.step(f.in).empty());
  f.in.now = 0.5;
  d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].robot, 0u);  // robot 0 is busy now (goal sent, no status yet)
}

TEST(RrtStrategy, ArgMaxWithHysteresis) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.)};
  f.in.frontiers = {frontier(5., 0., 3.), frontier(2.5, 0., 1.2)};
  // (5, 0): R = 3 * 3 - 5 = 4; (2.5, 0): R = 3 * 1.2 * 2 - 2.5 = 4.7
  const auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].point, V(2.5, 0.));
}

TEST(RrtStrategy, DiscountIsTheSharedUnknownAreaInSquareMetres) {
  Fixture f;
  auto m = test::makeMap(200, 200, 0.05, Cell::Unknown);
  f.in.map = m;
  f.in.frontiers = {frontier(3., 5., informationGain(*m, {3., 5.}, 1.)),
                    frontier(8., 5., informationGain(*m, {8., 5.}, 1.))};
  const std::vector<V> assigned{V(4., 5.)};
  const auto g = f.s.discountedGains(f.in, assigned);
  const double shared = sharedUnknownArea(*m, {3., 5.}, {4., 5.}, 1.);
  const double lens = 2. * std::acos(0.5) - 0.5 * std::sqrt(3.);  // 1.228 m^2
  EXPECT_NEAR(shared, lens, 0.03 * lens);
  EXPECT_DOUBLE_EQ(g[0], f.in.frontiers[0].info_gain - shared);
  EXPECT_GT(g[0], 1.5);  // the reference's 1-per-cell discount would give pi - 491 < 0
  EXPECT_DOUBLE_EQ(g[1], f.in.frontiers[1].info_gain);  // 4 m away: no overlap
}

TEST(RrtStrategy, DiscountsAroundEveryRobotsAssignedPoint) {
  Fixture f;
  f.in.map = test::makeMap(200, 200, 0.05, Cell::Unknown);
  f.in.robots = {idleRobot(1., 1.), busyRobot(5., 5., V(6., 5.), 0.)};
  const auto pts = f.s.assignedPoints(f.in);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0], V(1., 1.));  // never assigned: its start position
  EXPECT_EQ(pts[1], V(6., 5.));
}

TEST(RrtStrategy, NoTimeoutNoBlacklist) {
  Fixture f;
  f.in.now = 1e4;
  f.in.robots = {busyRobot(0., 0., V(2., 0.), 0., 1.)};
  EXPECT_TRUE(f.s.monitor(f.in).empty());
  f.in.robots[0].status = GoalStatus::Aborted;
  f.in.robots[0].status_stamp = 5.;
  f.in.frontiers = {frontier(2., 0., 2.)};
  const auto d = f.s.step(f.in);  // available again, and the same centroid comes back
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].type, Decision::Type::SendGoal);
  EXPECT_EQ(d[0].point, V(2., 0.));
  EXPECT_TRUE(f.in.invalid.empty());
}

TEST(RrtStrategy, BusyRobotsAreReassignedWhenNoneIsAvailable) {
  Fixture f;
  f.in.now = 10.;
  f.in.robots = {busyRobot(0., 0., V(20., 0.), 0.), busyRobot(0., 5., V(-20., 5.), 0.)};
  f.in.frontiers = {frontier(1., 0., 2.)};
  const auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].robot, 0u);
  EXPECT_EQ(d[0].reason, DecisionReason::Reassigned);
}

TEST(RrtStrategy, AdjacentCentroidsCanGoToTwoRobots) {
  Fixture f;
  f.in.robots = {idleRobot(0., 0.), idleRobot(0., 0.2)};
  f.in.frontiers = {frontier(2., 0., 2.), frontier(2., 0.1, 2.)};
  auto d = f.s.step(f.in);
  f.in.now = 1.;
  auto d2 = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_NE(d[0].robot, d2[0].robot);
  EXPECT_LT((d[0].point - d2[0].point).norm(), 0.2);  // nothing keeps them apart
}

}  // namespace
}  // namespace tmrrt::assigner
