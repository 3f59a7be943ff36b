// The pipeline's livelock guard: goal spots that keep ending without progress go on the invalid
// list; goals that reveal the map around them, and a robot driving on to the same spot, do not.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/goal_progress.h"

namespace tmrrt::assigner {
namespace {

using test::busyRobot;
using test::Cell;
using test::fillRect;
using test::idleRobot;
using V = Eigen::Vector2d;

TEST(GoalProgress, AGoalResentAndAbortedInALoopIsGivenUp) {
  auto map = test::roomMap();
  fillRect(*map, 8.95, 2.5, 9.05, 3.5, Cell::Free);  // a 1 m gap in the east wall: a frontier
  GoalProgressMonitor guard({}, 1);
  std::vector<V> invalid;
  const V spot(8.9, 3.0);
  for (int loop = 0; loop < 3; ++loop) {
    EXPECT_TRUE(invalid.empty()) << "listed after " << loop << " aborts";
    // Sent (the strategy opened the goal) ...
    guard.update({busyRobot(5., 3., spot + V(0.01 * loop, 0.), 10. * loop)}, *map, invalid);
    // ... and ended: the navigator aborted it and the strategy released the robot; the map is
    // unchanged.
    RobotState aborted = idleRobot(5., 3.);
    aborted.status = GoalStatus::Aborted;
    aborted.status_stamp = 10. * loop + 5.;
    guard.update({aborted}, *map, invalid);
  }
  ASSERT_EQ(invalid.size(), 1u);
  EXPECT_LT((invalid[0] - spot).norm(), 0.5);
  EXPECT_EQ(guard.listed(), 1u);
}

TEST(GoalProgress, GoalsThatRevealTheMapOrContinueAreNoStrikes) {
  auto map = test::roomMap();
  fillRect(*map, 8.95, 2.5, 9.05, 3.5, Cell::Free);
  GoalProgressMonitor guard({}, 2);
  std::vector<V> invalid;
  const V spot(8.9, 3.0);
  for (int loop = 0; loop < 10; ++loop) {
    // Robot 0 is sent to the spot again and again while it drives there (a re-sent goal within
    // the spot radius continues the same goal); robot 1 alternates and each of its goals reveals
    // a strip of the unknown corridor behind the gap.
    guard.update({busyRobot(5., 3., spot + V(0., 0.02 * (loop % 3)), loop), idleRobot(2., 2.)},
                 *map, invalid);
    guard.update({busyRobot(5., 3., spot, loop), busyRobot(2., 2., spot, loop)}, *map, invalid);
    fillRect(*map, 9.05 + 0.2 * loop, 2.0, 9.25 + 0.2 * loop, 4.0, Cell::Free);
    guard.update({busyRobot(5., 3., spot, loop), idleRobot(2., 2.)}, *map, invalid);
  }
  EXPECT_TRUE(invalid.empty());
}

TEST(GoalProgress, ReachedWithoutProgressIsAStrikeAbandonedOnTheWayIsNot) {
  auto map = test::roomMap();
  fillRect(*map, 8.95, 2.5, 9.05, 3.5, Cell::Free);
  const V spot(8.9, 3.0);
  GoalProgressMonitor far({}, 1), near({}, 1);
  std::vector<V> from_far, from_near;
  for (int loop = 0; loop < 5; ++loop) {
    // Interrupted 4 m before the spot (timeout, re-assignment): no strike.
    far.update({busyRobot(5., 3., spot, loop)}, *map, from_far);
    far.update({idleRobot(4.9, 3.)}, *map, from_far);
    // Reached (0.3 m) and the frontier is still there: a strike.
    near.update({busyRobot(5., 3., spot, loop)}, *map, from_near);
    near.update({idleRobot(8.6, 3.)}, *map, from_near);
  }
  EXPECT_TRUE(from_far.empty());
  EXPECT_EQ(from_near.size(), 1u);
}

TEST(GoalProgress, ACornerNoBeamReachesReachedAgainAndAgainIsGivenUp) {
  auto map = test::roomMap();
  fillRect(*map, 8.9, 4.9, 9.0, 5.0, Cell::Unknown);  // 2 x 2 unknown cells in a corner: 0.01 m^2
  const V spot(8.7, 4.7);
  GoalProgressMonitor guard({}, 1);
  std::vector<V> invalid;
  for (int loop = 0; loop < 3; ++loop) {
    EXPECT_TRUE(invalid.empty()) << "listed after " << loop << " visits";
    guard.update({busyRobot(5., 3., spot + V(0.02 * loop, 0.), loop)}, *map, invalid);
    guard.update({idleRobot(8.5, 4.6)}, *map, invalid);  // reached; the cell stays unknown
  }
  EXPECT_EQ(invalid.size(), 1u);
}

TEST(GoalProgress, AGoalTheRobotNeverGetsNearerToIsStalledAfterTheApproachTimeout) {
  auto map = test::roomMap();
  fillRect(*map, 8.95, 2.5, 9.05, 3.5, Cell::Free);
  const V spot(8.9, 3.0);
  GoalProgressParams p;
  p.strikes = 1;
  GoalProgressMonitor circling(p, 1), driving(p, 1);
  std::vector<V> invalid;
  std::size_t listed = 0;
  // Robot 0 drives round and round 3-5 m from its goal (a route its drifting map closes and opens
  // again); the other drives to it at 0.26 m/s and gets there.
  std::vector<std::size_t> stalled_at;
  for (int k = 0; k <= 200; ++k) {
    const double t = k;  // [s]
    const std::vector<RobotState> round = {
        busyRobot(4.9 + 1. * std::cos(0.1 * t), 3. + 1. * std::sin(0.1 * t), spot, 0.)};
    circling.update(round, *map, invalid);
    if (!circling.stalled(round, *map, t, invalid, listed).empty()) stalled_at.push_back(k);
    const std::vector<RobotState> straight = {
        busyRobot(std::min(8.5, 1.5 + 0.26 * 0.2 * t), 3., spot, 0.)};
    driving.update(straight, *map, invalid);
    EXPECT_TRUE(driving.stalled(straight, *map, t, invalid, listed).empty()) << t;
  }
  // Closest first at t = 0 (the clock starts there) and no 0.5 m nearer since: stalled at 120 s,
  // once - the goal ended there; a strike on its spot (its unknown area did not shrink).
  ASSERT_EQ(stalled_at.size(), 1u);
  EXPECT_EQ(stalled_at[0], 120u);
  EXPECT_EQ(listed, 1u);
  ASSERT_EQ(invalid.size(), 1u);
  EXPECT_LT((invalid[0] - spot).norm(), 0.5);
  // Off with approach_timeout 0.
  p.approach_timeout = 0.;
  GoalProgressMonitor off(p, 1);
  for (int k = 0; k <= 200; ++k) {
    const std::vector<RobotState> round = {busyRobot(4.9, 3., spot, 0.)};
    off.update(round, *map, invalid);
    EXPECT_TRUE(off.stalled(round, *map, k, invalid, listed).empty());
  }
}

TEST(GoalProgress, OffWithZeroStrikes) {
  auto map = test::roomMap();
  GoalProgressParams p;
  p.strikes = 0;
  GoalProgressMonitor guard(p, 1);
  std::vector<V> invalid;
  for (int loop = 0; loop < 10; ++loop) {
    guard.update({busyRobot(5., 3., V(8.9, 3.), loop)}, *map, invalid);
    guard.update({idleRobot(5., 3.)}, *map, invalid);
  }
  EXPECT_TRUE(invalid.empty());
}

}  // namespace
}  // namespace tmrrt::assigner
