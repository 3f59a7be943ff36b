// tmrrt_sim_node as a stand-in for move_base + SLAM, seen by a client of move_base: the two
// make_plan services, goals in the global frame `map` and in a frame tf does not know, the
// costmap in costmap_2d's values, the merged map on /map_merge/map and the tf map -> robot maps,
// rrt_exploration's five clicked points (the world's corners, then robot_1's start).
#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/PointStamped.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace {

using Client = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

geometry_msgs::PoseStamped inMap(const geometry_msgs::TransformStamped& t) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "map";
  p.pose.position.x = t.transform.translation.x;
  p.pose.position.y = t.transform.translation.y;
  p.pose.orientation.w = 1.;
  return p;
}

class SimServices : public ::testing::Test {
 protected:
  void SetUp() override {
    listener_ = std::make_unique<tf2_ros::TransformListener>(tf_);
    costmap_sub_ =
        nh_.subscribe<nav_msgs::OccupancyGrid>("/robot_1/move_base_node/global_costmap/costmap", 1,
                                               [this](const nav_msgs::OccupancyGrid::ConstPtr& g) {
                                                 std::lock_guard<std::mutex> lock(m_);
                                                 costmap_ = g;
                                               });
    map_sub_ = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "/map_merge/map", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& g) {
          std::lock_guard<std::mutex> lock(m_);
          merged_ = g;
        });
    clicked_sub_ = nh_.subscribe<geometry_msgs::PointStamped>(
        "/clicked_point", 10, [this](const geometry_msgs::PointStamped::ConstPtr& p) {
          std::lock_guard<std::mutex> lock(m_);
          clicked_.push_back(*p);
        });
  }
  /// robot's base_link in `map`, waiting up to 30 s wall.
  geometry_msgs::TransformStamped where(const std::string& robot) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < end) {
      try {
        return tf_.lookupTransform("map", robot + "/base_link", ros::Time(0));
      } catch (const tf2::TransformException&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    ADD_FAILURE() << "no tf map -> " << robot << "/base_link";
    return {};
  }

  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  ros::Subscriber costmap_sub_, map_sub_, clicked_sub_;
  std::vector<geometry_msgs::PointStamped> clicked_;
  std::mutex m_;
  nav_msgs::OccupancyGrid::ConstPtr costmap_, merged_;
};

TEST_F(SimServices, MoveBaseStandIn) {
  for (const char* s :
       {"/robot_1/move_base_node/NavfnROS/make_plan", "/robot_1/move_base/make_plan"})
    ASSERT_TRUE(ros::service::waitForService(s, ros::Duration(30.))) << s;
  const auto r1 = where("robot_1"), r2 = where("robot_2");

  // A plan from robot_2's pose to robot_1's, both in `map`: in robot_1/map, ending at the goal.
  nav_msgs::GetPlan plan;
  plan.request.start = inMap(r2);
  plan.request.goal = inMap(r1);
  ASSERT_TRUE(ros::service::call("/robot_1/move_base_node/NavfnROS/make_plan", plan));
  ASSERT_GE(plan.response.plan.poses.size(), 2u);
  EXPECT_EQ(plan.response.plan.header.frame_id, "robot_1/map");
  // The goal in robot_1's own frame is its base_link's pose there.
  const auto own = tf_.lookupTransform("robot_1/map", "robot_1/base_link", ros::Time(0));
  const auto& last = plan.response.plan.poses.back().pose.position;
  EXPECT_NEAR(last.x, own.transform.translation.x, 0.05);
  EXPECT_NEAR(last.y, own.transform.translation.y, 0.05);
  // move_base's own service, start empty (the robot's pose): the same answer's end.
  nav_msgs::GetPlan own_start;
  own_start.request.goal = inMap(r2);
  own_start.request.tolerance = 1.0f;  // robot_2 stands on its goal: a cell next to it
  ASSERT_TRUE(ros::service::call("/robot_1/move_base/make_plan", own_start));
  EXPECT_GE(own_start.response.plan.poses.size(), 2u);

  // Goals: in `map` (here the robot's own pose: the anchors' first goal) it succeeds; in a frame
  // tf does not know it is aborted with the frame named.
  Client client("/robot_1/move_base", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.)));
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose = inMap(r1);
  goal.target_pose.header.frame_id = "/map";  // tf1 style, as rrt_exploration's launch files
  EXPECT_EQ(client.sendGoalAndWait(goal, ros::Duration(60.)).state_,
            actionlib::SimpleClientGoalState::SUCCEEDED);
  goal.target_pose.header.frame_id = "nowhere";
  const auto state = client.sendGoalAndWait(goal, ros::Duration(60.));
  EXPECT_EQ(state.state_, actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_NE(state.getText().find("nowhere"), std::string::npos) << state.getText();

  // The costmap in costmap_2d's values, and the merged map in `map`.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < end) {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (costmap_ && merged_ && clicked_.size() >= 5) break;  // the points come 1 s after
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::lock_guard<std::mutex> lock(m_);
  ASSERT_TRUE(costmap_ && merged_);
  int unknown = 0, free = 0, inflation = 0, inscribed = 0, lethal = 0, other = 0;
  for (const auto v : costmap_->data) {
    unknown += v == -1;
    free += v == 0;
    inflation += v >= 1 && v <= 98;
    inscribed += v == 99;
    lethal += v == 100;
    other += v < -1 || v > 100;
  }
  std::cout << "costmap: unknown " << unknown << ", free " << free << ", inflation " << inflation
            << ", inscribed " << inscribed << ", lethal " << lethal << "\n";
  EXPECT_GT(unknown, 0);
  EXPECT_GT(free, 0);
  EXPECT_GT(inflation, 0);
  EXPECT_GT(inscribed, 0);
  EXPECT_GT(lethal, 0);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(merged_->header.frame_id, "map");
  EXPECT_GT(merged_->data.size(), 0u);
  ASSERT_GE(clicked_.size(), 5u);
  double x = 0., y = 0.;
  ASSERT_TRUE(ros::param::get("/robot_1/map_merge/init_pose_x", x));
  ASSERT_TRUE(ros::param::get("/robot_1/map_merge/init_pose_y", y));
  EXPECT_EQ(clicked_[4].header.frame_id, "map");
  EXPECT_NEAR(clicked_[4].point.x, x, 1e-6);
  EXPECT_NEAR(clicked_[4].point.y, y, 1e-6);
  // The first and the third are opposite corners around the start.
  EXPECT_LT(std::min(clicked_[0].point.x, clicked_[2].point.x), x);
  EXPECT_GT(std::max(clicked_[0].point.x, clicked_[2].point.x), x);
  EXPECT_LT(std::min(clicked_[0].point.y, clicked_[2].point.y), y);
  EXPECT_GT(std::max(clicked_[0].point.y, clicked_[2].point.y), y);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_services");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
