#include "tmrrt/octomap_merge/cleanup.h"
#include "tmrrt/octomap_merge/map_merger.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "test_maps.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

using map2d::Cell;
using map2d::GridInfo;
using map2d::Map2D;

const cv::Scalar kFree(kStateFree), kWall(kStateOccupied);

// Two rooms at 0.05 m joined by a 1 m (20-cell) corridor and by a 0.8 m (16-cell) door; a
// one-cell-wide free leak through the outer wall into unknown space; an isolated 3 x 3 free speck.
TEST(Cleanup, RemovesLeakAndSpeckKeepsCorridorAndDoor) {
  cv::Mat s(300, 400, CV_8U, cv::Scalar(kStateUnknown));
  cv::rectangle(s, {10, 10}, {150, 200}, kFree, cv::FILLED);  // room A
  cv::rectangle(s, {10, 10}, {150, 200}, kWall, 1);
  cv::rectangle(s, {152, 10}, {300, 200}, kFree, cv::FILLED);  // room B
  cv::rectangle(s, {152, 10}, {300, 200}, kWall, 1);
  cv::rectangle(s, {150, 150}, {152, 165}, kFree, cv::FILLED);  // door: rows 150..165 = 16 cells
  cv::rectangle(s, {10, 200}, {150, 200}, kWall, 1);
  cv::rectangle(s, {60, 201}, {79, 260}, kFree, cv::FILLED);  // corridor: cols 60..79 = 20 cells
  cv::line(s, {59, 200}, {59, 260}, kWall);
  cv::line(s, {80, 200}, {80, 260}, kWall);
  cv::rectangle(s, {60, 200}, {79, 200}, kFree, cv::FILLED);    // corridor opening in the wall
  cv::rectangle(s, {30, 261}, {120, 295}, kFree, cv::FILLED);   // room C at the corridor's end
  cv::line(s, {300, 100}, {380, 100}, kFree);                   // leak: through the wall at x=300
  cv::rectangle(s, {350, 250}, {352, 252}, kFree, cv::FILLED);  // speck
  const Map2D before = testing::fromState(s, GridInfo{400, 300, 0.05, 0., 0.});
  const Map2D after = cleanupMap(before);
  EXPECT_TRUE(after.treeAndRasterAgree());
  // The leak's cell in the wall (x = 300) touches the room and stays free; beyond it all goes.
  EXPECT_EQ(before.at(300, 100), Cell::Free);
  for (int x = 301; x <= 380; ++x) EXPECT_EQ(after.at(x, 100), Cell::Unknown) << "leak " << x;
  for (int y = 250; y <= 252; ++y)
    for (int x = 350; x <= 352; ++x) EXPECT_EQ(after.at(x, y), Cell::Unknown) << "speck";
  for (int y = 150; y <= 165; ++y)
    for (int x = 140; x <= 162; ++x)
      EXPECT_EQ(after.at(x, y), Cell::Free) << "door " << x << "," << y;
  for (int y = 205; y <= 255; ++y)
    for (int x = 60; x <= 79; ++x)
      EXPECT_EQ(after.at(x, y), Cell::Free) << "corridor " << x << "," << y;
  // Walls and unknown cells never change; only free cells may become unknown.
  std::size_t removed = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) {
      const Cell b = before.at(x, y), a = after.at(x, y);
      if (b != Cell::Free) {
        EXPECT_EQ(a, b);
      }
      if (b == Cell::Free && a == Cell::Unknown) ++removed;
    }
  EXPECT_GE(removed, 80u + 9u);
  // In place gives the same result and reports the count.
  Map2D in_place = before;
  EXPECT_EQ(cleanupInPlace(in_place), removed);
  EXPECT_EQ(in_place.raster(), after.raster());
}

