// End-to-end with unknown initial poses (pipeline.poses = estimate) on map_c, whose rooms and
// corridor repeat: the merger cannot place a robot that only saw its start, so without solo
// exploration the robots it cannot place stand still for the whole run.
#include <string>

#include <gtest/gtest.h>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {
namespace {

EpisodeResult mapCEstimated(bool solo) {
  EpisodeSpec spec;
  spec.map = "map_c";
  spec.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  spec.robots = 3;
  spec.config = assigner::loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  spec.config.pipeline.poses = assigner::PoseMode::Estimate;
  spec.config.pipeline.solo.enabled = solo;
  spec.sim.time_cap = 300.;  // seeds 1-2 placed every robot by 110-165 s (c4a7460 + solo)
  spec.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  spec.seed = 1;
  return runEpisode(spec);
}

TEST(EstimatedPoses, RobotsThatCannotBePlacedExploreTheirOwnMapUntilTheyAre) {
  const EpisodeResult r = mapCEstimated(true);
  ASSERT_EQ(r.placements.size(), 3u);
  EXPECT_GE(r.all_merged_s, 0.);
  for (const RobotPlacement& p : r.placements) {
    EXPECT_NE(p.source, "pending");
    EXPECT_LT(p.error_m, 0.2);
    EXPECT_LT(p.error_deg, 2.);
  }
  for (double d : r.metrics.distance) EXPECT_GT(d, 5.);
}

TEST(EstimatedPoses, WithoutSoloExplorationTheUnplacedRobotsStandStill) {
  const EpisodeResult r = mapCEstimated(false);
  ASSERT_EQ(r.placements.size(), 3u);
  EXPECT_LT(r.all_merged_s, 0.);
  EXPECT_EQ(r.placements[0].source, "reference");
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(r.placements[i].source, "pending") << i;  // refused, never placed wrong
    EXPECT_EQ(r.metrics.distance[i], 0.) << i;
  }
}

}  // namespace
}  // namespace tmrrt::explore
