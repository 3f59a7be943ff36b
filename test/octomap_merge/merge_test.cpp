#include "tmrrt/octomap_merge/map_merger.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "test_maps.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

using map2d::Cell;
using map2d::GridInfo;
using map2d::Map2D;

/// Chebyshev distance [merged cells] from the cell containing `w` to the nearest occupied cell.
int wallDistance(const Map2D& m, const Eigen::Vector2d& w, int max_d = 3) {
  const map2d::CellIndex c = m.worldToCellUnchecked(w.x(), w.y());
  for (int d = 0; d <= max_d; ++d)
    for (int dy = -d; dy <= d; ++dy)
      for (int dx = -d; dx <= d; ++dx)
        if (m.get(c.x + dx, c.y + dy) == Cell::Occupied) return d;
  return max_d + 1;
}

struct Case {
  double yaw_deg, robot_res, ox, oy;
  int tolerance;  ///< [merged cells]
};

// Every wall cell of a robot map lands on a merged wall (tolerance 0 for axis-aligned maps of the
// merged resolution on the merged lattice, 1 merged cell when rotated or resampled), and every
// merged wall comes from a robot wall within the same tolerance.
TEST(MapMerger, KnownPoseWallsLandWhereTheyBelong) {
  const std::vector<Case> cases = {{0, 0.05, 0.0, 0.0, 0},     {90, 0.05, -1.0, 2.0, 0},
                                   {37, 0.05, 0.3, -0.7, 1},   {0, 0.1, -2.0, 1.0, 1},
                                   {37, 0.1, 0.35, 0.15, 1},   {90, 0.025, 1.0, -1.0, 1},
                                   {-123, 0.03, 0.01, 0.02, 1}};
  for (const Case& c : cases) {
    SCOPED_TRACE("yaw " + std::to_string(c.yaw_deg) + " res " + std::to_string(c.robot_res));
    const int w = static_cast<int>(6.0 / c.robot_res), h = static_cast<int>(4.0 / c.robot_res);
    const GridInfo info{w, h, c.robot_res, c.ox, c.oy};
    auto robot = std::make_shared<Map2D>(testing::fromState(testing::roomsState(w, h), info));
    const Pose2D pose{3.0, -2.0, c.yaw_deg * M_PI / 180.};
    MergeParams p;
    p.world_bounds = GridInfo{400, 400, 0.05, -10.0, -10.0};
    MapMerger merger(p);
    merger.setRobot(0, robot, pose);
    const MergeResult& r = merger.merge(0.);
    ASSERT_TRUE(r.robots[0].merged);
    const Map2D& m = *r.map;
    int walls = 0;
    for (int y = 0; y < robot->height(); ++y)
      for (int x = 0; x < robot->width(); ++x) {
        if (robot->cellUnchecked(x, y) != Cell::Occupied) continue;
        ++walls;
        const Eigen::Vector2d wp = pose.apply(robot->cellToWorld(x, y));
        ASSERT_LE(wallDistance(m, wp), c.tolerance) << "robot wall cell " << x << ", " << y;
      }
    EXPECT_GT(walls, 100);
    for (int y = 0; y < m.height(); ++y)
      for (int x = 0; x < m.width(); ++x) {
        if (m.cellUnchecked(x, y) != Cell::Occupied) continue;
        const Eigen::Vector2d rp = pose.inverse().apply(m.cellToWorld(x, y));
        // Back in the robot map: a robot wall within tolerance (+1 robot cell for resampling).
        const int tol = static_cast<int>(std::ceil((c.tolerance + 1) * 0.05 / c.robot_res));
        ASSERT_LE(wallDistance(*robot, rp, tol + 1), tol) << "merged wall " << x << ", " << y;
      }
    EXPECT_TRUE(m.treeAndRasterAgree());
  }
}

TEST(MapMerger, OccupiedBeatsFreeBeatsUnknown) {
  const GridInfo info{20, 20, 0.05, 0., 0.};
  auto a = std::make_shared<Map2D>(info, Cell::Free);
  auto b = std::make_shared<Map2D>(info, Cell::Unknown);
  b->set(5, 5, Cell::Occupied);
  a->set(6, 6, Cell::Unknown);
  MergeParams p;
  p.world_bounds = info;
  p.cleanup.enabled = false;
  MapMerger merger(p);
  merger.setRobot(0, a, Pose2D{});
  merger.setRobot(1, b, Pose2D{});
  const Map2D& m = *merger.merge(0.).map;
  EXPECT_EQ(m.at(5, 5), Cell::Occupied);
  EXPECT_EQ(m.at(6, 6), Cell::Unknown);
  EXPECT_EQ(m.at(0, 0), Cell::Free);
}

