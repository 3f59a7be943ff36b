// The branch-and-bound correlative matcher of the map search (src/bnb_search.cpp, private API).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "map_search.h"
#include "robot_view.h"
#include "test_maps.h"
#include "tmrrt/octomap_merge/pose_estimation.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

/// The true candidate of moving pixel frame -> reference pixel frame (map_search.h convention:
/// ref_px = R(theta) (mov_px - c) + u) for maps with grids `ga`, `gb` and a <- b = `a_from_b`.
detail::Candidate truthOf(const map2d::GridInfo& ga, const map2d::GridInfo& gb,
                          const Pose2D& a_from_b, const cv::Point2d& c) {
  const Eigen::Vector2d world_b(gb.origin_x + gb.resolution * (c.x + 0.5),
                                gb.origin_y + gb.resolution * (c.y + 0.5));
  const Eigen::Vector2d in_a = a_from_b.apply(world_b);
  detail::Candidate t;
  t.theta = a_from_b.yaw;
  t.u = cv::Point2d((in_a.x() - ga.origin_x) / ga.resolution - 0.5,
                    (in_a.y() - ga.origin_y) / ga.resolution - 0.5);
  return t;
}

cv::Point2d wallCentroid(const cv::Mat& state) {
  std::vector<cv::Point> pts;
  cv::findNonZero(state == kStateOccupied, pts);
  cv::Point2d s(0., 0.);
  for (const auto& p : pts) s += cv::Point2d(p.x, p.y);
  return s / static_cast<double>(pts.size());
}

/// Two maps of one layout, wholly seen by both robots; B's frame is A's turned by 40 deg.
struct LayoutPair {
  cv::Mat ref, mov;
  map2d::GridInfo ga, gb;
  Pose2D a_from_b{1.1, -0.7, 40. * M_PI / 180.};
};

LayoutPair layoutPair(const cv::Mat& s) {
  LayoutPair r;
  const bench::GroundTruth gt = bench::makeGroundTruth(
      "layout", testing::fromState(s, map2d::GridInfo{s.cols, s.rows, 0.05, 0., 0.}));
  const cv::Mat all = gt.state != kStateUnknown;
  const map2d::Map2D a = bench::robotMap(gt, all, Pose2D{}, 0.05);
  const map2d::Map2D b = bench::robotMap(gt, all, r.a_from_b, 0.05);
  r.ref = toStateImage(a);
  r.mov = toStateImage(b);
  r.ga = a.info();
  r.gb = b.info();
  return r;
}

LayoutPair roomsPair() {
  return layoutPair(testing::roomsState(120, 90));
}

/// A hall with a regular grid of identical square pillars (their corners all look alike to a
/// feature descriptor) and one short wall stub that breaks the symmetry; 0.05 m cells.
cv::Mat pillarHall() {
  const int w = 180, h = 130;
  cv::Mat s(h, w, CV_8U, cv::Scalar(kStateUnknown));
  cv::rectangle(s, {2, 2}, {w - 3, h - 3}, cv::Scalar(kStateFree), cv::FILLED);
  cv::rectangle(s, {2, 2}, {w - 3, h - 3}, cv::Scalar(kStateOccupied), 1);
  for (int y = 25; y < h - 20; y += 30)
    for (int x = 25; x < w - 20; x += 30)
      cv::rectangle(s, {x, y}, {x + 5, y + 5}, cv::Scalar(kStateOccupied), cv::FILLED);
  cv::line(s, {2, 70}, {14, 70}, cv::Scalar(kStateOccupied));
  return s;
}

