#include <gtest/gtest.h>

#include <cmath>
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
  const auto kept =
      computeObservability(*world, {{1.1, 1.1, 0.}}, 0.22, LidarParams{}, 0.05, "", 0.08);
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

TEST(Observability, OpeningDropsThinStripsAndKeepsRooms) {
  // A 2 x 2 m room with a 0.25 m wide, 1 m deep alcove in its north wall, open to the start.
  // The cleanup's opening (0.30 m deep at 0.05 m: 6 iterations) removes strips up to 0.60 m wide:
  // the alcove is seen but not explorable; the room's middle stays.
  test::Builder b(60, 80);
  b.room(10, 10, 50, 50).room(28, 50, 33, 70);
  auto world = b.world();
  ObservabilityOptions opt;
  opt.stride = 0.05;
  const auto all = computeObservability(*world, {{1.5, 1.5, 0.}}, LidarParams{}, opt);
  opt.opening = 0.30;
  const auto opened = computeObservability(*world, {{1.5, 1.5, 0.}}, LidarParams{}, opt);
  const auto alcove = static_cast<std::size_t>(60) * 60 + 30;  // (1.5, 3.0) m
  const auto middle = static_cast<std::size_t>(30) * 60 + 30;  // (1.5, 1.5) m
  EXPECT_TRUE(all.observable[alcove]);
  EXPECT_TRUE(opened.seen[alcove]);
  EXPECT_FALSE(opened.observable[alcove]);
  EXPECT_TRUE(opened.observable[middle]);
  EXPECT_EQ(opened.seen, all.seen);
  EXPECT_EQ(all.count, all.seen_count);
  EXPECT_LT(opened.count, all.count - 5u * 20u);  // at least the alcove's 100 cells
  EXPECT_GT(opened.count, 40u * 40u - 4u * 21u);  // the room, less its four corner triangles
}

TEST(Observability, ViewsThroughACrackAreNotRobust) {
  // Room A (2 x 2 m) holds the start; room B behind it is seen only through a one-cell crack in
  // the wall between them. B's cells are seen from some poses, but (except those just behind the
  // crack, seen over a wide fan) not robustly: a pose one stride to the side loses the view. A's
  // cells are seen robustly.
  test::Builder b(60, 110);
  b.room(10, 10, 50, 50).room(10, 52, 50, 92).room(30, 50, 31, 52);
  auto world = b.world();
  ObservabilityOptions opt;
  opt.stride = 0.15;  // the simulator's default: a robust view survives a 0.15 m shift
  const auto any = computeObservability(*world, {{1.5, 1.0, 0.}}, LidarParams{}, opt);
  opt.robust_views = true;
  const auto robust = computeObservability(*world, {{1.5, 1.0, 0.}}, LidarParams{}, opt);
  std::size_t seen_b = 0, observable_b = 0, observable_a = 0;
  for (int y = 10; y < 92; ++y)
    for (int x = 10; x < 50; ++x) {
      const auto i = static_cast<std::size_t>(y) * 60 + x;
      if (y >= 52) {
        seen_b += any.observable[i];
        observable_b += robust.observable[i];
      } else if (y < 50) {
        observable_a += robust.observable[i];
      }
    }
  EXPECT_GT(seen_b, 200u);
  EXPECT_LT(observable_b, seen_b / 2);
  std::size_t far_seen = 0, far_observable = 0;  // B's half away from the crack
  for (int y = 72; y < 92; ++y)
    for (int x = 10; x < 50; ++x) {
      far_seen += any.observable[static_cast<std::size_t>(y) * 60 + x];
      far_observable += robust.observable[static_cast<std::size_t>(y) * 60 + x];
    }
  EXPECT_GT(far_seen, 50u);
  EXPECT_LT(far_observable, far_seen / 10) << far_observable << " of " << far_seen;
  EXPECT_EQ(observable_a, 40u * 40u);
  EXPECT_THROW(computeObservability(*world, {{1.5, 1.0, 0.}}, LidarParams{},
                                    [] {
                                      ObservabilityOptions bad;
                                      bad.opening = -1.;
                                      return bad;
                                    }()),
               std::invalid_argument);
}

