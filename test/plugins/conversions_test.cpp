// OccupancyGrid / Pose / Transform conversions: every bad field refused with its name, never a
// crash.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tmrrt/plugins/conversions.h"

namespace tp = tmrrt::plugins;
using tmrrt::map2d::Cell;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

nav_msgs::OccupancyGrid grid(int w = 4, int h = 3) {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = "robot_1/map";
  g.info.width = w;
  g.info.height = h;
  g.info.resolution = 0.05f;
  g.info.origin.position.x = -1.;
  g.info.origin.position.y = 2.;
  g.info.origin.orientation.w = 1.;
  g.data.assign(static_cast<std::size_t>(w) * h, -1);
  return g;
}

/// Expects fromMsg to refuse `g` with an InputError naming `field` and the topic.
void expectRefused(const nav_msgs::OccupancyGrid& g, const std::string& field,
                   const tp::GridConversionOptions& opt = {}) {
  try {
    tp::fromMsg(g, "/robot_1/map", opt);
    FAIL() << "accepted a grid with a bad " << field;
  } catch (const tp::InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.source(), "/robot_1/map");
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/robot_1/map"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(GridConversion, ConvertsCellsAndGeometry) {
  auto g = grid();
  g.data[0] = 0;    // (0,0) free
  g.data[1] = 100;  // (1,0) occupied
  g.data[4] = 65;   // (0,1) occupied (threshold)
  g.data[5] = 19;   // (1,1) free (threshold)
  g.data[6] = 40;   // (2,1) between: unknown
  const auto m = tp::fromMsg(g, "/robot_1/map");
  EXPECT_EQ(m.width(), 4);
  EXPECT_EQ(m.height(), 3);
  EXPECT_DOUBLE_EQ(m.resolution(), double(0.05f));
  EXPECT_DOUBLE_EQ(m.origin().x(), -1.);
  EXPECT_DOUBLE_EQ(m.origin().y(), 2.);
  EXPECT_EQ(m.at(0, 0), Cell::Free);
  EXPECT_EQ(m.at(1, 0), Cell::Occupied);
  EXPECT_EQ(m.at(0, 1), Cell::Occupied);
  EXPECT_EQ(m.at(1, 1), Cell::Free);
  EXPECT_EQ(m.at(2, 1), Cell::Unknown);
  EXPECT_EQ(m.at(3, 2), Cell::Unknown);

  const auto back = tp::toMsg(m, "robot_1/map", ros::Time(5.));
  EXPECT_EQ(back.header.frame_id, "robot_1/map");
  EXPECT_EQ(back.header.stamp, ros::Time(5.));
  EXPECT_EQ(back.info.width, 4u);
  EXPECT_EQ(back.info.height, 3u);
  EXPECT_DOUBLE_EQ(back.info.origin.position.x, -1.);
  EXPECT_DOUBLE_EQ(back.info.origin.orientation.w, 1.);
  ASSERT_EQ(back.data.size(), 12u);
  EXPECT_EQ(back.data[0], 0);
  EXPECT_EQ(back.data[1], 100);
  EXPECT_EQ(back.data[6], -1);
  EXPECT_EQ(tp::fromMsg(back, "x").raster(), m.raster());
}

TEST(GridConversion, RefusesAnEmptyGrid) {
  expectRefused(grid(0, 0), "info.width/info.height");
  expectRefused(grid(4, 0), "info.width/info.height");
}

TEST(GridConversion, RefusesAMappedAreaWiderThanTheMergedMapHolds) {
  auto g = grid(4000, 1);
  g.info.resolution = 1.f;  // 4 km
  g.data.assign(4000, 0);
  expectRefused(g, "info.width/info.height");
}

TEST(GridConversion, RefusesWrongDataSize) {
  auto g = grid();
  g.data.pop_back();
  expectRefused(g, "data");
  g.data.assign(13, 0);
  expectRefused(g, "data");
}

TEST(GridConversion, RefusesBadResolution) {
  // 1e-9 m would make the merger's resampling allocate petabytes in every cycle; 1e30 m a merged
  // grid beyond any size.
  for (float r : {0.f, -0.05f, std::numeric_limits<float>::quiet_NaN(),
                  std::numeric_limits<float>::infinity(), 1e-9f, 1e30f, 1e6f}) {
    auto g = grid();
    g.info.resolution = r;
    expectRefused(g, "info.resolution");
  }
}

TEST(GridConversion, RefusesNonFiniteOrigin) {
  for (double v : {kNaN, kInf, -kInf}) {
    auto g = grid();
    g.info.origin.position.x = v;
    expectRefused(g, "info.origin.position");
    g = grid();
    g.info.origin.position.y = v;
    expectRefused(g, "info.origin.position");
    g = grid();
    g.info.origin.orientation.z = v;
    expectRefused(g, "info.origin.orientation");
  }
}

