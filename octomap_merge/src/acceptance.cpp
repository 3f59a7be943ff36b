#include "acceptance.h"

#include <cmath>
#include <sstream>

namespace tmrrt::octomap_merge::detail {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string below(const std::string& what, int value, const std::string& rule, int limit) {
  return what + " " + std::to_string(value) + " < " + rule + " " + std::to_string(limit);
}

std::string below(const std::string& what, double value, const std::string& rule, double limit) {
  return what + " " + fmt(value) + " < " + rule + " " + fmt(limit);
}

}  // namespace

std::string featureFitRefusal(const EstimateQuality& q, const EstimationParams& p) {
  if (std::abs(q.scale - 1.) > p.max_scale_deviation)
    return "scale " + fmt(q.scale) + " too far from 1";
  if (q.inliers < p.min_inliers) return below("inliers", q.inliers, "min_inliers", p.min_inliers);
  if (q.confidence < p.min_confidence)
    return below("confidence", q.confidence, "min_confidence", p.min_confidence);
  if (q.inlier_ratio < p.min_inlier_ratio)
    return below("inlier ratio", q.inlier_ratio, "min_inlier_ratio", p.min_inlier_ratio);
  if (q.overlap_cells < p.min_overlap_cells)
    return "overlap " + std::to_string(q.overlap_cells) + " cells < min_overlap_cells " +
           std::to_string(p.min_overlap_cells);
  if (q.second_inliers > p.max_ambiguity * q.inliers)
    return "ambiguous: a second transform has " + std::to_string(q.second_inliers) +
           " inliers (> max_ambiguity " + fmt(p.max_ambiguity) + " x " + std::to_string(q.inliers) +
           ")";
  if (q.wall_hits < p.min_wall_hits)
    return below("wall hits", q.wall_hits, "min_wall_hits", p.min_wall_hits);
  if (q.agreement < p.min_agreement)
    return below("wall agreement", q.agreement, "min_agreement", p.min_agreement);
  return "";
}

std::string mapSearchRefusal(const EstimateQuality& q, int matched_wall_hits,
                             const EstimationParams& p) {
  if (q.score <= 0.) return "best map score " + fmt(q.score) + " <= 0";
  if (q.overlap_cells < p.min_overlap_cells)
    return "overlap " + std::to_string(q.overlap_cells) + " cells < min_overlap_cells " +
           std::to_string(p.min_overlap_cells);
  if (q.overlap_fraction < p.min_overlap_fraction)
    return below("overlap fraction", q.overlap_fraction, "min_overlap_fraction",
                 p.min_overlap_fraction);
  if (q.wall_hits < p.min_wall_hits)
    return below("wall hits", q.wall_hits, "min_wall_hits", p.min_wall_hits);
  if (q.agreement < p.min_agreement)
    return below("wall agreement", q.agreement, "min_agreement", p.min_agreement);
  if (q.structural_conflicts > p.max_conflict_fraction * 0.5 * matched_wall_hits)
    return "inconsistent: " + std::to_string(q.structural_conflicts) +
           " wall cells across free space (> max_conflict_fraction " +
           fmt(p.max_conflict_fraction) + " x " + std::to_string(matched_wall_hits / 2) +
           " matched wall cells)";
  if (q.confidence < p.min_margin)
    return "ambiguous: margin 1 - " + fmt(q.second_score) + " / " + fmt(q.score) + " = " +
           fmt(q.confidence) + " < min_margin " + fmt(p.min_margin);
  if (q.jackknife_deg > p.max_jackknife_deg)
    return "imprecise: jackknife angle sd " + fmt(q.jackknife_deg) + " deg > max_jackknife_deg " +
           fmt(p.max_jackknife_deg);
  return "";
}

}  // namespace tmrrt::octomap_merge::detail
