#include "tmrrt/octomap_merge/pose_estimation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "acceptance.h"
#include "map_search.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

constexpr int kMargin = 32;  ///< [cells] white border so that ORB finds features near the edges

void checkImage(const cv::Mat& img, const map2d::GridInfo& grid, const std::string& what) {
  grid.validate(what + "_grid");
  if (img.type() != CV_8U || img.rows != grid.height || img.cols != grid.width)
    throw std::invalid_argument("estimateTransform: " + what + " image must be CV_8U " +
                                std::to_string(grid.width) + " x " + std::to_string(grid.height));
}

/// A grid cropped to the bounding box of the known cells plus kMargin (may extend past the map;
/// the extension reads unknown).
struct Cropped {
  cv::Mat state;
  map2d::GridInfo grid;
};

Cropped cropKnown(const cv::Mat& state, const map2d::GridInfo& grid) {
  std::vector<cv::Point> known;
  cv::findNonZero(state, known);
  if (known.empty()) return {cv::Mat(), grid};
  const cv::Rect box = cv::boundingRect(known);
  const cv::Rect big(box.x - kMargin, box.y - kMargin, box.width + 2 * kMargin,
                     box.height + 2 * kMargin);
  cv::Mat out(big.size(), CV_8U, cv::Scalar(kStateUnknown));
  const cv::Rect inside = big & cv::Rect(0, 0, state.cols, state.rows);
  state(inside).copyTo(
      out(cv::Rect(inside.x - big.x, inside.y - big.y, inside.width, inside.height)));
  map2d::GridInfo g = grid;
  g.width = big.width;
  g.height = big.height;
  g.origin_x = grid.origin_x + big.x * grid.resolution;
  g.origin_y = grid.origin_y + big.y * grid.resolution;
  return {out, g};
}

/// Walls black (thickened by `p.wall_thickness_cells`), free white, unknown grey (or white),
/// lightly blurred so that corners have gradients.
cv::Mat render(const cv::Mat& state, const EstimationParams& p) {
  cv::Mat gray(state.size(), CV_8U, cv::Scalar(255));
  if (p.render_unknown_grey) gray.setTo(cv::Scalar(128), state == kStateUnknown);
  cv::Mat wall = state == kStateOccupied;
  const int t = p.wall_thickness_cells;
  if (t > 0)
    cv::dilate(wall, wall,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * t + 1, 2 * t + 1)));
  gray.setTo(cv::Scalar(0), wall);
  const double sigma = p.blur_sigma_cells;
  if (sigma > 0.) cv::GaussianBlur(gray, gray, cv::Size(0, 0), sigma);
  return gray;
}

void detect(const cv::Mat& gray, const EstimationParams& p, std::vector<cv::KeyPoint>& kp,
            cv::Mat& desc) {
  cv::Ptr<cv::Feature2D> f;
  if (p.feature == FeatureType::Orb) {
    f = cv::ORB::create(p.max_features, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 10);
  } else {
    f = cv::AKAZE::create(cv::AKAZE::DESCRIPTOR_MLDB, 0, 3, p.akaze_threshold);
  }
  f->detect(gray, kp);
  if (p.feature == FeatureType::Akaze && static_cast<int>(kp.size()) > p.max_features)
    cv::KeyPointsFilter::retainBest(kp, p.max_features);
  f->compute(gray, kp, desc);
}

/// The feature match's rigid fit in cropped pixel coordinates, ref_px = r mov_px + tp; `reason`
/// is empty when a fit was found. Fills the feature fields of `q`.
struct FeatureFit {
  Eigen::Matrix2d r = Eigen::Matrix2d::Identity();
  Eigen::Vector2d tp = Eigen::Vector2d::Zero();
  std::string reason;
};

