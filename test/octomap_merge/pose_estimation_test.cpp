#include "tmrrt/octomap_merge/pose_estimation.h"

#include <chrono>
#include <memory>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "robot_view.h"
#include "test_maps.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

using map2d::Map2D;

/// The map search with the coarser sweep of earlier defaults (2 deg, 32 refined candidates): half
/// the cost of the defaults (1 deg, 48), so that the suite stays fast under the sanitizers; the
/// same code paths. The benchmark measures the defaults.
EstimationParams fastParams() {
  EstimationParams p;
  p.sweep_step_deg = 2.;
  p.refine_candidates = 32;
  return p;
}

const bench::GroundTruth& willow() {
  static const bench::GroundTruth gt = bench::makeGroundTruth(
      "willow-full", map2d::loadMap(std::string(TMRRT_SOURCE_DIR) + "/maps/willow-full.yaml"));
  return gt;
}

/// The ground-truth cells in the window [x0, x1) x [y0, y1) [m], in a robot frame placed at
/// `gt_from_robot`.
Map2D window(double x0, double y0, double x1, double y1, const Pose2D& gt_from_robot) {
  const auto& gt = willow();
  cv::Mat vis(gt.state.size(), CV_8U, cv::Scalar(0));
  const double r = gt.grid.resolution;
  vis(cv::Rect(static_cast<int>(x0 / r), static_cast<int>(y0 / r), static_cast<int>((x1 - x0) / r),
               static_cast<int>((y1 - y0) / r)))
      .setTo(255);
  vis.setTo(0, gt.state == kStateUnknown);
  return bench::robotMap(gt, vis, gt_from_robot, r);
}

TEST(PoseEstimation, RecoversKnownTransformOnOverlappingMaps) {
  const Pose2D gt_from_a{2.0, -3.0, 0.2}, gt_from_b{-5.0, 4.0, 37. * M_PI / 180.};
  const Map2D a = window(5., 5., 30., 30., gt_from_a);
  const Map2D b = window(15., 12., 40., 37., gt_from_b);  // ~40 % of each window shared
  for (const bool search : {true, false})
    for (FeatureType f : {FeatureType::Orb, FeatureType::Akaze}) {
      SCOPED_TRACE(std::string("map_search ") + (search ? "on" : "off"));
      EstimationParams p = fastParams();
      p.feature = f;
      p.map_search = search;
      const TransformEstimate e = estimateTransform(a, b, p);
      const Pose2D truth = gt_from_a.inverse() * gt_from_b;
      ASSERT_TRUE(e.accepted) << e.reason;
      const Eigen::Vector2d c = b.cellToWorld(b.width() / 2, b.height() / 2);
      EXPECT_LT((e.reference_from_moving.apply(c) - truth.apply(c)).norm(), 0.2);
      EXPECT_LT(std::abs(Pose2D::wrapAngle(e.reference_from_moving.yaw - truth.yaw)),
                2. * M_PI / 180.);
      if (!search) {
        EXPECT_GT(e.quality.inliers, p.min_inliers);
      } else {
        EXPECT_GE(e.quality.confidence, p.min_margin);
      }
      EXPECT_GE(e.quality.agreement, p.min_agreement);
    }
}

TEST(PoseEstimation, RefusesMapsWithoutOverlap) {
  const Map2D a = window(2., 2., 20., 20., Pose2D{});
  const Map2D b = window(32., 35., 52., 55., Pose2D{1., 2., 1.0});
  for (const bool search : {true, false}) {
    EstimationParams p = fastParams();
    p.map_search = search;
    const TransformEstimate e = estimateTransform(a, b, p);
    EXPECT_FALSE(e.accepted) << "map_search " << search;
    EXPECT_FALSE(e.reason.empty());
  }
  EstimationParams bad;
  bad.sweep_step_deg = 0.;
  EXPECT_THROW(estimateTransform(a, b, bad), std::invalid_argument);
  EstimationParams bad_scatter;
  bad_scatter.scatter_weight = -1.;
  try {
    estimateTransform(a, b, bad_scatter);
    ADD_FAILURE() << "negative scatter_weight accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scatter_weight"), std::string::npos) << e.what();
  }
  // Empty maps: refused with a reason, no crash.
  const TransformEstimate z = estimateTransform(a, Map2D(map2d::GridInfo{50, 50, 0.1, 0., 0.}), {});
  EXPECT_FALSE(z.accepted);
  EXPECT_NE(z.reason.find("no known cell"), std::string::npos);
}

