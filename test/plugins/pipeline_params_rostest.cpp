// The pipeline's parameters as a standalone node sees them (pipeline_params.test): an
// out-of-range value is refused with its ROS name and a non-zero exit; an unknown parameter is
// warned about by name and the node keeps running; the anchors' names are read as the project's
// keys; /explore_start starts a node without autostart; the same through readPipelineConfig
// directly.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/pipeline_params.h"

namespace {

const std::string kNode = std::string(TMRRT_NODE_DIR) + "/tmrrt_assigner_node";

/// Runs `cmd` with stderr merged; returns (exit status, output).
std::pair<int, std::string> run(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, ""};
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST(PipelineParams, OutOfRangeValueStopsTheNodeNamingTheParameter) {
  ros::param::set("/bad_assigner/robot_namelist", "robot_1");
  ros::param::set("/bad_assigner/tmrrt/rp_dist", -1.0);
  const auto [code, out] = run("timeout 20 " + kNode + " __name:=bad_assigner");
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("/bad_assigner/tmrrt/rp_dist"), std::string::npos) << out;
}

TEST(PipelineParams, BadStrategyStopsTheNodeNamingTheParameter) {
  ros::param::set("/bad_strategy/robot_namelist", "robot_1");
  ros::param::set("/bad_strategy/strategy", "tmrr");
  const auto [code, out] = run("timeout 20 " + kNode + " __name:=bad_strategy");
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("/bad_strategy/strategy"), std::string::npos) << out;
}

TEST(PipelineParams, UnknownParameterIsWarnedAboutAndTheNodeRuns) {
  ros::param::set("/warn_assigner/robot_namelist", "robot_1");
  ros::param::set("/warn_assigner/autostart", false);
  ros::param::set("/warn_assigner/tmrrt/no_such_key", 1.0);
  ros::param::set("/warn_assigner/no_such_top_level", "x");
  const auto [code, out] = run("timeout 4 " + kNode + " __name:=warn_assigner");
  EXPECT_EQ(code, 124) << "the node should still run when timeout ends it\n" << out;
  EXPECT_NE(out.find("/warn_assigner/tmrrt/no_such_key"), std::string::npos) << out;
  EXPECT_NE(out.find("/warn_assigner/no_such_top_level"), std::string::npos) << out;
}

TEST(PipelineParams, AnchorNamesAreReadAsTheProjectsKeysWithOneLineEach) {
  ros::param::set("/alias_assigner/n_robots", 2);
  ros::param::set("/alias_assigner/autostart", false);
  ros::param::set("/alias_assigner/time_per_meter", 6.0);
  ros::param::set("/alias_assigner/rp_metric_distance", -1.0);  // refused under its project key
  const auto [code, out] = run("timeout 20 " + kNode + " __name:=alias_assigner");
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("'/alias_assigner/time_per_meter' read as '/alias_assigner/tmrrt/t_pm'"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("/alias_assigner/robot_namelist' = robot_1,robot_2"), std::string::npos)
      << out;
  EXPECT_NE(out.find("/alias_assigner/tmrrt/rp_dist"), std::string::npos) << out;
  EXPECT_EQ(out.find("unknown parameter"), std::string::npos) << out;
}

TEST(PipelineParams, ExploreStartTopicStartsWithoutAutostart) {
  ros::param::set("/start_assigner/robot_namelist", "robot_1");
  ros::param::set("/start_assigner/autostart", false);
  const std::string publish =
      "(sleep 4; rostopic pub -1 /explore_start std_msgs/Bool 'data: true' >/dev/null) & ";
  // Line-buffered stdout: the INFO lines must reach the pipe before timeout ends the node.
  const auto [code, out] =
      run(publish + "stdbuf -oL timeout 12 " + kNode + " __name:=start_assigner");
  EXPECT_EQ(code, 124) << out;
  EXPECT_NE(out.find("exploration started with 1 robots"), std::string::npos) << out;
  EXPECT_NE(out.find("/explore_start: exploring"), std::string::npos) << out;
}

TEST(PipelineParams, RosparamTreeReadsLikeTheYamlConfig) {
  ros::param::set("/direct/tmrrt/rp_dist", 13.0);
  ros::param::set("/direct/pipeline/merge_rate", 2);
  ros::param::set("/direct/merge/cleanup/iterations", 2);
  ros::param::set("/direct/strategy", "greedy");
  ros::param::set("/direct/filter/bogus", 3);
  const auto rc = tmrrt::plugins::readPipelineConfig(
      tmrrt::plugins::readNamespace(ros::NodeHandle("/direct")), "/direct");
  EXPECT_DOUBLE_EQ(rc.config.exploration.tmrrt.rp_dist, 13.0);
  EXPECT_DOUBLE_EQ(rc.config.pipeline.merge_rate, 2.0);
  EXPECT_EQ(rc.config.merge.cleanup.iterations, 2);
  EXPECT_EQ(rc.strategy, "greedy");
  EXPECT_EQ(rc.config.exploration.strategy, "greedy");
  ASSERT_EQ(rc.unknown.size(), 1u);
  EXPECT_EQ(rc.unknown[0], "/direct/filter/bogus");
  // Defaults are those of the YAML loader, but for pose estimation in the background.
  EXPECT_DOUBLE_EQ(rc.config.exploration.tmrrt.t_pm, tmrrt::assigner::TmrrtParams{}.t_pm);
  EXPECT_TRUE(rc.config.merge.estimation.background);
  EXPECT_FALSE(tmrrt::octomap_merge::EstimationParams{}.background);
  ros::param::set("/direct/merge/estimation/background", false);
  ros::param::set("/direct/merge/estimation/period_s", 5.0);
  const auto off = tmrrt::plugins::readPipelineConfig(
      tmrrt::plugins::readNamespace(ros::NodeHandle("/direct")), "/direct");
  EXPECT_FALSE(off.config.merge.estimation.background);
  EXPECT_DOUBLE_EQ(off.config.merge.estimation.period_s, 5.0);
  ros::param::del("/direct/merge/estimation/background");
  const auto on = tmrrt::plugins::readPipelineConfig(
      tmrrt::plugins::readNamespace(ros::NodeHandle("/direct")), "/direct");
  EXPECT_TRUE(on.config.merge.estimation.background);  // merge/estimation given, background not
  ros::param::set("/direct/pipeline/merge_rate", 0.0);
  try {
    tmrrt::plugins::readPipelineConfig(tmrrt::plugins::readNamespace(ros::NodeHandle("/direct")),
                                       "/direct");
    FAIL() << "merge_rate 0 accepted";
  } catch (const tmrrt::plugins::ParamError& e) {
    EXPECT_EQ(e.name(), "/direct/pipeline/merge_rate") << e.what();
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_pipeline_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
