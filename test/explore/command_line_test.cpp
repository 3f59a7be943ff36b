// tmrrt_explore's configuration: the file, then the command line's overrides, which win; errors
// name the flag or the file they come from.
#include "tmrrt/explore/command_line.h"

#include <string>

#include <gtest/gtest.h>

namespace tmrrt::explore {
namespace {

/// The error message of resolving `yaml` with `overrides` ("" when it is accepted).
std::string errorOf(const std::string& yaml, const std::vector<ConfigOverride>& overrides,
                    assigner::PipelineConfig* out = nullptr) {
  assigner::PipelineConfig config;
  sim::SimConfig sim;
  try {
    resolveConfig(yaml, "cfg.yaml", overrides, config, sim);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (out) *out = config;
  return "";
}

ConfigOverride set(const std::string& assignment) {
  return {"--set", assignment, assignment};
}

TEST(ResolveConfig, DuplicateKeysAreRefusedWithBothLines) {
  // rp_dist given twice (18, then -3): the first was read, and --set changed only that one, so
  // the -3 still failed.
  const std::string yaml = "tmrrt:\n  rp_dist: 18\n  rp_dist: -3\n";
  const std::string error = errorOf(yaml, {set("tmrrt.rp_dist=13")});
  EXPECT_NE(error.find("cfg.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("tmrrt.rp_dist"), std::string::npos) << error;
  EXPECT_NE(error.find("line 2 and on line 3"), std::string::npos) << error;
  EXPECT_NE(errorOf("sim:\n  step: 0.05\n  step: 0.1\n", {}).find("sim.step"), std::string::npos);
}

TEST(ResolveConfig, SetIsAppliedAfterTheFileAndWins) {
  assigner::PipelineConfig c;
  ASSERT_EQ(errorOf("tmrrt:\n  rp_dist: 18\n", {set("tmrrt.rp_dist=13")}, &c), "");
  EXPECT_DOUBLE_EQ(c.exploration.tmrrt.rp_dist, 13.);
  // A bad value in the file that --set replaces is not an error.
  ASSERT_EQ(errorOf("tmrrt:\n  rp_dist: -3\n", {set("tmrrt.rp_dist=13")}, &c), "");
  EXPECT_DOUBLE_EQ(c.exploration.tmrrt.rp_dist, 13.);
  ASSERT_EQ(errorOf("strategy: tmrrt\n", {{"--strategy", "greedy", "strategy=greedy"}}, &c), "");
  EXPECT_EQ(c.exploration.strategy, "greedy");
}

TEST(ResolveConfig, ErrorsNameTheFlagOrTheFile) {
  // Was "cfg.yaml: parameter 'tmrrt.rp_dist': ..." for a value the file never had.
  std::string error = errorOf("tmrrt:\n  rp_dist: 18\n", {set("tmrrt.rp_dist=-3")});
  EXPECT_EQ(error.rfind("--set tmrrt.rp_dist=-3: ", 0), 0u) << error;
  EXPECT_EQ(error.find("cfg.yaml"), std::string::npos) << error;
  error = errorOf("", {{"--strategy", "bogus", "strategy=bogus"}});
  EXPECT_EQ(error.rfind("--strategy bogus: ", 0), 0u) << error;
  error = errorOf("", {set("tmrrt.no_such_key=1")});
  EXPECT_EQ(error.rfind("--set tmrrt.no_such_key=1: ", 0), 0u) << error;
  error = errorOf("", {set("rp_dist")});
  EXPECT_EQ(error.rfind("--set rp_dist: ", 0), 0u) << error;
  error = errorOf("", {set("tmrrt.rp_dist=[")});
  EXPECT_EQ(error.rfind("--set tmrrt.rp_dist=[: ", 0), 0u) << error;
  error = errorOf("", {set("sim.lidar.range_max=-1")});
  EXPECT_EQ(error.rfind("--set sim.lidar.range_max=-1: ", 0), 0u) << error;
  // An error of the file, with an unrelated override, names the file.
  error = errorOf("tmrrt:\n  lambda: -1\n", {set("tmrrt.rp_dist=13")});
  EXPECT_EQ(error.rfind("cfg.yaml: ", 0), 0u) << error;
}

TEST(ExploreCommandLine, NumbersAreCheckedAndOverridesKeepTheirOrder) {
  ExploreOptions o;
  cli::ArgParser args("tmrrt_explore", "");
  declareExploreOptions(args, o);
  const char* argv[] = {"tmrrt_explore", "--map",   "map_a",      "--out",    "/tmp/x",
                        "--set",         "a=1",     "--strategy", "greedy",   "--set",
                        "b=2",           "--poses", "estimate",   "--robots", "2"};
  ASSERT_TRUE(args.parse(15, argv));
  const auto overrides = configOverrides(o);
  ASSERT_EQ(overrides.size(), 4u);
  EXPECT_EQ(overrides[0].assignment, "strategy=greedy");
  EXPECT_EQ(overrides[1].assignment, "a=1");
  EXPECT_EQ(overrides[2].assignment, "b=2");
  EXPECT_EQ(overrides[3].assignment, "pipeline.poses=estimate");
  ExploreOptions bad;
  cli::ArgParser again("tmrrt_explore", "");
  declareExploreOptions(again, bad);
  const char* robots[] = {"tmrrt_explore", "--map", "m", "--out", "o", "--robots", "abc"};
  EXPECT_THROW(again.parse(7, robots), cli::UsageError);
}

}  // namespace
}  // namespace tmrrt::explore
