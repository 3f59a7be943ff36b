// RosRobotInterface against a live master (ros_robot_interface.test): maps from topics, poses
// from tf2, goals through actionlib against tmrrt_fake_move_base, a robot without move_base.
//   robot_1: fake move_base, succeeds after 1 s; known start pose
//   robot_2: NO move_base; partial start pose (unknown)
//   robot_3: fake move_base, aborts after 0.2 s
//   robot_4: fake move_base, never finishes (hang); non-finite start pose (unknown)
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <thread>

#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/ros_robot_interface.h"

namespace tp = tmrrt::plugins;
using tmrrt::assigner::GoalStatus;
using tmrrt::assigner::Pose2D;
using tmrrt::map2d::Cell;

namespace {

/// Polls `pred` every 10 ms for up to `timeout` [s, wall]; the test's only use of the clock.
bool waitFor(const std::function<bool()>& pred, double timeout) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// A 40 x 20 grid at 0.1 m from (-2, -1): covers [-2, 2] x [-1, 1] m; free except cell (3, 2).
nav_msgs::OccupancyGrid grid(const std::string& frame) {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame;
  g.header.stamp = ros::Time::now();
  g.info.width = 40;
  g.info.height = 20;
  g.info.resolution = 0.1f;
  g.info.origin.position.x = -2.;
  g.info.origin.position.y = -1.;
  g.info.origin.orientation.w = 1.;
  g.data.assign(40 * 20, 0);
  g.data[2 * 40 + 3] = 100;
  return g;
}

class RosRobotInterfaceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh, pnh("~");
    tp::ParamReader reader(tp::readNamespace(pnh), pnh.getNamespace());
    robots_ =
        std::make_unique<tp::RosRobotInterface>(nh, tp::RosRobotInterfaceParams::read(reader));
    for (int r = 1; r <= 4; ++r) {
      const std::string name = "robot_" + std::to_string(r);
      pubs_.push_back(nh.advertise<nav_msgs::OccupancyGrid>("/" + name + "/map", 1, true));
    }
  }
  static void TearDownTestSuite() {
    robots_.reset();
    pubs_.clear();
  }
  /// Publishes a good map for robot i and waits until it is converted.
  static void giveMap(std::size_t i) {
    if (robots_->map(i).map) return;
    pubs_[i].publish(grid("robot_" + std::to_string(i + 1) + "/map"));
    ASSERT_TRUE(waitFor([&] { return robots_->map(i).map != nullptr; }, 10.))
        << "no map for robot " << i;
  }
  static void waitNavigator(std::size_t i) {
    ASSERT_TRUE(waitFor([&] { return robots_->navigatorAvailable(i); }, 15.))
        << robots_->robotName(i) << ": fake move_base never connected";
  }
  static bool waitStatus(std::size_t i, GoalStatus s, double timeout) {
    return waitFor([&] { return robots_->goalStatus(i).status == s; }, timeout);
  }

  static std::unique_ptr<tp::RosRobotInterface> robots_;
  static std::vector<ros::Publisher> pubs_;
};
std::unique_ptr<tp::RosRobotInterface> RosRobotInterfaceTest::robots_;
std::vector<ros::Publisher> RosRobotInterfaceTest::pubs_;

TEST_F(RosRobotInterfaceTest, RobotsFromTheCommaSeparatedNamelist) {
  ASSERT_EQ(robots_->robotCount(), 4u);
  EXPECT_EQ(robots_->robotName(0), "robot_1");
  EXPECT_EQ(robots_->robotName(3), "robot_4");
  EXPECT_EQ(robots_->mapFrame(1), "robot_2/map");
  EXPECT_EQ(robots_->baseFrame(1), "robot_2/base_link");
  EXPECT_THROW(robots_->robotName(4), std::out_of_range);
  EXPECT_EQ(robots_->goalStatus(0).status, GoalStatus::NoGoal);
}

TEST_F(RosRobotInterfaceTest, InitialPosesNeedAllThreeFiniteParameters) {
  const auto p = robots_->initialPose(0);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x, 1.0);
  EXPECT_DOUBLE_EQ(p->y, -2.0);  // given as an int
  EXPECT_DOUBLE_EQ(p->yaw, 0.5);
  EXPECT_FALSE(robots_->initialPose(1).has_value());  // only x given
  EXPECT_FALSE(robots_->initialPose(2).has_value());  // none given
  EXPECT_FALSE(robots_->initialPose(3).has_value());  // yaw is nan
}

