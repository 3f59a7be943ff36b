#include "tmrrt/ompl_frontier/partial_map.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace tmrrt::ompl_frontier {

using map2d::Cell;
using map2d::CellIndex;

CellIndex defaultStart(const map2d::Map2D& truth) {
  if (truth.empty() || truth.count(Cell::Free) == 0)
    throw std::invalid_argument("defaultStart: the map has no free cell");
  const cv::Mat grid(truth.height(), truth.width(), CV_8SC1,
                     const_cast<std::int8_t*>(truth.raster().data()));
  cv::Mat free_mask, labels, stats, centroids;
  cv::compare(grid, static_cast<int>(Cell::Free), free_mask, cv::CMP_EQ);
  const int n = cv::connectedComponentsWithStats(free_mask, labels, stats, centroids, 4, CV_32S);
  int best_label = 1;
  for (int l = 2; l < n; ++l)
    if (stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(best_label, cv::CC_STAT_AREA))
      best_label = l;
  // Clearance [cells] of each free cell: distance to the nearest cell that is not free.
  cv::Mat clearance;
  cv::Mat padded;
  cv::copyMakeBorder(free_mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  float max_clearance = 0.f;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x)
      if (labels.at<int>(y, x) == best_label)
        max_clearance = std::max(max_clearance, clearance.at<float>(y + 1, x + 1));
  const double wanted =
      std::min(1.0 / truth.resolution(), 0.5 * static_cast<double>(max_clearance));
  const double cx = 0.5 * (truth.width() - 1), cy = 0.5 * (truth.height() - 1);
  CellIndex best{0, 0};
  double best_d = std::numeric_limits<double>::infinity();
  for (int y = 0; y < truth.height(); ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < truth.width(); ++x) {
      if (row[x] != best_label || clearance.at<float>(y + 1, x + 1) < wanted) continue;
      const double d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (d < best_d) {
        best_d = d;
        best = {x, y};
      }
    }
  }
  return best;
}

double defaultKnownRadius(const map2d::Map2D& truth) {
  int x0 = truth.width(), y0 = truth.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x)
      if (truth.cellUnchecked(x, y) == Cell::Free) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  if (x1 < 0) return 0.;
  return 0.3 * std::max(x1 - x0 + 1, y1 - y0 + 1) * truth.resolution();
}

map2d::Map2D partiallyExplored(const map2d::Map2D& truth, const CellIndex& start, double radius) {
  if (!std::isfinite(radius) || radius < 0.)
    throw std::invalid_argument("partiallyExplored: parameter 'radius' must be finite and >= 0");
  if (!truth.inBounds(start) || truth.cellUnchecked(start.x, start.y) != Cell::Free)
    throw std::invalid_argument("partiallyExplored: parameter 'start' (" + std::to_string(start.x) +
                                ", " + std::to_string(start.y) + ") is not a free cell of the map");
  const int w = truth.width(), h = truth.height();
  const double r_cells = radius / truth.resolution();
  const double r2 = r_cells * r_cells + 1e-9;
  std::vector<std::int8_t> out(static_cast<std::size_t>(w) * h,
                               static_cast<std::int8_t>(Cell::Unknown));
  auto idx = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  std::deque<CellIndex> queue{start};
  out[idx(start.x, start.y)] = static_cast<std::int8_t>(Cell::Free);
  const int dx4[] = {1, -1, 0, 0}, dy4[] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    for (int oy = -1; oy <= 1; ++oy)  // walls seen from this cell
      for (int ox = -1; ox <= 1; ++ox) {
        const int x = c.x + ox, y = c.y + oy;
        if (truth.inBounds(x, y) && truth.cellUnchecked(x, y) == Cell::Occupied)
          out[idx(x, y)] = static_cast<std::int8_t>(Cell::Occupied);
      }
    for (int k = 0; k < 4; ++k) {
      const int x = c.x + dx4[k], y = c.y + dy4[k];
      if (!truth.inBounds(x, y) || out[idx(x, y)] != static_cast<std::int8_t>(Cell::Unknown))
        continue;
      if (truth.cellUnchecked(x, y) != Cell::Free) continue;
      const double ddx = x - start.x, ddy = y - start.y;
      if (ddx * ddx + ddy * ddy > r2) continue;
      out[idx(x, y)] = static_cast<std::int8_t>(Cell::Free);
      queue.push_back({x, y});
    }
  }
  map2d::Map2D map(truth.info());
  map.assign(out);
  return map;
}

}  // namespace tmrrt::ompl_frontier
