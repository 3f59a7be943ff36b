// Private to tmrrt_octomap_merge: candidate rigid transforms between two state images (same
// resolution), scored directly on the maps. Pixel frame: ref_px = R(theta) (mov_px - c) + u, with
// c the centroid of the moving map's walls [cells].
//
// map_score.cpp: the scores; map_fit.cpp: the wall fits (ICP polish, precision); map_search.cpp:
// the rotation sweep and the search that refines and ranks the candidates; bnb_search.cpp: the
// branch-and-bound correlative matcher (optional candidates).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/octomap_merge/params.h"

namespace tmrrt::octomap_merge::detail {

/// Conflict weight of the coarse sweep and of the local refinement: a candidate is only
/// approximately placed there, so a conflict costs less than in the exact score.
constexpr double kSearchConflict = 2.;

/// The mask dilated by a 3 x 3 square (cells within 1 cell, Chebyshev).
cv::Mat near3(const cv::Mat& mask);
/// The mask dilated by a 5 x 5 square: free space this close (2 cells) to a wall is not evidence
/// against a wall (two resamplings of rotated grids move a wall by up to ~1.5 cells).
cv::Mat near5(const cv::Mat& mask);

/// The free side of walls: the unit direction towards free space (gradient of the blurred free
/// mask, sigma 1 cell), (0, 0) where no free cell is near; CV_32F x and y components. A wall seen
/// from the same side in two maps has agreeing directions; a thick wall seen from its two sides
/// (a room and the corridor behind it) has opposite ones.
void freeSide(const cv::Mat& state, cv::Mat& nx, cv::Mat& ny);
/// Opposite free sides: the dot product of two freeSide() directions below this is a wall face
/// matched onto the other face of a wall, not a wall hit.
constexpr float kOppositeSides = -0.5f;

/// \brief Cell counts of two maps overlaid at a transform (exact, warped images, both ways).
struct MatchTerms {
  int overlap{0};     ///< cells known in both
  int free_agree{0};  ///< free in both, more than 2 cells from a wall of either
  /// wall cells of either map within 1 cell of a wall of the other, seen from the same side
  /// (freeSide() directions not opposite)
  int wall_hits{0};
  int wall_conflicts{
      0};  ///< wall cells of either map on the other's free space > 2 cells from its walls
  int structural_conflicts{0};  ///< the conflict cells in 8-connected groups of >= 4 cells
};

/// \brief A rigid candidate in pixel coordinates and its map score.
struct Candidate {
  double theta{0.};  ///< [rad]
  cv::Point2d u;     ///< [cells] where the moving walls' centroid lands in the reference
  double score{0.};  ///< [cells] coarse / search score, the exact score once evaluated
  bool from_features{false};
  MatchTerms terms;  ///< filled by MapScorer::evaluate
};

/// \brief Scores candidates of one map pair [cells].
///
/// Search score (`score`, point-sampled, for the local search): a moving wall cell on a reference
/// wall +1, next to one +0.5, on reference free space more than 2 cells from a wall
/// -kSearchConflict; a moving free cell more than 2 cells from its own walls (every 3rd row and
/// column, weighted x 9) on a reference wall -kSearchConflict, on reference free space (as above)
/// +free_weight. Exact score (`evaluate` + `exactScore`): wall_hits / 2 + free_weight x
/// free_agree - conflict_weight x structural_conflicts - scatter_weight x the other conflicts,
/// counted both ways on warped images.
class MapScorer {
 public:
  MapScorer(const cv::Mat& ref_state, const cv::Mat& mov_state, double free_weight,
            double conflict_weight, double scatter_weight);
  double score(double theta, const cv::Point2d& u) const;
  /// Local search (coordinate steps in angle and translation, shrinking) from `c`; with
  /// `fixed_angle` in translation only.
  Candidate refine(Candidate c, bool fixed_angle = false) const;
  /// Sub-cell polish: ICP of the moving walls onto their nearest reference walls (within 3 then 2
  /// cells; nearest walls from the reference's distance transform), closed-form rigid fits.
  Candidate polish(Candidate c) const;
  /// Exact counts of the overlay at (theta, u): the moving map warped into the reference grid
  /// (only the region it covers).
  MatchTerms evaluate(double theta, const cv::Point2d& u) const;
  /// The exact score of `t`.
  double exactScore(const MatchTerms& t) const;
  /// refine, polish (kept when its exact score is within 2 % of the refined one's), evaluate.
  Candidate finish(const Candidate& c) const;

