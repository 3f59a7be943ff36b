// The baselines explore buildings their originals explore: explore_lite (greedy) in an open hall.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"
#include "tmrrt/map2d/map_io.h"

namespace tmrrt::explore {
namespace {

using map2d::Cell;

/// A 16 x 16 m hall at 0.05 m with a pillar in each corner, written as
/// `<build>/test_maps/open_hall.yaml`; the robots start in the middle, 8 m from the walls.
std::string openHall() {
  map2d::GridInfo info;
  info.width = info.height = 330;
  info.resolution = 0.05;
  map2d::Map2D m(info, Cell::Unknown);
  for (int y = 4; y < 326; ++y)
    for (int x = 4; x < 326; ++x) {
      const bool wall = x < 6 || y < 6 || x >= 324 || y >= 324;
      const bool pillar = (x % 260 >= 60 && x % 260 < 66) && (y % 260 >= 60 && y % 260 < 66);
      m.set(x, y, wall || pillar ? Cell::Occupied : Cell::Free);
    }
  const std::string dir = std::string(TMRRT_BINARY_DIR) + "/test_maps";
  std::filesystem::create_directories(dir);
  map2d::saveMap(m, dir + "/open_hall");
  return dir + "/open_hall.yaml";
}

// The first scan leaves a ring of frontier around the robots, whose centroid - explore_lite's
// goal - is where they stand: explore_lite as written declared itself done at 7.7 % of a 30 x 30 m
// hall; with the goal on the frontier it explores the whole hall.
TEST(Baselines, GreedyExploresAnOpenHall) {
  EpisodeSpec spec = mapASpec(1);
  spec.map = openHall();
  spec.config.exploration.strategy = "greedy";
  spec.sim.time_cap = 900.;
  const EpisodeResult r = runEpisode(spec);
  EXPECT_TRUE(r.completed) << "coverage " << r.metrics.coverage << ", done at " << r.done_s;
  EXPECT_FALSE(r.endedEarly());
  EXPECT_FALSE(r.stuck);
}

}  // namespace
}  // namespace tmrrt::explore