/// What breaks the symmetry of symmetricRoom().
enum class Asymmetry { None, Box, Bar };

/// A room that is symmetric under a 180-degree turn about its centre (doors and pillars in
/// symmetric places), optionally with one extra asymmetric box (10 x 20 cells) or a thin bar (a
/// 1-cell line of 12 cells); 0.05 m cells.
bench::GroundTruth symmetricRoom(Asymmetry asym) {
  const int w = 240, h = 140;
  cv::Mat s(h, w, CV_8U, cv::Scalar(kStateUnknown));
  const cv::Scalar free(kStateFree), wall(kStateOccupied);
  cv::rectangle(s, {10, 10}, {w - 11, h - 11}, free, cv::FILLED);
  cv::rectangle(s, {10, 10}, {w - 11, h - 11}, wall, 1);
  cv::line(s, {60, 10}, {80, 10}, free, 1);                                // door, bottom left
  cv::line(s, {w - 61, h - 11}, {w - 81, h - 11}, free, 1);                // its mirror, top right
  cv::rectangle(s, {50, 40}, {70, 55}, wall, cv::FILLED);                  // pillar
  cv::rectangle(s, {w - 51, h - 41}, {w - 71, h - 56}, wall, cv::FILLED);  // its mirror
  cv::rectangle(s, {110, 60}, {130, 80}, wall, cv::FILLED);                // centre block
  if (asym == Asymmetry::Box) cv::rectangle(s, {170, 25}, {180, 45}, wall, cv::FILLED);
  if (asym == Asymmetry::Bar) cv::line(s, {170, 25}, {170, 36}, wall, 1);
  return bench::makeGroundTruth("room", testing::fromState(s, map2d::GridInfo{w, h, 0.05, 0., 0.}));
}

// Two robots that both saw the whole of a 180-degree symmetric room: the true transform and the
// turned one explain the maps equally, so the estimate must be refused as ambiguous (never a
// guess); one asymmetric box breaks the tie and the estimate is then accepted and right. So does
// a thin bar: the turned placement then scores within the margin of the truth (the bar costs it
// only ~24 conflict cells), but it puts the bar across the other map's free space (structural
// conflicts), so it is no rival explanation and the margin rule ignores it.
TEST(PoseEstimation, RefusesASymmetricRoomAcceptsOnceTheSymmetryIsBroken) {
  const Pose2D gt_from_a{1.0, -2.0, 0.3}, gt_from_b{-3.0, 1.5, -1.1};
  const Pose2D truth = gt_from_a.inverse() * gt_from_b;
  for (const Asymmetry asym : {Asymmetry::None, Asymmetry::Box, Asymmetry::Bar}) {
    SCOPED_TRACE(asym == Asymmetry::None ? "symmetric" : asym == Asymmetry::Box ? "box" : "bar");
    const bench::GroundTruth gt = symmetricRoom(asym);
    const cv::Mat all = gt.state != kStateUnknown;
    const Map2D a = bench::robotMap(gt, all, gt_from_a, 0.05);
    const Map2D b = bench::robotMap(gt, all, gt_from_b, 0.05);
    const TransformEstimate e = estimateTransform(a, b, fastParams());
    if (asym == Asymmetry::None) {
      EXPECT_FALSE(e.accepted);
      EXPECT_NE(e.reason.find("ambiguous"), std::string::npos) << e.reason;
      continue;
    }
    ASSERT_TRUE(e.accepted) << e.reason;
    const Eigen::Vector2d c = b.cellToWorld(b.width() / 2, b.height() / 2);
    EXPECT_LT((e.reference_from_moving.apply(c) - truth.apply(c)).norm(), 0.05);
    EXPECT_LT(std::abs(Pose2D::wrapAngle(e.reference_from_moving.yaw - truth.yaw)),
              0.5 * M_PI / 180.);
  }
}