  /// \brief Standard deviations of a wall fit.
  struct Spread {
    bool valid{false};
    double theta{0.};     ///< [rad]
    double position{0.};  ///< [cells] of u (where the moving walls' centroid lands)
    /// [cells] jackknife only: the largest position spread of a corner of the moving map's known
    /// cells (the fit's uncertainty where its angle error has the longest lever)
    double far{0.};
  };
  /// The ICP fit at `c` (walls matched within 2 cells) repeated without each of `blocks` angular
  /// sectors of the matched walls around their centroid; the jackknife spread of angle and
  /// position. Sectors keep neighbouring (correlated) cells together.
  Spread jackknife(const Candidate& c, int blocks = 8) const;
  /// Least-squares standard deviations of the chamfer fit at `c` (distances, bilinear in the
  /// distance transforms, of moving walls to reference walls and back, gated at 2 cells):
  /// s^2 (J^T J)^-1 with s^2 the residual variance, as if the wall cells were independent.
  Spread fitSpread(const Candidate& c) const;

  /// How well the matched walls at `c` fix the translation in its weakest direction: the smaller
  /// eigenvalue of sum n n^T over the moving walls that land on or next to a reference wall seen
  /// from the same side, n their freeSide() directions [cells]. Parallel walls only (a corridor)
  /// give ~0: only the walls across the corridor fix the position along it.
  double weakestConstraint(const Candidate& c) const;

  const cv::Point2d& centroid() const { return c_; }
  bool empty() const { return wall_.empty(); }

 private:
  /// Whether moving wall point `i`, turned by (cos, sin) = (`c`, `s`) and landing on reference
  /// cell (`x`, `y`), faces the other way than the reference's free side there.
  bool oppositeSide(std::size_t i, float c, float s, int x, int y) const {
    const cv::Point2f& n = wall_side_[i];
    return (c * n.x - s * n.y) * ref_side_x_.ptr<float>(y)[x] +
               (s * n.x + c * n.y) * ref_side_y_.ptr<float>(y)[x] <
           kOppositeSides;
  }
  /// Normal equations of the chamfer residuals at `c`; returns the number of residuals.
  int chamferSystem(const Candidate& c, cv::Matx33d& a, cv::Vec3d& b, double& rss) const;
  void matchWalls(const Candidate& c, float tau,
                  std::vector<std::pair<cv::Point2d, cv::Point2d>>& pairs) const;

