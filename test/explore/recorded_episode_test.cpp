// Same seed, same episode: whole map_a episodes against the figures recorded in
// test/explore/data/ (tmrrt and rrt re-recorded when TM-RRT's default interruption rule became the
// public code's and the pipeline's "done" began to count only what a LiDAR can still map; greedy's
// from before the pure speed-ups of the pipeline). A change that alters an episode on purpose
// re-records them: TMRRT_RECORD=1 bin/test_explore
// --gtest_filter='RecordedEpisode.*' rewrites the files, and the diff shows what moved.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

/// Every figure of an episode that does not depend on the wall clock, at full precision.
std::string fingerprint(const EpisodeResult& r) {
  std::ostringstream o;
  auto real = [&](const char* name, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    o << name << " " << buf << "\n";
  };
  real("end_s", r.metrics.time);
  real("t90_s", r.metrics.t90);
  real("t99_s", r.metrics.t99);
  real("done_s", r.done_s);
  for (double d : r.metrics.distance) real("distance_m", d);
  real("coverage", r.metrics.coverage);
  real("seen_coverage", r.metrics.seen_coverage);
  real("overlap", r.metrics.overlap);
  o << "goals " << r.goals << "\naborted " << r.aborted << "\ntimeouts " << r.timeouts
    << "\ninvalid_left " << r.invalid_left << "\nlivelocks " << r.livelocks << "\nswept " << r.swept
    << "\nleftover_cells " << r.leftover.cells << "\n";
  for (const auto& [t, c] : r.metrics.coverage_curve) {
    char buf[80];
    std::snprintf(buf, sizeof(buf), "curve %.17g %.17g\n", t, c);
    o << buf;
  }
  return o.str();
}

void expectRecorded(const EpisodeResult& r, const std::string& name) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  const std::string path = std::string(TMRRT_SOURCE_DIR) + "/test/explore/data/" + name + ".txt";
  const std::string now = fingerprint(r);
  if (std::getenv("TMRRT_RECORD") != nullptr) {
    std::ofstream(path) << now;
    GTEST_SKIP() << "recorded " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " cannot be read";
  std::ostringstream recorded;
  recorded << in.rdbuf();
  EXPECT_EQ(now, recorded.str()) << "the episode differs from " << path;
}

TEST(RecordedEpisode, TmrrtOnMapAIsTheRecordedOne) {
  expectRecorded(mapAEpisode(1), "map_a_tmrrt_seed1");
}

TEST(RecordedEpisode, GreedyOnMapAIsTheRecordedOne) {
  EpisodeSpec spec = mapASpec(2);
  spec.config.exploration.strategy = "greedy";
  expectRecorded(runEpisode(spec), "map_a_greedy_seed2");
}

TEST(RecordedEpisode, RrtOnMapAIsTheRecordedOne) {
  EpisodeSpec spec = mapASpec(2);
  spec.config.exploration.strategy = "rrt";
  expectRecorded(runEpisode(spec), "map_a_rrt_seed2");
}

}  // namespace
}  // namespace tmrrt::explore
