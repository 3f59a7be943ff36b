#include "tmrrt/sim/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tmrrt::sim {

namespace {
/// Heap key: costs are finite and >= 0, so their float bits order like the floats; the low word
/// breaks ties by the smaller cell index.
inline std::uint64_t makeKey(float f, int index) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return (static_cast<std::uint64_t>(bits) << 32) | static_cast<std::uint32_t>(index);
}
constexpr std::uint64_t kSentinel = ~0ull;
constexpr std::uint32_t kClosed = 8;
}  // namespace

void GridPlanner::push(std::uint64_t key) {
  std::size_t i = heap_size_++;
  if (heap_.size() < heap_size_ + 4) heap_.resize(2 * heap_size_ + 8, kSentinel);
  std::uint64_t* const h = heap_.data();
  while (i > 0) {
    const std::size_t p = (i - 1) >> 2;
    if (h[p] <= key) break;
    h[i] = h[p];
    i = p;
  }
  h[i] = key;
}

std::uint64_t GridPlanner::pop() {
  std::uint64_t* const h = heap_.data();
  const std::uint64_t top = h[0];
  const std::size_t n = --heap_size_;
  const std::uint64_t last = h[n];
  h[n] = kSentinel;
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t c = 4 * i + 1;
    if (c >= n) break;
    // Smallest of the four children, without branches (missing children are sentinels).
    const std::uint64_t a = h[c], b = h[c + 1], d = h[c + 2], e = h[c + 3];
    const bool ab = b < a, de = e < d;
    const std::uint64_t m1 = ab ? b : a, m2 = de ? e : d;
    const std::size_t i1 = ab ? c + 1 : c, i2 = de ? c + 3 : c + 2;
    const bool lo = m2 < m1;
    const std::uint64_t mk = lo ? m2 : m1;
    const std::size_t m = lo ? i2 : i1;
    if (mk >= last) break;
    h[i] = mk;
    i = m;
  }
  h[i] = last;
  return top;
}

bool GridPlanner::plan(const Costmap& cm, int start, int goal, std::vector<int>& path) {
  path.clear();
  expanded_ = 0;
  const int w = cm.planWidth(), h = cm.planHeight();
  const auto n = static_cast<std::size_t>(w) * h;
  if (start < 0 || goal < 0 || static_cast<std::size_t>(start) >= n || static_cast<std::size_t>(goal) >= n) return false;
  const float* const cost = cm.planCosts();
  if (cost[goal] >= Costmap::kLethal) return false;
  if (nodes_.size() != n || generation_ >= 0x0ffffffeu) {
    nodes_.assign(n, {0.f, 0u});
    generation_ = 0;
  }
  ++generation_;
  const std::uint32_t gen = generation_ << 4;
  NodeState* const nodes = nodes_.data();
  const int gx = goal % w, gy = goal / w;
  constexpr float kDiag = 1.41421356f;
  auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return static_cast<float>(std::max(dx, dy)) + (kDiag - 1.f) * static_cast<float>(std::min(dx, dy));
  };
  std::fill(heap_.begin(), heap_.begin() + static_cast<std::ptrdiff_t>(std::min(heap_.size(), heap_size_)), kSentinel);
  heap_size_ = 0;
  nodes[start] = {0.f, gen};
  push(makeKey(heuristic(start % w, start / w), start));
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  // Relax neighbour k of cell ci (at cx, cy) with entry cost c.
  auto relax = [&](int ci, int cx, int cy, float gc, int k, float c) {
    const int ni = ci + off[k];
    NodeState& s = nodes[ni];
    const bool seen = (s.mark & ~7u & ~kClosed) == gen;
    if (seen && (s.mark & kClosed)) return;
    const float ng = gc + c * (k >= 4 ? kDiag : 1.f);
    if (!seen || ng < s.g) {
      s.mark = gen | static_cast<std::uint32_t>(k);
      s.g = ng;
      push(makeKey(ng + heuristic(cx + kDx[k], cy + kDy[k]), ni));
    }
  };
  while (heap_size_ > 0) {
    const std::uint64_t key = pop();
    const int ci = static_cast<int>(static_cast<std::uint32_t>(key));
    NodeState& cs = nodes[ci];
    if (cs.mark & kClosed) continue;  // a stale entry (every entry is of this generation)
    cs.mark |= kClosed;
    ++expanded_;
    if (ci == goal) {
      for (int i = goal; i != start; i -= off[nodes[i].mark & 7u]) path.push_back(i);
      path.push_back(start);
      std::reverse(path.begin(), path.end());
      return true;
    }
    const int cx = ci % w, cy = ci / w;
    const float gc = cs.g;
    if (cx > 0 && cy > 0 && cx < w - 1 && cy < h - 1) {
      // Interior cell: every neighbour is on the grid.
      const float c0 = cost[ci + 1], c1 = cost[ci - 1], c2 = cost[ci + w], c3 = cost[ci - w];
      const bool l0 = c0 >= Costmap::kLethal, l1 = c1 >= Costmap::kLethal, l2 = c2 >= Costmap::kLethal,
                 l3 = c3 >= Costmap::kLethal;
      if (!l0) relax(ci, cx, cy, gc, 0, c0);
      if (!l1) relax(ci, cx, cy, gc, 1, c1);
      if (!l2) relax(ci, cx, cy, gc, 2, c2);
      if (!l3) relax(ci, cx, cy, gc, 3, c3);
      // Diagonals (no corner cutting): (1,1) needs x+1 and y+1, (1,-1) x+1 and y-1, ...
      if (!l0 && !l2 && cost[ci + w + 1] < Costmap::kLethal) relax(ci, cx, cy, gc, 4, cost[ci + w + 1]);
      if (!l0 && !l3 && cost[ci - w + 1] < Costmap::kLethal) relax(ci, cx, cy, gc, 5, cost[ci - w + 1]);
      if (!l1 && !l2 && cost[ci + w - 1] < Costmap::kLethal) relax(ci, cx, cy, gc, 6, cost[ci + w - 1]);
      if (!l1 && !l3 && cost[ci - w - 1] < Costmap::kLethal) relax(ci, cx, cy, gc, 7, cost[ci - w - 1]);
      continue;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const float c = cost[ny * w + nx];
      if (c >= Costmap::kLethal) continue;
      if (k >= 4 && (cost[cy * w + nx] >= Costmap::kLethal || cost[ny * w + cx] >= Costmap::kLethal))
        continue;  // no corner cutting
      relax(ci, cx, cy, gc, k, c);
    }
  }
  return false;
}

}  // namespace tmrrt::sim