TEST_F(RosRobotInterfaceTest, MapReceivedAndConverted) {
  giveMap(0);
  const auto snap = robots_->map(0);
  ASSERT_TRUE(snap.map);
  EXPECT_GE(snap.stamp, 0.);
  EXPECT_EQ(snap.map->width(), 40);
  EXPECT_EQ(snap.map->height(), 20);
  EXPECT_NEAR(snap.map->resolution(), 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(snap.map->origin().x(), -2.);
  EXPECT_EQ(snap.map->at(3, 2), Cell::Occupied);
  EXPECT_EQ(snap.map->at(4, 2), Cell::Free);
  EXPECT_EQ(robots_->rejectedMaps(0), 0u);
}

TEST_F(RosRobotInterfaceTest, BadMapsAreRefusedAndThePreviousKept) {
  giveMap(0);
  const auto before = robots_->map(0).map;
  struct Case {
    std::string field;
    std::function<void(nav_msgs::OccupancyGrid&)> spoil;
  };
  const std::vector<Case> cases{
      {"data", [](auto& g) { g.data.pop_back(); }},
      {"info.resolution", [](auto& g) { g.info.resolution = std::nanf(""); }},
      {"info.resolution", [](auto& g) { g.info.resolution = -0.1f; }},
      {"info.origin.position", [](auto& g) { g.info.origin.position.x = INFINITY; }},
      {"info.origin.orientation",
       [](auto& g) {
         g.info.origin.orientation.z = std::sin(0.25);
         g.info.origin.orientation.w = std::cos(0.25);
       }},
      {"info.width", [](auto& g) { g.info.width = 100000; }},
      {"header.frame_id", [](auto& g) { g.header.frame_id = "robot_2/map"; }},
  };
  for (const auto& c : cases) {
    const std::size_t n = robots_->rejectedMaps(0);
    auto g = grid("robot_1/map");
    c.spoil(g);
    pubs_[0].publish(g);
    ASSERT_TRUE(waitFor([&] { return robots_->rejectedMaps(0) == n + 1; }, 10.)) << c.field;
    const std::string error = robots_->lastMapError(0);
    EXPECT_TRUE(contains(error, "'" + c.field + "'")) << error;
    EXPECT_TRUE(contains(error, "/robot_1/map")) << error;
    EXPECT_EQ(robots_->map(0).map, before) << "previous map not kept after a bad " << c.field;
  }
  // A good map replaces it again.
  pubs_[0].publish(grid("/robot_1/map"));  // a leading slash is fine
  ASSERT_TRUE(waitFor([&] { return robots_->map(0).map != before; }, 10.));
  EXPECT_EQ(robots_->lastMapError(0), "");
}

TEST_F(RosRobotInterfaceTest, PoseFromTfAndMissingFrameReported) {
  static tf2_ros::StaticTransformBroadcaster broadcaster;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "robot_1/map";
  t.child_frame_id = "robot_1/base_link";
  t.header.stamp = ros::Time::now();
  t.transform.translation.x = 1.5;
  t.transform.translation.y = -0.5;
  t.transform.rotation.z = std::sin(0.3 / 2);
  t.transform.rotation.w = std::cos(0.3 / 2);
  broadcaster.sendTransform(t);
  ASSERT_TRUE(waitFor([&] { return robots_->pose(0).has_value(); }, 10.))
      << robots_->lastPoseError(0);
  const auto p = robots_->pose(0);
  EXPECT_NEAR(p->pose.x, 1.5, 1e-9);
  EXPECT_NEAR(p->pose.y, -0.5, 1e-9);
  EXPECT_NEAR(p->pose.yaw, 0.3, 1e-9);
  EXPECT_GT(p->stamp, 0.);
  EXPECT_EQ(robots_->lastPoseError(0), "");

  EXPECT_FALSE(robots_->pose(1).has_value());
  EXPECT_TRUE(contains(robots_->lastPoseError(1), "robot_2/base_link"))
      << robots_->lastPoseError(1);
}

TEST_F(RosRobotInterfaceTest, GoalGoesActiveThenSucceeded) {
  giveMap(0);
  waitNavigator(0);
  const double t0 = robots_->now();
  ASSERT_TRUE(robots_->sendGoal(0, {1.0, 0.5, 0.}));
  EXPECT_TRUE(isBusy(robots_->goalStatus(0).status));
  ASSERT_TRUE(robots_->currentGoal(0).has_value());
  EXPECT_DOUBLE_EQ(robots_->currentGoal(0)->x, 1.0);
  ASSERT_TRUE(waitStatus(0, GoalStatus::Active, 5.)) << toString(robots_->goalStatus(0).status);
  ASSERT_TRUE(waitStatus(0, GoalStatus::Succeeded, 10.)) << toString(robots_->goalStatus(0).status);
  const auto s = robots_->goalStatus(0);
  EXPECT_GE(s.stamp - t0, 0.9);  // the fake succeeds after 1 s
  EXPECT_FALSE(robots_->currentGoal(0).has_value());
}

TEST_F(RosRobotInterfaceTest, AbortReported) {
  giveMap(2);
  waitNavigator(2);
  ASSERT_TRUE(robots_->sendGoal(2, {0., 0., 0.}));
  ASSERT_TRUE(waitStatus(2, GoalStatus::Aborted, 10.)) << toString(robots_->goalStatus(2).status);
}

TEST_F(RosRobotInterfaceTest, CancelIsARealCancel) {
  giveMap(3);
  waitNavigator(3);
  ASSERT_TRUE(robots_->sendGoal(3, {0.5, 0.5, 0.}));
  ASSERT_TRUE(waitStatus(3, GoalStatus::Active, 5.));
  robots_->cancelGoal(3);
  ASSERT_TRUE(waitStatus(3, GoalStatus::Preempted, 10.)) << toString(robots_->goalStatus(3).status);
  robots_->cancelGoal(3);  // nothing to cancel: a no-op
  EXPECT_EQ(robots_->goalStatus(3).status, GoalStatus::Preempted);
}

TEST_F(RosRobotInterfaceTest, ANewGoalIsNotOverwrittenByTheOldGoalsResult) {
  giveMap(3);
  waitNavigator(3);
  ASSERT_TRUE(robots_->sendGoal(3, {0.5, 0.5, 0.}));
  ASSERT_TRUE(waitStatus(3, GoalStatus::Active, 5.));
  ASSERT_TRUE(robots_->sendGoal(3, {-0.5, 0.5, 0.}));  // preempts the first on the server
  ASSERT_TRUE(waitStatus(3, GoalStatus::Active, 5.));
  // The server reports PREEMPTED for the first goal; it must not become this robot's status.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(robots_->goalStatus(3).status, GoalStatus::Active);
  EXPECT_DOUBLE_EQ(robots_->currentGoal(3)->x, -0.5);
  robots_->cancelGoal(3);
  ASSERT_TRUE(waitStatus(3, GoalStatus::Preempted, 10.));
}

TEST_F(RosRobotInterfaceTest, GoalsOutsideTheMapOrNonFiniteAreRefused) {
  giveMap(0);
  EXPECT_FALSE(robots_->sendGoal(0, {2.5, 0., 0.}));  // map covers x in [-2, 2]
  EXPECT_TRUE(contains(robots_->lastGoalError(0), "outside")) << robots_->lastGoalError(0);
  EXPECT_FALSE(robots_->sendGoal(0, {NAN, 0., 0.}));
  EXPECT_TRUE(contains(robots_->lastGoalError(0), "not finite"));

  // A robot without any map yet.
  ros::NodeHandle nh;
  tp::RosRobotInterfaceParams p;
  p.robot_namelist = {"robot_9"};
  tp::RosRobotInterface lonely(nh, p);
  EXPECT_FALSE(lonely.sendGoal(0, {0., 0., 0.}));
  EXPECT_TRUE(contains(lonely.lastGoalError(0), "no map")) << lonely.lastGoalError(0);
}

TEST_F(RosRobotInterfaceTest, MissingActionServerReportedWhileOthersWork) {
  giveMap(1);
  giveMap(0);
  waitNavigator(0);
  waitNavigator(3);
  EXPECT_FALSE(robots_->navigatorAvailable(1));
  EXPECT_FALSE(robots_->sendGoal(1, {0., 0., 0.}));
  EXPECT_TRUE(contains(robots_->lastGoalError(1), "/robot_2/move_base"))
      << robots_->lastGoalError(1);
  EXPECT_TRUE(contains(robots_->lastGoalError(1), "not connected"));
  EXPECT_EQ(robots_->goalStatus(1).status, GoalStatus::NoGoal);
  // The others keep working.
  ASSERT_TRUE(robots_->sendGoal(0, {-1., -0.5, 0.}));
  ASSERT_TRUE(waitStatus(0, GoalStatus::Succeeded, 10.));
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ros_robot_interface");
  ros::NodeHandle nh;  // keeps the node up for the whole run
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
