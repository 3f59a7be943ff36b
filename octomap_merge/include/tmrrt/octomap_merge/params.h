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
  bool enabled{true};  ///< used by MapMerger only (the free functions always clean)
  int iterations{6};   ///< erosions, then as many dilations; >= 1
  int kernel_size{3};  ///< [cells] odd, >= 3

  void validate(const std::string& prefix = "cleanup") const;
};

/// Feature detector for pose estimation.
enum class FeatureType { Orb, Akaze };

/// \brief Unknown-pose estimation: candidate transforms scored directly against the maps.
///
/// With `map_search` (default) candidates come from the feature match (ORB or AKAZE, RANSAC with
/// estimateAffinePartial2D, rigid refit) and from a rotation sweep (every `sweep_step_deg`, the
/// translation of each angle by FFT cross-correlation of coarse wall / free images, `coarse_factor`
/// cells per coarse cell). The best `refine_candidates` are refined by a local search on the full
/// grid, polished by ICP of the walls, and scored on the overlay of the two maps, counted both
/// ways: score = wall_hits / 2 (walls within 1 cell of a wall of the other map, seen from the same
/// side: the two maps' free-side directions there are not opposite) + free_weight x
/// free cells on free cells - conflict_weight x structural conflicts (wall cells on the other
/// map's free space more than 2 cells from its walls, in groups of >= 4 cells) - scatter_weight x
/// the other (isolated) conflict cells. Accepted when:
/// score > 0, overlap >= min_overlap_cells and >= min_overlap_fraction of the smaller map,
/// wall_hits >= min_wall_hits, agreement >= min_agreement, structural conflicts <=
/// max_conflict_fraction x matched wall cells, confidence = 1 - second / best score >=
/// min_margin, where second is the best refined candidate farther than `distinct_m` /
/// `distinct_deg` from the best (repeated or mirrored rooms make it close to the best) that is
/// consistent itself (structural conflicts within max_conflict_fraction), and the
/// block-jackknife spread of the fitted angle <= max_jackknife_deg. The feature thresholds
/// (min_inliers, min_confidence, min_inlier_ratio, max_ambiguity) then do not apply.
///
/// Without `map_search` (the feature-only estimator): accepted when all of: inliers >=
/// min_inliers, confidence = inliers / (8 + 0.3 matches) >= min_confidence, inlier_ratio >=
/// min_inlier_ratio, |scale - 1| <= max_scale_deviation, overlap >= min_overlap_cells, agreement
/// >= min_agreement, wall_hits >= min_wall_hits and second_inliers <= max_ambiguity * inliers.
struct EstimationParams {
  FeatureType feature{FeatureType::Orb};
  int max_features{4000};          ///< ORB nfeatures (AKAZE: keeps the strongest this many)
  float akaze_threshold{0.0005f};  ///< AKAZE detector response threshold
  double ratio_test{0.8};          ///< Lowe's ratio on the two nearest descriptors, (0, 1]
  double ransac_reproj_px{3.0};    ///< [cells] RANSAC inlier threshold
  int ransac_max_iters{5000};
  double ransac_confidence{0.995};  ///< (0, 1)
  int min_inliers{12};
  /// Threshold of `confidence` = inliers / (8 + 0.3 * matches) (Brown & Lowe, the score the
  /// reference merger thresholds, default 1.0 there).
  double min_confidence{0.6};
  double min_inlier_ratio{0.1};      ///< inliers / matches, [0, 1]
  double max_scale_deviation{0.05};  ///< accepted |scale - 1| of the RANSAC similarity
  int min_overlap_cells{500};        ///< known cells of both maps that coincide after the fit
  /// map_search: overlap_cells / known cells of the smaller map, [0, 1]
  double min_overlap_fraction{0.15};
  double min_agreement{0.93};  ///< wall agreement after the fit, [0, 1]
  /// Refuse when the best other transform (RANSAC on the remaining matches) has more than this
  /// fraction of the inliers: repeated structure makes the match ambiguous. [0, 1]
  double max_ambiguity{0.4};
  int min_wall_hits{30};           ///< wall cells that coincide after the fit
  double blur_sigma_cells{1.0};    ///< Gaussian blur of the rendered map before detection; 0 = off
  int wall_thickness_cells{1};     ///< walls are dilated by this radius [cells] for rendering
  bool render_unknown_grey{true};  ///< render unknown grey (else like free)
  double period_s{2.0};            ///< [s] MapMerger: minimum time between two attempts per robot
  /// MapMerger: a robot is matched again only once its map's known cells, or those of the maps it
  /// is matched against (the other merged robots'), have grown by this fraction since its last
  /// attempt, [0, 10]; 0 = on any change. An attempt is a global search (~0.3-1 s on a building),
  /// and a map that grew by a few cells seldom answers differently.
  double regrow_fraction{0.25};
  /// MapMerger: run each attempt on a worker thread, one at a time, and apply its result at the
  /// first merge() after it finished (merge() never waits for it), instead of inside the merge()
  /// that starts it. For wall-clock callers (the ROS nodes default to true): an attempt takes
  /// ~0.3-4 s on a building and would stall the merge and the decision cycle. Off (default) for
  /// simulated time: the result then depends on how long the attempt took on this machine.
  bool background{false};
  bool map_search{true};       ///< candidates (features + rotation sweep) scored on the maps
  double sweep_step_deg{1.0};  ///< [deg] rotation sweep step, (0, 90]
  int coarse_factor{4};        ///< [cells] per coarse cell of the sweep, [1, 16]
  int refine_candidates{48};   ///< candidates refined on the full grid, >= 2
  /// map_search: further candidates from the branch-and-bound correlative matcher (the exact best
  /// translation of each rotation over the whole overlap range, on a grid of `bnb_cell_factor`
  /// cells), refined like the sweep's; 0 = off, [0, 256]. Off by default: on the benchmark
  /// (16, 2 cells, 1 deg) it found the truth of most search misses, but those pairs were then
  /// refused (ambiguous / imprecise), it caused wrong accepts below 30 % overlap, and it costs
  /// +25..75 % estimation time on the benchmark, ~10 x on 25 x 25 m maps.
  int bnb_candidates{0};
  int bnb_cell_factor{2};        ///< [cells] per cell of the branch-and-bound grid, [1, 8]
  double bnb_step_deg{1.0};      ///< [deg] rotation step of the branch and bound, (0, 90]
  double min_margin{0.4};        ///< map_search: 1 - second / best score, [0, 1]
  double distinct_m{0.5};        ///< [m] a candidate this far from the best is "another" one
  double distinct_deg{5.0};      ///< [deg] or this far in angle
  double free_weight{0.05};      ///< map score per free cell on free space (a wall hit is 1)
  double conflict_weight{20.0};  ///< map score penalty per wall cell on the other's free space
  /// map score penalty per conflict cell outside the structural groups (isolated wall cells on
  /// the other's free space more than 2 cells from its walls), [0, 100]
  double scatter_weight{3.0};
  /// map_search: refuse when the best placement puts more structural conflict cells (walls across
  /// the other map's free space, in groups of >= 4 cells) than this fraction of its matched wall
  /// cells (wall_hits / 2): the true placement has none, up to noise (e.g. a door seen open and
  /// shut). [0, 1]
  double max_conflict_fraction{0.01};
  /// map_search: refuse when the block-jackknife standard deviation of the fitted angle exceeds
  /// this [deg] (too little wall structure in the overlap to fix the angle to ~2 deg)
  double max_jackknife_deg{0.35};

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
  double resolution{0.05};  ///< [m/cell] merged grid (ignored with world_bounds)
  std::optional<map2d::GridInfo> world_bounds;  ///< fixed merged grid; nullopt = growing grid
  double anchor_x{0.}, anchor_y{0.};            ///< [m] lattice anchor of the growing grid
  double grow_step_m{5.0};                      ///< [m] growing grid extends by multiples of this
  FusionMode fusion{FusionMode::Max};
  double map_occupied_logodds{2.0};  ///< LogOdds: contribution of an occupied cell without a layer
  double map_free_logodds{-2.0};     ///< LogOdds: contribution of a free cell without a layer
  double occupied_logodds{0.619};    ///< LogOdds: sum above = occupied (logit 0.65)
  double free_logodds{-1.41};        ///< LogOdds: sum below = free (logit 0.196)
  EstimationParams estimation;
  CleanupParams cleanup;

  void validate() const;
  /// The merged resolution actually used [m/cell].
  double mergedResolution() const { return world_bounds ? world_bounds->resolution : resolution; }
};

}  // namespace tmrrt::octomap_merge
