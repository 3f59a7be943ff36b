#include <gtest/gtest.h>

#include <cmath>

#include "test_worlds.h"
#include "tmrrt/sim/lidar.h"
#include "tmrrt/sim/occupancy_mapper.h"
#include "tmrrt/sim/robot.h"

using namespace tmrrt::sim;
using tmrrt::map2d::Cell;

namespace {
// 4 x 4 m: free cells 1..78, walls in rows/columns 0 and 79 (0.05 m cells).
std::shared_ptr<const World> room4() {
  return test::Builder(80, 80).room(1, 1, 79, 79).world();
}
}  // namespace

TEST(Lidar, HandComputedRanges) {
  auto world = room4();
  Lidar lidar(LidarParams{});
  Scan s;
  lidar.scan(*world, {2.0, 2.0, 0.}, {}, nullptr, s);
  ASSERT_EQ(s.ranges.size(), 360u);
  EXPECT_NEAR(s.ranges[0], 1.95, 1e-5);                   // +x: wall cell 79 begins at x = 3.95 m
  EXPECT_NEAR(s.ranges[90], 1.95, 1e-5);                  // +y
  EXPECT_NEAR(s.ranges[180], 1.95, 1e-5);                 // -x: wall cell 0 ends at x = 0.05 m
  EXPECT_NEAR(s.ranges[45], 1.95 * std::sqrt(2.), 1e-5);  // into the corner
  EXPECT_TRUE(s.hit[0] && s.hit[45]);
  // Rotated robot: beam 0 now points along +y.
  lidar.scan(*world, {2.0, 1.0, M_PI / 2}, {}, nullptr, s);
  EXPECT_NEAR(s.ranges[0], 2.95, 1e-5);
  EXPECT_NEAR(s.ranges[270], 1.95, 1e-5);  // -> +x
  // Another robot's disc in front.
  lidar.scan(*world, {2.0, 2.0, 0.}, {{3.0, 2.0, 0.22}}, nullptr, s);
  EXPECT_NEAR(s.ranges[0], 0.78, 1e-6);
}

TEST(Lidar, MaxRangeAndNoise) {
  auto world = test::Builder(200, 200).room(1, 1, 199, 199).world();
  LidarParams p;
  Lidar lidar(p);
  Scan s;
  lidar.scan(*world, {5.0, 5.0, 0.}, {}, nullptr, s);
  EXPECT_FLOAT_EQ(s.ranges[0], 3.5f);
  EXPECT_FALSE(s.hit[0]);
  p.range_noise_std = 0.02;
  Lidar noisy(p);
  std::mt19937_64 rng(3);
  lidar.scan(*world, {2.0, 5.0, 0.}, {}, nullptr, s);
  const float exact = s.ranges[180];  // 1.95 m to the west wall
  noisy.scan(*world, {2.0, 5.0, 0.}, {}, &rng, s);
  EXPECT_NE(s.ranges[180], exact);
  EXPECT_NEAR(s.ranges[180], exact, 0.1);
}

TEST(OccupancyMapper, OneScanMapsTheRoom) {
  auto world = room4();
  const Pose2D start{2.0, 2.0, 0.};
  OccupancyMapper mapper(SimRobot::mapGeometry(*world, start, 0.05), MappingParams{});
  Lidar lidar(LidarParams{});
  Scan s;
  lidar.scan(*world, start, {}, nullptr, s);
  std::vector<CellChange> changes;
  mapper.integrate({0., 0., 0.}, s, changes);  // robot frame: origin at the start
  EXPECT_FALSE(changes.empty());
  const auto& g = mapper.info();
  auto at = [&](double x, double y) {
    const int cx = static_cast<int>(std::floor((x - g.origin_x) / g.resolution));
    const int cy = static_cast<int>(std::floor((y - g.origin_y) / g.resolution));
    return mapper.state(cy * g.width + cx);
  };
  EXPECT_EQ(at(0.5, 0.), Cell::Free);
  EXPECT_EQ(at(-1.5, 1.2), Cell::Free);
  EXPECT_EQ(at(1.97, 0.), Cell::Occupied);    // world x = 3.97: east wall
  EXPECT_EQ(at(-1.97, 0.3), Cell::Occupied);  // world x = 0.03: west wall
  EXPECT_EQ(at(2.5, 0.), Cell::Unknown);      // beyond the wall
  // Free cells of the room: almost all known after one scan (a few grazing cells may be missed).
  int free = 0;
  for (int y = 1; y < 79; ++y)
    for (int x = 1; x < 79; ++x)
      free += at(x * 0.05 + 0.025 - 2.0, y * 0.05 + 0.025 - 2.0) == Cell::Free;
  EXPECT_GT(free, 78 * 78 * 95 / 100);
  // A hit is never cleared by another beam of the same scan; a repeated scan changes nothing.
  changes.clear();
  mapper.integrate({0., 0., 0.}, s, changes);
  EXPECT_TRUE(changes.empty());
}

