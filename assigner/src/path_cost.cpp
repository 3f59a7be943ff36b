#include "tmrrt/assigner/path_cost.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace tmrrt::assigner {

namespace {
constexpr float kInfF = std::numeric_limits<float>::infinity();
}

PathCostField::PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                             double start_search_radius)
    : info_(map.info()) {
  const int w = map.width();
  const int h = map.height();
  dist_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), kInfF);
  if (map.empty() || !start.allFinite()) return;
  const double res = map.resolution();
  auto isFree = [&](int x, int y) { return map.get(x, y) == map2d::Cell::Free; };
  auto idx = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };

  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const map2d::CellIndex s = map.worldToCellUnchecked(start.x(), start.y());
  if (isFree(s.x, s.y)) {
    dist_[idx(s.x, s.y)] = 0.f;
    open.push({0.f, idx(s.x, s.y)});
  } else {
    const int n = static_cast<int>(std::ceil(start_search_radius / res));
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        const int x = s.x + dx;
        const int y = s.y + dy;
        if (!isFree(x, y)) continue;
        const double d = (map.cellToWorld(x, y) - start).norm();
        if (d > start_search_radius) continue;
        const float df = static_cast<float>(d);
        if (df < dist_[idx(x, y)]) {
          dist_[idx(x, y)] = df;
          open.push({df, idx(x, y)});
        }
      }
    }
  }
  const float straight = static_cast<float>(res);
  const float diagonal = static_cast<float>(res * std::sqrt(2.0));
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist_[i]) continue;
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx;
        const int ny = y + dy;
        if (!isFree(nx, ny)) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && (!isFree(x + dx, y) || !isFree(x, y + dy))) continue;
        const float nd = d + (diag ? diagonal : straight);
        if (nd < dist_[idx(nx, ny)]) {
          dist_[idx(nx, ny)] = nd;
          open.push({nd, idx(nx, ny)});
        }
      }
    }
  }
}

double PathCostField::cost(const Eigen::Vector2d& goal, double goal_tolerance) const {
  if (dist_.empty() || !goal.allFinite()) return std::numeric_limits<double>::infinity();
  const double res = info_.resolution;
  const int gx = static_cast<int>(std::floor((goal.x() - info_.origin_x) / res));
  const int gy = static_cast<int>(std::floor((goal.y() - info_.origin_y) / res));
  auto inBounds = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < info_.width && y < info_.height;
  };
  auto at = [&](int x, int y) { return dist_[static_cast<std::size_t>(y) * info_.width + x]; };
  if (inBounds(gx, gy) && std::isfinite(at(gx, gy))) return at(gx, gy);
  double best = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(std::ceil(goal_tolerance / res));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const int x = gx + dx;
      const int y = gy + dy;
      if (!inBounds(x, y) || !std::isfinite(at(x, y))) continue;
      const Eigen::Vector2d c(info_.origin_x + (x + 0.5) * res, info_.origin_y + (y + 0.5) * res);
      const double rest = (c - goal).norm();
      if (rest > goal_tolerance) continue;
      best = std::min(best, static_cast<double>(at(x, y)) + rest);
    }
  }
  return best;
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
