// Every pipeline nodelet loads into one manager from the exported plugin description (no fatal
// error, services up), and the strategy plugins load by name through pluginlib
// (nodelets_load.test).
#include <algorithm>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <pluginlib/class_loader.hpp>

#include "tmrrt/plugins/strategy_loader.h"

namespace {

const std::vector<std::string> kNodelets{
    "tmrrt_exploration/Assigner",       "tmrrt_exploration/MapMerge",
    "tmrrt_exploration/GlobalDetector", "tmrrt_exploration/LocalDetector",
    "tmrrt_exploration/FrontierFilter", "tmrrt_exploration/RobotMonitor"};

}  // namespace

TEST(Nodelets, AreDeclaredThroughThePackageExport) {
  pluginlib::ClassLoader<nodelet::Nodelet> loader("nodelet", "nodelet::Nodelet");
  const auto declared = loader.getDeclaredClasses();
  for (const auto& name : kNodelets)
    EXPECT_NE(std::find(declared.begin(), declared.end(), name), declared.end()) << name;
}

TEST(Nodelets, AllLoadIntoOneManagerWithoutFatalErrors) {
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<std::string> fatal;
  auto sub =
      nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& l) {
        std::lock_guard<std::mutex> lock(m);
        if (l->level >= rosgraph_msgs::Log::FATAL) fatal.push_back(l->name + ": " + l->msg);
      });
  ASSERT_TRUE(ros::service::waitForService("/manager/list", ros::Duration(20.)));
  const std::vector<std::string> expected{"/assigner", "/map_merge", "/global_detector",
                                          "/local_detector_1", "/frontier_filter"};
  nodelet::NodeletList list;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::size_t found = 0;
  while (std::chrono::steady_clock::now() < end) {
    ASSERT_TRUE(ros::service::call("/manager/list", list));
    found = 0;
    for (const auto& e : expected)
      found += std::count(list.response.nodelets.begin(), list.response.nodelets.end(), e);
    if (found == expected.size()) break;
    ros::spinOnce();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(found, expected.size());
  EXPECT_TRUE(ros::service::waitForService("/assigner/start", ros::Duration(5.)));
  EXPECT_TRUE(ros::service::waitForService("/assigner/reset", ros::Duration(5.)));
  for (int k = 0; k < 20; ++k) {  // collect log messages for 2 s
    ros::spinOnce();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::lock_guard<std::mutex> lock(m);
  EXPECT_TRUE(fatal.empty()) << fatal.front();
}

TEST(StrategyPlugins, LoadByName) {
  tmrrt::plugins::StrategyLoader loader;
  for (const std::string name : {"tmrrt", "rrt", "greedy", "utility"}) {
    auto s = loader.create(name);
    ASSERT_TRUE(s) << name;
    EXPECT_EQ(s->name(), name);
  }
  EXPECT_EQ(tmrrt::plugins::StrategyLoader::lookupName("other_pkg/mine"), "other_pkg/mine");
}

TEST(StrategyPlugins, UnknownNameIsRefusedWithTheParameterAndTheDeclaredNames) {
  tmrrt::plugins::StrategyLoader loader;
  try {
    loader.create("tmrr", "/assigner/strategy");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/assigner/strategy"), std::string::npos) << what;
    EXPECT_NE(what.find("tmrrt_exploration/greedy"), std::string::npos) << what;
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_nodelets_load");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
