// Exhaustive frontier extraction: every free cell next to unknown space, in connected clusters.
// Ground truth for the recall of the sampling detectors, and an alternative detector.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// \brief One 8-connected cluster of frontier cells.
struct FrontierCluster {
  std::vector<map2d::CellIndex> cells;
  Eigen::Vector2d centroid{0., 0.};  ///< [m] mean of the cell centres
  std::size_t size() const { return cells.size(); }
};

/// CV_8UC1 mask (rows = map rows y, not flipped): 255 at free cells with an unknown 8-neighbour.
/// Cells outside the map count as unknown.
cv::Mat frontierMask(const map2d::Map2D& map);

/// All frontier clusters (cv::connectedComponentsWithStats, 8-connectivity) of at least
/// `min_cluster_size` cells, largest first (ties: by first cell). Throws std::invalid_argument
/// naming `min_cluster_size` if it is < 1.
std::vector<FrontierCluster> extractFrontiers(const map2d::Map2D& map, int min_cluster_size = 1);

/// \brief Recall of frontier clusters by a set of detected points.
///
/// A cluster is recalled when the cell of some point has its centre within `radius` [m] of the
/// centre of one of the cluster's cells (the benchmark uses 2 cells). Build once per map, score
/// many point sets.
class ClusterRecall {
 public:
  ClusterRecall(const map2d::Map2D& map, const std::vector<FrontierCluster>& clusters,
                double radius);
  /// Number of clusters recalled by `points` [m].
  std::size_t recalled(const std::vector<Eigen::Vector2d>& points) const;
  /// recalled / clusters (1 when there is no cluster).
  double recall(const std::vector<Eigen::Vector2d>& points) const;
  std::size_t clusterCount() const { return clusters_; }

 private:
  map2d::GridInfo info_;
  std::vector<int> labels_;  ///< cluster index per cell, -1 elsewhere
  std::vector<map2d::CellIndex> offsets_;
  std::size_t clusters_{0};
};

}  // namespace tmrrt::ompl_frontier
