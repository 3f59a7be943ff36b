// End-to-end: the whole pipeline (merge, cleanup, detectors, filter, TM-RRT) exploring map_a in
// the simulator through the robot interface.
#include "tmrrt/explore/episode.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

// Over seeds 1-10 both configurations explore map_a completely and end by themselves: the paper's
// (config/sim.yaml) with 99.86-100 % and no abort, the fault-tolerant one (faultTolerantSpec) with
// 99.996-100 % and 0-4 aborts. (Before the navigator's plan_tolerance, its view of the robots it
// sees and the slide along walls, the paper's ended short of 99 % on 4-5 of them.)
void expectCompleteByItselfWithEveryRobot(const EpisodeResult& r) {
  EXPECT_GE(r.metrics.coverage, 0.99);
  EXPECT_FALSE(r.stuck);
  EXPECT_GT(r.done_s, 0.);  // the system declared itself done
  EXPECT_GT(r.goals, 3u);
  ASSERT_EQ(r.metrics.distance.size(), 3u);
  for (double d : r.metrics.distance) EXPECT_GT(d, 1.);  // every robot took part
}

TEST(Episode, ThreeRobotsExploreMapACompletely) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectCompleteByItselfWithEveryRobot(mapAEpisode(seed));
  }
}

TEST(Episode, FaultTolerantRulesExploreMapACompletely) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectCompleteByItselfWithEveryRobot(faultTolerantEpisode(seed));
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