TEST(Observability, RoomSeenOnlyThroughASlitIsNotExplorable) {
  // Room A (2.25 x 2.25 m) holds the start; room B beside it is seen through a 0.3 m slit in the
  // wall between them, wide enough that poses a stride apart keep the view (robust) but narrower
  // than the cleanup keeps: B is cut off from where the robots can stand, as a glass gap in a
  // SLAM map's outer wall cuts off what the LiDAR saw outside.
  test::Builder b(110, 50);
  b.room(2, 2, 47, 47).room(49, 2, 94, 47).room(47, 21, 49, 27);
  auto world = b.world();
  ObservabilityOptions opt;
  opt.robust_views = true;
  const auto seen_through = computeObservability(*world, {{1.2, 1.2, 0.}}, LidarParams{}, opt);
  opt.opening = 0.30;
  const auto explorable = computeObservability(*world, {{1.2, 1.2, 0.}}, LidarParams{}, opt);
  std::size_t b_robust = 0, b_explorable = 0, a_explorable = 0;
  for (int y = 2; y < 47; ++y)
    for (int x = 2; x < 94; ++x) {
      const auto i = static_cast<std::size_t>(y) * 110 + x;
      if (x >= 49) {
        b_robust += seen_through.observable[i];
        b_explorable += explorable.observable[i];
      } else {
        a_explorable += explorable.observable[i];
      }
    }
  EXPECT_GT(b_robust, 200u);     // seen robustly through the slit ...
  EXPECT_LT(b_explorable, 10u);  // ... but not explorable, but for the cells at the slit's exit
  EXPECT_GT(a_explorable, 45u * 45u - 4u * 21u - 10u);
}

namespace {

/// A 10 x 8 m hall at `res` with pillars and a side room behind a door: open space and straight
/// walls, where views are the clipped template, and corners, pillars and a door, where the beams
/// are cast.
std::shared_ptr<const World> hall(double res) {
  const auto m = [&](double metres) { return static_cast<int>(std::lround(metres / res)); };
  test::Builder b(m(13), m(9), res);
  b.room(m(0.5), m(0.5), m(10.5), m(8.5)).room(m(11.5), m(2), m(12.5), m(6));
  b.fill(m(10.5), m(3), m(11.5), m(4.5), Cell::Free);  // the door
  b.fill(m(3), m(3), m(3.5), m(3.5), Cell::Occupied).fill(m(7), m(5), m(8), m(5.2), Cell::Occupied);
  return b.world();
}

void expectSameAsExhaustive(const World& world, bool robust, double opening, double range) {
  LidarParams lidar;
  lidar.range_max = range;  // [m] short: many poses have whole or clipped template views
  ObservabilityOptions fast;
  fast.reach_margin = 0.08;
  fast.robust_views = robust;
  fast.opening = opening;
  ObservabilityOptions exhaustive = fast;
  exhaustive.exhaustive = true;
  const std::vector<Pose2D> starts{{2., 2., 0.}, {6., 6., 0.}};
  const auto a = computeObservability(world, starts, lidar, fast);
  const auto b = computeObservability(world, starts, lidar, exhaustive);
  EXPECT_GT(a.count, 0u);
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.seen_count, b.seen_count);
  EXPECT_TRUE(a.observable == b.observable);
  EXPECT_TRUE(a.seen == b.seen);
  EXPECT_TRUE(a.reach_distance == b.reach_distance);
}

}  // namespace

TEST(Observability, OpenAreaTemplateGivesTheSameSetsAsCastingEveryPose) {
  const auto coarse = hall(0.1);
  expectSameAsExhaustive(*coarse, true, 0.3, 1.5);
  expectSameAsExhaustive(*coarse, false, 0., 1.5);
  expectSameAsExhaustive(*hall(0.05), true, 0.3, 0.8);
}
