// End-to-end: the whole pipeline (merge, cleanup, detectors, filter, TM-RRT) exploring map_a in
// the simulator through the robot interface.
#include "tmrrt/explore/episode.h"

#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

TEST(Episode, ThreeRobotsExploreMapACompletely) {
  const EpisodeResult r = runEpisode(mapASpec(1));
  EXPECT_GE(r.metrics.coverage, 0.99);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.stuck);
  EXPECT_GT(r.done_s, 0.);  // the system declared itself done
  EXPECT_GT(r.goals, 3u);
  ASSERT_EQ(r.metrics.distance.size(), 3u);
  for (double d : r.metrics.distance) EXPECT_GT(d, 1.);  // every robot took part
}

TEST(Episode, SameSeedSameResult) {
  const EpisodeResult a = runEpisode(mapASpec(7), /*stop_at_99=*/true);
  const EpisodeResult b = runEpisode(mapASpec(7), /*stop_at_99=*/true);
  EXPECT_EQ(a.metrics.time, b.metrics.time);
  EXPECT_EQ(a.metrics.t99, b.metrics.t99);
  EXPECT_EQ(a.metrics.distance, b.metrics.distance);
  EXPECT_EQ(a.goals, b.goals);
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
