#include "tmrrt/ompl_frontier/frontier_extraction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tmrrt/ompl_frontier/validity_checker.h"

namespace tmrrt::ompl_frontier {

using map2d::Cell;
using map2d::CellIndex;

cv::Mat frontierMask(const map2d::Map2D& map) {
  cv::Mat out = cv::Mat::zeros(map.height(), map.width(), CV_8UC1);
  if (map.empty()) return out;
  const cv::Mat grid(map.height(), map.width(), CV_8SC1,
                     const_cast<std::int8_t*>(map.raster().data()));
  cv::Mat free_mask, unknown_mask, near_unknown;
  cv::compare(grid, static_cast<int>(Cell::Free), free_mask, cv::CMP_EQ);
  cv::compare(grid, static_cast<int>(Cell::Unknown), unknown_mask, cv::CMP_EQ);
  // Outside the map is unknown: dilate with a border of 255.
  cv::dilate(unknown_mask, near_unknown, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}),
             cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::bitwise_and(free_mask, near_unknown, out);
  return out;
}

std::vector<FrontierCluster> extractFrontiers(const map2d::Map2D& map, int min_cluster_size) {
  if (min_cluster_size < 1)
    throw std::invalid_argument(
        "extractFrontiers: parameter 'min_cluster_size' must be >= 1, got " +
        std::to_string(min_cluster_size));
  std::vector<FrontierCluster> out;
  if (map.empty()) return out;
  const cv::Mat mask = frontierMask(map);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<int> index(static_cast<std::size_t>(n), -1);  // label -> position in `out`
  for (int l = 1; l < n; ++l) {
    const int area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (area < min_cluster_size) continue;
    index[static_cast<std::size_t>(l)] = static_cast<int>(out.size());
    FrontierCluster c;
    c.cells.reserve(static_cast<std::size_t>(area));
    // OpenCV's centroid is the mean cell index; a cell's centre is at index + 0.5.
    c.centroid =
        map.origin() + (Eigen::Vector2d(centroids.at<double>(l, 0), centroids.at<double>(l, 1)) +
                        Eigen::Vector2d(0.5, 0.5)) *
                           map.resolution();
    out.push_back(std::move(c));
  }
  for (int y = 0; y < map.height(); ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < map.width(); ++x)
      if (row[x] > 0 && index[static_cast<std::size_t>(row[x])] >= 0)
        out[static_cast<std::size_t>(index[static_cast<std::size_t>(row[x])])].cells.push_back(
            {x, y});
  }
  std::stable_sort(out.begin(), out.end(), [](const FrontierCluster& a, const FrontierCluster& b) {
    return a.size() > b.size();
  });
  return out;
}

ClusterRecall::ClusterRecall(const map2d::Map2D& map, const std::vector<FrontierCluster>& clusters,
                             double radius)
    : info_(map.info()),
      labels_(static_cast<std::size_t>(map.width()) * map.height(), -1),
      clusters_(clusters.size()) {
  if (!std::isfinite(radius) || radius < 0.)
    throw std::invalid_argument("ClusterRecall: parameter 'radius' must be finite and >= 0");
  offsets_ = discOffsets(radius, map.resolution());
  offsets_.push_back({0, 0});
  for (std::size_t i = 0; i < clusters.size(); ++i)
    for (const CellIndex& c : clusters[i].cells)
      if (map.inBounds(c))
        labels_[static_cast<std::size_t>(c.y) * info_.width + c.x] = static_cast<int>(i);
}

std::size_t ClusterRecall::recalled(const std::vector<Eigen::Vector2d>& points) const {
  std::vector<char> hit(clusters_, 0);
  std::size_t n = 0;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    const double fx = std::floor((p.x() - info_.origin_x) / info_.resolution);
    const double fy = std::floor((p.y() - info_.origin_y) / info_.resolution);
    if (fx < -1e6 || fy < -1e6 || fx > 1e6 || fy > 1e6) continue;
    const int px = static_cast<int>(fx), py = static_cast<int>(fy);
    for (const CellIndex& o : offsets_) {
      const int x = px + o.x, y = py + o.y;
      if (x < 0 || y < 0 || x >= info_.width || y >= info_.height) continue;
      const int l = labels_[static_cast<std::size_t>(y) * info_.width + x];
      if (l >= 0 && !hit[static_cast<std::size_t>(l)]) {
        hit[static_cast<std::size_t>(l)] = 1;
        ++n;
      }
    }
  }
  return n;
}

double ClusterRecall::recall(const std::vector<Eigen::Vector2d>& points) const {
  return clusters_ == 0 ? 1.
                        : static_cast<double>(recalled(points)) / static_cast<double>(clusters_);
}

}  // namespace tmrrt::ompl_frontier
