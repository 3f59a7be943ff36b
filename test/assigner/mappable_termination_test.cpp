// What holds the system's "done" off, through a synthetic RobotInterface: a frontier a LiDAR can
// still map does; a sliver of unknown that no LiDAR will map (what two drifted maps leave between
// their scans), which the frontier filter keeps, does not.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "test_util.h"
#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/assigner/pipeline_config.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;

/// One robot standing in test::roomMap's room with a fixed map; its navigator accepts every goal
/// and stays ACTIVE until cancelled (it never gets there).
class StandingRobot : public RobotInterface {
 public:
  explicit StandingRobot(std::shared_ptr<const map2d::Map2D> map) : map_(std::move(map)) {}
  double now() const override { return now_; }
  std::size_t robotCount() const override { return 1; }
  std::string robotName(std::size_t) const override { return "robot_1"; }
  std::optional<Pose2D> initialPose(std::size_t) const override { return Pose2D{}; }
  MapSnapshot map(std::size_t) const override { return {map_, 0.}; }
  std::optional<PoseStamped2D> pose(std::size_t) const override {
    return PoseStamped2D{Pose2D{3., 2., 0.}, now_};
  }
  StatusStamped goalStatus(std::size_t) const override { return {status_, stamp_}; }
  bool sendGoal(std::size_t, const Pose2D&) override {
    ++goals;
    status_ = GoalStatus::Active;
    stamp_ = now_;
    return true;
  }
  void cancelGoal(std::size_t) override {
    status_ = GoalStatus::Preempted;
    stamp_ = now_;
  }
  bool navigatorAvailable(std::size_t) const override { return true; }

  double now_{0.};
  std::size_t goals{0};

 private:
  std::shared_ptr<const map2d::Map2D> map_;
  GoalStatus status_{GoalStatus::NoGoal};
  double stamp_{-1.};
};

/// rrt (no timeout of its own) for `seconds` at the cycle rate; the time it said done (< 0: not).
double runRrt(std::shared_ptr<const map2d::Map2D> map, double seconds, std::size_t* goals) {
  StandingRobot robot(std::move(map));
  PipelineConfig config;
  config.exploration.strategy = "rrt";
  ExplorationSystem system(robot, config, 1);
  const double dt = 1. / config.exploration.cycle_rate;
  for (int k = 0; k * dt < seconds; ++k) {
    robot.now_ = k * dt;
    system.cycle();
  }
  *goals = robot.goals;
  return system.doneTime();
}

/// The room with a strip of unknown 0.25 m wide across its floor, y in [2.9, 3.15) m.
std::shared_ptr<map2d::Map2D> roomWithAnUnknownSliver() {
  auto m = test::roomMap();
  fillRect(*m, 2.0, 2.9, 8.0, 3.15, Cell::Unknown);
  return m;
}

TEST(MappableTermination, ASliverOfUnknownDoesNotHoldTheSystemOff) {
  const auto map = roomWithAnUnknownSliver();
  // The filter keeps a point beside it (rrt_exploration's rule: enough unknown cells around it),
  // so the exhaustive sweep would hand it to rrt, which keeps a robot on its goal until it is
  // reached - here never.
  const FrontierFilter filter(PipelineConfig{}.exploration);
  EXPECT_EQ(filter.classify({5.0, 2.87}, *map, {}), DropReason::Count);
  std::size_t goals = 0;
  const double done = runRrt(map, 60., &goals);
  EXPECT_GT(done, 0.) << "not done after 60 s";
  EXPECT_LT(done, 30.);
}

TEST(MappableTermination, ADoorwayToTheUnknownDoes) {
  auto m = roomWithAnUnknownSliver();
  fillRect(*m, 9.0, 1.5, 9.05, 2.5, Cell::Free);  // a doorway in the east wall, unknown behind
  std::size_t goals = 0;
  EXPECT_LT(runRrt(m, 60., &goals), 0.);
  EXPECT_GE(goals, 1u);
}

}  // namespace
}  // namespace tmrrt::assigner
