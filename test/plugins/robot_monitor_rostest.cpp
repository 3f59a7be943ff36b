// The RobotMonitor nodelet loads into a manager from the exported plugin description and publishes
// one goal/pose marker set per robot (robot_monitor.test).
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

TEST(RobotMonitor, LoadsAndPublishesMarkersForEveryRobot) {
  ros::NodeHandle nh;
  visualization_msgs::MarkerArray last;
  std::atomic<int> received{0};
  auto sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/exploration_markers", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        last = *m;
        ++received;
      });
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (received < 2 && std::chrono::steady_clock::now() < end) {
    ros::spinOnce();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(received, 2) << "no markers from the RobotMonitor nodelet";
  // Per robot: goal ARROW + TEXT (DELETE: no goal) and one POINTS marker.
  ASSERT_EQ(last.markers.size(), 6u);
  EXPECT_EQ(last.markers[0].header.frame_id, "robot_1/map");
  EXPECT_EQ(last.markers[0].action, visualization_msgs::Marker::DELETE);
  EXPECT_EQ(last.markers[2].ns, "robots");
  EXPECT_EQ(last.markers[5].header.frame_id, "robot_2/map");
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_monitor");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
