// The map pairs of the pose-estimation benchmark, and a cache of them on disk: generating the
// pairs (random walks and ray-cast views on three buildings) takes 2-4 minutes per seed and
// estimating them about 1, so runs with other estimator parameters can load the same pairs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::octomap_merge::bench {

/// \brief Two robot maps of one building, each in its own frame, and the true transform.
struct Pair {
  std::string map;    ///< ground-truth map name
  double overlap{0};  ///< |A and B seen cells| / min(|A|, |B|)
  map2d::Map2D a, b;
  Pose2D a_from_b;           ///< true transform, b frame -> a frame
  Eigen::Vector2d b_centre;  ///< centroid of b's known cells in b's frame [m]
};

/// Writes `pairs` to directory `dir` (created if missing): `pairs.txt` (a header with `key`, then
/// one line per pair: map, overlap, a_from_b, b_centre) and each map as map_server trinary files
/// (map2d::saveMap, `pair<i>_a` / `_b`). Throws on I/O failure.
void savePairs(const std::string& dir, const std::string& key, const std::vector<Pair>& pairs);

/// Loads the pairs saved in `dir`; false when `dir/pairs.txt` does not exist. Throws
/// std::runtime_error when it exists but was written for another `key` (seed, pairs per bucket,
/// maps) or is malformed, map2d::MapFileError for a bad map file.
bool loadPairs(const std::string& dir, const std::string& key, std::vector<Pair>& pairs);

}  // namespace tmrrt::octomap_merge::bench
