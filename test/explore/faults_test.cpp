// One test per fault kind on map_a (issue "Faults, bad input and scale"): the pipeline notices the
// fault, frees the robot's goal, keeps its map data, takes the robot back when it returns, and the
// other robots finish the exploration - no crash, no hang, no lost merged map.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

EpisodeResult run(const std::string& faults) { return runEpisode(mapASpec(1, faults)); }

/// Time [s] of the first event containing `text`; -1 if none.
double eventTime(const EpisodeResult& r, const std::string& text) {
  for (const std::string& e : r.log)
    if (e.find(text) != std::string::npos) return std::stod(e.substr(2));
  return -1.;
}

/// The exploration ended by itself (done, not the time cap) with the fleet's map nearly complete.
void expectFinished(const EpisodeResult& r) {
  EXPECT_GT(r.done_s, 0.) << "the system never declared itself done";
  EXPECT_FALSE(r.stuck);
  EXPECT_GE(r.metrics.coverage, 0.97);
}

TEST(Faults, DroppedRobotIsNoticedAndTheOthersFinish) {
  const EpisodeResult r = run("drop:2@40");
  const double lost = eventTime(r, "robot_2 lost");
  ASSERT_GE(lost, 40.) << "robot_2's drop was not noticed";
  EXPECT_LE(lost, 40. + 5.5);  // pipeline.robot_timeout 5 s (navigator down: at once)
  EXPECT_LT(eventTime(r, "back"), 0.);  // a dropped robot never returns
  expectFinished(r);
  // Robot 2 stopped at 40 s: the others covered the rest.
  EXPECT_GT(r.metrics.distance[0] + r.metrics.distance[2], r.metrics.distance[1]);
}

TEST(Faults, MutedRobotIsLostAndTakenBack) {
  const EpisodeResult r = run("mute:1@30-60");
  const double lost = eventTime(r, "robot_1 lost");
  ASSERT_GE(lost, 30.);
  EXPECT_LE(lost, 30. + 5.5);  // stale pose for pipeline.robot_timeout
  const double back = eventTime(r, "back");
  EXPECT_GE(back, 60.);
  EXPECT_LE(back, 61.);
  expectFinished(r);
}

TEST(Faults, AbortWindowBlacklistsAndGoesOn) {
  const EpisodeResult r = run("abort:3@20-50");
  EXPECT_GT(r.aborted, 3u);  // every goal of robot 3 in the window
  expectFinished(r);
}

TEST(Faults, InvalidFrontiersAreForgottenAfterTheirTtl) {
  EpisodeSpec spec = mapASpec(1, "abort:3@20-50");
  const EpisodeResult kept = runEpisode(spec);
  spec.config.pipeline.invalid_ttl = 30.;
  const EpisodeResult forgotten = runEpisode(spec);
  EXPECT_GT(kept.aborted, 3u);
  EXPECT_GE(kept.invalid_left, 3u);  // the paper's list only grows
  EXPECT_GT(forgotten.done_s, 0.);
  // Every abort of the window is at least 30 s old when the system declares itself done.
  EXPECT_LT(forgotten.invalid_left, kept.invalid_left);
  expectFinished(forgotten);
}

TEST(Faults, InvalidTtlIsValidatedWithItsKey) {
  for (const char* bad : {"-1", ".nan", ".inf"}) {
    try {
      assigner::pipelineConfigFromYamlString(std::string("pipeline:\n  invalid_ttl: ") + bad + "\n", "t.yaml");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const assigner::ParamError& e) {
      EXPECT_EQ(e.key(), "pipeline.invalid_ttl");
    }
  }
  EXPECT_EQ(assigner::pipelineConfigFromYamlString("pipeline:\n  invalid_ttl: 60\n").pipeline.invalid_ttl, 60.);
}

TEST(Faults, SlowRobotStillFinishes) {
  const EpisodeResult r = run("slow:1x0.5");
  expectFinished(r);
}

TEST(Faults, KidnappedRobotDoesNotBreakThePipeline) {
  const EpisodeResult r = run("kidnap:2@40");
  EXPECT_GE(eventTime(r, "kidnap robot_2"), 40.);
  expectFinished(r);
}

}  // namespace
}  // namespace tmrrt::explore