TEST(MapMerger, LogOddsFusion) {
  const GridInfo info{10, 10, 0.05, 0., 0.};
  auto a = std::make_shared<Map2D>(info, Cell::Unknown);
  auto b = std::make_shared<Map2D>(info, Cell::Unknown);
  auto la = std::make_shared<cv::Mat>(10, 10, CV_32F, cv::Scalar(0.f));
  auto lb = std::make_shared<cv::Mat>(10, 10, CV_32F, cv::Scalar(0.f));
  la->at<float>(1, 1) = 0.4f;   // each alone below the 0.619 threshold ...
  lb->at<float>(1, 1) = 0.4f;   // ... together occupied
  la->at<float>(2, 2) = 0.4f;   // alone: unknown
  la->at<float>(3, 3) = -1.0f;  // free evidence in both: free
  lb->at<float>(3, 3) = -1.0f;
  la->at<float>(4, 4) = 3.0f;  // strong occupied beats weak free
  lb->at<float>(4, 4) = -1.0f;
  MergeParams p;
  p.world_bounds = info;
  p.fusion = FusionMode::LogOdds;
  p.cleanup.enabled = false;
  MapMerger merger(p);
  merger.setRobot(0, a, Pose2D{}, la);
  merger.setRobot(1, b, Pose2D{}, lb);
  const Map2D& m = *merger.merge(0.).map;
  EXPECT_EQ(m.at(1, 1), Cell::Occupied);
  EXPECT_EQ(m.at(2, 2), Cell::Unknown);
  EXPECT_EQ(m.at(3, 3), Cell::Free);
  EXPECT_EQ(m.at(4, 4), Cell::Occupied);
  EXPECT_EQ(m.at(5, 5), Cell::Unknown);
}

TEST(MapMerger, IncrementalReWarpsOnlyChangedMaps) {
  const GridInfo info{40, 40, 0.05, 0., 0.};
  auto a = std::make_shared<Map2D>(info, Cell::Free);
  auto b = std::make_shared<Map2D>(info, Cell::Free);
  MergeParams p;
  p.resolution = 0.05;
  MapMerger merger(p);
  merger.setRobot(0, a, Pose2D{0., 0., 0.});
  merger.setRobot(1, b, Pose2D{1.5, 0., 0.3});
  EXPECT_EQ(merger.merge(0.).rewarped, 2u);
  EXPECT_EQ(merger.merge(1.).rewarped, 0u);
  EXPECT_EQ(merger.result().changed_cells, 0u);
  b->set(20, 20, Cell::Occupied);
  const MergeResult& r = merger.merge(2.);
  EXPECT_EQ(r.rewarped, 1u);
  EXPECT_TRUE(r.robots[1].rewarped);
  EXPECT_FALSE(r.robots[0].rewarped);
  EXPECT_GE(r.changed_cells, 1u);
  EXPECT_EQ(r.map->get(*r.map->worldToCell(1.5 + std::cos(0.3) * 1.025 - std::sin(0.3) * 1.025,
                                           std::sin(0.3) * 1.025 + std::cos(0.3) * 1.025)),
            Cell::Occupied);
}

// The tile-wise incremental merge (changed map tiles only) gives exactly what a fresh merger
// computes from the same maps: merged map, cleaned map and the count of removed cells.
TEST(MapMerger, IncrementalTilesMatchAFullMerge) {
  struct Robot {
    GridInfo info;
    Pose2D pose;
  };
  const std::vector<Robot> robots = {{{300, 260, 0.05, 0.0, 0.0}, {0.0, 0.0, 0.0}},
                                     {{280, 240, 0.05, -1.0, 0.5}, {4.0, 1.5, 37. * M_PI / 180.}},
                                     {{150, 130, 0.10, 0.0, 0.0}, {-2.0, 3.0, M_PI / 2.}}};
  std::vector<std::shared_ptr<Map2D>> maps;
  for (const Robot& r : robots)
    maps.push_back(std::make_shared<Map2D>(
        testing::fromState(testing::roomsState(r.info.width, r.info.height), r.info)));
  MergeParams p;  // a growing grid, max fusion, cleanup on
  MapMerger incremental(p);
  auto feed = [&](MapMerger& m) {
    for (std::size_t i = 0; i < maps.size(); ++i) m.setRobot(i, maps[i], robots[i].pose);
  };
  feed(incremental);
  ASSERT_TRUE(incremental.merge(0.).full);
  std::uint32_t rng = 12345;
  auto next = [&rng](int n) {
    rng = rng * 1664525u + 1013904223u;
    return static_cast<int>((rng >> 8) % static_cast<std::uint32_t>(n));
  };
  for (int step = 1; step <= 12; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const std::size_t k = static_cast<std::size_t>(step) % maps.size();
    // A published snapshot: copy, then change a patch (walls, free leaks, unknown specks).
    auto changed = std::make_shared<Map2D>(*maps[k]);
    const int cx = next(changed->width()), cy = next(changed->height());
    for (int n = 0; n < 300; ++n) {
      const int x = std::clamp(cx + next(41) - 20, 0, changed->width() - 1);
      const int y = std::clamp(cy + next(41) - 20, 0, changed->height() - 1);
      const int v = next(3);
      changed->set(x, y, v == 0 ? Cell::Free : v == 1 ? Cell::Occupied : Cell::Unknown);
    }
    for (int x = 0; x < 30; ++x)  // a one-cell free leak
      changed->set(std::min(cx + x, changed->width() - 1), cy, Cell::Free);
    maps[k] = changed;
    feed(incremental);
    const MergeResult& a = incremental.merge(step);
    EXPECT_FALSE(a.full);
    EXPECT_GT(a.recomposed_tiles, 0u);
    EXPECT_EQ(a.rewarped, 1u);
    MapMerger fresh(p);
    feed(fresh);
    const MergeResult& b = fresh.merge(step);
    ASSERT_EQ(a.map->info().width, b.map->info().width);
    ASSERT_EQ(a.map->info().height, b.map->info().height);
    EXPECT_LT(a.recomposed_tiles, b.recomposed_tiles);
    EXPECT_TRUE(a.map->raster() == b.map->raster());
    EXPECT_TRUE(a.cleaned->raster() == b.cleaned->raster());
    EXPECT_EQ(a.cleanup_removed, b.cleanup_removed);
  }
  // Nothing changed: nothing recomposed.
  feed(incremental);
  EXPECT_EQ(incremental.merge(20.).recomposed_tiles, 0u);
}

