// Eqs. 1-4 of the TM-RRT paper against hand-computed values.
#include <gtest/gtest.h>

#include "tmrrt/assigner/tmrrt_equations.h"

namespace tmrrt::assigner {
namespace {

TEST(Hysteresis, BothBranches) {
  EXPECT_DOUBLE_EQ(hysteresisGain(2.9, 3.0, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(hysteresisGain(3.0, 3.0, 3.0), 3.0);  // |x_r - x_fp| > h_rad is the 1.0 case
  EXPECT_DOUBLE_EQ(hysteresisGain(3.01, 3.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(hysteresisGain(0.0, 3.0, 5.0), 5.0);
}

TEST(RelativeDistance, ClampsAndMiddle) {
  const Eigen::Vector2d fp(0., 0.);
  // min distance 0.05 m / 18 m = 0.0028 -> clamped to 0.01
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{0.05, 0.}}, 18.), 0.01);
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{0., 0.}}, 18.), 0.01);
  // 20 m / 18 m -> clamped to 1
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{20., 0.}}, 18.), 1.0);
  // 9 m / 18 m = 0.5
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{0., 9.}}, 18.), 0.5);
  // the MIN over the goals: 4.5 m of {9, 4.5, 30} -> 0.25
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{9., 0.}, {0., -4.5}, {30., 0.}}, 18.), 0.25);
  // exactly at the clamps
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{0.18, 0.}}, 18.), 0.01);
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {{18., 0.}}, 18.), 1.0);
  // no other robot
  EXPECT_DOUBLE_EQ(relativeDistanceFactor(fp, {}, 18.), 1.0);
}

TEST(AdaptiveDuration, ThreeBranches) {
  TmrrtParams p;                                     // t_pm 8, h_rad 3 (the lower bound), z 10
  EXPECT_DOUBLE_EQ(adaptiveDuration(2.0, p), 8.0);   // d < h_rad -> t_pm
  EXPECT_DOUBLE_EQ(adaptiveDuration(3.0, p), 24.0);  // h_rad <= d <= z -> t_pm d
  EXPECT_DOUBLE_EQ(adaptiveDuration(5.5, p), 44.0);
  EXPECT_DOUBLE_EQ(adaptiveDuration(10.0, p), 80.0);
  EXPECT_DOUBLE_EQ(adaptiveDuration(12.0, p), 80.0);  // d > z -> t_pm z
  // the public code's 1 m lower bound, as an option
  p.duration_min_distance = 1.0;
  EXPECT_DOUBLE_EQ(adaptiveDuration(0.5, p), 8.0);
  EXPECT_DOUBLE_EQ(adaptiveDuration(2.0, p), 16.0);
  EXPECT_DOUBLE_EQ(adaptiveDuration(2.0, 6.0, 1.0, 10.0), 12.0);
}

TEST(Revenue, Equation1) {
  // R = lambda h I f - C = 3 * 3 * 2 * 0.5 - 4 = 5
  EXPECT_DOUBLE_EQ(revenue(3., 3., 2., 0.5, 4.), 5.);
  EXPECT_DOUBLE_EQ(revenue(3., 1., 2., 0.01, 1.), 3. * 2. * 0.01 - 1.);
}

TEST(Interruption, NearAndFarOnly) {
  TmrrtParams p;  // h_rad 3 -> near bound 4.5 m; rp_dist 18 -> far bound 27 m
  EXPECT_TRUE(interruptible(1.0, p));
  EXPECT_TRUE(interruptible(4.5, p));  // dist > 4.5 is needed to skip
  EXPECT_FALSE(interruptible(4.51, p));
  EXPECT_FALSE(interruptible(20.0, p));
  EXPECT_FALSE(interruptible(27.0, p));  // dist <= 27 still skips
  EXPECT_TRUE(interruptible(27.01, p));
}

TEST(Interruption, PublicCodeRuleKeepsNearGoalsAfterTheNonInterruptTime) {
  TmrrtParams p;  // h_rad 3, rp_dist 18 (far bound 27 m), non_interrupt_time 1.2 s
  EXPECT_TRUE(interruptibleAsCode(1.0, 0.5, p));   // near, just assigned
  EXPECT_FALSE(interruptibleAsCode(1.0, 1.3, p));  // near, after 1.2 s: keeps its goal
  EXPECT_FALSE(interruptibleAsCode(3.0, 0.5, p));  // h_rad <= d <= 27: keeps its goal
  EXPECT_FALSE(interruptibleAsCode(27.0, 5.0, p));
  EXPECT_TRUE(interruptibleAsCode(27.01, 5.0, p));  // very far
}

}  // namespace
}  // namespace tmrrt::assigner