TEST(OccupancyMapper, NearlyRightAngleFrameKeepsWallNeighboursFree) {
  // A start yaw of 1.5708 (pi/2 + 4e-6 rad, as start files print it) leaves the robot's grid
  // aligned with the world's to 3e-4 cells at 3.5 m: hits must still land in the wall cells, never
  // in the free cells in front of them.
  auto world = room4();
  for (const double yaw : {1.5708, 3.1416, -1.5708, 0.}) {
    const Pose2D start{2.0, 2.0, yaw};
    OccupancyMapper mapper(SimRobot::mapGeometry(*world, start, 0.05), MappingParams{});
    Lidar lidar(LidarParams{});
    Scan s;
    lidar.scan(*world, start, {}, nullptr, s);
    std::vector<CellChange> changes;
    mapper.integrate({0., 0., 0.}, s, changes);
    const auto& g = mapper.info();
    const Pose2D inv = inverse(start);
    int wrong = 0, walls = 0;
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 80; ++x) {
        const Pose2D p = compose(inv, {x * 0.05 + 0.025, y * 0.05 + 0.025, 0.});
        const int cx = static_cast<int>(std::floor((p.x - g.origin_x) / g.resolution));
        const int cy = static_cast<int>(std::floor((p.y - g.origin_y) / g.resolution));
        const Cell c = mapper.state(cy * g.width + cx);
        const bool truth_free = x >= 1 && x < 79 && y >= 1 && y < 79;
        wrong += truth_free && c == Cell::Occupied;
        walls += !truth_free && c == Cell::Occupied;
      }
    EXPECT_EQ(wrong, 0) << "yaw " << yaw;
    EXPECT_GE(walls, 300) << "yaw " << yaw;
  }
}

TEST(MapPublisher, WritesOnlyChangesAndNeverTouchesAHeldSnapshot) {
  auto world = room4();
  const Pose2D start{2.0, 2.0, 0.};
  OccupancyMapper mapper(SimRobot::mapGeometry(*world, start, 0.05), MappingParams{});
  MapPublisher pub(mapper.info());
  Lidar lidar(LidarParams{});
  Scan s;
  lidar.scan(*world, start, {}, nullptr, s);
  std::vector<CellChange> changes;
  mapper.integrate({0., 0., 0.}, s, changes);
  pub.noteChanges(changes);
  pub.publish(mapper.states(), 1.0);
  EXPECT_EQ(pub.map()->raster(), mapper.states());
  EXPECT_EQ(pub.copies(), 0u);
  EXPECT_TRUE(pub.map()->treeAndRasterAgree());
  auto held = pub.map();
  const auto before = held->raster();
  changes.clear();
  lidar.scan(*world, {2.5, 2.0, 0.}, {}, nullptr, s);
  mapper.integrate({0.5, 0., 0.}, s, changes);
  pub.noteChanges(changes);
  pub.publish(mapper.states(), 2.0);
  EXPECT_EQ(held->raster(), before);
  EXPECT_EQ(pub.map()->raster(), mapper.states());
  EXPECT_EQ(pub.copies(), 1u);
  EXPECT_DOUBLE_EQ(pub.stamp(), 2.0);
}