TEST(MapMerger, MergedOriginIsStableAsMapsGrow) {
  MergeParams p;
  p.resolution = 0.05;
  p.anchor_x = 0.;
  p.anchor_y = 0.;
  p.grow_step_m = 2.0;
  MapMerger merger(p);
  const Pose2D pose{0.37, -0.21, 0.4};
  auto small = std::make_shared<Map2D>(GridInfo{40, 40, 0.05, -1.0, -1.0}, Cell::Free);
  small->set(30, 30, Cell::Occupied);
  merger.setRobot(0, small, pose);
  merger.merge(0.);
  const Eigen::Vector2d wall = pose.apply(small->cellToWorld(30, 30));
  const map2d::CellIndex c0 = *merger.map().worldToCell(wall.x(), wall.y());
  const Eigen::Vector2d o0 = merger.map().origin();
  EXPECT_EQ(merger.map().get(c0), Cell::Occupied);
  // The robot's map grows in every direction (new origin, new size, same content in its frame).
  auto big = std::make_shared<Map2D>(GridInfo{400, 300, 0.05, -8.0, -6.0}, Cell::Free);
  big->set(30 + 140, 30 + 100, Cell::Occupied);
  merger.setRobot(0, big, pose);
  const MergeResult& r = merger.merge(1.);
  EXPECT_TRUE(r.grid_changed);
  const Eigen::Vector2d o1 = merger.map().origin();
  // The origin moved by whole grow steps; the lattice is the same, the wall keeps its world cell.
  for (int k = 0; k < 2; ++k) {
    const double steps = (o1[k] - o0[k]) / 2.0;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
    EXPECT_NEAR(o1[k] / 0.05, std::round(o1[k] / 0.05), 1e-9);
  }
  const map2d::CellIndex c1 = *merger.map().worldToCell(wall.x(), wall.y());
  EXPECT_EQ(merger.map().get(c1), Cell::Occupied);
  EXPECT_EQ(merger.map().cellToWorld(c1), merger.map().cellToWorld(c1));
  EXPECT_NEAR((merger.map().cellToWorld(c1) -
               Eigen::Vector2d(o0.x() + (c0.x + 0.5) * 0.05, o0.y() + (c0.y + 0.5) * 0.05))
                  .norm(),
              0., 1e-9);
  // A fixed world box never moves.
  MergeParams f;
  f.world_bounds = GridInfo{300, 300, 0.05, -7.5, -7.5};
  MapMerger fixed(f);
  fixed.setRobot(0, small, pose);
  fixed.merge(0.);
  fixed.setRobot(0, big, pose);
  const MergeResult& rf = fixed.merge(1.);
  EXPECT_EQ(fixed.map().origin(), Eigen::Vector2d(-7.5, -7.5));
  EXPECT_FALSE(rf.grid_changed);
  EXPECT_TRUE(rf.robots[0].extends_outside);
}

