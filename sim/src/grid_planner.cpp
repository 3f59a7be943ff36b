#include "tmrrt/sim/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tmrrt::sim {

namespace {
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

bool GridPlanner::plan(const Costmap& cm, int start, int goal, std::vector<int>& path,
                       double tolerance) {
  path.clear();
  expanded_ = 0;
  const auto n = static_cast<std::size_t>(cm.planWidth()) * cm.planHeight();
  if (start < 0 || goal < 0 || static_cast<std::size_t>(start) >= n ||
      static_cast<std::size_t>(goal) >= n)
    return false;
  if (cm.planCost(goal) >= Costmap::kLethal) {
    // A goal in an obstacle's inflation (a frontier next to a wall): first the known-free cell
    // nearest to it within the tolerance - on the robot's side of the wall, and a directed search
    // finds it - before the full search that the nearest reachable cell needs.
    if (tolerance <= 0.) return false;
    const int near = nearestKnownFree(cm, goal, tolerance);
    if (near >= 0 && near != start) {
      for (std::uint64_t scale = kCostScale; scale >= 1; scale /= 8) {
        const int r = search(cm, start, near, scale, path);
        if (r == 1) return true;
        if (r == 0) return toNearestReached(cm, start, goal, tolerance, scale, path);
        path.clear();
      }
    }
  }
  for (std::uint64_t scale = kCostScale; scale >= 1; scale /= 8) {
    const int r = search(cm, start, goal, scale, path);
    if (r == 1) return true;
    if (r == 0) return tolerance > 0. && toNearestReached(cm, start, goal, tolerance, scale, path);
    path.clear();
  }
  throw std::overflow_error(
      "GridPlanner: path costs do not fit in the 64-bit key even at scale 1 (navigator costs too "
      "large)");
}

bool GridPlanner::toNearestReached(const Costmap& cm, int start, int goal, double tolerance,
                                   std::uint64_t scale, std::vector<int>& path) {
  if (proven_) return toNearestReachedProven(cm, start, goal, tolerance, scale, path);
  // The failed search closed every cell reachable from the start (to the goal, or to the goal's
  // nearest known-free cell when that one is cut off: the same component, no second search).
  const std::size_t expanded = expanded_;
  const int near = nearestReached(cm, goal, tolerance);
  if (near < 0) return false;
  const bool ok = search(cm, start, near, scale, path) == 1;
  expanded_ += expanded;
  return ok;
}

namespace {
/// The cell nearest to `goal` (row-major index on a w x h grid) within `tolerance` [cells] that
/// `accept` takes, or -1; ties go to the first in row-major order.
template <typename Accept>
int nearestWithin(int w, int h, int goal, double tolerance, Accept accept) {
  const int gx = goal % w, gy = goal / w;
  const int r = static_cast<int>(std::floor(tolerance));
  int best = -1;
  long best_d2 = static_cast<long>(tolerance * tolerance) + 1;
  for (int y = std::max(0, gy - r); y <= std::min(h - 1, gy + r); ++y)
    for (int x = std::max(0, gx - r); x <= std::min(w - 1, gx + r); ++x) {
      const long d2 = static_cast<long>(x - gx) * (x - gx) + static_cast<long>(y - gy) * (y - gy);
      if (d2 >= best_d2 || static_cast<double>(d2) > tolerance * tolerance) continue;
      if (!accept(y * w + x)) continue;
      best_d2 = d2;
      best = y * w + x;
    }
  return best;
}
}  // namespace

bool GridPlanner::toNearestReachedProven(const Costmap& cm, int start, int goal, double tolerance,
                                         std::uint64_t scale, std::vector<int>& path) {
  // The full search's substitute is the first of these candidates (by squared distance, ties in
  // row-major order) that it closed: the start itself or a non-lethal cell of its component. Search
  // them in that order; the first found is that substitute, with the path the full search's rule
  // then plans (the same directed search). A candidate proven cut off rules out its whole flood.
  std::size_t work = expanded_;
  const int w = cm.planWidth(), h = cm.planHeight();
  const int gx = goal % w, gy = goal / w;
  const int rad = static_cast<int>(std::floor(tolerance));
  std::vector<std::pair<long, int>> cand;
  for (int y = std::max(0, gy - rad); y <= std::min(h - 1, gy + rad); ++y)
    for (int x = std::max(0, gx - rad); x <= std::min(w - 1, gx + rad); ++x) {
      const long d2 = static_cast<long>(x - gx) * (x - gx) + static_cast<long>(y - gy) * (y - gy);
      if (static_cast<double>(d2) > tolerance * tolerance) continue;
      const int i = y * w + x;
      if (i != start && (cm.planCost(i) >= Costmap::kLethal || flooded(i))) continue;
      cand.emplace_back(d2, i);
    }
  std::sort(cand.begin(), cand.end());
  std::vector<char> cut_off(cand.size(), 0);
  int proofs = 0;
  bool complete = false;  // the last search closed the start's whole component
  for (std::size_t j = 0; j < cand.size() && !complete; ++j) {
    if (cut_off[j]) continue;
    if (proofs == 3) {
      // Many cut-off pockets near the goal: close the start's component once instead.
      proofs_ = false;
      const int r = search(cm, start, goal, scale, path);
      proofs_ = true;
      work += expanded_;
      if (r != 0) break;  // an overflow (the target is unreachable, r != 1)
      complete = true;
      break;
    }
    const int r = search(cm, start, cand[j].second, scale, path);
    work += expanded_;
    if (r == 1) {
      expanded_ = work;
      return true;
    }
    if (r < 0) break;
    if (!proven_) {
      complete = true;
      break;
    }
    ++proofs;
    for (std::size_t k = j + 1; k < cand.size(); ++k)
      if (flooded(cand[k].second)) cut_off[k] = 1;
  }
  if (complete) {
    const int near = nearestReached(cm, goal, tolerance);
    if (near >= 0) {
      const bool ok = search(cm, start, near, scale, path) == 1;
      expanded_ += work;
      return ok;
    }
  }
  path.clear();
  expanded_ = work;
  return false;
}

int GridPlanner::flood(const Costmap& cm, int start, std::size_t steps) {
  const int w = cm.planWidth(), h = cm.planHeight();
  const float* const cost = cm.planCosts();
  while (flood_head_ < flood_queue_.size()) {
    if (flood_head_ >= steps) return 0;
    const int y = flood_queue_[flood_head_++];
    const int yx = y % w, yy = y / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int px = yx + dx, py = yy + dy;
        if ((dx == 0 && dy == 0) || px < 0 || py < 0 || px >= w || py >= h) continue;
        // A move from p into y (y is not lethal); a diagonal one may not cut a lethal corner.
        if (dx != 0 && dy != 0 &&
            (cost[py * w + yx] >= Costmap::kLethal || cost[yy * w + px] >= Costmap::kLethal))
          continue;
        const int p = py * w + px;
        if (p == start) return 2;
        if (cost[p] >= Costmap::kLethal || flood_mark_[static_cast<std::size_t>(p)] == generation_)
          continue;
        flood_mark_[static_cast<std::size_t>(p)] = generation_;
        flood_queue_.push_back(p);
      }
  }
  return 1;
}

