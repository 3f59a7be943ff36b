#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_worlds.h"
#include "tmrrt/sim/config.h"
#include "tmrrt/sim/simulation.h"

using namespace tmrrt::sim;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    parseConfig(YAML::Load(yaml));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SimConfig, DefaultsAreValidAndParsed) {
  const SimConfig c =
      parseConfig(YAML::Load("starts: [[1, 2, 0.5]]\nlidar: {range_max: 3.0}\nseed: 7\n"));
  ASSERT_EQ(c.starts.size(), 1u);
  EXPECT_DOUBLE_EQ(c.starts[0].y, 2.);
  EXPECT_DOUBLE_EQ(c.lidar.range_max, 3.);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_DOUBLE_EQ(c.robot.max_linear, 0.26);
  EXPECT_EQ(c.lidar.beams, 360);
}

TEST(SimConfig, BadValuesNameTheParameter) {
  EXPECT_NE(errorOf("lidar: {range_max: -1}").find("lidar.range_max"), std::string::npos);
  EXPECT_NE(errorOf("robot: {radius: abc}").find("robot.radius"), std::string::npos);
  EXPECT_NE(errorOf("navigator: {plan_downsample: 0}").find("navigator.plan_downsample"),
            std::string::npos);
  EXPECT_NE(errorOf("step: 0").find("'step'"), std::string::npos);
  EXPECT_NE(errorOf("starts: [[1, 2]]").find("starts[0]"), std::string::npos);
  EXPECT_NE(errorOf("mapping: {free_threshold: 0.5}").find("mapping.free_threshold"),
            std::string::npos);
  EXPECT_NE(errorOf("navigator: {recovery_behaviors: 3}").find("navigator.recovery_behaviors"),
            std::string::npos);
  EXPECT_NE(errorOf("navigator: {recovery_behaviors: -1}").find("navigator.recovery_behaviors"),
            std::string::npos);
  EXPECT_NE(errorOf("observable_opening: -0.1").find("observable_opening"), std::string::npos);
  EXPECT_NE(errorOf("observable_robust_views: 2").find("observable_robust_views"),
            std::string::npos);
}

TEST(SimConfig, UnknownKeysAreRefused) {
  EXPECT_NE(errorOf("lidar: {rnage_max: 3}").find("lidar.rnage_max"), std::string::npos);
  EXPECT_NE(errorOf("speed: 3").find("'speed'"), std::string::npos);
}

TEST(SimConfig, LoadFileNamesFile) {
  const std::string path = std::string(TMRRT_BINARY_DIR) + "/sim_config_test.yaml";
  std::ofstream(path) << "robot: {max_linear: 0}\n";
  try {
    loadConfig(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("robot.max_linear"), std::string::npos);
  }
}

TEST(SimConfig, StartInWallIsRefused) {
  auto world = test::Builder(60, 60).room(10, 10, 50, 50).world();
  SimConfig c;
  c.starts = {{1.5, 1.5, 0.}, {0.52, 1.5, 0.}};  // second one touches the wall at x = 0.5 m
  try {
    Simulation sim(world, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("starts[1]"), std::string::npos) << e.what();
  }
}