TEST(MapMerger, SingleRobotIdentityReproducesItsMap) {
  const GridInfo info{60, 50, 0.05, -1.0, 0.5};
  auto a = std::make_shared<Map2D>(testing::fromState(testing::roomsState(60, 50), info));
  MergeParams p;
  p.world_bounds = info;
  p.cleanup.enabled = false;
  MapMerger merger(p);
  merger.setRobot(0, a, std::nullopt);  // no known pose anywhere: robot 0 is the reference
  const MergeResult& r = merger.merge(0.);
  EXPECT_EQ(r.robots[0].source, PoseSource::Reference);
  EXPECT_EQ(r.map->raster(), a->raster());
  EXPECT_TRUE(r.left_out.empty());
  // Frames: identity both ways.
  EXPECT_EQ(*merger.mapToWorld(0, Eigen::Vector2d(1., 2.)), Eigen::Vector2d(1., 2.));
}

TEST(MapMerger, FrameConversionsRoundTrip) {
  MapMerger merger;
  auto a = std::make_shared<Map2D>(GridInfo{10, 10, 0.05, 0., 0.}, Cell::Free);
  const Pose2D pose{2.0, -1.0, 0.7};
  merger.setRobot(0, a, pose);
  merger.merge(0.);
  const Pose2D goal_world{3.0, 1.0, 0.2};
  const Pose2D goal_map = *merger.worldToMap(0, goal_world);
  const Pose2D back = *merger.mapToWorld(0, goal_map);
  EXPECT_NEAR(back.x, 3.0, 1e-12);
  EXPECT_NEAR(back.y, 1.0, 1e-12);
  EXPECT_NEAR(back.yaw, 0.2, 1e-12);
  EXPECT_FALSE(merger.worldToMap(5, goal_world).has_value());
}

TEST(MapMerger, EmptyAndMissingInputsAreReported) {
  MergeParams p;
  MapMerger merger(p);
  const MergeResult& r0 = merger.merge(0.);  // no robot at all: empty map, no crash
  EXPECT_TRUE(r0.map->empty());
  merger.setRobot(2, std::make_shared<Map2D>(), Pose2D{});  // empty 0 x 0 map, known pose
  merger.setRobot(1, nullptr, Pose2D{});                    // no map yet
  const MergeResult& r = merger.merge(1.);
  ASSERT_EQ(r.robots.size(), 3u);
  EXPECT_EQ(r.robots[0].reason, "no input set for this robot");
  EXPECT_EQ(r.robots[1].reason, "no map yet");
  EXPECT_TRUE(r.robots[2].merged);
  EXPECT_EQ(r.left_out, (std::vector<std::size_t>{0, 1}));
  // A robot with an unknown pose and an all-unknown map: left out with a reason.
  merger.setRobot(3, std::make_shared<Map2D>(GridInfo{5, 5, 0.05, 0., 0.}), std::nullopt);
  const MergeResult& r2 = merger.merge(2.);
  EXPECT_FALSE(r2.robots[3].merged);
  EXPECT_NE(r2.robots[3].reason.find("no known cell"), std::string::npos);
}

TEST(MapMerger, BadInputsGetClearErrors) {
  MergeParams p;
  p.resolution = -1.;
  EXPECT_THROW(
      {
        try {
          MapMerger m(p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("merge.resolution"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  MergeParams q;
  q.estimation.min_agreement = 2.;
  try {
    MapMerger m(q);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("merge.estimation.min_agreement"), std::string::npos);
  }
  for (const double bad : {-0.1, 11., std::nan("")}) {
    MergeParams r;
    r.estimation.regrow_fraction = bad;
    try {
      MapMerger m(r);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("merge.estimation.regrow_fraction"), std::string::npos);
    }
  }
  MergeParams c;
  c.cleanup.kernel_size = 4;
  try {
    MapMerger m(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("merge.cleanup.kernel_size"), std::string::npos);
  }
  MapMerger merger;
  auto a = std::make_shared<Map2D>(GridInfo{10, 10, 0.05, 0., 0.});
  try {
    merger.setRobot(0, a, Pose2D{}, std::make_shared<cv::Mat>(9, 10, CV_32F));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot 0: log_odds"), std::string::npos);
  }
  EXPECT_THROW(merger.setRobot(0, a, Pose2D{0., NAN, 0.}), std::invalid_argument);
  EXPECT_THROW(merger.setRobot(0, a, Pose2D{}, std::make_shared<cv::Mat>(10, 10, CV_8U)),
               std::invalid_argument);
  EXPECT_THROW(merger.merge(NAN), std::invalid_argument);
}

TEST(MapMerger, MergedMapWritesBinaryTree) {
  auto a = std::make_shared<Map2D>(
      testing::fromState(testing::roomsState(40, 40), GridInfo{40, 40, 0.05, 0., 0.}));
  MapMerger merger;
  merger.setRobot(0, a, Pose2D{1., 1., 0.5});
  merger.merge(0.);
  const std::string path = std::string(TMRRT_BINARY_DIR) + "/test_octomap_merge_merged.bt";
  merger.map().writeBinaryTree(path);
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  EXPECT_GT(f.tellg(), 100);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace tmrrt::octomap_merge