bool GridPlanner::sumsFit(const Costmap& cm, std::uint64_t scale, std::uint64_t key_max) const {
  const std::size_t n = static_cast<std::size_t>(cm.planWidth()) * cm.planHeight();
  const float* const cost = cm.planCosts();
  float max_cost = 0.f;
  for (std::size_t i = 0; i < n; ++i)
    if (cost[i] < Costmap::kLethal) max_cost = std::max(max_cost, cost[i]);
  // A closed cell's g is at most n steps of the largest cost, its h at most 2 (w + h) straight
  // steps.
  const double step = static_cast<double>(max_cost) * 1.41421356 * static_cast<double>(scale) + 1.;
  const double f_max = static_cast<double>(n) * step +
                       2. * static_cast<double>(scale) * (cm.planWidth() + cm.planHeight());
  return step < 0x1p62 && f_max < 0.5 * static_cast<double>(key_max);
}

bool GridPlanner::reusable(const Costmap& cm, int start, int goal, std::uint64_t scale,
                           std::uint64_t key_max, std::vector<int>& path) const {
  if (goal != reuse_goal_ || scale != reuse_scale_ || cm.planWidth() != reuse_w_ ||
      cm.planHeight() != reuse_h_)
    return false;
  const auto at = std::find(reuse_path_.begin(), reuse_path_.end(), start);
  if (at == reuse_path_.end()) return false;
  // The search from `start` pushes keys of at most the path's cost plus one step and one
  // heuristic step: no overflow where the kept search had none.
  const double step =
      static_cast<double>(cm.maxPlanCost()) * 1.41421356 * static_cast<double>(scale) + 1.;
  if (!(step < 0x1p62) ||
      static_cast<double>(reuse_cost_) + 2. * step + 3. * static_cast<double>(scale) >=
          0.5 * static_cast<double>(key_max))
    return false;
  const int w = cm.planWidth(), h = cm.planHeight();
  const float* const costs = cm.planCosts();
  const float* old = reuse_costs_.data();
  for (const int e : reuse_closed_) {
    if (e >= 0) {
      bool same = true;
      for (int r = -1; r <= 1; ++r) {
        const float* const row = costs + e + r * w;
        same &= (old[0] == row[-1]) & (old[1] == row[0]) & (old[2] == row[1]);
        old += 3;
      }
      if (!same) return false;
      continue;
    }
    const int c = ~e, cx = c % w, cy = c / w;
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x, ++old)
        if (x >= 0 && y >= 0 && x < w && y < h && costs[y * w + x] != *old) return false;
  }
  path.assign(at, reuse_path_.end());
  return true;
}