/// A room and a corridor separated by a thick wall (0.4 m, like willow-full's walls) with one
/// door; each robot sees only the faces of the walls (the beams stop at the first wall cell).
bench::GroundTruth roomAndCorridor() {
  const int w = 260, h = 150;
  cv::Mat s(h, w, CV_8U, cv::Scalar(kStateUnknown));
  const cv::Scalar free(kStateFree), wall(kStateOccupied);
  cv::rectangle(s, {10, 10}, {250, 139}, wall, cv::FILLED);
  cv::rectangle(s, {20, 20}, {140, 95}, free, cv::FILLED);    // room
  cv::rectangle(s, {20, 104}, {240, 128}, free, cv::FILLED);  // corridor, behind 8 wall cells
  cv::rectangle(s, {60, 96}, {75, 103}, free, cv::FILLED);    // door
  cv::rectangle(s, {100, 45}, {112, 52}, wall, cv::FILLED);   // a cupboard in the room
  return bench::makeGroundTruth("room", testing::fromState(s, map2d::GridInfo{w, h, 0.05, 0., 0.}));
}

// One robot walked the corridor, the other the room; they share the views through the door. The
// room's long wall face and the corridor's face of the same thick wall are parallel, 0.4 m apart.
// Before wall cells had to be seen from the same side in both maps (agreeing free sides), the
// placement that puts the faces onto each other was a local optimum of the refinement; now the
// refinement leaves it, and the estimate is right.
TEST(PoseEstimation, WallFacesSeenFromOppositeSidesDoNotMatch) {
  const bench::GroundTruth gt = roomAndCorridor();
  std::vector<Eigen::Vector2d> pa, pb;
  for (double x = 1.6; x <= 11.6; x += 0.1) pa.emplace_back(x, 5.8);  // corridor centre line
  for (double x = 1.6; x <= 6.4; x += 0.1) pb.emplace_back(x, 2.6);   // across the room
  const cv::Mat va = bench::visibleMask(gt, pa, 4.0, 360),
                vb = bench::visibleMask(gt, pb, 4.0, 360);
  const Pose2D gt_from_a{1.0, -2.0, 0.3}, gt_from_b{-3.0, 1.5, -1.1};
  const Pose2D truth = gt_from_a.inverse() * gt_from_b;
  const Map2D a = bench::robotMap(gt, va, gt_from_a, 0.05);
  const Map2D b = bench::robotMap(gt, vb, gt_from_b, 0.05);
  // The face-to-face placement: B moved by 0.45 m towards the corridor (world +y), refined and
  // scored by the estimator like a candidate.
  EstimateDiagnostics diag;
  diag.probe = gt_from_a.inverse() * Pose2D{0., 0.45, 0.} * gt_from_b;
  const TransformEstimate e = estimateTransform(a, b, fastParams(), &diag);
  ASSERT_TRUE(diag.probe_result.has_value());
  // Refined from there, the placement leaves the faces and moves towards the truth (it stayed
  // 0.15 m from the face-to-face placement, 0.33 m from the truth, when opposite faces matched).
  const Eigen::Vector2d c = b.cellToWorld(b.width() / 2, b.height() / 2);
  const Pose2D& refined = diag.probe_result->reference_from_moving;
  EXPECT_LT((refined.apply(c) - truth.apply(c)).norm(),
            (refined.apply(c) - diag.probe->apply(c)).norm());
  ASSERT_TRUE(e.accepted) << e.reason;
  EXPECT_LT((e.reference_from_moving.apply(c) - truth.apply(c)).norm(), 0.1);
  EXPECT_LT(std::abs(Pose2D::wrapAngle(e.reference_from_moving.yaw - truth.yaw)), M_PI / 180.);
}

