// Burgard et al.'s cost-utility assignment.
#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/utility_strategy.h"

namespace tmrrt::assigner {
namespace {

using test::busyRobot;
using test::frontier;
using test::idleRobot;
using V = Eigen::Vector2d;

struct Fixture {
  ExplorationParams params;
  UtilityStrategy s;
  std::mt19937 rng{1};
  AssignmentInput in;
  Fixture() {
    s.configure(params);
    in.rng = &rng;
  }
};

TEST(UtilityStrategy, VisibilityProbability) {
  EXPECT_DOUBLE_EQ(visibilityProbability(0., 3.5), 1.);
  EXPECT_DOUBLE_EQ(visibilityProbability(1.75, 3.5), 0.5);
  EXPECT_DOUBLE_EQ(visibilityProbability(3.5, 3.5), 0.);
  EXPECT_DOUBLE_EQ(visibilityProbability(5., 3.5), 0.);
}

TEST(UtilityStrategy, DiscountSendsTheSecondRobotElsewhere) {
  // U = 1, beta = 0.1. Robot 0 -> T1 (2, 0): 1 - 0.2 = 0.8 is the best pair. Then
  // U(T2) = 1 - P(0.5) = 0.5 / 3.5 = 0.143, so robot 1 scores T2 at 0.143 - 0.25 < T3 at 1 - 0.30.
  // Without the discount robot 1 would take T2 (0.75 > 0.70).
  Fixture f;
  f.in.robots = {idleRobot(0., 0.), idleRobot(0., 0.1)};
  f.in.frontiers = {frontier(2., 0., 1.), frontier(2.5, 0., 1.), frontier(-3., 0., 1.)};
  const auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].robot, 0u);
  EXPECT_EQ(d[0].point, V(2., 0.));
  EXPECT_EQ(d[1].robot, 1u);
  EXPECT_EQ(d[1].point, V(-3., 0.));
  std::vector<double> U{1., 1., 1.};
  f.s.discountAround(f.in, V(2., 0.), U);
  EXPECT_DOUBLE_EQ(U[0], 0.);
  EXPECT_NEAR(U[1], 0.5 / 3.5, 1e-12);
  EXPECT_DOUBLE_EQ(U[2], 1.);
}

TEST(UtilityStrategy, MultiplicativeDiscount) {
  Fixture f;
  f.params.utility.discount = UtilityDiscount::Multiply;
  f.s.configure(f.params);
  f.in.frontiers = {frontier(2.5, 0., 1.)};
  std::vector<double> U{0.5};
  f.s.discountAround(f.in, V(2., 0.), U);
  EXPECT_NEAR(U[0], 0.5 * (0.5 / 3.5), 1e-12);
}

TEST(UtilityStrategy, BusyRobotsGoalsCountAsAssignedTargets) {
  Fixture f;
  f.in.now = 5.;
  f.in.robots = {busyRobot(0., 0., V(2., 0.), 1.), idleRobot(0., 0.1)};
  f.in.frontiers = {frontier(2.5, 0., 1.), frontier(-3., 0., 1.)};
  const auto d = f.s.assign(f.in);
  ASSERT_EQ(d.size(), 1u);  // idle robots only
  EXPECT_EQ(d[0].robot, 1u);
  EXPECT_EQ(d[0].point, V(-3., 0.));
}

TEST(UtilityStrategy, InfoGainAsInitialUtility) {
  Fixture f;
  f.params.utility.initial_utility = UtilityInit::InfoGain;
  f.s.configure(f.params);
  f.in.robots = {idleRobot(0., 0.)};
  f.in.frontiers = {frontier(1., 0., 0.5), frontier(4., 0., 3.)};  // 0.4 vs 2.6
  EXPECT_EQ(f.s.assign(f.in).at(0).point, V(4., 0.));
}

}  // namespace
}  // namespace tmrrt::assigner