void GridPlanner::keepForReuse(const Costmap& cm, int goal, std::uint64_t scale, std::uint64_t cost,
                               const std::vector<int>& path) {
  // The costs the search read: the 3 x 3 cells around each cell it expanded (its moves and their
  // corners), kept per expanded cell (overlaps and all: cheaper than marking them off).
  const int w = cm.planWidth(), h = cm.planHeight();
  const float* const costs = cm.planCosts();
  reuse_closed_.swap(closed_list_);
  reuse_costs_.resize(9 * reuse_closed_.size());
  float* out = reuse_costs_.data();
  for (const int e : reuse_closed_) {
    if (e >= 0) {  // an interior cell
      for (int r = -1; r <= 1; ++r) {
        const float* const row = costs + e + r * w;
        out[0] = row[-1];
        out[1] = row[0];
        out[2] = row[1];
        out += 3;
      }
      continue;
    }
    const int c = ~e, cx = c % w, cy = c / w;
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x)
        *out++ = (x < 0 || y < 0 || x >= w || y >= h) ? 0.f : costs[y * w + x];
  }
  reuse_path_ = path;
  reuse_goal_ = goal;
  reuse_scale_ = scale;
  reuse_cost_ = cost;
  reuse_w_ = w;
  reuse_h_ = h;
  reuse_valid_ = true;
}

int GridPlanner::nearestKnownFree(const Costmap& cm, int goal, double tolerance) const {
  return nearestWithin(cm.planWidth(), cm.planHeight(), goal, tolerance, [&cm](int i) {
    return cm.planCost(i) < Costmap::kLethal && cm.planHasFree(i);
  });
}

int GridPlanner::nearestReached(const Costmap& cm, int goal, double tolerance) const {
  const std::uint32_t gen = generation_ << 4;
  return nearestWithin(cm.planWidth(), cm.planHeight(), goal, tolerance, [this, gen](int i) {
    const NodeState& s = nodes_[static_cast<std::size_t>(i)];
    return (s.mark & ~7u & ~kClosed) == gen && (s.mark & kClosed);
  });
}