// Simulated robot maps as in map_merge_benchmark (random walks, 360-beam 4 m ray casts, each map in
// its own random frame) on map_b, overlap >= 30 %: every accepted estimate must be right (within
// 0.2 m and 2 deg), and the estimator must not simply refuse them all.
TEST(PoseEstimation, SimulatedRobotMapsAreRightOrRefused) {
  const bench::GroundTruth gt = bench::makeGroundTruth(
      "map_b", map2d::loadMap(std::string(TMRRT_SOURCE_DIR) + "/maps/map_b.yaml"));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI), ut(-20., 20.);
  int pairs = 0, accepted = 0;
  for (int attempt = 0; attempt < 200 && pairs < 6; ++attempt) {
    const auto wa =
        bench::randomWalk(gt, bench::randomFreePoint(gt, 0.35, rng), 40, 0.5, 0.35, rng);
    const auto wb =
        bench::randomWalk(gt, wa[std::uniform_int_distribution<std::size_t>(0, wa.size() - 1)(rng)],
                          40, 0.5, 0.35, rng);
    const cv::Mat va = bench::visibleMask(gt, bench::densify(wa, 0.1), 4.0, 360);
    const cv::Mat vb = bench::visibleMask(gt, bench::densify(wb, 0.1), 4.0, 360);
    const double overlap =
        cv::countNonZero(va & vb) /
        static_cast<double>(std::min(cv::countNonZero(va), cv::countNonZero(vb)));
    if (overlap < 0.3) continue;
    ++pairs;
    const Pose2D gt_from_a{ut(rng), ut(rng), uyaw(rng)}, gt_from_b{ut(rng), ut(rng), uyaw(rng)};
    const Map2D a = bench::robotMap(gt, va, gt_from_a, 0.05);
    const Map2D b = bench::robotMap(gt, vb, gt_from_b, 0.05);
    const TransformEstimate e = estimateTransform(a, b, fastParams());
    if (!e.accepted) continue;
    ++accepted;
    const Pose2D truth = gt_from_a.inverse() * gt_from_b;
    const Eigen::Vector2d c = b.cellToWorld(b.width() / 2, b.height() / 2);
    EXPECT_LT((e.reference_from_moving.apply(c) - truth.apply(c)).norm(), 0.2) << "pair " << pairs;
    EXPECT_LT(std::abs(Pose2D::wrapAngle(e.reference_from_moving.yaw - truth.yaw)),
              2. * M_PI / 180.)
        << "pair " << pairs;
  }
  EXPECT_EQ(pairs, 6);
  EXPECT_GE(accepted, 5);  // all 6 are accepted with fastParams()
}

/// Marks `n` unknown cells of `m` free, in place (the same map object, a new revision).
void growMap(Map2D& m, std::size_t n) {
  for (int y = 0; y < m.height() && n > 0; ++y)
    for (int x = 0; x < m.width() && n > 0; ++x)
      if (m.get(x, y) == map2d::Cell::Unknown) {
        m.set(x, y, map2d::Cell::Free);
        --n;
      }
}

std::size_t knownCells(const Map2D& m) {
  return m.raster().size() - m.count(map2d::Cell::Unknown);
}

// A robot that cannot be placed yet is matched again only once its map (or the maps it is matched
// against) has grown by regrow_fraction since its last attempt, not on every change: an attempt
// is a global search.
TEST(PoseEstimation, MergerRetriesOnlyOnceAMapHasGrown) {
  const Pose2D gt_from_a{0., 0., 0.};
  auto a = std::make_shared<Map2D>(window(5., 5., 30., 30., gt_from_a));
  auto c = std::make_shared<Map2D>(window(2., 40., 15., 55., Pose2D{3., 3., 2.0}));  // no overlap
  for (const double fraction : {0.25, 0.}) {
    MergeParams p;
    p.resolution = 0.1;
    p.estimation = fastParams();
    p.estimation.regrow_fraction = fraction;
    MapMerger merger(p);
    merger.setRobot(0, a, gt_from_a);
    merger.setRobot(1, c, std::nullopt);
    merger.merge(0.);
    ASSERT_EQ(merger.result().robots[1].attempts, 1) << merger.result().robots[1].reason;
    const std::size_t known = knownCells(*c);
    growMap(*c, known / 10);  // +10 %
    merger.merge(10.);
    EXPECT_EQ(merger.result().robots[1].attempts, fraction > 0. ? 1 : 2) << "fraction " << fraction;
    if (fraction == 0.) continue;
    growMap(*c, known / 5);  // +30 % since the attempt
    merger.merge(20.);
    EXPECT_EQ(merger.result().robots[1].attempts, 2);
    merger.merge(30.);  // unchanged
    EXPECT_EQ(merger.result().robots[1].attempts, 2);
    EXPECT_FALSE(merger.result().robots[1].merged);
  }
}

