#include "tmrrt/assigner/path_cost.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace tmrrt::assigner {

namespace {
constexpr float kInfF = std::numeric_limits<float>::infinity();
}

PathCostField::PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                             double start_search_radius, double min_cell_size) {
  // The search grid: blocks of f x f map cells, each free when all its cells are.
  const double map_res = map.resolution();
  const int f =
      map.empty() ? 1 : std::max(1, static_cast<int>(std::floor(min_cell_size / map_res + 1e-9)));
  info_ = map.info();
  info_.width = (map.width() + f - 1) / f;
  info_.height = (map.height() + f - 1) / f;
  info_.resolution = map_res * f;
  const int w = info_.width;
  const int h = info_.height;
  stride_ = static_cast<std::size_t>(w) + 2;
  const std::size_t cells = stride_ * (static_cast<std::size_t>(h) + 2);
  if (cells > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("PathCostField: a map of " + std::to_string(cells) +
                            " cells is too large");
  dist_.assign(cells, kInfF);
  free_.assign(cells, 0);
  if (map.empty() || !start.allFinite()) return;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool all = (x + 1) * f <= map.width() && (y + 1) * f <= map.height();
      for (int j = 0; all && j < f; ++j)
        for (int i = 0; all && i < f; ++i)
          all = map.cellUnchecked(x * f + i, y * f + j) == map2d::Cell::Free;
      free_[padded(x, y)] = all;
    }
  }
  const double res = info_.resolution;
  straight_ = static_cast<float>(res);
  diagonal_ = static_cast<float>(res * std::sqrt(2.0));
  auto isFree = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && free_[padded(x, y)];
  };
  auto centre = [&](int x, int y) {
    return Eigen::Vector2d(info_.origin_x + (x + 0.5) * res, info_.origin_y + (y + 0.5) * res);
  };

  const int sx = static_cast<int>(std::floor((start.x() - info_.origin_x) / res));
  const int sy = static_cast<int>(std::floor((start.y() - info_.origin_y) / res));
  if (isFree(sx, sy)) {
    dist_[padded(sx, sy)] = 0.f;
    open_.push({0.f, static_cast<std::uint32_t>(padded(sx, sy))});
    return;
  }
  const int n = static_cast<int>(std::ceil(start_search_radius / res));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const int x = sx + dx;
      const int y = sy + dy;
      if (!isFree(x, y)) continue;
      const double d = (centre(x, y) - start).norm();
      if (d > start_search_radius) continue;
      const float df = static_cast<float>(d);
      if (df < dist_[padded(x, y)]) {
        dist_[padded(x, y)] = df;
        open_.push({df, static_cast<std::uint32_t>(padded(x, y))});
      }
    }
  }
}

void PathCostField::settle(double bound, std::size_t until) const {
  const auto row = static_cast<std::ptrdiff_t>(stride_);
  while (!open_.empty() && open_.top().first < bound) {
    const auto [d, i] = open_.top();
    open_.pop();
    if (d > dist_[i]) continue;
    // Neighbours in row order (as the map's rows run); a diagonal step needs both side cells free.
    for (std::ptrdiff_t dy = -1; dy <= 1; ++dy) {
      for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const std::size_t j = i + dy * row + dx;
        if (!free_[j]) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && (!free_[i + dx] || !free_[i + dy * row])) continue;
        const float nd = d + (diag ? diagonal_ : straight_);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          open_.push({nd, static_cast<std::uint32_t>(j)});
        }
      }
    }
    if (i == until) return;
  }
}

double PathCostField::cost(const Eigen::Vector2d& goal, double goal_tolerance) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (dist_.empty() || !goal.allFinite()) return kInf;
  const double res = info_.resolution;
  const int gx = static_cast<int>(std::floor((goal.x() - info_.origin_x) / res));
  const int gy = static_cast<int>(std::floor((goal.y() - info_.origin_y) / res));
  auto inBounds = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < info_.width && y < info_.height;
  };
  // A free goal cell: its cost is final once the search has passed it (or ended without it).
  if (inBounds(gx, gy) && free_[padded(gx, gy)]) {
    const std::size_t g = padded(gx, gy);
    const bool settled = !open_.empty() ? open_.top().first >= dist_[g] : true;
    if (!settled) settle(kInf, g);
    if (std::isfinite(dist_[g])) return dist_[g];
  }
  // The best cell within the tolerance. Cells not yet settled cost at least open_'s top, so once
  // the top is past the best candidate from the tentative costs, that candidate is the answer.
  const int n = static_cast<int>(std::ceil(goal_tolerance / res));
  auto bestWithin = [&] {
    double best = kInf;
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        const int x = gx + dx;
        const int y = gy + dy;
        if (!inBounds(x, y) || !std::isfinite(dist_[padded(x, y)])) continue;
        const Eigen::Vector2d c(info_.origin_x + (x + 0.5) * res, info_.origin_y + (y + 0.5) * res);
        const double rest = (c - goal).norm();
        if (rest > goal_tolerance) continue;
        best = std::min(best, static_cast<double>(dist_[padded(x, y)]) + rest);
      }
    }
    return best;
  };
  for (;;) {
    const double best = bestWithin();
    if (open_.empty() || open_.top().first >= best) return best;
    settle(best);
  }
}

const PathCostField& PathCostCache::field(std::size_t i,
                                          const std::shared_ptr<const map2d::Map2D>& map,
                                          const Eigen::Vector2d& start) {
  if (entries_.size() <= i) entries_.resize(i + 1);
  Entry& e = entries_[i];
  const map2d::CellIndex s =
      map ? map->worldToCellUnchecked(start.x(), start.y()) : map2d::CellIndex{};
  if (!map) {
    e = Entry{};
    return e.field;
  }
  if (e.map != map || e.revision != map->revision() || e.start != s || !e.field.valid()) {
    e.map = map;
    e.revision = map->revision();
    e.start = s;
    e.field = PathCostField(*map, start);
    ++computations_;
  }
  return e.field;
}

double NavigationCost::cost(std::size_t i, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                            const std::shared_ptr<const map2d::Map2D>& map) {
  if (mode_ == CostMode::Euclidean || !map) return (to - from).norm();
  return cache_.field(i, map, from).cost(to);
}

}  // namespace tmrrt::assigner