FeatureFit featureFit(const cv::Mat& ref_state, const cv::Mat& mov_state,
                      const EstimationParams& params, EstimateQuality& q) {
  FeatureFit out;
  std::vector<cv::KeyPoint> kp_ref, kp_mov;
  cv::Mat d_ref, d_mov;
  detect(render(ref_state, params), params, kp_ref, d_ref);
  detect(render(mov_state, params), params, kp_mov, d_mov);
  q.keypoints_reference = static_cast<int>(kp_ref.size());
  q.keypoints_moving = static_cast<int>(kp_mov.size());
  if (kp_ref.size() < 3 || kp_mov.size() < 3 || d_ref.empty() || d_mov.empty()) {
    out.reason = "too few features (reference " + std::to_string(kp_ref.size()) + ", moving " +
                 std::to_string(kp_mov.size()) + ")";
    return out;
  }
  std::vector<cv::Point2f> src, dst;
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  matcher.knnMatch(d_mov, d_ref, knn, 2);
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance < params.ratio_test * m[1].distance) {
      if (m.empty()) continue;
      src.push_back(kp_mov[m[0].queryIdx].pt);
      dst.push_back(kp_ref[m[0].trainIdx].pt);
    }
  }
  q.matches = static_cast<int>(src.size());
  if (q.matches < 3) {
    out.reason = "too few matches (" + std::to_string(q.matches) + ")";
    return out;
  }
  std::vector<uchar> inlier_mask;
  const cv::Mat m =
      cv::estimateAffinePartial2D(src, dst, inlier_mask, cv::RANSAC, params.ransac_reproj_px,
                                  params.ransac_max_iters, params.ransac_confidence, 10);
  if (m.empty()) {
    out.reason = "RANSAC found no transform";
    return out;
  }
  q.scale = std::hypot(m.at<double>(0, 0), m.at<double>(1, 0));
  // Ambiguity: the best consensus among the matches that are not inliers of the first fit, if it
  // is a different transform (repeated structure: another room of the same shape).
  {
    std::vector<cv::Point2f> s2, d2;
    for (int i = 0; i < q.matches; ++i)
      if (!inlier_mask[i]) {
        s2.push_back(src[i]);
        d2.push_back(dst[i]);
      }
    if (s2.size() >= 3) {
      std::vector<uchar> mask2;
      const cv::Mat m2 =
          cv::estimateAffinePartial2D(s2, d2, mask2, cv::RANSAC, params.ransac_reproj_px,
                                      params.ransac_max_iters, params.ransac_confidence, 10);
      if (!m2.empty()) {
        const double s2c = std::hypot(m2.at<double>(0, 0), m2.at<double>(1, 0));
        // Same transform as the first (near-threshold support)? Compare both at the matches'
        // centroid [cells] and in angle [rad].
        cv::Point2f c(0.f, 0.f);
        for (const auto& p : src) c += p;
        c *= 1.f / static_cast<float>(src.size());
        auto apply = [&c](const cv::Mat& a) {
          return cv::Point2d(
              a.at<double>(0, 0) * c.x + a.at<double>(0, 1) * c.y + a.at<double>(0, 2),
              a.at<double>(1, 0) * c.x + a.at<double>(1, 1) * c.y + a.at<double>(1, 2));
        };
        const double dpos = cv::norm(apply(m) - apply(m2));
        const double dang =
            std::abs(Pose2D::wrapAngle(std::atan2(m.at<double>(1, 0), m.at<double>(0, 0)) -
                                       std::atan2(m2.at<double>(1, 0), m2.at<double>(0, 0))));
        const bool different = dpos > 5. * params.ransac_reproj_px || dang > 5. * M_PI / 180.;
        if (different && std::abs(s2c - 1.) <= params.max_scale_deviation)
          q.second_inliers = static_cast<int>(std::count(mask2.begin(), mask2.end(), 1));
      }
    }
  }
  // Rigid least-squares refit of the inliers in pixel coordinates, ref_px = R mov_px + t_px
  // (closed form in 2D: the angle of the summed cross-covariance).
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  int n = 0;
  for (int i = 0; i < q.matches; ++i) {
    if (!inlier_mask[i]) continue;
    ca += Eigen::Vector2d(src[i].x, src[i].y);
    cb += Eigen::Vector2d(dst[i].x, dst[i].y);
    ++n;
  }
  q.inliers = n;
  q.inlier_ratio = static_cast<double>(n) / q.matches;
  q.confidence = n / (8. + 0.3 * q.matches);
  if (n < 2) {
    out.reason = "fewer than 2 RANSAC inliers";
    return out;
  }
  ca /= n;
  cb /= n;
  double sdot = 0., scross = 0.;
  for (int i = 0; i < q.matches; ++i) {
    if (!inlier_mask[i]) continue;
    const Eigen::Vector2d da = Eigen::Vector2d(src[i].x, src[i].y) - ca;
    const Eigen::Vector2d db = Eigen::Vector2d(dst[i].x, dst[i].y) - cb;
    sdot += da.dot(db);
    scross += da.x() * db.y() - da.y() * db.x();
  }
  out.r = Eigen::Rotation2Dd(std::atan2(scross, sdot)).toRotationMatrix();
  out.tp = cb - out.r * ca;
  return out;
}

