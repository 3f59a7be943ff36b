// Parameters of a private namespace on a live master (ros_params.test): the XmlRpc tree becomes
// the YAML a config file would give, and unknown names are listed.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/ros_robot_interface.h"

namespace tp = tmrrt::plugins;

TEST(RosParams, PrivateNamespaceAsYaml) {
  ros::NodeHandle pnh("~");
  const YAML::Node ns = tp::readNamespace(pnh);
  ASSERT_TRUE(ns.IsMap());
  EXPECT_EQ(ns["strategy"].as<std::string>(), "tmrrt");
  EXPECT_EQ(ns["info_radius"].as<double>(), 1.0);
  EXPECT_EQ(ns["tmrrt"]["rp_dist"].as<double>(), 15.5);
  EXPECT_EQ(ns["tmrrt"]["h_gain"].as<double>(), 3.0);
  ASSERT_TRUE(ns["robot_namelist"].IsSequence());
  EXPECT_EQ(ns["robot_namelist"].size(), 3u);

  // The text a YAML loader of the cores would be handed parses back to the same values.
  const YAML::Node again = YAML::Load(YAML::Dump(ns));
  EXPECT_EQ(again["tmrrt"]["rp_dist"].as<double>(), 15.5);

  tp::ParamReader reader(ns, pnh.getNamespace());
  const auto p = tp::RosRobotInterfaceParams::read(reader);
  EXPECT_EQ(p.robot_namelist, (std::vector<std::string>{"robot_1", "robot_2", "robot_3"}));
  EXPECT_EQ(p.robot_base_frame, "{robot}/base_footprint");
  const YAML::Node rest = reader.remaining();
  EXPECT_FALSE(rest["robot_namelist"].IsDefined());
  EXPECT_TRUE(rest["tmrrt"].IsMap());
}

TEST(RosParams, EmptyNamespaceIsAnEmptyMap) {
  ros::NodeHandle nh("/nothing_here");
  const YAML::Node ns = tp::readNamespace(nh);
  EXPECT_TRUE(ns.IsMap());
  EXPECT_EQ(ns.size(), 0u);
  EXPECT_TRUE(tp::paramNamesIn(nh).empty());
}

TEST(RosParams, PlainValueNamespaceIsRefusedWithItsName) {
  ros::NodeHandle nh("~/info_radius");
  try {
    tp::readNamespace(nh);
    FAIL();
  } catch (const tp::ParamError& e) {
    EXPECT_EQ(e.name(), ros::this_node::getName() + "/info_radius");
  }
}

TEST(RosParams, UnknownParametersAreListed) {
  ros::NodeHandle pnh("~");
  const auto names = tp::paramNamesIn(pnh);
  EXPECT_NE(std::find(names.begin(), names.end(), "tmrrt/rp_dist"), names.end());
  auto known = tp::RosRobotInterfaceParams::keys();
  for (const char* k : {"strategy", "info_radius", "tmrrt"}) known.push_back(k);
  const auto unknown = tp::warnUnknownParams(pnh, known);
  EXPECT_EQ(unknown, (std::vector<std::string>{"info_raduis", "tmrr/rp_dist"}));
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_ros_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