TEST(PoseEstimation, MergerMixesKnownAndEstimatedPoses) {
  const Pose2D gt_from_a{0., 0., 0.}, gt_from_b{-5.0, 4.0, 37. * M_PI / 180.};
  auto a = std::make_shared<Map2D>(window(5., 5., 30., 30., gt_from_a));
  auto b = std::make_shared<Map2D>(window(15., 12., 40., 37., gt_from_b));
  auto c = std::make_shared<Map2D>(window(2., 40., 15., 55., Pose2D{3., 3., 2.0}));  // no overlap
  MergeParams p;
  p.resolution = 0.1;
  p.estimation = fastParams();
  MapMerger merger(p);
  merger.setRobot(0, a, gt_from_a);     // known
  merger.setRobot(1, b, std::nullopt);  // to estimate
  merger.setRobot(2, c, std::nullopt);  // cannot be estimated: must stay out, reported
  const MergeResult& r = merger.merge(0.);
  EXPECT_EQ(r.robots[0].source, PoseSource::Known);
  ASSERT_EQ(r.robots[1].source, PoseSource::Estimated) << r.robots[1].reason;
  EXPECT_TRUE(r.robots[1].merged);
  const Eigen::Vector2d centre = b->cellToWorld(b->width() / 2, b->height() / 2);
  EXPECT_LT((r.robots[1].world_from_map->apply(centre) - gt_from_b.apply(centre)).norm(), 0.2);
  EXPECT_EQ(r.robots[2].source, PoseSource::Pending);
  EXPECT_FALSE(r.robots[2].merged);
  EXPECT_EQ(r.left_out, (std::vector<std::size_t>{2}));
  EXPECT_NE(r.robots[2].reason.find("best confidence"), std::string::npos);
  EXPECT_EQ(r.robots[2].attempts, 1);
  // No new attempt before the period, none without change; the accepted transform is kept.
  merger.merge(0.5);
  EXPECT_EQ(merger.result().robots[2].attempts, 1);
  merger.merge(10.);
  EXPECT_EQ(merger.result().robots[2].attempts, 1);  // nothing changed since the last attempt
  EXPECT_EQ(merger.result().robots[1].source, PoseSource::Estimated);
  EXPECT_FALSE(merger.worldFromMap(2).has_value());
  // The robot's next map snapshot (a new map object in the same frame) keeps its transform and
  // is not searched again: it has not grown.
  const int attempts = merger.result().robots[1].attempts;
  merger.setRobot(1, std::make_shared<Map2D>(*b), std::nullopt);
  merger.merge(20.);
  EXPECT_EQ(merger.result().robots[1].source, PoseSource::Estimated);
  EXPECT_TRUE(merger.result().robots[1].merged);
  EXPECT_EQ(merger.result().robots[1].attempts, attempts);
  EXPECT_EQ(merger.result().robots[1].last_attempt_time, 0.);  // the attempt at merge(0.)
  // A new frame (resetEstimate): estimated again from scratch.
  merger.resetEstimate(1);
  EXPECT_FALSE(merger.worldFromMap(1).has_value());
  merger.merge(30.);
  EXPECT_EQ(merger.result().robots[1].attempts, 1);
  EXPECT_EQ(merger.result().robots[1].source, PoseSource::Estimated);
  EXPECT_THROW(merger.resetEstimate(7), std::out_of_range);
}

/// Merge every 10 ms (merge time +0.01 s each) until `done` holds or 300 s of wall time passed
/// (an attempt takes ~1 s here, ~10 s under ASan on a loaded machine).
template <typename Done>
bool mergeUntil(MapMerger& merger, double& t, Done done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!done(merger.result())) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    t += 0.01;
    merger.merge(t);
  }
  return true;
}

