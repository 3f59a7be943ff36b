// What an episode left unexplored, and why: the explorable cells no robot observed, grouped into
// connected regions, each with the pipeline's reason for not going there.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::assigner {
class ExplorationSystem;
}
namespace tmrrt::sim {
class Simulation;
}

namespace tmrrt::explore {

/// Why the pipeline did not explore a region, as read off its state at the end of the episode (the
/// first that applies, in this order).
enum class LeftoverReason {
  /// No frontier of the cleaned merged map within `kFrontierReach` of the region: the map shows
  /// nothing to explore there (known as occupied, trimmed away by the cleanup, or behind walls).
  NoFrontier,
  /// A frontier is there, but an entry of the invalid list is within invalid_distance of it.
  Invalid,
  /// A frontier is there, but neither the detectors nor the filter kept a frontier near it.
  NotDetected,
  /// The filter kept a frontier near it, but the strategy did not send a robot (its memory refused
  /// it, or the episode ended first).
  NotAssigned,
};
const char* toString(LeftoverReason r);

/// \brief One connected (8-neighbour) region of explorable cells nobody observed.
struct LeftoverRegion {
  std::size_t cells{0};
  Eigen::Vector2d centroid{0., 0.};  ///< [m] world frame (the truth's)
  LeftoverReason reason{LeftoverReason::NoFrontier};
};

/// \brief The unobserved explorable cells of an episode.
struct Leftover {
  std::size_t cells{0};                 ///< explorable cells no robot observed
  std::size_t cells_by_reason[4]{};     ///< index: LeftoverReason
  std::vector<LeftoverRegion> regions;  ///< largest first, at most kMaxRegions
  static constexpr std::size_t kMaxRegions = 8;
};

/// [m] how far from a region a frontier cell of the cleaned merged map is looked for.
constexpr double kFrontierReach = 1.0;

/// The regions and their reasons, read off the pipeline's state in its merged frame, which
/// truthFromMerged() relates to the truth (identity when no robot anchors the merge yet).
Leftover analyseLeftover(const sim::Simulation& sim, const assigner::ExplorationSystem& system);

/// The truth's world frame from the merged frame: anchored on the first robot whose frame is
/// known or the merge's reference; nullopt while none is placed.
std::optional<octomap_merge::Pose2D> truthFromMerged(const sim::Simulation& sim,
                                                     const assigner::ExplorationSystem& system);

}  // namespace tmrrt::explore
