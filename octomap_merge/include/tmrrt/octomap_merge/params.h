// Parameters of the merger, the pose estimator and the cleanup. Each struct has `validate()`,
// which throws std::invalid_argument naming the first bad parameter; the merger and the free
// functions validate once, at construction or on entry.
#pragma once

#include <optional>
#include <string>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::octomap_merge {

/// \brief The paper's map post-processing: morphological opening of the free cells.
///
/// Free cells are isolated, eroded `iterations` times and then dilated `iterations` times with a
/// `kernel_size` x `kernel_size` elliptical kernel (cv::MORPH_ELLIPSE; for 3 x 3 this is the
/// 4-connected cross). Free cells removed by the opening become unknown; occupied and unknown
/// cells are never changed. Defaults are the paper's (6 iterations, 3 x 3).
struct CleanupParams {
  bool enabled{true};   ///< used by MapMerger only (the free functions always clean)
  int iterations{6};    ///< erosions, then as many dilations; >= 1
  int kernel_size{3};   ///< [cells] odd, >= 3

  void validate(const std::string& prefix = "cleanup") const;
};

/// Feature detector for pose estimation.
enum class FeatureType { Orb, Akaze };

/// \brief Unknown-pose estimation by feature matching (OpenCV) and a rigid RANSAC fit.
///
/// An estimate is accepted when all of: inliers >= min_inliers, confidence >= min_confidence,
/// inlier_ratio >= min_inlier_ratio, |scale - 1| <= max_scale_deviation (scale of the RANSAC
/// similarity before the rigid refit), overlap >= min_overlap_cells and agreement >=
/// min_agreement (walls of one map landing on walls, not on free space, of the other), wall_hits >=
/// min_wall_hits and second_inliers <= max_ambiguity * inliers (no other transform of similar
/// support: repeated rooms).
struct EstimationParams {
  FeatureType feature{FeatureType::Orb};
  int max_features{4000};           ///< ORB nfeatures (AKAZE: keeps the strongest this many)
  float akaze_threshold{0.0005f};   ///< AKAZE detector response threshold
  double ratio_test{0.8};           ///< Lowe's ratio on the two nearest descriptors, (0, 1]
  double ransac_reproj_px{3.0};     ///< [cells] RANSAC inlier threshold
  int ransac_max_iters{5000};
  double ransac_confidence{0.995};  ///< (0, 1)
  int min_inliers{12};
  /// Threshold of `confidence` = inliers / (8 + 0.3 * matches) (Brown & Lowe, the score the
  /// reference merger thresholds, default 1.0 there).
  double min_confidence{0.6};
  double min_inlier_ratio{0.1};      ///< inliers / matches, [0, 1]
  double max_scale_deviation{0.05};  ///< accepted |scale - 1| of the RANSAC similarity
  int min_overlap_cells{500};        ///< known cells of both maps that coincide after the fit
  double min_agreement{0.85};        ///< wall agreement after the fit, [0, 1]
  /// Refuse when the best other transform (RANSAC on the remaining matches) has more than this
  /// fraction of the inliers: repeated structure makes the match ambiguous. [0, 1]
  double max_ambiguity{0.4};
  int min_wall_hits{30};            ///< wall cells that coincide after the fit
  double blur_sigma_cells{1.0};      ///< Gaussian blur of the rendered map before detection; 0 = off
  int wall_thickness_cells{1};       ///< walls are dilated by this radius [cells] for rendering
  bool render_unknown_grey{true};    ///< render unknown grey (else like free)
  double period_s{2.0};              ///< [s] MapMerger: minimum time between two attempts per robot

  void validate(const std::string& prefix = "estimation") const;
};

/// How cells of several robots combine.
enum class FusionMode {
  Max,     ///< occupied > free > unknown (the reference merger's per-cell max)
  LogOdds  ///< sum of per-cell log-odds; thresholds below
};

/// \brief Merger configuration: the merged grid, the fusion rule, estimation and cleanup.
///
/// Merged frame = the world frame of the robots' known initial poses (or, when no robot has a
/// known pose, the map frame of the reference robot). The merged grid is either fixed
/// (`world_bounds` set: that exact GridInfo, never changes) or grows by whole blocks of
/// `grow_step_m` while its cell lattice stays anchored at (`anchor_x`, `anchor_y`): every merged
/// cell boundary is at anchor + k * resolution for an integer k, so a world point keeps its cell
/// forever and the origin only moves by whole multiples of the grow step.
struct MergeParams {
  double resolution{0.05};                    ///< [m/cell] merged grid (ignored with world_bounds)
  std::optional<map2d::GridInfo> world_bounds;  ///< fixed merged grid; nullopt = growing grid
  double anchor_x{0.}, anchor_y{0.};          ///< [m] lattice anchor of the growing grid
  double grow_step_m{5.0};                    ///< [m] growing grid extends by multiples of this
  FusionMode fusion{FusionMode::Max};
  double map_occupied_logodds{2.0};   ///< LogOdds: contribution of an occupied cell without a layer
  double map_free_logodds{-2.0};      ///< LogOdds: contribution of a free cell without a layer
  double occupied_logodds{0.619};     ///< LogOdds: sum above = occupied (logit 0.65)
  double free_logodds{-1.41};         ///< LogOdds: sum below = free (logit 0.196)
  EstimationParams estimation;
  CleanupParams cleanup;

  void validate() const;
  /// The merged resolution actually used [m/cell].
  double mergedResolution() const { return world_bounds ? world_bounds->resolution : resolution; }
};

}  // namespace tmrrt::octomap_merge
