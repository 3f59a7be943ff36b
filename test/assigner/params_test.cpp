#include <gtest/gtest.h>

#include <string>

#include "tmrrt/assigner/params.h"
#include "tmrrt/assigner/strategy_registry.h"

namespace tmrrt::assigner {
namespace {

/// The key named by the ParamError thrown for `yaml` ("<none>" when nothing is thrown).
std::string refusedKey(const std::string& yaml) {
  try {
    paramsFromYamlString(yaml, "test.yaml");
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
    if (!e.key().empty()) {
      EXPECT_NE(std::string(e.what()).find(e.key()), std::string::npos) << e.what();
    }
    return e.key();
  }
  return "<none>";
}

TEST(Params, DefaultsAreValidAndThePapers) {
  ExplorationParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.strategy, "tmrrt");
  EXPECT_DOUBLE_EQ(p.tmrrt.rp_dist, 18.0);
  EXPECT_DOUBLE_EQ(p.tmrrt.t_pm, 8.0);
  EXPECT_DOUBLE_EQ(p.tmrrt.h_gain, 3.0);
  EXPECT_DOUBLE_EQ(p.tmrrt.z, 10.0);
  EXPECT_DOUBLE_EQ(p.tmrrt.durationMinDistance(), p.tmrrt.h_rad);
  EXPECT_DOUBLE_EQ(p.filter.bandwidth, 0.3);
  EXPECT_DOUBLE_EQ(p.rrt.delay_after_assignment, 0.5);
  EXPECT_DOUBLE_EQ(p.greedy.progress_timeout, 30.0);
  EXPECT_EQ(p.cost_mode, CostMode::Euclidean);
  EXPECT_EQ(p.tmrrt.memory,
            TmrrtMemory::Fallback);  // the paper's (never forgets): tmrrt.memory paper
  EXPECT_EQ(paramsFromYamlString("tmrrt:\n  memory: paper\n").tmrrt.memory, TmrrtMemory::Paper);
}

TEST(Params, LoadsTheShippedConfigs) {
  const ExplorationParams sim = loadParams(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  EXPECT_DOUBLE_EQ(sim.tmrrt.rp_dist, 18.0);
  EXPECT_DOUBLE_EQ(sim.tmrrt.t_pm, 8.0);
  EXPECT_DOUBLE_EQ(sim.tmrrt.h_gain, 3.0);
  const ExplorationParams real = loadParams(std::string(TMRRT_SOURCE_DIR) + "/config/real.yaml");
  EXPECT_DOUBLE_EQ(real.tmrrt.rp_dist, 25.0);
  EXPECT_DOUBLE_EQ(real.tmrrt.t_pm, 6.0);
  EXPECT_DOUBLE_EQ(real.tmrrt.h_gain, 5.0);
}

TEST(Params, ReadsNestedAndTopLevelKeys) {
  const ExplorationParams p = paramsFromYamlString(
      "strategy: rrt\ncost_mode: path\ntmrrt:\n  rp_dist: 12.5\n  duration_min_distance: 1.0\n"
      "filter:\n  kernel: gaussian\nutility:\n  discount: multiply\n");
  EXPECT_EQ(p.strategy, "rrt");
  EXPECT_EQ(p.cost_mode, CostMode::Path);
  EXPECT_DOUBLE_EQ(p.tmrrt.rp_dist, 12.5);
  ASSERT_TRUE(p.tmrrt.duration_min_distance.has_value());
  EXPECT_DOUBLE_EQ(p.tmrrt.durationMinDistance(), 1.0);
  EXPECT_EQ(p.filter.kernel, MeanShiftKernel::Gaussian);
  EXPECT_EQ(p.utility.discount, UtilityDiscount::Multiply);
  EXPECT_DOUBLE_EQ(p.tmrrt.t_pm, 8.0);  // untouched default
}

TEST(Params, EmptyDocumentGivesDefaults) {
  EXPECT_DOUBLE_EQ(paramsFromYamlString("").tmrrt.rp_dist, 18.0);
}

TEST(Params, RefusesUnknownKeys) {
  EXPECT_EQ(refusedKey("rp_dist: 3\n"), "rp_dist");  // lives under tmrrt:
  EXPECT_EQ(refusedKey("tmrrt:\n  rp_distance: 3\n"), "tmrrt.rp_distance");
  EXPECT_EQ(refusedKey("tmrrt:\n  rd_metric: 15\n"), "tmrrt.rd_metric");  // the launch-file bug
  EXPECT_EQ(refusedKey("planner:\n  x: 1\n"), "planner");
}

TEST(Params, RefusesOutOfRangeValues) {
  EXPECT_EQ(refusedKey("tmrrt:\n  rp_dist: -1\n"), "tmrrt.rp_dist");
  EXPECT_EQ(refusedKey("tmrrt:\n  rp_dist: 0\n"), "tmrrt.rp_dist");
  EXPECT_EQ(refusedKey("tmrrt:\n  h_gain: 0.5\n"), "tmrrt.h_gain");
  EXPECT_EQ(refusedKey("tmrrt:\n  t_pm: .nan\n"), "tmrrt.t_pm");
  EXPECT_EQ(refusedKey("tmrrt:\n  z: .inf\n"), "tmrrt.z");
  EXPECT_EQ(refusedKey("tmrrt:\n  duration_min_distance: 11\n"), "tmrrt.duration_min_distance");
  EXPECT_EQ(refusedKey("filter:\n  bandwidth: 0\n"), "filter.bandwidth");
  EXPECT_EQ(refusedKey("cycle_rate: 0\n"), "cycle_rate");
  EXPECT_EQ(refusedKey("invalid_distance: -0.1\n"), "invalid_distance");
  EXPECT_EQ(refusedKey("greedy:\n  progress_timeout: 0\n"), "greedy.progress_timeout");
  EXPECT_EQ(refusedKey("strategy: frontier\n"), "strategy");
}

TEST(Params, RefusesWrongTypes) {
  EXPECT_EQ(refusedKey("tmrrt:\n  t_pm: fast\n"), "tmrrt.t_pm");
  EXPECT_EQ(refusedKey("tmrrt:\n  t_pm: [1, 2]\n"), "tmrrt.t_pm");
  EXPECT_EQ(refusedKey("tmrrt: 3\n"), "tmrrt");
  EXPECT_EQ(refusedKey("cost_mode: straight\n"), "cost_mode");
  EXPECT_EQ(refusedKey("tmrrt:\n  memory: forever\n"), "tmrrt.memory");
  EXPECT_EQ(refusedKey("tmrrt:\n  memory_fallback: true\n"), "tmrrt.memory_fallback");
  EXPECT_EQ(refusedKey("strategy: {a: 1}\n"), "strategy");
  EXPECT_EQ(refusedKey("[1, 2]\n"), "");
  EXPECT_EQ(refusedKey("tmrrt: {rp_dist: 3\n"), "");  // syntax error
}

TEST(Params, MissingFileNamesTheFile) {
  try {
    loadParams("/nonexistent/params.yaml");
    FAIL() << "no exception";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/params.yaml");
  }
}

TEST(Params, RoundTripsThroughYaml) {
  ExplorationParams p;
  p.strategy = "utility";
  p.tmrrt.rp_dist = 13.25;
  p.tmrrt.duration_min_distance = 0.75;
  p.utility.initial_utility = UtilityInit::InfoGain;
  p.filter.kernel = MeanShiftKernel::Gaussian;
  p.cost_mode = CostMode::Path;
  p.greedy.gain_scale = 0.1 + 0.2;  // not exactly representable in short decimal
  const ExplorationParams q = paramsFromYamlString(toYamlString(p));
  EXPECT_EQ(toYamlString(q), toYamlString(p));
  EXPECT_EQ(q.strategy, "utility");
  EXPECT_EQ(q.greedy.gain_scale, p.greedy.gain_scale);
  EXPECT_EQ(*q.tmrrt.duration_min_distance, 0.75);
  const ExplorationParams d = paramsFromYamlString(toYamlString(ExplorationParams{}));
  EXPECT_FALSE(d.tmrrt.duration_min_distance.has_value());
}

TEST(Registry, MakesEveryStrategyAndRefusesUnknownNames) {
  for (const auto& name : strategyNames()) {
    ExplorationParams p;
    p.strategy = name;
    auto s = makeStrategy(p);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->name(), name);
  }
  try {
    makeStrategy("nearest");
    FAIL() << "no exception";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "strategy");
  }
}

}  // namespace
}  // namespace tmrrt::assigner
