// End-to-end: the whole pipeline (merge, cleanup, detectors, filter, TM-RRT) exploring map_a in
// the simulator through the robot interface.
#include "tmrrt/explore/episode.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

// With the paper's configuration (config/sim.yaml: tmrrt's memory refuses frontiers for good, the
// invalid list is permanent) the pipeline does not finish map_a on every seed: over seeds 1-10 it
// declared itself done short of 99 % on 5 seeds (97.68-98.91 %; which seeds depends on the
// simulator's trajectories), always by itself and above 97 % with every robot moving. With
// tmrrt.memory_fallback (the memory only holds frontiers off while open ones remain) and the
// invalid list forgotten after 60 s - the configuration the ROS test uses - all of seeds 1-10 reach
// 100 % and end done (1-25 aborts).
EpisodeSpec completeSpec(std::uint64_t seed) {
  EpisodeSpec spec = mapASpec(seed);
  spec.config.exploration.tmrrt.memory_fallback = true;
  spec.config.pipeline.invalid_ttl = 60.;
  return spec;
}

void expectEndedByItselfWithEveryRobot(const EpisodeResult& r) {
  EXPECT_FALSE(r.stuck);
  EXPECT_GT(r.done_s, 0.);  // the system declared itself done
  EXPECT_GT(r.goals, 3u);
  ASSERT_EQ(r.metrics.distance.size(), 3u);
  for (double d : r.metrics.distance) EXPECT_GT(d, 1.);  // every robot took part
}

TEST(Episode, ThreeRobotsExploreMapACompletely) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const EpisodeResult r = runEpisode(completeSpec(seed));
    EXPECT_GE(r.metrics.coverage, 0.99);
    expectEndedByItselfWithEveryRobot(r);
  }
}

TEST(Episode, PaperConfigurationEndsByItselfNearlyComplete) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const EpisodeResult& r = mapAEpisode(seed);
    EXPECT_GE(r.metrics.coverage, 0.97);
    expectEndedByItselfWithEveryRobot(r);
  }
}

TEST(Episode, SameSeedSameResult) {
  // A fresh run against the one of the test above (or a second fresh run when run alone).
  const EpisodeResult a = runEpisode(mapASpec(1));
  const EpisodeResult& b = mapAEpisode(1);
  EXPECT_EQ(a.metrics.time, b.metrics.time);
  EXPECT_EQ(a.metrics.t99, b.metrics.t99);
  EXPECT_EQ(a.metrics.distance, b.metrics.distance);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_EQ(a.done_s, b.done_s);
  EXPECT_EQ(a.metrics.coverage_curve, b.metrics.coverage_curve);
}

TEST(Episode, BadMapIsRefusedWithItsName) {
  EpisodeSpec spec = mapASpec(1);
  spec.map = "no_such_map";
  try {
    runEpisode(spec);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_map"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tmrrt::explore
