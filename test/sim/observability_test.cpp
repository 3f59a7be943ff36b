#include <gtest/gtest.h>

#include <filesystem>

#include "test_worlds.h"
#include "tmrrt/sim/observability.h"

using namespace tmrrt::sim;
using tmrrt::map2d::Cell;

TEST(Observability, SealedRoomIsNotObservable) {
  // Room A (2 x 2 m) holds the start; room B is sealed off; everything in A is within range.
  test::Builder b(120, 60);
  b.room(2, 2, 42, 42).room(60, 2, 100, 42);
  auto world = b.world();
  const auto o = computeObservability(*world, {{1.1, 1.1, 0.}}, 0.22, 3.5, 0.15, "");
  EXPECT_EQ(o.count, 40u * 40u);
  for (int y = 2; y < 42; ++y)
    for (int x = 2; x < 42; ++x) EXPECT_TRUE(o.observable[static_cast<std::size_t>(y) * 120 + x]);
  EXPECT_FALSE(o.observable[static_cast<std::size_t>(20) * 120 + 80]);
  EXPECT_DOUBLE_EQ(o.max_reach_distance, 0.);  // the start sees the whole room
}

TEST(Observability, CorridorLowerBoundAndCache) {
  // Corridor 10 m x 1 m; start at its west end. The east end (x = 10.1 m) is visible from
  // x = 10.1 - 3.5 m at the earliest, so the bound is about (6.6 - 0.5) m / 0.26 m/s.
  test::Builder b(210, 30);
  b.room(2, 5, 202, 25);
  auto world = b.world();
  const std::string dir = std::string(TMRRT_BINARY_DIR) + "/cache/test_sim";
  std::filesystem::remove_all(dir);
  const auto o = computeObservability(*world, {{0.5, 0.75, 0.}}, 0.22, 3.5, 0.05, dir);
  EXPECT_EQ(o.count, 200u * 20u);
  EXPECT_NEAR(o.max_reach_distance, 10.1 - 3.5 - 0.5, 0.15);
  EXPECT_NEAR(o.lowerBound(0.26), o.max_reach_distance / 0.26, 1e-9);
  EXPECT_FALSE(std::filesystem::is_empty(dir));
  const auto cached = computeObservability(*world, {{0.5, 0.75, 0.}}, 0.22, 3.5, 0.05, dir);
  EXPECT_EQ(cached.count, o.count);
  EXPECT_EQ(cached.observable, o.observable);
  EXPECT_EQ(cached.reach_distance, o.reach_distance);
}

TEST(Observability, ReachMarginClosesDoorsTheNavigatorCannotPass) {
  // Two 2 x 2 m rooms joined by a 0.5 m door: the 0.44 m footprint fits, a planner that keeps
  // 0.08 m more (lethal radius 0.30 m) does not, so room B is then seen only through the door.
  test::Builder b(102, 44);
  b.room(2, 2, 42, 42).room(60, 2, 100, 42).room(42, 17, 60, 27);
  auto world = b.world();
  const auto wide = computeObservability(*world, {{1.1, 1.1, 0.}}, 0.22, 3.5, 0.05, "");
  const auto kept = computeObservability(*world, {{1.1, 1.1, 0.}}, 0.22, LidarParams{}, 0.05, "", 0.08);
  EXPECT_EQ(wide.count, 2u * 40u * 40u + 18u * 10u);
  EXPECT_LT(kept.count, wide.count - 200u);
  EXPECT_TRUE(kept.observable[static_cast<std::size_t>(22) * 102 + 30]);  // room A
  EXPECT_THROW(computeObservability(*world, {{1.1, 1.1, 0.}}, 0.22, LidarParams{}, 0.05, "", -1.),
               std::invalid_argument);
}

TEST(World, DiscCollisionIsExact) {
  auto world = test::Builder(60, 60).room(10, 10, 50, 50).world();  // free x in [0.5, 2.5)
  EXPECT_FALSE(world->discCollides(0.5 + 0.221, 1.5, 0.22));
  EXPECT_TRUE(world->discCollides(0.5 + 0.219, 1.5, 0.22));
  EXPECT_FALSE(world->discCollides(1.5, 1.5, 0.22));
  EXPECT_TRUE(world->discCollides(-1., 1.5, 0.22));  // outside the map
}
