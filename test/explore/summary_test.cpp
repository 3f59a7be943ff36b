#include "tmrrt/explore/summary.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

namespace tmrrt::explore {
namespace {

TEST(Summary, StatsIgnoreMissingValues) {
  const Stats s = stats({1., 2., NAN, 3., 10.});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 4.);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.std, std::sqrt((9. + 4. + 1. + 36.) / 3.), 1e-12);
  EXPECT_EQ(stats({}).n, 0u);
}

TEST(Summary, JsonHasEveryDocumentedField) {
  EpisodeResult r;
  r.seed = 3;
  r.metrics.t90 = 50.;
  r.metrics.t99 = -1.;  // not reached: null
  r.metrics.distance = {1., 2., 3.};
  r.metrics.total_distance = 6.;
  r.stuck = true;
  BatchInfo info;
  info.map = "maps/map_a.yaml";
  info.strategy = "tmrrt";
  info.robots = 3;
  const std::string json = summaryJson(info, {r});
  for (const char* key : {"\"map\"",
                          "\"strategy\"",
                          "\"robots\"",
                          "\"config\"",
                          "\"runs\"",
                          "\"seed\": 3",
                          "\"completed\": false",
                          "\"stuck\": true",
                          "\"t90_s\": 50",
                          "\"t99_s\": null",
                          "\"done_s\"",
                          "\"distance_m\": [1, 2, 3]",
                          "\"total_distance_m\": 6",
                          "\"coverage\"",
                          "\"overlap\"",
                          "\"goals\"",
                          "\"aborted\"",
                          "\"timeouts\"",
                          "\"lower_bound_s\"",
                          "\"wall_s\"",
                          "\"summary\"",
                          "\"speedup\"",
                          "\"median\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

// Each robot's placement (estimated poses): the run lists them; the summary's worst error is
// left out of the statistics while a robot was never placed.
TEST(Summary, PlacementsAreListedAndTheWorstErrorSummarised) {
  EpisodeResult placed, unplaced;
  placed.placements = {{"reference", 0., 0., 0.}, {"estimated", 12.5, 0.04, 0.3}};
  placed.all_merged_s = 12.5;
  unplaced.placements = {{"reference", 0., 0., 0.}, {"pending", -1., NAN, NAN}};
  const std::string json = summaryJson(BatchInfo{}, {placed, unplaced});
  for (const char* key : {"\"all_merged_s\": 12.5", "\"all_merged_s\": null",
                          "{\"source\": \"estimated\", \"merged_at_s\": 12.5, \"error_m\": 0.04, "
                          "\"error_deg\": 0.3}",
                          "{\"source\": \"pending\", \"merged_at_s\": null, \"error_m\": null",
                          "\"placement_error_max_m\": {\"mean\": 0.04"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

}  // namespace
}  // namespace tmrrt::explore

namespace tmrrt::explore {
namespace {

TEST(Summary, AFailedRunCarriesItsErrorAndIsLeftOutOfTheStatistics) {
  EpisodeResult good;
  good.seed = 1;
  good.metrics.coverage = 0.99;
  good.metrics.t99 = 100.;
  good.completed = true;
  EpisodeResult failed;  // its figures are defaults (zeros), not measurements
  failed.seed = 2;
  failed.error = "maps/x.yaml: cannot open the file";
  BatchInfo info;
  info.map = "map_a";
  const std::string json = summaryJson(info, {good, failed});
  EXPECT_NE(json.find("{\"seed\": 2, \"error\": \"maps/x.yaml: cannot open the file\"}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"seed\": 1, \"error\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"failed\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"runs_in_statistics\": 1"), std::string::npos) << json;
  // Was mean 0.495 (the failed run averaged in as 0) with n = 2.
  EXPECT_NE(json.find("\"coverage\": {\"mean\": 0.99, \"std\": 0, \"median\": 0.99, \"n\": 1}"),
            std::string::npos)
      << json;
  std::ostringstream table;
  printTable(table, info, {good, failed});
  EXPECT_NE(table.str().find("1 FAILED"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("(n=1)"), std::string::npos) << table.str();
}

}  // namespace
}  // namespace tmrrt::explore