TEST(GridConversion, OriginFarOutsideTheKeySpaceIsRefused) {
  auto g = grid();
  g.info.origin.position.x = 1e9;
  expectRefused(g, "info");
}

TEST(GridConversion, OriginYawRefusedUnlessBelowHalfACell) {
  auto g = grid(100, 100);
  g.data.assign(100 * 100, 0);
  g.info.origin.orientation.z = std::sin(0.3 / 2);
  g.info.origin.orientation.w = std::cos(0.3 / 2);
  expectRefused(g, "info.origin.orientation");
  // 1e-4 rad over a 141-cell diagonal moves no corner by more than 0.015 cells: rounding noise.
  g.info.origin.orientation.z = std::sin(1e-4 / 2);
  g.info.origin.orientation.w = std::cos(1e-4 / 2);
  EXPECT_NO_THROW(tp::fromMsg(g, "/robot_1/map"));
  // ... but not on a map 10000 cells long (1 cell at the far end).
  g.info.width = 10000;
  g.info.height = 1;
  g.data.assign(10000, 0);
  expectRefused(g, "info.origin.orientation");
}

TEST(GridConversion, RefusesZeroAndTiltedQuaternions) {
  auto g = grid();
  g.info.origin.orientation.w = 0.;
  expectRefused(g, "info.origin.orientation");
  g = grid();
  g.info.origin.orientation.x = std::sin(0.5 / 2);  // 0.5 rad roll
  g.info.origin.orientation.w = std::cos(0.5 / 2);
  expectRefused(g, "info.origin.orientation");
  g = grid();
  g.info.origin.orientation.w = 2.;  // not unit, but the identity rotation: accepted
  EXPECT_NO_THROW(tp::fromMsg(g, "/robot_1/map"));
}

TEST(GridConversion, RefusesHugeDimensionsWithoutAllocating) {
  auto g = grid();
  g.info.width = 4000000000u;
  expectRefused(g, "info.width");
  g = grid();
  g.info.height = 40000;
  expectRefused(g, "info.height");
  g = grid();
  g.info.width = 20000;  // within the side limit, but 4e8 cells
  g.info.height = 20000;
  expectRefused(g, "info.width*info.height");  // data is still 12 values: never allocated
  tp::GridConversionOptions small;
  small.max_cells = 11;
  expectRefused(grid(), "info.width*info.height", small);
}

TEST(GridConversion, RefusesValuesOutsideTheOccupancyRange) {
  auto g = grid();
  g.data[7] = 101;
  expectRefused(g, "data[7]");
  g = grid();
  g.data[2] = -2;
  expectRefused(g, "data[2]");
}

TEST(GridConversion, RefusesBadThresholds) {
  tp::GridConversionOptions opt;
  opt.free_threshold = 70;
  expectRefused(grid(), "occupied_threshold/free_threshold", opt);
}

TEST(PoseConversion, PoseAndTransform) {
  geometry_msgs::Pose p;
  p.position.x = 1.5;
  p.position.y = -2.;
  p.orientation.z = std::sin(0.7 / 2) * 3.;  // not normalised
  p.orientation.w = std::cos(0.7 / 2) * 3.;
  auto q = tp::fromMsg(p, "goal");
  EXPECT_DOUBLE_EQ(q.x, 1.5);
  EXPECT_DOUBLE_EQ(q.y, -2.);
  EXPECT_NEAR(q.yaw, 0.7, 1e-12);
  const auto back = tp::toMsg(tmrrt::assigner::Pose2D{1., 2., -3.});
  EXPECT_NEAR(tp::fromMsg(back, "x").yaw, -3., 1e-12);

  geometry_msgs::Transform t;
  t.translation.x = 3.;
  t.rotation.w = 1.;
  EXPECT_DOUBLE_EQ(tp::fromMsg(t, "tf").x, 3.);
}

TEST(PoseConversion, RefusesNonFinite) {
  geometry_msgs::Pose p;
  p.orientation.w = 1.;
  p.position.y = kNaN;
  try {
    tp::fromMsg(p, "tf robot_1/map -> robot_1/base_link");
    FAIL();
  } catch (const tp::InputError& e) {
    EXPECT_EQ(e.field(), "position");
    EXPECT_NE(std::string(e.what()).find("robot_1/base_link"), std::string::npos);
  }
  p.position.y = 0.;
  p.orientation.w = kInf;
  EXPECT_THROW(tp::fromMsg(p, "p"), tp::InputError);
  geometry_msgs::Transform t;
  t.rotation.w = 1.;
  t.translation.z = kNaN;
  EXPECT_THROW(tp::fromMsg(t, "t"), tp::InputError);
  t.translation.z = 0.;
  t.rotation.w = 0.;
  EXPECT_THROW(tp::fromMsg(t, "t"), tp::InputError);
}
