// The anchors' assigner parameter names become the project's keys, one log line each naming it.
#include <gtest/gtest.h>

#include "tmrrt/plugins/anchor_aliases.h"
#include "tmrrt/plugins/param_reader.h"

using tmrrt::plugins::applyAnchorAliases;

namespace {
bool mentions(const std::vector<std::string>& log, const std::string& a, const std::string& b) {
  for (const auto& l : log)
    if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(AnchorAliases, TmrrtNamesBecomeTheTmrrtSection) {
  YAML::Node p = YAML::Load(
      "{time_per_meter: 6, rp_metric_distance: 15, hysteresis_gain: 3, info_multiplier: 4,"
      " global_frame: /map, n_robots: 3, namespace: /robot_, map_topic: /map}");
  const auto log = applyAnchorAliases(p, "/assigner");
  EXPECT_EQ(p["tmrrt"]["t_pm"].as<double>(), 6.);
  EXPECT_EQ(p["tmrrt"]["rp_dist"].as<double>(), 15.);
  EXPECT_EQ(p["tmrrt"]["h_gain"].as<double>(), 3.);
  EXPECT_EQ(p["tmrrt"]["lambda"].as<double>(), 4.);
  EXPECT_EQ(p["world_frame"].as<std::string>(), "/map");
  ASSERT_TRUE(p["robot_namelist"].IsSequence());
  EXPECT_EQ(p["robot_namelist"].size(), 3u);
  EXPECT_EQ(p["robot_namelist"][2].as<std::string>(), "robot_3");
  for (const char* gone : {"time_per_meter", "rp_metric_distance", "hysteresis_gain",
                           "info_multiplier", "global_frame", "n_robots", "namespace", "map_topic"})
    EXPECT_FALSE(p[gone].IsDefined()) << gone;
  EXPECT_EQ(log.size(), 7u);  // n_robots and namespace share one line
  EXPECT_TRUE(mentions(log, "/assigner/time_per_meter", "/assigner/tmrrt/t_pm"));
  EXPECT_TRUE(mentions(log, "/assigner/n_robots", "/assigner/robot_namelist"));
  EXPECT_TRUE(mentions(log, "/assigner/map_topic", "not used"));
}

TEST(AnchorAliases, RrtNamesBecomeTheRrtSectionAndProjectKeysWin) {
  YAML::Node p = YAML::Load(
      "{strategy: rrt, info_multiplier: 5, hysteresis_radius: 2, rrt: {hysteresis_gain: 7},"
      " hysteresis_gain: 1.5, delay_after_assignement: 0.3, rate: 10}");
  const auto log = applyAnchorAliases(p, "/a");
  EXPECT_EQ(p["rrt"]["info_multiplier"].as<double>(), 5.);
  EXPECT_EQ(p["rrt"]["hysteresis_radius"].as<double>(), 2.);
  EXPECT_EQ(p["rrt"]["hysteresis_gain"].as<double>(), 7.);  // the project's key was given
  EXPECT_EQ(p["rrt"]["delay_after_assignment"].as<double>(), 0.3);
  EXPECT_EQ(p["cycle_rate"].as<double>(), 10.);
  EXPECT_TRUE(mentions(log, "/a/hysteresis_gain", "ignored"));
}

TEST(AnchorAliases, BadRobotCountNamesTheParameter) {
  YAML::Node p = YAML::Load("{n_robots: 0}");
  try {
    applyAnchorAliases(p, "/a");
    FAIL() << "n_robots 0 accepted";
  } catch (const tmrrt::plugins::ParamError& e) {
    EXPECT_EQ(e.name(), "/a/n_robots");
  }
}