/// The moving map at resolution `res` (same origin), cropped like cropKnown.
Cropped atResolution(const cv::Mat& moving, const map2d::GridInfo& moving_grid, double res) {
  if (std::abs(moving_grid.resolution - res) <= 1e-9 * res) return cropKnown(moving, moving_grid);
  map2d::GridInfo grid = moving_grid;
  grid.resolution = res;
  grid.width = static_cast<int>(std::ceil(moving_grid.width * moving_grid.resolution / res));
  grid.height = static_cast<int>(std::ceil(moving_grid.height * moving_grid.resolution / res));
  return cropKnown(
      warpToGrid(moving, moving_grid, Pose2D{}, grid, cv::Rect(0, 0, grid.width, grid.height)),
      grid);
}

/// The map search's figures of its best candidate (sr.refined.front()) in `q`: angles in degrees,
/// lengths in metres (`res` m per cell), spreads of 180 deg / 1 km when they were not computed.
void searchQuality(const detail::SearchResult& sr, const cv::Mat& reference, const cv::Mat& moving,
                   double res, EstimateQuality& q) {
  const detail::Candidate& best = sr.refined.front();
  q.score = best.score;
  q.second_score = sr.second;
  q.from_features = best.from_features;
  q.confidence = best.score > 0. ? 1. - std::max(0., sr.second) / best.score : 0.;
  q.jackknife_deg = sr.jackknife.valid ? sr.jackknife.theta * 180. / M_PI : 180.;
  q.jackknife_m = sr.jackknife.valid ? sr.jackknife.position * res : 1e3;
  q.jackknife_far_m = sr.jackknife.valid ? sr.jackknife.far * res : 1e3;
  q.weakest_walls = sr.weakest;
  q.fit_sd_deg = sr.fit.valid ? sr.fit.theta * 180. / M_PI : 180.;
  q.fit_sd_m = sr.fit.valid ? sr.fit.position * res : 1e3;
  q.structural_conflicts = best.terms.structural_conflicts;
  const int kr = cv::countNonZero(reference), km = cv::countNonZero(moving);
  q.overlap_fraction = static_cast<double>(best.terms.overlap) / std::max(1, std::min(kr, km));
}

}  // namespace

void checkAgreement(const cv::Mat& reference, const map2d::GridInfo& reference_grid,
                    const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                    const Pose2D& reference_from_moving, EstimateQuality& q) {
  const cv::Rect roi = coveredRect(moving_grid, reference_from_moving, reference_grid);
  q.overlap_cells = q.wall_hits = q.wall_conflicts = 0;
  q.agreement = 0.;
  if (roi.empty()) return;
  const cv::Mat mov = warpToGrid(moving, moving_grid, reference_from_moving, reference_grid, roi);
  const cv::Mat ref = reference(roi);
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  const cv::Mat ref_wall = ref == kStateOccupied, mov_wall = mov == kStateOccupied;
  cv::Mat ref_near, mov_near;
  cv::dilate(ref_wall, ref_near, k3);
  cv::dilate(mov_wall, mov_near, k3);
  const cv::Mat ref_free = ref == kStateFree, mov_free = mov == kStateFree;
  q.overlap_cells = cv::countNonZero((ref != kStateUnknown) & (mov != kStateUnknown));
  q.wall_hits = cv::countNonZero(mov_wall & ref_near) + cv::countNonZero(ref_wall & mov_near);
  q.wall_conflicts = cv::countNonZero(mov_wall & ref_free & ~ref_near) +
                     cv::countNonZero(ref_wall & mov_free & ~mov_near);
  const int total = q.wall_hits + q.wall_conflicts;
  q.agreement = total > 0 ? static_cast<double>(q.wall_hits) / total : 0.;
}