/// Does any of a free strip `width` cells wide (exactly `width` cells across when axis-aligned)
/// at `angle_deg` survive the cleanup?
bool stripSurvives(int width, double angle_deg, const CleanupParams& p = {}) {
  cv::Mat s(200, 200, CV_8U, cv::Scalar(kStateUnknown));
  const double a = angle_deg * M_PI / 180.;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), nrm(-std::sin(a), std::cos(a));
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const Eigen::Vector2d q(x + 0.5 - 100., y + 0.5 - 100.);
      const double across = q.dot(nrm);
      if (std::abs(q.dot(dir)) < 80. && across >= -width / 2. && across < width / 2.)
        s.at<std::uint8_t>(y, x) = kStateFree;
    }
  cleanupStateImage(s, p);
  return cv::countNonZero(s == kStateFree) > 0;
}

// The scale of the default opening (6 iterations, 3 x 3 ellipse = cross): an axis-aligned strip
// survives from 13 cells (0.65 m at 0.05 m, 1.95 m at 0.15 m); 12 cells (0.60 m / 1.80 m) vanish.
// At 45 degrees the strip's width perpendicular to itself must be at least 9 cells (~0.45 m /
// 1.35 m), so diagonal leaks narrower than that vanish too.
TEST(Cleanup, MeasuredWidthThresholds) {
  EXPECT_FALSE(stripSurvives(12, 0.));
  EXPECT_TRUE(stripSurvives(13, 0.));
  EXPECT_FALSE(stripSurvives(12, 90.));
  EXPECT_TRUE(stripSurvives(13, 90.));
  int diag = 0;
  for (int w = 2; w < 20 && !diag; ++w)
    if (stripSurvives(w, 45.)) diag = w;
  EXPECT_EQ(diag, 9);
  // A 0.8 m door (16 cells at 0.05 m) and a 1 m corridor survive; a 0.6 m one does not.
  EXPECT_TRUE(stripSurvives(16, 0.));
  EXPECT_TRUE(stripSurvives(20, 30.));
  EXPECT_FALSE(stripSurvives(10, 30.));  // at 30 degrees: from 11 cells
  EXPECT_TRUE(stripSurvives(11, 30.));
  // Fewer iterations: narrower strips survive (3 iterations -> from 7 cells).
  CleanupParams p3;
  p3.iterations = 3;
  EXPECT_FALSE(stripSurvives(6, 0., p3));
  EXPECT_TRUE(stripSurvives(7, 0., p3));
}

TEST(Cleanup, ParametersAreValidated) {
  Map2D m(GridInfo{10, 10, 0.05, 0., 0.}, Cell::Free);
  CleanupParams p;
  p.iterations = 0;
  try {
    cleanupMap(m, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cleanup.iterations"), std::string::npos);
  }
  p = {};
  p.kernel_size = 2;
  EXPECT_THROW(cleanupMap(m, p), std::invalid_argument);
  // An empty map is fine.
  EXPECT_TRUE(cleanupMap(Map2D()).empty());
}

TEST(Cleanup, MergerPublishesCleanedMap) {
  cv::Mat s(100, 100, CV_8U, cv::Scalar(kStateUnknown));
  cv::rectangle(s, {10, 10}, {60, 60}, kFree, cv::FILLED);
  cv::line(s, {61, 30}, {95, 30}, kFree);  // leak
  auto m = std::make_shared<Map2D>(testing::fromState(s, GridInfo{100, 100, 0.05, 0., 0.}));
  MergeParams p;
  p.world_bounds = m->info();
  MapMerger merger(p);
  merger.setRobot(0, m, Pose2D{});
  const MergeResult& r = merger.merge(0.);
  ASSERT_NE(r.cleaned, nullptr);
  EXPECT_EQ(r.map->at(80, 30), Cell::Free);
  EXPECT_EQ(r.cleaned->at(80, 30), Cell::Unknown);
  EXPECT_EQ(r.cleaned->at(35, 35), Cell::Free);
  EXPECT_GE(r.cleanup_removed, 35u);
}

}  // namespace
}  // namespace tmrrt::octomap_merge
