// The acceptance rules of a start-pose estimate: why it is refused, from its quality figures.
#pragma once

#include <string>

#include "tmrrt/octomap_merge/params.h"
#include "tmrrt/octomap_merge/pose_estimation.h"

namespace tmrrt::octomap_merge::detail {

/// Feature fit alone (`map_search` off): the reason the estimate is refused, "" when it is
/// accepted. Rules in order: scale, inliers, confidence, inlier ratio, overlap, a second transform
/// with nearly as many inliers, wall hits, wall agreement.
std::string featureFitRefusal(const EstimateQuality& q, const EstimationParams& params);

/// Map search: the reason the best candidate is refused, "" when it is accepted. Rules in order:
/// its map score, overlap (cells and fraction), wall hits, wall agreement, structural conflicts
/// against its `matched_wall_hits`, the margin over the runner-up (`q.confidence`), the jackknife
/// angle spread.
std::string mapSearchRefusal(const EstimateQuality& q, int matched_wall_hits,
                             const EstimationParams& params);

}  // namespace tmrrt::octomap_merge::detail