// The branch and bound finds the exact maximum of its score over every rotation and translation
// (checked by brute force), and that maximum is the true transform.
TEST(BranchAndBound, FindsTheExactBestAndItIsTheTruth) {
  const LayoutPair r = roomsPair();
  EstimationParams p;
  p.bnb_step_deg = 10.;  // 36 rotations: brute force stays fast; 40 deg is one of them
  const cv::Point2d c = wallCentroid(r.mov);
  const detail::BranchAndBoundMatcher m(r.ref, r.mov, c, p);
  ASSERT_EQ(m.rotations(), 36);
  float brute = -std::numeric_limits<float>::infinity();
  int brute_rot = -1;
  const cv::Rect t = m.translations();
  for (int rot = 0; rot < m.rotations(); ++rot)
    for (int y = t.y; y < t.y + t.height; ++y)
      for (int x = t.x; x < t.x + t.width; ++x) {
        const float s = m.score(rot, cv::Point(x, y));
        if (s > brute) {
          brute = s;
          brute_rot = rot;
        }
      }
  const std::vector<detail::Candidate> found = m.search(4, 8);
  ASSERT_FALSE(found.empty());
  EXPECT_FLOAT_EQ(static_cast<float>(found.front().score), brute);
  EXPECT_NEAR(found.front().theta, brute_rot * 10. * M_PI / 180., 1e-9);
  const detail::Candidate truth = truthOf(r.ga, r.gb, r.a_from_b, c);
  EXPECT_NEAR(found.front().theta, truth.theta, 1e-9);
  // Within one block (2 cells) and the rounding of the rotated cells.
  EXPECT_LT(cv::norm(found.front().u - truth.u), 3.) << found.front().u << " vs " << truth.u;
  // Candidates are sorted and distinct.
  for (std::size_t i = 1; i < found.size(); ++i) EXPECT_LE(found[i].score, found[i - 1].score);
}

// On a hall of identical pillars the feature match alone (ORB + RANSAC) misses the transform;
// the branch and bound's candidates, refined and scored like the sweep's, contain it as their
// best, and the map search with them accepts it.
TEST(BranchAndBound, ItsCandidatesRecoverWhatTheFeaturesMiss) {
  const LayoutPair r = layoutPair(pillarHall());
  const cv::Point2d cb(r.mov.cols / 2., r.mov.rows / 2.);
  const Eigen::Vector2d centre(r.gb.origin_x + r.gb.resolution * cb.x,
                               r.gb.origin_y + r.gb.resolution * cb.y);
  auto right = [&](const TransformEstimate& e) {
    return e.accepted &&
           (e.reference_from_moving.apply(centre) - r.a_from_b.apply(centre)).norm() < 0.2 &&
           std::abs(Pose2D::wrapAngle(e.reference_from_moving.yaw - r.a_from_b.yaw)) <
               2. * M_PI / 180.;
  };
  EstimationParams feat;
  feat.map_search = false;
  EXPECT_FALSE(right(estimateTransform(r.ref, r.ga, r.mov, r.gb, feat)))
      << "the feature match alone recovers it: the test shows nothing";

  EstimationParams p;
  p.sweep_step_deg = 2.;
  p.bnb_step_deg = 2.;
  const detail::MapScorer scorer(r.ref, r.mov, p.free_weight, p.conflict_weight, p.scatter_weight);
  const detail::BranchAndBoundMatcher m(r.ref, r.mov, scorer.centroid(), p);
  const std::vector<detail::Candidate> cands = m.search(8, 64);
  ASSERT_FALSE(cands.empty());
  detail::Candidate best;
  best.score = -std::numeric_limits<double>::infinity();
  for (const auto& c : cands) {
    const detail::Candidate f = scorer.finish(c);
    if (f.score > best.score) best = f;
  }
  const detail::Candidate truth = truthOf(r.ga, r.gb, r.a_from_b, scorer.centroid());
  EXPECT_LT(cv::norm(best.u - truth.u), 2.) << best.u << " vs " << truth.u;  // [cells]
  EXPECT_LT(std::abs(Pose2D::wrapAngle(best.theta - truth.theta)), 0.5 * M_PI / 180.);

  p.refine_candidates = 2;
  p.bnb_candidates = 8;
  const TransformEstimate e = estimateTransform(r.ref, r.ga, r.mov, r.gb, p);
  EXPECT_TRUE(right(e)) << e.reason;
  EstimationParams bad;
  bad.bnb_cell_factor = 0;
  EXPECT_THROW(estimateTransform(r.ref, r.ga, r.mov, r.gb, bad), std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::octomap_merge
