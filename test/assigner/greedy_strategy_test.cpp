// The explore_lite baseline: frontier search, cost, blacklist on abort and on no progress.
#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/greedy_strategy.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;
using test::idleRobot;
using test::ofType;
using V = Eigen::Vector2d;

/// 10 x 10 m at 0.1 m: a free room x < 5 closed by a wall at x = 5.0-5.1 with three openings into
/// unknown space: A (y 2-3 m, 1 m), B (y 7-8 m, 1 m) and a small one (y 5-5.5 m, 0.5 m).
std::shared_ptr<map2d::Map2D> roomWithDoors() {
  auto m = test::makeMap(100, 100, 0.1, Cell::Unknown);
  fillRect(*m, 0., 0., 5., 10., Cell::Free);
  fillRect(*m, 5.0, 0., 5.1, 2., Cell::Occupied);
  fillRect(*m, 5.0, 3., 5.1, 5., Cell::Occupied);
  fillRect(*m, 5.0, 5.5, 5.1, 7., Cell::Occupied);
  fillRect(*m, 5.0, 8., 5.1, 10., Cell::Occupied);
  return m;
}
const V kA(5.05, 2.5);
const V kB(5.05, 7.5);

struct Fixture {
  ExplorationParams params;
  GreedyStrategy s;
  std::mt19937 rng{1};
  AssignmentInput in;
  Fixture() {
    s.configure(params);
    in.rng = &rng;
    in.map = roomWithDoors();
    in.robots = {idleRobot(4.0, 2.0)};
  }
};

TEST(FrontierSearch, FindsTheDoorsAndIgnoresSmallOnes) {
  const auto fs = searchFrontiers(*roomWithDoors(), {4.0, 2.0}, 0.75);
  ASSERT_EQ(fs.size(), 2u);
  for (const auto& f : fs) {
    EXPECT_EQ(f.cells, 10u);
    EXPECT_NEAR(f.size, 1.0, 1e-12);
  }
  EXPECT_NEAR((fs[0].centroid - kA).norm(), 0., 1e-9);  // BFS meets A first
  EXPECT_NEAR(fs[0].min_distance, (V(5.05, 2.05) - V(4.0, 2.0)).norm(), 1e-9);
  EXPECT_NEAR((fs[1].centroid - kB).norm(), 0., 1e-9);
  EXPECT_EQ(searchFrontiers(*roomWithDoors(), {4.0, 2.0}, 0.4).size(), 3u);
}

TEST(GreedyStrategy, PicksTheCheapestFrontier) {
  Fixture f;
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR((d[0].point - kA).norm(), 0., 1e-9);
  GridFrontier g;
  g.min_distance = 2.;
  g.size = 1.5;
  EXPECT_DOUBLE_EQ(f.s.frontierCost(g), 3. * 2. - 1. * 1.5);
}

TEST(GreedyStrategy, BlacklistsAnAbortedGoal) {
  Fixture f;
  f.s.step(f.in);
  f.in.now = 5.;
  f.in.robots[0].status = GoalStatus::Aborted;
  f.in.robots[0].status_stamp = 4.;
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].type, Decision::Type::Cancel);
  EXPECT_EQ(d[0].reason, DecisionReason::NavigatorFailure);
  EXPECT_EQ(d[1].type, Decision::Type::SendGoal);
  EXPECT_NEAR((d[1].point - kB).norm(), 0., 1e-9);
  ASSERT_EQ(f.s.blacklist(0).size(), 1u);
  EXPECT_TRUE(f.in.invalid.empty());  // not shared
}

TEST(GreedyStrategy, BlacklistsAfterProgressTimeoutWithoutProgress) {
  Fixture f;
  ASSERT_EQ(f.s.step(f.in).size(), 1u);  // goal A at t = 0
  f.in.robots[0].status = GoalStatus::Active;
  f.in.robots[0].status_stamp = 0.;
  for (int t = 1; t <= 30; ++t) {  // the robot does not move: no progress, same goal not re-sent
    f.in.now = t;
    EXPECT_TRUE(f.s.step(f.in).empty()) << "t = " << t;
  }
  f.in.now = 31.;  // 31 s > progress_timeout = 30 s
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].type, Decision::Type::Cancel);
  EXPECT_EQ(d[0].reason, DecisionReason::Timeout);
  EXPECT_NEAR((d[1].point - kB).norm(), 0., 1e-9);
  EXPECT_EQ(f.s.blacklist(0).size(), 1u);
}

TEST(GreedyStrategy, ProgressPreventsTheTimeout) {
  Fixture f;
  f.s.step(f.in);
  f.in.robots[0].status = GoalStatus::Active;
  f.in.robots[0].status_stamp = 0.;
  for (int t = 1; t <= 40; ++t) {
    f.in.now = t;
    f.in.robots[0].pose.x = 4.0 + 0.02 * t;  // creeping towards A
    EXPECT_TRUE(ofType(f.s.step(f.in), Decision::Type::Cancel).empty()) << "t = " << t;
  }
  EXPECT_TRUE(f.s.blacklist(0).empty());
}

TEST(GreedyStrategy, NoCoordinationAndOwnMapsWhenGiven) {
  Fixture f;
  f.in.robots = {idleRobot(4.0, 2.0), idleRobot(4.0, 2.0)};
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].point, d[1].point);  // both go to A
  Fixture g;
  auto own = roomWithDoors();
  fillRect(*own, 5.0, 2., 5.1, 3., Cell::Occupied);  // this robot's map has door A closed
  g.in.robots[0].own_map = own;
  const auto e = g.s.step(g.in);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR((e[0].point - kB).norm(), 0., 1e-9);
}

TEST(GreedyStrategy, NothingLeftCancelsTheGoal) {
  Fixture f;
  f.s.step(f.in);
  f.in.now = 2.;
  auto explored = test::makeMap(100, 100, 0.1, Cell::Free);
  f.in.map = explored;
  const auto d = f.s.step(f.in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].type, Decision::Type::Cancel);
  EXPECT_EQ(d[0].reason, DecisionReason::NoFrontier);
  EXPECT_EQ(f.s.frontierCount(), 0u);
}

}  // namespace
}  // namespace tmrrt::assigner

namespace tmrrt::assigner {
namespace {

/// 20 x 20 m at 0.1 m, unknown but a free disc of radius 3.5 m around (10, 10): what one scan of an
/// open hall leaves, a ring of frontier whose centroid is the robot's own position.
std::shared_ptr<map2d::Map2D> openHallScan() {
  auto m = test::makeMap(200, 200, 0.1, Cell::Unknown);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x)
      if ((m->cellToWorld(x, y) - Eigen::Vector2d(10., 10.)).norm() <= 3.5)
        m->set(x, y, Cell::Free);
  return m;
}

TEST(GreedyStrategy, ARingOfFrontierSendsTheRobotToTheRingNotToItself) {
  ExplorationParams params;
  GreedyStrategy s;
  s.configure(params);
  std::mt19937 rng{1};
  AssignmentInput in;
  in.rng = &rng;
  in.map = openHallScan();
  in.robots = {idleRobot(10.02, 10.01)};
  const auto fs = searchFrontiers(*in.map, in.robots[0].position(), 0.75);
  ASSERT_EQ(fs.size(), 1u);
  EXPECT_LT((fs[0].centroid - in.robots[0].position()).norm(), 0.1);  // the ring's centroid
  const auto d = s.step(in);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].type, Decision::Type::SendGoal);
  EXPECT_GT((d[0].point - in.robots[0].position()).norm(), 3.);  // on the ring, 3.5 m away
}

}  // namespace
}  // namespace tmrrt::assigner
