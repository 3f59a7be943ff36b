#include <gtest/gtest.h>

#include <cmath>

#include "tmrrt/sim/kinematics.h"

using namespace tmrrt::sim;

TEST(Kinematics, VelocityAndAccelerationLimits) {
  RobotParams p;
  // From rest, one 0.05 s step: acceleration limits bind (2.5 m/s^2, 3.2 rad/s^2).
  Twist t = limitTwist({1.0, 5.0}, {}, p, 0.05);
  EXPECT_NEAR(t.v, 0.125, 1e-12);
  EXPECT_NEAR(t.w, 0.16, 1e-12);
  // Steady state: velocity limits bind.
  for (int i = 0; i < 100; ++i) t = limitTwist({1.0, 5.0}, t, p, 0.05);
  EXPECT_DOUBLE_EQ(t.v, 0.26);
  EXPECT_DOUBLE_EQ(t.w, 1.82);
  t = limitTwist({1.0, -5.0}, t, p, 0.05, 0.5);  // speed factor halves the limits:
  EXPECT_NEAR(t.v, 0.26 - 0.125, 1e-12);         // decelerate at the acceleration limit
  EXPECT_NEAR(t.w, 1.82 - 0.16, 1e-12);
  t = limitTwist({1.0, -5.0}, t, p, 0.05, 0.5);
  EXPECT_DOUBLE_EQ(t.v, 0.13);
}

TEST(Kinematics, StraightLineAndArc) {
  Pose2D p = integrateUnicycle({1., 2., M_PI / 2}, {0.2, 0.}, 1.);
  EXPECT_NEAR(p.x, 1., 1e-12);
  EXPECT_NEAR(p.y, 2.2, 1e-12);
  // Quarter circle of radius 1 m: from (0, 0) heading +x to (1, 1) heading +y.
  p = integrateUnicycle({0., 0., 0.}, {M_PI / 2, M_PI / 2}, 1.);
  EXPECT_NEAR(p.x, 1., 1e-12);
  EXPECT_NEAR(p.y, 1., 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  // A full circle in 100 steps returns to the start.
  Pose2D q{3., 4., 0.3};
  for (int i = 0; i < 100; ++i) q = integrateUnicycle(q, {0.26, 2 * M_PI / 10.}, 0.1);
  EXPECT_NEAR(q.x, 3., 1e-9);
  EXPECT_NEAR(q.y, 4., 1e-9);
}

TEST(Kinematics, FrameComposition) {
  const Pose2D a{1., 2., M_PI / 2};
  const Pose2D b = compose(a, {1., 0., 0.});
  EXPECT_NEAR(b.x, 1., 1e-12);
  EXPECT_NEAR(b.y, 3., 1e-12);
  const Pose2D id = compose(inverse(a), a);
  EXPECT_NEAR(id.x, 0., 1e-12);
  EXPECT_NEAR(id.y, 0., 1e-12);
  EXPECT_NEAR(id.yaw, 0., 1e-12);
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
}
