#include "tmrrt/octomap_merge/params.h"

#include <cmath>
#include <stdexcept>

namespace tmrrt::octomap_merge {
namespace {

[[noreturn]] void fail(const std::string& prefix, const std::string& name, const std::string& why) {
  throw std::invalid_argument(prefix + "." + name + " " + why);
}

void requireFinite(const std::string& prefix, const std::string& name, double v) {
  if (!std::isfinite(v)) fail(prefix, name, "must be finite");
}

}  // namespace

void CleanupParams::validate(const std::string& prefix) const {
  if (iterations < 1)
    fail(prefix, "iterations", "must be >= 1 (got " + std::to_string(iterations) + ")");
  if (kernel_size < 3 || kernel_size % 2 == 0)
    fail(prefix, "kernel_size", "must be odd and >= 3 (got " + std::to_string(kernel_size) + ")");
  if (iterations * (kernel_size / 2) > 4096)
    fail(prefix, "iterations", "* kernel radius exceeds 4096 cells");
}

void EstimationParams::validate(const std::string& prefix) const {
  if (max_features < 10) fail(prefix, "max_features", "must be >= 10");
  if (!(akaze_threshold > 0.f) || !std::isfinite(akaze_threshold))
    fail(prefix, "akaze_threshold", "must be finite and > 0");
  if (!(ratio_test > 0. && ratio_test <= 1.)) fail(prefix, "ratio_test", "must be in (0, 1]");
  if (!(ransac_reproj_px > 0.) || !std::isfinite(ransac_reproj_px))
    fail(prefix, "ransac_reproj_px", "must be finite and > 0");
  if (ransac_max_iters < 1) fail(prefix, "ransac_max_iters", "must be >= 1");
  if (!(ransac_confidence > 0. && ransac_confidence < 1.))
    fail(prefix, "ransac_confidence", "must be in (0, 1)");
  if (min_inliers < 3)
    fail(prefix, "min_inliers", "must be >= 3 (a rigid fit needs 2 points, a check 1 more)");
  requireFinite(prefix, "min_confidence", min_confidence);
  if (min_confidence < 0.) fail(prefix, "min_confidence", "must be >= 0");
  if (!(min_inlier_ratio >= 0. && min_inlier_ratio <= 1.))
    fail(prefix, "min_inlier_ratio", "must be in [0, 1]");
  if (!(max_scale_deviation >= 0. && max_scale_deviation < 1.))
    fail(prefix, "max_scale_deviation", "must be in [0, 1)");
  if (min_overlap_cells < 0) fail(prefix, "min_overlap_cells", "must be >= 0");
  if (!(min_overlap_fraction >= 0. && min_overlap_fraction <= 1.))
    fail(prefix, "min_overlap_fraction", "must be in [0, 1]");
  if (!(min_agreement >= 0. && min_agreement <= 1.))
    fail(prefix, "min_agreement", "must be in [0, 1]");
  if (!(max_ambiguity >= 0. && max_ambiguity <= 1.))
    fail(prefix, "max_ambiguity", "must be in [0, 1]");
  if (min_wall_hits < 0) fail(prefix, "min_wall_hits", "must be >= 0");
  if (!(blur_sigma_cells >= 0.) || !std::isfinite(blur_sigma_cells))
    fail(prefix, "blur_sigma_cells", "must be finite and >= 0");
  if (wall_thickness_cells < 0 || wall_thickness_cells > 10)
    fail(prefix, "wall_thickness_cells", "must be in [0, 10]");
  if (!(period_s >= 0.) || !std::isfinite(period_s))
    fail(prefix, "period_s", "must be finite and >= 0");
  if (!(regrow_fraction >= 0. && regrow_fraction <= 10.))
    fail(prefix, "regrow_fraction", "must be in [0, 10]");
  if (!(sweep_step_deg > 0. && sweep_step_deg <= 90.))
    fail(prefix, "sweep_step_deg", "must be in (0, 90]");
  if (coarse_factor < 1 || coarse_factor > 16) fail(prefix, "coarse_factor", "must be in [1, 16]");
  if (refine_candidates < 2) fail(prefix, "refine_candidates", "must be >= 2");
  if (bnb_candidates < 0 || bnb_candidates > 256)
    fail(prefix, "bnb_candidates", "must be in [0, 256]");
  if (bnb_cell_factor < 1 || bnb_cell_factor > 8)
    fail(prefix, "bnb_cell_factor", "must be in [1, 8]");
  if (!(bnb_step_deg > 0. && bnb_step_deg <= 90.))
    fail(prefix, "bnb_step_deg", "must be in (0, 90]");
  if (!(min_margin >= 0. && min_margin <= 1.)) fail(prefix, "min_margin", "must be in [0, 1]");
  if (!(distinct_m > 0.) || !std::isfinite(distinct_m))
    fail(prefix, "distinct_m", "must be finite and > 0");
  if (!(distinct_deg > 0. && distinct_deg <= 180.))
    fail(prefix, "distinct_deg", "must be in (0, 180]");
  if (!(free_weight >= 0. && free_weight <= 1.)) fail(prefix, "free_weight", "must be in [0, 1]");
  if (!(max_conflict_fraction >= 0. && max_conflict_fraction <= 1.))
    fail(prefix, "max_conflict_fraction", "must be in [0, 1]");
  if (!(max_jackknife_deg > 0.) || !std::isfinite(max_jackknife_deg))
    fail(prefix, "max_jackknife_deg", "must be finite and > 0");
  if (!(conflict_weight >= 0. && conflict_weight <= 100.))
    fail(prefix, "conflict_weight", "must be in [0, 100]");
  if (!(scatter_weight >= 0. && scatter_weight <= 100.))
    fail(prefix, "scatter_weight", "must be in [0, 100]");
}

void MergeParams::validate() const {
  const std::string p = "merge";
  if (world_bounds) {
    world_bounds->validate("merge.world_bounds");
    if (world_bounds->width == 0 || world_bounds->height == 0)
      fail(p, "world_bounds", "must have a non-zero width and height");
  } else {
    if (!(resolution > 0.) || !std::isfinite(resolution))
      fail(p, "resolution", "must be finite and > 0");
    requireFinite(p, "anchor_x", anchor_x);
    requireFinite(p, "anchor_y", anchor_y);
    if (!(grow_step_m >= resolution) || !std::isfinite(grow_step_m))
      fail(p, "grow_step_m", "must be finite and >= resolution");
  }
  requireFinite(p, "map_occupied_logodds", map_occupied_logodds);
  requireFinite(p, "map_free_logodds", map_free_logodds);
  requireFinite(p, "occupied_logodds", occupied_logodds);
  requireFinite(p, "free_logodds", free_logodds);
  if (fusion == FusionMode::LogOdds) {
    if (!(free_logodds < occupied_logodds)) fail(p, "free_logodds", "must be < occupied_logodds");
    if (!(map_occupied_logodds > occupied_logodds))
      fail(p, "map_occupied_logodds",
           "must be > occupied_logodds (else one map cannot mark a wall)");
    if (!(map_free_logodds < free_logodds))
      fail(p, "map_free_logodds", "must be < free_logodds (else one map cannot mark free space)");
  }
  estimation.validate("merge.estimation");
  cleanup.validate("merge.cleanup");
}

}  // namespace tmrrt::octomap_merge
