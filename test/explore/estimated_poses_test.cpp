// End-to-end with unknown initial poses (pipeline.poses = estimate). On map_c, whose rooms and
// corridor repeat, the merger cannot place a robot that only saw its start, so without solo
// exploration the robots it cannot place stand still for the whole run. On map_b (far starts) a
// small map is first placed 5 m off along a repeated corridor; the estimate must be corrected
// once the maps have grown.
#include <string>

#include <gtest/gtest.h>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {
namespace {

EpisodeSpec estimated(const std::string& map, const std::string& starts, double time_cap) {
  EpisodeSpec spec;
  spec.map = map;
  spec.starts = starts;
  spec.maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  spec.robots = 3;
  spec.config = assigner::loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  spec.config.pipeline.poses = assigner::PoseMode::Estimate;
  spec.sim.time_cap = time_cap;
  spec.sim.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  spec.seed = 1;
  return spec;
}

EpisodeResult mapCEstimated(bool solo) {
  // Seeds 1-2 placed every robot by 110-165 s (c4a7460 + solo).
  EpisodeSpec spec = estimated("map_c", "close", 300.);
  spec.config.pipeline.solo.enabled = solo;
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

TEST(EstimatedPoses, APlacementAlongARepeatedCorridorIsCorrectedOnceTheMapsGrow) {
  // Seed 1: robot 3 is accepted at 29 s 5.0 m off (its map then fits a stretch of corridor 5 m
  // away as well as the truth); at 218 s the estimator finds the truth, which explains the grown
  // maps better than the kept transform. The earlier rule, keep the estimate of the highest
  // confidence, kept the wrong one to the end (5.0 m off; the full run ended at coverage 0.905).
  const EpisodeResult r = runEpisode(estimated("map_b", "far", 260.));
  ASSERT_EQ(r.placements.size(), 3u);
  for (const RobotPlacement& p : r.placements) {
    EXPECT_NE(p.source, "pending");
    EXPECT_LT(p.error_m, 0.2);
    EXPECT_LT(p.error_deg, 2.);
  }
}

}  // namespace
}  // namespace tmrrt::explore
