#include "tmrrt/assigner/frontier_targets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "tmrrt/assigner/map_queries.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/grid_traversal.h"

namespace tmrrt::assigner {
namespace {

/// No occupied cell lies closer than `clear_cells` [cells] to cell `c` (centre to centre), the
/// distance in single precision as cv::distanceTransform's precise L2 gives it.
bool clearOfObstacles(const map2d::Map2D& map, const map2d::CellIndex& c, double clear_cells) {
  const int r = static_cast<int>(std::ceil(clear_cells));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int x = c.x + dx, y = c.y + dy;
      if (!map.inBounds(x, y) || map.cellUnchecked(x, y) != map2d::Cell::Occupied) continue;
      if (std::sqrt(static_cast<float>(dx * dx + dy * dy)) < clear_cells) return false;
    }
  }
  return true;
}

/// The unknown cells a LiDAR at `p` would see (`rays` rays within `range` [m], each stopped by the
/// first occupied cell), each once, for which counts(cell) holds, times the cell area [m^2].
template <typename Counts>
double visibleArea(const map2d::Map2D& map, const Eigen::Vector2d& p, double range, int rays,
                   Counts&& counts) {
  if (map.empty() || rays < 1) return 0.;
  const auto& info = map.info();
  // Cells seen, on a (2n+1)^2 window around p.
  const int n = static_cast<int>(std::ceil(range / map.resolution())) + 1;
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(2 * n + 1) * (2 * n + 1), 0);
  std::size_t unknown = 0;
  for (int k = 0; k < rays; ++k) {
    const double a = 2. * M_PI * k / rays;
    const Eigen::Vector2d end = p + range * Eigen::Vector2d(std::cos(a), std::sin(a));
    ompl_frontier::traverseSegment(info, p, end, [&](const map2d::CellIndex& q, double) {
      const map2d::Cell cell = map.get(q.x, q.y);
      if (cell == map2d::Cell::Occupied) return false;
      if (std::abs(q.x - c.x) > n || std::abs(q.y - c.y) > n) return false;
      auto& s = seen[static_cast<std::size_t>(q.y - c.y + n) * (2 * n + 1) + (q.x - c.x + n)];
      if (cell == map2d::Cell::Unknown && !s && counts(q)) ++unknown;
      s = 1;
      return true;
    });
  }
  return static_cast<double>(unknown) * map.resolution() * map.resolution();
}

}  // namespace

std::vector<std::uint8_t> deepUnknownCells(const map2d::Map2D& map, double depth) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(map.width()) * map.height(), 0);
  if (map.empty()) return out;
  cv::Mat unknown(map.height(), map.width(), CV_8U, out.data());  // a view of `out`
  for (int y = 0; y < map.height(); ++y) {
    auto* row = unknown.ptr<std::uint8_t>(y);
    for (int x = 0; x < map.width(); ++x)
      row[x] = map.cellUnchecked(x, y) == map2d::Cell::Unknown ? 255 : 0;
  }
  const int k = static_cast<int>(std::ceil(depth / map.resolution() - 1e-9));
  if (k <= 0) return out;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * k + 1, 2 * k + 1));
  cv::erode(unknown, unknown, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  return out;
}

double visibleUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p, double range, int rays,
                          const std::vector<std::uint8_t>* counted) {
  const std::size_t width = static_cast<std::size_t>(map.width());
  return visibleArea(map, p, range, rays, [&](const map2d::CellIndex& q) {
    return !counted || !map.inBounds(q.x, q.y) ||
           (*counted)[static_cast<std::size_t>(q.y) * width + q.x] != 0;
  });
}

double visibleDeepUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p, double range,
                              int rays, double depth) {
  const int k = std::max(0, static_cast<int>(std::ceil(depth / map.resolution() - 1e-9)));
  return visibleArea(map, p, range, rays, [&](const map2d::CellIndex& q) {
    for (int y = q.y - k; y <= q.y + k; ++y)
      for (int x = q.x - k; x <= q.x + k; ++x)
        if (map.get(x, y) != map2d::Cell::Unknown) return false;
    return true;
  });
}

std::vector<FrontierTarget> frontierTargets(const map2d::Map2D& map, const TargetParams& p) {
  std::vector<FrontierTarget> out;
  if (map.empty()) return out;
  const double res = map.resolution();
  const double clear_cells = p.clearance / res;
  const std::vector<std::uint8_t> deep = p.visible_gain && p.unknown_depth > 0.
                                             ? deepUnknownCells(map, p.unknown_depth)
                                             : std::vector<std::uint8_t>{};
  for (const auto& cluster : ompl_frontier::extractFrontiers(map, std::max(1, p.min_cells))) {
    // Segments: the cluster's cells binned into squares of segment_length.
    std::map<std::pair<int, int>, std::vector<map2d::CellIndex>> bins;
    for (const map2d::CellIndex& c : cluster.cells) {
      const Eigen::Vector2d w = map.cellToWorld(c);
      bins[{static_cast<int>(std::floor(w.x() / p.segment_length)),
            static_cast<int>(std::floor(w.y() / p.segment_length))}]
          .push_back(c);
    }
    for (const auto& [key, cells] : bins) {
      if (static_cast<int>(cells.size()) * 2 < p.min_cells) continue;  // a sliver of a cluster
      Eigen::Vector2d mean(0., 0.);
      for (const auto& c : cells) mean += map.cellToWorld(c);
      mean /= static_cast<double>(cells.size());
      const map2d::CellIndex* best = nullptr;
      bool best_clear = false;
      double best_d = std::numeric_limits<double>::infinity();
      for (const auto& c : cells) {
        const bool clear = clearOfObstacles(map, c, clear_cells);
        const double d = (map.cellToWorld(c) - mean).norm();
        if ((clear && !best_clear) || (clear == best_clear && d < best_d))
          best = &c, best_clear = clear, best_d = d;
      }
      FrontierTarget t;
      t.position = map.cellToWorld(*best);
      t.cells = cells.size();
      t.gain = p.visible_gain
                   ? visibleUnknownArea(map, t.position, p.sensor_range, std::max(8, p.gain_rays),
                                        deep.empty() ? nullptr : &deep)
                   : informationGain(map, t.position, p.sensor_range);
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace tmrrt::assigner