  cv::Mat label_;  ///< per reference cell: 1 near wall, 2 free far from walls, 3 wall, 0 other
  cv::Mat wall_ref_, ref_near3_;  ///< reference walls, and cells within 1 cell of them
  cv::Mat ref_state_, mov_state_;
  cv::Mat ref_far_free_;  ///< reference free cells more than 2 cells from a reference wall
  cv::Mat ref_dist_;      ///< CV_32F [cells] distance to the nearest reference wall (5 x 5 mask)
  cv::Mat ref_label_;     ///< CV_32S index + 1 into ref_wall_pts_ of that wall
  std::vector<cv::Point> ref_wall_pts_;  ///< reference wall cells in raster order
  cv::Mat ref_dt_, mov_dt_;  ///< CV_32F [cells] exact distance to the nearest wall of each map
  std::vector<cv::Point2f> wall_, free_;  ///< moving points, relative to c_
  std::vector<cv::Point2f> wall_side_;    ///< freeSide() of each moving wall point
  cv::Mat ref_side_x_, ref_side_y_;       ///< freeSide() of the reference
  cv::Point2d c_;
  std::vector<cv::Point2d> corners_;  ///< corners of the moving known cells' box, relative to c_
  double free_w_, conflict_w_, scatter_w_;
};

/// Rotation sweep: for every angle, the best translations by FFT cross-correlation of coarse
/// images. Returns candidates sorted by coarse score (not yet map-scored), at most `max_out`,
/// mutually distinct by 3 coarse cells or 6 deg.
std::vector<Candidate> rotationSweep(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                     const cv::Point2d& mov_centroid, const EstimationParams& p,
                                     int max_out);

/// \brief Branch-and-bound correlative matcher (Olson, "Real-time correlative scan matching",
/// ICRA 2009; the multi-resolution search of Cartographer's FastCorrelativeScanMatcher2D;
/// bnb_search.cpp).
///
/// For every rotation (every `p.bnb_step_deg`), the exact best translation over the whole
/// overlap range of a search score on a grid of `p.bnb_cell_factor` cells ("blocks"): a moving
/// wall block +1 on a reference wall block, +0.5 next to one, -kSearchConflict on free space away
/// from walls; a moving free block (every 2nd row and column, weighted x 4) -kSearchConflict on a
/// wall (no free-on-free reward: it would loosen every bound). Found by depth-first branch
/// and bound over a max-pooled pyramid of the reference: the bound of a 2^k x 2^k window of
/// translations sums, over the moving blocks, the maximum of the reference values under them.
/// Translations t [blocks] put the moving walls' centroid at u = bnb_cell_factor x t [cells].
class BranchAndBoundMatcher {
 public:
  BranchAndBoundMatcher(const cv::Mat& ref_state, const cv::Mat& mov_state,
                        const cv::Point2d& mov_centroid, const EstimationParams& p);
  /// Number of rotations (0 when either map has no wall); rotation r is r x bnb_step_deg.
  int rotations() const { return static_cast<int>(woff_.size()); }
  /// The translations searched [blocks].
  const cv::Rect& translations() const { return range_; }
  /// The score of rotation `rot` at translation `t` [blocks] (t within translations()).
  float score(int rot, const cv::Point& t) const;
  /// The search: the best translation of each rotation, kept for the `keep_rotations` best
  /// rotations (the `keep_rotations`-th best so far prunes the others), best first, at most
  /// `max_out`, mutually distinct by 6 deg or 3 x coarse_factor cells.
  std::vector<Candidate> search(int max_out, int keep_rotations) const;
  /// Rotation `rot` at translation `t` [blocks] as a candidate with `score`.
  Candidate candidate(int rot, const cv::Point& t, float score) const;

 private:
  float bound(int rot, int tx, int ty, int level) const;

  int g_;                         ///< [cells] per block
  double same_cells_;             ///< [cells] distinctness of the output
  double step_{0.};               ///< [rad] rotation step
  int depth_{0};                  ///< pyramid levels above the leaves
  int stride_{0};                 ///< floats per pyramid row
  cv::Rect range_;                ///< translations [blocks]
  std::vector<cv::Mat> pa_, pb_;  ///< padded max-pooled values for moving walls / free blocks
  std::vector<std::vector<int>> woff_, foff_;  ///< per rotation: flat offsets of moving blocks
};

/// The BranchAndBoundMatcher's candidates (the 16 best rotations bound the search), at most
/// `max_out`.
std::vector<Candidate> branchAndBoundSweep(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                           const cv::Point2d& mov_centroid,
                                           const EstimationParams& p, int max_out);

/// \brief The outcome of a map search.
struct SearchResult {
  std::vector<Candidate> refined;    ///< every candidate after MapScorer::finish, best first
  double second{0.};                 ///< best exact score of a candidate distinct from the best
  MapScorer::Spread jackknife, fit;  ///< precision of the best (MapScorer::jackknife, fitSpread)
  double weakest{0.};                ///< MapScorer::weakestConstraint of the best [cells]
  std::optional<Candidate> probe;    ///< the probe after MapScorer::finish
};

/// The map search: the rotation sweep's `p.refine_candidates` best candidates, the
/// branch-and-bound matcher's `p.bnb_candidates` best, plus `extra` (the feature fit), each
/// finished and ranked by exact score; "distinct" = farther than `distinct_cells` or `distinct_rad`
/// from the best. `probe` (diagnostics) is finished too.
SearchResult searchTransform(const MapScorer& scorer, const cv::Mat& ref_state,
                             const cv::Mat& mov_state, const EstimationParams& p,
                             const std::optional<Candidate>& extra, double distinct_cells,
                             double distinct_rad, const std::optional<Candidate>& probe);

}  // namespace tmrrt::octomap_merge::detail
