// Private to tmrrt_octomap_merge: candidate rigid transforms between two state images (same
// resolution), scored directly on the maps. Pixel frame: ref_px = R(theta) (mov_px - c) + u, with
// c the centroid of the moving map's walls [cells].
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/octomap_merge/params.h"

namespace tmrrt::octomap_merge::detail {

/// \brief Cell counts of two maps overlaid at a transform (exact, on the full grids, both ways).
struct MatchTerms {
  int overlap{0};         ///< cells known in both
  int free_agree{0};      ///< free in both, more than 2 cells from a wall of either
  int wall_hits{0};       ///< wall cells of either map within 1 cell of a wall of the other
  int wall_conflicts{0};  ///< wall cells of either map on the other's free space > 2 cells from its walls
};

/// \brief A rigid candidate in pixel coordinates and its map score.
struct Candidate {
  double theta{0.};    ///< [rad]
  cv::Point2d u;       ///< [cells] where the moving walls' centroid lands in the reference
  double score{0.};    ///< [cells] see MapScorer
  bool from_features{false};
  MatchTerms terms;    ///< filled by MapScorer::evaluate
};

/// \brief Scores candidates [cells]: a moving wall cell on a reference wall +1, next to one +0.5,
/// on reference free space more than 2 cells from a wall -2; a moving free cell more than 2 cells
/// from its own walls on a reference wall -2, on reference free space (as above) +0.01.
class MapScorer {
 public:
  MapScorer(const cv::Mat& ref_state, const cv::Mat& mov_state);
  double score(double theta, const cv::Point2d& u) const;
  /// Local search (coordinate steps in angle and translation, shrinking) from `c`.
  Candidate refine(Candidate c) const;
  /// Exact counts of the overlay at (theta, u): the moving map warped into the reference grid.
  MatchTerms evaluate(double theta, const cv::Point2d& u) const;
  const cv::Point2d& centroid() const { return c_; }
  bool empty() const { return wall_.empty(); }

 private:
  cv::Mat label_;  ///< per reference cell: 1 near wall, 2 free far from walls, 0 other
  cv::Mat wall_ref_;
  cv::Mat ref_state_, mov_state_;
  cv::Mat ref_far_free_;  ///< reference free cells more than 2 cells from a reference wall
  std::vector<cv::Point2f> wall_, free_;  ///< moving points, relative to c_
  cv::Point2d c_;
};

/// Rotation sweep: for every angle, the best translations by FFT cross-correlation of coarse
/// images. Returns candidates sorted by coarse score (not yet map-scored), at most `max_out`,
/// mutually distinct by a few coarse cells or the sweep step.
std::vector<Candidate> rotationSweep(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                     const cv::Point2d& mov_centroid, const EstimationParams& p,
                                     int max_out);

}  // namespace tmrrt::octomap_merge::detail
