#include "tmrrt/assigner/path_cost.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace tmrrt::assigner {

namespace {
constexpr float kInfF = std::numeric_limits<float>::infinity();
}

PathCostGrid::PathCostGrid(const map2d::Map2D& map, double min_cell_size) {
  const double map_res = map.resolution();
  const int f =
      map.empty() ? 1 : std::max(1, static_cast<int>(std::floor(min_cell_size / map_res + 1e-9)));
  info = map.info();
  info.width = (map.width() + f - 1) / f;
  info.height = (map.height() + f - 1) / f;
  info.resolution = map_res * f;
  stride = static_cast<std::size_t>(info.width) + 2;
  const std::size_t cells = stride * (static_cast<std::size_t>(info.height) + 2);
  if (cells > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("PathCostField: a map of " + std::to_string(cells) +
                            " cells is too large");
  free.assign(cells, 0);
  for (int y = 0; y < info.height; ++y) {
    for (int x = 0; x < info.width; ++x) {
      bool all = (x + 1) * f <= map.width() && (y + 1) * f <= map.height();
      for (int j = 0; all && j < f; ++j)
        for (int i = 0; all && i < f; ++i)
          all = map.cellUnchecked(x * f + i, y * f + j) == map2d::Cell::Free;
      free[padded(x, y)] = all;
    }
  }
}

PathCostField::PathCostField(const map2d::Map2D& map, const Eigen::Vector2d& start,
                             double start_search_radius, double min_cell_size) {
  auto grid = std::make_shared<const PathCostGrid>(map, min_cell_size);
  if (map.empty()) {  // a field that answers +inf everywhere
    grid_ = grid;
    dist_.assign(grid->free.size(), kInfF);
    return;
  }
  this->start(std::move(grid), start, start_search_radius);
}

void PathCostField::push(float d, std::size_t i) const {
  open_.push_back({d, static_cast<std::uint32_t>(i)});
  std::push_heap(open_.begin(), open_.end(), std::greater<Item>());
}

void PathCostField::start(std::shared_ptr<const PathCostGrid> grid, const Eigen::Vector2d& start,
                          double start_search_radius) {
  grid_ = std::move(grid);
  const PathCostGrid& g = *grid_;
  dist_.assign(g.free.size(), kInfF);
  open_.clear();
  if (!start.allFinite()) return;
  const double res = g.info.resolution;
  straight_ = static_cast<float>(res);
  diagonal_ = static_cast<float>(res * std::sqrt(2.0));
  auto centre = [&](int x, int y) {
    return Eigen::Vector2d(g.info.origin_x + (x + 0.5) * res, g.info.origin_y + (y + 0.5) * res);
  };
  const int sx = static_cast<int>(std::floor((start.x() - g.info.origin_x) / res));
  const int sy = static_cast<int>(std::floor((start.y() - g.info.origin_y) / res));
  if (g.isFree(sx, sy)) {
    dist_[g.padded(sx, sy)] = 0.f;
    push(0.f, g.padded(sx, sy));
    return;
  }
  const int n = static_cast<int>(std::ceil(start_search_radius / res));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const int x = sx + dx;
      const int y = sy + dy;
      if (!g.isFree(x, y)) continue;
      const double d = (centre(x, y) - start).norm();
      if (d > start_search_radius) continue;
      const float df = static_cast<float>(d);
      if (df < dist_[g.padded(x, y)]) {
        dist_[g.padded(x, y)] = df;
        push(df, g.padded(x, y));
      }
    }
  }
}

void PathCostField::settle(double bound, std::size_t until) const {
  const auto row = static_cast<std::ptrdiff_t>(grid_->stride);
  const std::uint8_t* free = grid_->free.data();
  while (!open_.empty() && open_.front().first < bound) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<Item>());
    const auto [d, i] = open_.back();
    open_.pop_back();
    if (d > dist_[i]) continue;
    // Neighbours in row order (as the map's rows run); a diagonal step needs both side cells free.
    for (std::ptrdiff_t dy = -1; dy <= 1; ++dy) {
      for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const std::size_t j = i + dy * row + dx;
        if (!free[j]) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && (!free[i + dx] || !free[i + dy * row])) continue;
        const float nd = d + (diag ? diagonal_ : straight_);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          push(nd, j);
        }
      }
    }
    if (i == until) return;
  }
}

double PathCostField::cost(const Eigen::Vector2d& goal, double goal_tolerance) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!valid() || !goal.allFinite()) return kInf;
  const PathCostGrid& grid = *grid_;
  const map2d::GridInfo& info = grid.info;
  const double res = info.resolution;
  const int gx = static_cast<int>(std::floor((goal.x() - info.origin_x) / res));
  const int gy = static_cast<int>(std::floor((goal.y() - info.origin_y) / res));
  auto inBounds = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < info.width && y < info.height;
  };
  // A free goal cell: its cost is final once the search has passed it (or ended without it).
  if (grid.isFree(gx, gy)) {
    const std::size_t g = grid.padded(gx, gy);
    const bool settled = !open_.empty() ? open_.front().first >= dist_[g] : true;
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
        if (!inBounds(x, y) || !std::isfinite(dist_[grid.padded(x, y)])) continue;
        const Eigen::Vector2d c(info.origin_x + (x + 0.5) * res, info.origin_y + (y + 0.5) * res);
        const double rest = (c - goal).norm();
        if (rest > goal_tolerance) continue;
        best = std::min(best, static_cast<double>(dist_[grid.padded(x, y)]) + rest);
      }
    }
    return best;
  };
  for (;;) {
    const double best = bestWithin();
    if (open_.empty() || open_.front().first >= best) return best;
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
    if (grid_map_ != map || grid_revision_ != map->revision() || !grid_) {  // one per revision
      grid_ = std::make_shared<const PathCostGrid>(*map);
      grid_map_ = map;
      grid_revision_ = map->revision();
    }
    if (map->empty())
      e.field = PathCostField(*map, start);
    else
      e.field.start(grid_, start);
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
