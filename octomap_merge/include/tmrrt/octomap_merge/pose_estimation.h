// Unknown-pose estimation: where does one map lie in another's frame? (EstimationParams: with
// map_search, the feature fit below is one candidate among those of a rotation sweep, all scored
// on the maps.) Features (ORB or AKAZE) are
// detected on a rendering of the walls, matched with Lowe's ratio test, and a similarity is fitted
// with RANSAC (cv::estimateAffinePartial2D). A similarity whose scale is far from 1 is rejected;
// otherwise the RANSAC inliers are refitted rigidly (rotation + translation, closed-form 2D least
// squares, no scale). The fit is then checked on the maps themselves: the moving map is warped into
// the reference grid and its walls must land on walls, not free space (`agreement`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/params.h"
#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::octomap_merge {

/// \brief The figures behind an estimate's acceptance.
struct EstimateQuality {
  int keypoints_reference{0};
  int keypoints_moving{0};
  int matches{0};           ///< after the ratio test
  int inliers{0};           ///< RANSAC inliers
  double inlier_ratio{0.};  ///< inliers / matches
  /// map_search: 1 - second_score / score; else inliers / (8 + 0.3 matches)
  double confidence{0.};
  double scale{0.};       ///< scale of the RANSAC similarity (1 for a consistent fit)
  int second_inliers{0};  ///< inliers of the best other transform among the non-inliers
  int overlap_cells{0};   ///< cells known in both maps after the fit
  int wall_hits{0};       ///< moving walls within one cell of a reference wall (and vice versa)
  int wall_conflicts{0};  ///< walls of one map on free space (not near a wall) of the other
  double agreement{0.};   ///< wall_hits / (wall_hits + wall_conflicts)
  // map_search only (EstimationParams):
  double score{0.};             ///< map score of the accepted / best candidate [cells]
  double second_score{0.};      ///< best score of a distinct other candidate [cells]
  int candidates{0};            ///< candidates refined and scored
  double overlap_fraction{0.};  ///< overlap_cells / known cells of the smaller map
  int structural_conflicts{0};  ///< conflict cells in groups of >= 4 (a wall across free space)
  double jackknife_deg{0.};     ///< block-jackknife standard deviation of the fitted angle [deg]
  double jackknife_m{0.};       ///< ... of the fitted position [m]
  /// ... of the position of the moving map's far end (largest over the corners of its known
  /// cells' bounding box) [m]
  double jackknife_far_m{0.};
  /// matched wall cells that fix the translation in its weakest direction (smaller eigenvalue of
  /// the sum of n n^T over the matched walls' free-side directions) [cells]
  double weakest_walls{0.};
  double fit_sd_deg{0.};      ///< least-squares standard deviation of the angle (cells independent)
  double fit_sd_m{0.};        ///< ... of the position [m]
  bool from_features{false};  ///< the best candidate came from the feature match
};

/// \brief Result of one estimation: the transform reference <- moving and why it was (not)
/// accepted.
struct TransformEstimate {
  bool accepted{false};
  Pose2D reference_from_moving;  ///< meaningful when a fit was found (quality.inliers > 0)
  EstimateQuality quality;
  std::string reason;  ///< empty when accepted, else the failed criterion
};

/// \brief Optional look inside one map-search estimation (failure analysis in the benchmark).
struct EstimateDiagnostics {
  /// \brief One refined candidate.
  struct Scored {
    Pose2D reference_from_moving;
    double score{0.};  ///< map score [cells]
    bool from_features{false};
    int overlap{0}, free_agree{0}, wall_hits{0}, wall_conflicts{0};  ///< exact overlay counts
    int structural_conflicts{0};
  };
  std::vector<Scored> candidates;      ///< out: the refined candidates, best score first
  std::optional<Pose2D> probe;         ///< in: a transform to refine and score like a candidate
  std::optional<Scored> probe_result;  ///< out: the probe after refinement (map search only)
};

/// Estimate the transform from `moving`'s frame to `reference`'s frame. Both are state images
/// (warp.h) with their grids; the moving map is resampled to the reference resolution. Throws
/// std::invalid_argument on bad params or an image that does not match its grid.
TransformEstimate estimateTransform(const cv::Mat& reference, const map2d::GridInfo& reference_grid,
                                    const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                                    const EstimationParams& params,
                                    EstimateDiagnostics* diagnostics = nullptr);
TransformEstimate estimateTransform(const map2d::Map2D& reference, const map2d::Map2D& moving,
                                    const EstimationParams& params = {},
                                    EstimateDiagnostics* diagnostics = nullptr);

/// Evaluate a given transform reference <- moving with the map check of the estimator (fills the
/// overlap / wall fields of `quality`).
void checkAgreement(const cv::Mat& reference, const map2d::GridInfo& reference_grid,
                    const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                    const Pose2D& reference_from_moving, EstimateQuality& quality);

}  // namespace tmrrt::octomap_merge
