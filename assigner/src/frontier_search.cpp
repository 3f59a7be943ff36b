#include "tmrrt/assigner/frontier_search.h"

#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace tmrrt::assigner {

namespace {

using map2d::Cell;

/// explore_lite compares costmap values: FREE 0 < LETHAL 254 < NO_INFORMATION 255.
int costValue(Cell c) {
  switch (c) {
    case Cell::Free:
      return 0;
    case Cell::Occupied:
      return 254;
    case Cell::Unknown:
      break;
  }
  return 255;
}

}  // namespace

std::vector<GridFrontier> searchFrontiers(const map2d::Map2D& map, const Eigen::Vector2d& robot,
                                          double min_size) {
  std::vector<GridFrontier> out;
  if (map.empty() || !robot.allFinite()) return out;
  const int w = map.width();
  const int h = map.height();
  const double res = map.resolution();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  auto idx = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  auto cell = [&](std::size_t i) {
    return map.cellUnchecked(static_cast<int>(i % w), static_cast<int>(i / w));
  };
  const int dx4[4] = {1, -1, 0, 0};
  const int dy4[4] = {0, 0, 1, -1};

  auto c0 = map.worldToCell(robot.x(), robot.y());
  if (!c0) return out;  // explore_lite: robot out of costmap bounds, no frontiers
  // nearestCell: BFS for the nearest free cell (4-connected), else start where the robot is.
  std::size_t start = idx(c0->x, c0->y);
  {
    std::vector<bool> seen(n, false);
    std::queue<std::size_t> q;
    q.push(start);
    seen[start] = true;
    while (!q.empty()) {
      const std::size_t i = q.front();
      q.pop();
      if (cell(i) == Cell::Free) {
        start = i;
        break;
      }
      const int x = static_cast<int>(i % w);
      const int y = static_cast<int>(i / w);
      for (int k = 0; k < 4; ++k) {
        const int nx = x + dx4[k];
        const int ny = y + dy4[k];
        if (!map.inBounds(nx, ny) || seen[idx(nx, ny)]) continue;
        seen[idx(nx, ny)] = true;
        q.push(idx(nx, ny));
      }
    }
  }

  std::vector<bool> visited(n, false);
  std::vector<bool> frontier_flag(n, false);
  auto isNewFrontierCell = [&](int x, int y) {
    const std::size_t i = idx(x, y);
    if (cell(i) != Cell::Unknown || frontier_flag[i]) return false;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx4[k];
      const int ny = y + dy4[k];
      if (map.inBounds(nx, ny) && map.cellUnchecked(nx, ny) == Cell::Free) return true;
    }
    return false;
  };
  auto buildFrontier = [&](int x0, int y0) {
    GridFrontier f;
    f.min_distance = std::numeric_limits<double>::infinity();
    Eigen::Vector2d sum(0., 0.);
    std::queue<std::pair<int, int>> q;
    q.push({x0, y0});
    frontier_flag[idx(x0, y0)] = true;
    while (!q.empty()) {
      const auto [x, y] = q.front();
      q.pop();
      const Eigen::Vector2d wpos = map.cellToWorld(x, y);
      sum += wpos;
      ++f.cells;
      f.points.push_back(wpos);
      const double d = (wpos - robot).norm();
      if (d < f.min_distance) {
        f.min_distance = d;
        f.nearest = wpos;
      }
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int nx = x + dx;
          const int ny = y + dy;
          if (!map.inBounds(nx, ny) || !isNewFrontierCell(nx, ny)) continue;
          frontier_flag[idx(nx, ny)] = true;
          q.push({nx, ny});
        }
      }
    }
    f.centroid = sum / static_cast<double>(f.cells);
    f.size = static_cast<double>(f.cells) * res;
    return f;
  };

  std::queue<std::size_t> bfs;
  bfs.push(start);
  visited[start] = true;
  while (!bfs.empty()) {
    const std::size_t i = bfs.front();
    bfs.pop();
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx4[k];
      const int ny = y + dy4[k];
      if (!map.inBounds(nx, ny)) continue;
      const std::size_t j = idx(nx, ny);
      if (costValue(cell(j)) <= costValue(cell(i)) && !visited[j]) {
        visited[j] = true;
        bfs.push(j);
      } else if (isNewFrontierCell(nx, ny)) {
        GridFrontier f = buildFrontier(nx, ny);
        if (f.size >= min_size) out.push_back(f);
      }
    }
  }
  return out;
}

}  // namespace tmrrt::assigner
