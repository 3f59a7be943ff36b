// MapMerger's per-robot state (internal to octomap_merge: map_merger.cpp merges,
// map_merger_estimation.cpp estimates the unknown transforms).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/octomap_merge/map_merger.h"

namespace tmrrt::octomap_merge {

/// Per-robot input, pose state and cached warped layer.
struct MapMerger::Slot {
  bool set{false};
  RobotInput input;
  bool force{false};
  // Estimated pose (kept across merges).
  std::optional<Pose2D> estimate;
  std::optional<EstimateQuality> accepted;
  int attempts{0};
  double last_attempt_time{-std::numeric_limits<double>::infinity()};
  TransformEstimate last_attempt;
  double best_confidence{0.};
  std::uint64_t attempt_map_rev{0};
  std::uint64_t attempt_anchor_version{0};
  const map2d::Map2D* attempt_map_ptr{nullptr};
  std::size_t attempt_known{0};            ///< [cells] its map's known cells at the last attempt
  std::size_t attempt_reference_known{0};  ///< [cells] the other merged maps' known cells then
  std::uint64_t generation{0};             ///< bumps when the estimate is forgotten
  // Resolved this merge.
  std::optional<Pose2D> pose;
  PoseSource source{PoseSource::Pending};
  // Cache.
  bool cached{false};
  const map2d::Map2D* cached_map{nullptr};
  std::uint64_t cached_rev{0};
  map2d::GridInfo cached_info;
  const cv::Mat* cached_lo{nullptr};
  Pose2D cached_pose;
  std::uint64_t cached_grid_version{0};
  cv::Rect roi;
  cv::Mat state;                             ///< CV_8U states over roi
  cv::Mat log_odds;                          ///< CV_32F over roi (FusionMode::LogOdds only)
  std::vector<map2d::TileStamp> seen_tiles;  ///< the map's tile stamps when last warped (tiled)
  bool rewarped{false};
  bool in_merge{false};

  void forgetEstimate() {
    ++generation;
    estimate.reset();
    accepted.reset();
    attempts = 0;
    attempt_map_ptr = nullptr;
    attempt_known = attempt_reference_known = 0;
    best_confidence = 0.;
    last_attempt_time = -std::numeric_limits<double>::infinity();
    last_attempt = {};
  }
  bool hasKnownCells() const { return knownCells() > 0; }
  std::size_t knownCells() const {
    if (!input.map || input.map->empty()) return 0;
    return input.map->raster().size() - input.map->count(map2d::Cell::Unknown);
  }
};

}  // namespace tmrrt::octomap_merge