int GridPlanner::search(const Costmap& cm, int start, int goal, std::uint64_t scale,
                        std::vector<int>& path) {
  expanded_ = 0;
  const int w = cm.planWidth(), h = cm.planHeight();
  const auto n = static_cast<std::size_t>(w) * h;
  const float* const cost = cm.planCosts();
  if (nodes_.size() != n || generation_ >= 0x0ffffffeu) {
    nodes_.assign(n, {0u, 0u});
    flood_mark_.assign(n, 0u);
    generation_ = 0;
  }
  ++generation_;
  proven_ = false;
  // The target-side flood (see the class comment), seeded with the target unless it is lethal
  // (a lethal cell is never entered: its flood is empty).
  flood_queue_.clear();
  flood_head_ = 0;
  if (cost[goal] < Costmap::kLethal) {
    flood_mark_[static_cast<std::size_t>(goal)] = generation_;
    flood_queue_.push_back(goal);
  }
  std::size_t next_proof = proofs_ ? kProofStart : ~std::size_t{0};
  closed_list_.clear();
  const std::uint32_t gen = generation_ << 4;
  NodeState* const nodes = nodes_.data();
  const int gx = goal % w, gy = goal / w;
  constexpr float kSqrt2 = 1.41421356f;
  const auto dscale = static_cast<double>(scale);
  const auto diag = static_cast<double>(kSqrt2) * dscale;  // exact for a power-of-two scale
  const auto hdiag = static_cast<std::uint64_t>(std::floor(diag - dscale));
  auto heuristic = [&](int x, int y) {
    const auto dx = static_cast<std::uint64_t>(std::abs(x - gx)),
               dy = static_cast<std::uint64_t>(std::abs(y - gy));
    return scale * std::max(dx, dy) + hdiag * std::min(dx, dy);
  };
  // Keys: f above the index bits.
  int ib = 1;
  while ((std::size_t{1} << ib) < n) ++ib;
  const std::uint64_t kMax = ~0ull >> ib;
  if (reuse_valid_ && reusable(cm, start, goal, scale, kMax, path)) {
    ++reused_;
    return 1;
  }
  std::fill(heap_.begin(),
            heap_.begin() + static_cast<std::ptrdiff_t>(std::min(heap_.size(), heap_size_)),
            kSentinel);
  heap_size_ = 0;
  nodes[start] = {0u, gen};
  const std::uint64_t h0 = heuristic(start % w, start / w);
  if (h0 > kMax) return -1;
  push(h0 << ib | static_cast<std::uint32_t>(start));
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  bool overflow = false;
  // Relax neighbour k of cell ci (at cx, cy) with entry cost c (a planning cost, not lethal).
  auto relax = [&](int ci, int cx, int cy, std::uint64_t gc, int k, float c) {
    const int ni = ci + off[k];
    NodeState& s = nodes[ni];
    const bool seen = (s.mark & ~7u & ~kClosed) == gen;
    if (seen && (s.mark & kClosed)) return;
    const double step = static_cast<double>(c) * (k >= 4 ? diag : dscale);
    if (!(step < 0x1p62)) {  // a huge (finite) cost: the sum below must not wrap
      overflow = true;
      return;
    }
    // step >= 1 rounds to nearest; through int64 (step < 2^62): one conversion instruction.
    const std::uint64_t ng = gc + static_cast<std::uint64_t>(static_cast<std::int64_t>(step + 0.5));
    if (!seen || ng < s.g) {
      const std::uint64_t f = ng + heuristic(cx + kDx[k], cy + kDy[k]);
      if (f > kMax) {
        overflow = true;
        return;
      }
      s.mark = gen | static_cast<std::uint32_t>(k);
      s.g = ng;
      push(f << ib | static_cast<std::uint32_t>(ni));
    }
  };
  while (heap_size_ > 0 && !overflow) {
    const std::uint64_t key = pop();
    const int ci = static_cast<int>(key & ((std::uint64_t{1} << ib) - 1));
    NodeState& cs = nodes[ci];
    if (cs.mark & kClosed) continue;  // a stale entry (every entry is of this generation)
    cs.mark |= kClosed;
    ++expanded_;
    if (ci == goal) {
      for (int i = goal; i != start; i -= off[nodes[i].mark & 7u]) path.push_back(i);
      path.push_back(start);
      std::reverse(path.begin(), path.end());
      if (reuse_) keepForReuse(cm, goal, scale, cs.g, path);
      return 1;
    }
    if (expanded_ >= next_proof) {
      next_proof = expanded_ + 64;
      const int fl = flood(cm, start, (expanded_ - kProofStart) / kProofRatio + 1);
      if (fl == 2) {
        next_proof = ~std::size_t{0};  // the start can reach the target: search on
      } else if (fl == 1) {
        if (sumsFit(cm, scale, kMax)) {
          proven_ = true;  // the full search would close the start's component and fail
          return 0;
        }
        next_proof = ~std::size_t{0};
      }
    }
    const int cx = ci % w, cy = ci / w;
    const std::uint64_t gc = cs.g;
    const bool interior = cx > 0 && cy > 0 && cx < w - 1 && cy < h - 1;
    if (reuse_) closed_list_.push_back(interior ? ci : ~ci);  // border cells marked (negative)
    if (interior) {
      // Interior cell: every neighbour is on the grid.
      const float c0 = cost[ci + 1], c1 = cost[ci - 1], c2 = cost[ci + w], c3 = cost[ci - w];
      const bool l0 = c0 >= Costmap::kLethal, l1 = c1 >= Costmap::kLethal,
                 l2 = c2 >= Costmap::kLethal, l3 = c3 >= Costmap::kLethal;
      if (!l0) relax(ci, cx, cy, gc, 0, c0);
      if (!l1) relax(ci, cx, cy, gc, 1, c1);
      if (!l2) relax(ci, cx, cy, gc, 2, c2);
      if (!l3) relax(ci, cx, cy, gc, 3, c3);
      // Diagonals (no corner cutting): (1,1) needs x+1 and y+1, (1,-1) x+1 and y-1, ...
      if (!l0 && !l2 && cost[ci + w + 1] < Costmap::kLethal)
        relax(ci, cx, cy, gc, 4, cost[ci + w + 1]);
      if (!l0 && !l3 && cost[ci - w + 1] < Costmap::kLethal)
        relax(ci, cx, cy, gc, 5, cost[ci - w + 1]);
      if (!l1 && !l2 && cost[ci + w - 1] < Costmap::kLethal)
        relax(ci, cx, cy, gc, 6, cost[ci + w - 1]);
      if (!l1 && !l3 && cost[ci - w - 1] < Costmap::kLethal)
        relax(ci, cx, cy, gc, 7, cost[ci - w - 1]);
      continue;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const float c = cost[ny * w + nx];
      if (c >= Costmap::kLethal) continue;
      if (k >= 4 &&
          (cost[cy * w + nx] >= Costmap::kLethal || cost[ny * w + cx] >= Costmap::kLethal))
        continue;  // no corner cutting
      relax(ci, cx, cy, gc, k, c);
    }
  }
  return overflow ? -1 : 0;
}

}  // namespace tmrrt::sim
