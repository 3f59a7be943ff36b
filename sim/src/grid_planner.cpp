#include "tmrrt/sim/grid_planner.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::sim {

bool GridPlanner::plan(const Costmap& cm, int start, int goal, std::vector<int>& path) {
  path.clear();
  expanded_ = 0;
  const int w = cm.planWidth(), h = cm.planHeight();
  const auto n = static_cast<std::size_t>(w) * h;
  if (start < 0 || goal < 0 || static_cast<std::size_t>(start) >= n || static_cast<std::size_t>(goal) >= n) return false;
  if (cm.planCost(goal) >= Costmap::kLethal) return false;
  if (g_.size() != n) {
    g_.assign(n, 0.f);
    parent_.assign(n, -1);
    seen_.assign(n, 0);
    closed_.assign(n, 0);
    generation_ = 0;
  }
  ++generation_;
  const int gx = goal % w, gy = goal / w;
  constexpr float kDiag = 1.41421356f;
  auto heuristic = [&](int i) {
    const int dx = std::abs(i % w - gx), dy = std::abs(i / w - gy);
    return static_cast<float>(std::max(dx, dy)) + (kDiag - 1.f) * static_cast<float>(std::min(dx, dy));
  };
  heap_.clear();
  g_[static_cast<std::size_t>(start)] = 0.f;
  parent_[static_cast<std::size_t>(start)] = -1;
  seen_[static_cast<std::size_t>(start)] = generation_;
  heap_.push_back({heuristic(start), start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end());
    const Node cur = heap_.back();
    heap_.pop_back();
    const auto ci = static_cast<std::size_t>(cur.index);
    if (closed_[ci] == generation_) continue;
    closed_[ci] = generation_;
    ++expanded_;
    if (cur.index == goal) {
      for (int i = goal; i >= 0; i = parent_[static_cast<std::size_t>(i)]) path.push_back(i);
      std::reverse(path.begin(), path.end());
      return true;
    }
    const int cx = cur.index % w, cy = cur.index / w;
    const float gc = g_[ci];
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int ni = ny * w + nx;
      const float c = cm.planCost(ni);
      if (c >= Costmap::kLethal) continue;
      if (k >= 4 && (cm.planCost(cy * w + nx) >= Costmap::kLethal || cm.planCost(ny * w + cx) >= Costmap::kLethal))
        continue;  // no corner cutting
      const float ng = gc + c * (k >= 4 ? kDiag : 1.f);
      const auto nu = static_cast<std::size_t>(ni);
      if (closed_[nu] == generation_) continue;
      if (seen_[nu] != generation_ || ng < g_[nu]) {
        seen_[nu] = generation_;
        g_[nu] = ng;
        parent_[nu] = cur.index;
        heap_.push_back({ng + heuristic(ni), ni});
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
  }
  return false;
}

}  // namespace tmrrt::sim