TransformEstimate estimateTransform(const cv::Mat& reference, const map2d::GridInfo& reference_grid,
                                    const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                                    const EstimationParams& params, EstimateDiagnostics* diag) {
  params.validate();
  checkImage(reference, reference_grid, "reference");
  checkImage(moving, moving_grid, "moving");
  TransformEstimate est;
  const double res = reference_grid.resolution;

  const Cropped ref_c = cropKnown(reference, reference_grid);
  const Cropped mov_c = atResolution(moving, moving_grid, res);
  if (ref_c.state.empty() || mov_c.state.empty()) {
    est.reason =
        ref_c.state.empty() ? "reference map has no known cell" : "moving map has no known cell";
    return est;
  }

  auto& q = est.quality;
  const Eigen::Vector2d o_ref(ref_c.grid.origin_x, ref_c.grid.origin_y);
  const Eigen::Vector2d o_mov(mov_c.grid.origin_x, mov_c.grid.origin_y);
  const Eigen::Vector2d half(0.5, 0.5);
  // Pixel -> metres: world = O_ref + res (ref_px + 0.5); mov_px = (p - O_mov) / res - 0.5.
  auto toPose = [&](const Eigen::Matrix2d& r, const Eigen::Vector2d& tp) {
    const Eigen::Vector2d t = o_ref - r * o_mov + res * (tp + half - r * half);
    return Pose2D{t.x(), t.y(), std::atan2(r(1, 0), r(0, 0))};
  };
  const FeatureFit fit = featureFit(ref_c.state, mov_c.state, params, q);
  if (!params.map_search) {
    if (!fit.reason.empty()) {
      est.reason = fit.reason;
      return est;
    }
    est.reference_from_moving = toPose(fit.r, fit.tp);
    checkAgreement(ref_c.state, ref_c.grid, mov_c.state, mov_c.grid, est.reference_from_moving, q);
    est.reason = detail::featureFitRefusal(q, params);
    est.accepted = est.reason.empty();
    return est;
  }

  // Map search: candidates from the features and the rotation sweep, refined and scored on the
  // maps.
  const detail::MapScorer scorer(ref_c.state, mov_c.state, params.free_weight,
                                 params.conflict_weight, params.scatter_weight);
  if (scorer.empty()) {
    est.reason = "moving map has no wall cell";
    return est;
  }
  const Eigen::Vector2d cm(scorer.centroid().x, scorer.centroid().y);
  // Pose <-> pixel candidate: ref_px = R (mov_px - cm) + u, tp = u - R cm.
  auto poseOf = [&](const detail::Candidate& c) {
    const Eigen::Matrix2d rc = Eigen::Rotation2Dd(c.theta).toRotationMatrix();
    return toPose(rc, Eigen::Vector2d(c.u.x, c.u.y) - rc * cm);
  };
  auto candidateOf = [&](const Pose2D& pose) {
    // tp = (t - O_ref + R O_mov) / res - half + R half (the inverse of toPose).
    const Eigen::Matrix2d rp = Eigen::Rotation2Dd(pose.yaw).toRotationMatrix();
    const Eigen::Vector2d tp =
        (Eigen::Vector2d(pose.x, pose.y) - o_ref + rp * o_mov) / res - half + rp * half;
    const Eigen::Vector2d u = rp * cm + tp;
    detail::Candidate c;
    c.theta = pose.yaw;
    c.u = cv::Point2d(u.x(), u.y());
    return c;
  };
  std::optional<detail::Candidate> feature;
  if (fit.reason.empty() && std::abs(q.scale - 1.) <= params.max_scale_deviation) {
    detail::Candidate c;
    c.theta = std::atan2(fit.r(1, 0), fit.r(0, 0));
    const Eigen::Vector2d u = fit.r * cm + fit.tp;
    c.u = cv::Point2d(u.x(), u.y());
    c.from_features = true;
    feature = c;
  }
  std::optional<detail::Candidate> probe;
  if (diag && diag->probe) probe = candidateOf(*diag->probe);
  const detail::SearchResult sr =
      detail::searchTransform(scorer, ref_c.state, mov_c.state, params, feature,
                              params.distinct_m / res, params.distinct_deg * M_PI / 180., probe);
  q.candidates = static_cast<int>(sr.refined.size());
  if (sr.refined.empty()) {
    est.reason = "no candidate transform";
    return est;
  }
  const detail::Candidate& best = sr.refined.front();
  if (diag) {
    auto scored = [&](const detail::Candidate& c) {
      const detail::MatchTerms& t = c.terms;
      return EstimateDiagnostics::Scored{
          poseOf(c),    c.score,     c.from_features,  t.overlap,
          t.free_agree, t.wall_hits, t.wall_conflicts, t.structural_conflicts};
    };
    diag->candidates.clear();
    for (const auto& c : sr.refined) diag->candidates.push_back(scored(c));
    diag->probe_result.reset();
    if (sr.probe) diag->probe_result = scored(*sr.probe);
  }
  searchQuality(sr, ref_c.state, mov_c.state, res, q);
  est.reference_from_moving = poseOf(best);
  checkAgreement(ref_c.state, ref_c.grid, mov_c.state, mov_c.grid, est.reference_from_moving, q);
  est.reason = detail::mapSearchRefusal(q, best.terms.wall_hits, params);
  est.accepted = est.reason.empty();
  return est;
}

TransformEstimate estimateTransform(const map2d::Map2D& reference, const map2d::Map2D& moving,
                                    const EstimationParams& params, EstimateDiagnostics* diag) {
  return estimateTransform(toStateImage(reference), reference.info(), toStateImage(moving),
                           moving.info(), params, diag);
}

}  // namespace tmrrt::octomap_merge