/// Robot a with its pose known and robot b, 37 deg turned and overlapping a, to estimate.
struct KnownAndUnknown {
  Pose2D gt_from_a{0., 0., 0.}, gt_from_b{-5.0, 4.0, 37. * M_PI / 180.};
  std::shared_ptr<Map2D> a = std::make_shared<Map2D>(window(5., 5., 30., 30., gt_from_a));
  std::shared_ptr<Map2D> b = std::make_shared<Map2D>(window(15., 12., 40., 37., gt_from_b));
  static MergeParams params(bool background) {
    MergeParams p;
    p.resolution = 0.1;
    p.estimation = fastParams();
    p.estimation.background = background;
    return p;
  }
  void set(MapMerger& merger) const {
    merger.setRobot(0, a, gt_from_a);
    merger.setRobot(1, b, std::nullopt);
  }
};

TEST(PoseEstimation, BackgroundEstimationDoesNotHoldUpTheMergeAndGivesTheSameTransform) {
  const KnownAndUnknown robots;
  MapMerger sync(KnownAndUnknown::params(false));
  robots.set(sync);
  ASSERT_EQ(sync.merge(0.).robots[1].source, PoseSource::Estimated);
  const Pose2D expected = *sync.worldFromMap(1);

  MapMerger merger(KnownAndUnknown::params(true));
  robots.set(merger);
  double t = 0.;
  const MergeResult& r = merger.merge(t);
  // The attempt runs on its own thread: this merge places only the known robot and says so.
  EXPECT_TRUE(r.robots[0].merged);
  EXPECT_EQ(r.robots[1].source, PoseSource::Pending);
  EXPECT_TRUE(r.robots[1].estimating);
  EXPECT_FALSE(r.robots[1].merged);
  EXPECT_NE(r.robots[1].reason.find("background"), std::string::npos) << r.robots[1].reason;
  ASSERT_TRUE(mergeUntil(merger, t, [](const MergeResult& m) { return m.robots[1].merged; }));
  const RobotStatus& st = merger.result().robots[1];
  EXPECT_EQ(st.source, PoseSource::Estimated);
  EXPECT_FALSE(st.estimating);
  EXPECT_EQ(st.attempts, 1);
  EXPECT_EQ(st.last_attempt_time, 0.);  // the merge that started it
  EXPECT_DOUBLE_EQ(st.world_from_map->x, expected.x);
  EXPECT_DOUBLE_EQ(st.world_from_map->y, expected.y);
  EXPECT_DOUBLE_EQ(st.world_from_map->yaw, expected.yaw);
  // Nothing changed: no second attempt.
  merger.merge(t + 10.);
  EXPECT_FALSE(merger.result().robots[1].estimating);
  EXPECT_EQ(merger.result().robots[1].attempts, 1);
}

TEST(PoseEstimation, BackgroundResultForAFrameThatIsGoneIsDropped) {
  const KnownAndUnknown robots;
  const MergeParams p = KnownAndUnknown::params(true);
  MapMerger merger(p);
  robots.set(merger);
  double t = 0.;
  ASSERT_TRUE(merger.merge(t).robots[1].estimating);
  // Its pose becomes known while the attempt runs (here 1 m off the truth, so that an applied
  // estimate would show): the known pose stands.
  const Pose2D known{robots.gt_from_b.x + 1., robots.gt_from_b.y, robots.gt_from_b.yaw};
  merger.setRobot(1, robots.b, known);
  ASSERT_TRUE(mergeUntil(merger, t, [](const MergeResult& m) { return !m.robots[1].estimating; }));
  merger.merge(t + 0.01);
  const RobotStatus& st = merger.result().robots[1];
  EXPECT_EQ(st.source, PoseSource::Known);
  EXPECT_EQ(st.attempts, 0);
  EXPECT_DOUBLE_EQ(st.world_from_map->x, known.x);
  // A merger destroyed while an attempt runs waits for it (no thread outlives what it reads).
  {
    MapMerger short_lived(p);
    robots.set(short_lived);
    EXPECT_TRUE(short_lived.merge(0.).robots[1].estimating);
  }
}

}  // namespace
}  // namespace tmrrt::octomap_merge
