#include "tmrrt/sim/costmap.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::sim {

using map2d::Cell;

namespace {
void discOffsets(double radius_cells, std::vector<int>& dx, std::vector<int>& dy) {
  const int r = static_cast<int>(std::floor(radius_cells));
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x)
      if (x * x + y * y <= radius_cells * radius_cells) {
        dx.push_back(x);
        dy.push_back(y);
      }
}
}  // namespace

Costmap::Costmap(const map2d::GridInfo& info, const NavigatorParams& nav, double robot_radius)
    : info_(info), nav_(nav), k_(nav.plan_downsample) {
  const auto n = static_cast<std::size_t>(info_.width) * info_.height;
  state_.assign(n, static_cast<std::int8_t>(Cell::Unknown));
  lethal_.assign(n, 0);
  caution_.assign(n, 0);
  lethal_radius_ = robot_radius + nav.inflation_margin;
  caution_radius_ = std::max(nav.caution_radius, lethal_radius_);
  discOffsets(lethal_radius_ / info_.resolution, lethal_dx_, lethal_dy_);
  discOffsets(std::max(nav.caution_radius, robot_radius + nav.inflation_margin) / info_.resolution,
              caution_dx_, caution_dy_);
  pw_ = (info_.width + k_ - 1) / k_;
  ph_ = (info_.height + k_ - 1) / k_;
  const float unknown_cost = 1.f + static_cast<float>(nav.unknown_cost);
  pcost_.assign(static_cast<std::size_t>(pw_) * ph_, unknown_cost);
  pdirty_.assign(pcost_.size(), 0);
  base_max_cost_ = std::max(unknown_cost, 1.f + static_cast<float>(nav.caution_cost) +
                                              static_cast<float>(nav.unknown_cost));
  max_cost_ = base_max_cost_;
}

void Costmap::markPlanDirty(int x, int y) {
  const int p = (y / k_) * pw_ + x / k_;
  if (!pdirty_[static_cast<std::size_t>(p)]) {
    pdirty_[static_cast<std::size_t>(p)] = 1;
    pdirty_list_.push_back(p);
  }
}

void Costmap::stamp(int index, const std::vector<int>& ox, const std::vector<int>& oy,
                    std::vector<std::uint16_t>& counts, int delta) {
  const int w = info_.width, h = info_.height;
  const int cx = index % w, cy = index / w;
  const int r =
      oy.empty() ? 0 : -oy.front();  // the disc's radius [cells]: its first row is y = -r, |x| <= r
  if (cx >= r && cy >= r && cx + r < w && cy + r < h) {
    // Interior: every cell of the disc is on the grid.
    std::uint16_t* const c0 = counts.data() + index;
    for (std::size_t k = 0; k < ox.size(); ++k) {
      auto& c = c0[oy[k] * w + ox[k]];
      const bool before = c > 0;
      c = static_cast<std::uint16_t>(c + delta);
      if (before != (c > 0)) markPlanDirty(cx + ox[k], cy + oy[k]);
    }
    return;
  }
  for (std::size_t k = 0; k < ox.size(); ++k) {
    const int x = cx + ox[k], y = cy + oy[k];
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    auto& c = counts[static_cast<std::size_t>(y) * w + x];
    const bool before = c > 0;
    c = static_cast<std::uint16_t>(c + delta);
    if (before != (c > 0)) markPlanDirty(x, y);
  }
}

void Costmap::apply(const std::vector<CellChange>& changes) {
  const int w = info_.width;
  for (const auto& ch : changes) {
    state_[static_cast<std::size_t>(ch.index)] = static_cast<std::int8_t>(ch.after);
    const bool was = ch.before == Cell::Occupied, is = ch.after == Cell::Occupied;
    if (was != is) {
      const int d = is ? 1 : -1;
      stamp(ch.index, lethal_dx_, lethal_dy_, lethal_, d);
      stamp(ch.index, caution_dx_, caution_dy_, caution_, d);
    }
    if ((ch.before == Cell::Unknown) != (ch.after == Cell::Unknown))
      markPlanDirty(ch.index % w, ch.index / w);
  }
}

void Costmap::refresh() {
  const int w = info_.width, h = info_.height;
  const float unknown_extra = static_cast<float>(nav_.unknown_cost);
  const float caution_extra = static_cast<float>(nav_.caution_cost);
  bool changed = false;
  for (int p : pdirty_list_) {
    const int px = p % pw_, py = p / pw_;
    // A map change under the discs of the kept temporary obstacles: compute them again.
    if (px >= temp_x0_ && px <= temp_x1_ && py >= temp_y0_ && py <= temp_y1_) temp_valid_ = false;
    float best = kLethal;
    for (int y = py * k_; y < std::min(h, (py + 1) * k_); ++y)
      for (int x = px * k_; x < std::min(w, (px + 1) * k_); ++x) {
        const auto i = static_cast<std::size_t>(y) * w + x;
        if (lethal_[i]) continue;
        float c = 1.f;
        if (caution_[i]) c += caution_extra;
        if (state_[i] == static_cast<std::int8_t>(Cell::Unknown)) c += unknown_extra;
        best = std::min(best, c);
      }
    if (pcost_[static_cast<std::size_t>(p)] != best) changed = true;
    pcost_[static_cast<std::size_t>(p)] = best;
    pdirty_[static_cast<std::size_t>(p)] = 0;
  }
  pdirty_list_.clear();
  if (changed) ++version_;
}

int Costmap::planCellOf(double x, double y) const {
  const double fx = std::floor((x - info_.origin_x) / (info_.resolution * k_));
  const double fy = std::floor((y - info_.origin_y) / (info_.resolution * k_));
  if (!(fx >= 0 && fy >= 0 && fx < pw_ && fy < ph_)) return -1;
  return static_cast<int>(fy) * pw_ + static_cast<int>(fx);
}

bool Costmap::planHasFree(int p) const {
  const int px = p % pw_, py = p / pw_;
  for (int y = py * k_; y < std::min(info_.height, (py + 1) * k_); ++y)
    for (int x = px * k_; x < std::min(info_.width, (px + 1) * k_); ++x)
      if (state_[static_cast<std::size_t>(y) * info_.width + x] ==
          static_cast<std::int8_t>(Cell::Free))
        return true;
  return false;
}

void Costmap::planCellCentre(int p, double& x, double& y) const {
  // Centre of the planning cell, clipped to the map for partial border cells.
  const double r = info_.resolution * k_;
  x = info_.origin_x + ((p % pw_) + 0.5) * r;
  y = info_.origin_y + ((p / pw_) + 0.5) * r;
}

void Costmap::pushTemporaryObstacles(const std::vector<Eigen::Vector2d>& centres, double radius) {
  popTemporaryObstacles();
  if (centres.empty()) return;
  refresh();
  // Straight on the planning grid (a disc stamp per robot cell cost 20 k counter updates per robot
  // and plan): a map cell within radius + the lethal radius of a centre is lethal, within radius +
  // the caution radius it costs the caution extra, as if the disc's cells were occupied.
  const double res = info_.resolution, pres = res * k_;
  const double lethal2 = (radius + lethal_radius_) * (radius + lethal_radius_);
  const double caution_r = radius + caution_radius_, caution2 = caution_r * caution_r;
  const float unknown_extra = static_cast<float>(nav_.unknown_cost);
  const float caution_extra = static_cast<float>(nav_.caution_cost);
  if (temp_valid_ && radius == temp_radius_ && centres == temp_centres_) {
    // The same discs on the same map cells: the raised costs computed last time.
    for (const auto& [p, best] : temp_best_) {
      float& cost = pcost_[static_cast<std::size_t>(p)];
      if (cost >= kLethal || best <= cost) continue;
      temporary_.emplace_back(p, cost);
      cost = best;
    }
    if (!temporary_.empty()) ++version_;
    return;
  }
  temp_best_.clear();
  temp_x0_ = pw_;
  temp_y0_ = ph_;
  temp_x1_ = temp_y1_ = -1;
  std::vector<int> cells;  // planning cells near any centre
  for (const Eigen::Vector2d& c : centres) {
    const int x0 =
        std::max(0, static_cast<int>(std::floor((c.x() - caution_r - info_.origin_x) / pres)));
    const int y0 =
        std::max(0, static_cast<int>(std::floor((c.y() - caution_r - info_.origin_y) / pres)));
    const int x1 = std::min(
        pw_ - 1, static_cast<int>(std::floor((c.x() + caution_r - info_.origin_x) / pres)));
    const int y1 = std::min(
        ph_ - 1, static_cast<int>(std::floor((c.y() + caution_r - info_.origin_y) / pres)));
    for (int py = y0; py <= y1; ++py)
      for (int px = x0; px <= x1; ++px) cells.push_back(py * pw_ + px);
    temp_x0_ = std::min(temp_x0_, x0);
    temp_y0_ = std::min(temp_y0_, y0);
    temp_x1_ = std::max(temp_x1_, x1);
    temp_y1_ = std::max(temp_y1_, y1);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (const int p : cells) {
    float& cost = pcost_[static_cast<std::size_t>(p)];
    if (cost >= kLethal) continue;  // lethal on the map (a change to that would be a map change)
    const int px = p % pw_, py = p / pw_;
    float best = kLethal;
    for (int y = py * k_; y < std::min(info_.height, (py + 1) * k_); ++y)
      for (int x = px * k_; x < std::min(info_.width, (px + 1) * k_); ++x) {
        const auto i = static_cast<std::size_t>(y) * info_.width + x;
        if (lethal_[i]) continue;
        bool lethal = false, caution = caution_[i] > 0;
        for (const Eigen::Vector2d& c : centres) {
          const double dx = info_.origin_x + (x + 0.5) * res - c.x(),
                       dy = info_.origin_y + (y + 0.5) * res - c.y();
          const double d2 = dx * dx + dy * dy;
          lethal = lethal || d2 <= lethal2;
          caution = caution || d2 <= caution2;
        }
        if (lethal) continue;
        float cell = 1.f;
        if (caution) cell += caution_extra;
        if (state_[i] == static_cast<std::int8_t>(Cell::Unknown)) cell += unknown_extra;
        best = std::min(best, cell);
      }
    temp_best_.emplace_back(p, best);
    if (best <= cost) continue;
    temporary_.emplace_back(p, cost);
    cost = best;
  }
  temp_centres_ = centres;
  temp_radius_ = radius;
  temp_valid_ = true;
  if (!temporary_.empty()) ++version_;
}

void Costmap::popTemporaryObstacles() {
  if (temporary_.empty()) return;
  for (const auto& [p, c] : temporary_) pcost_[static_cast<std::size_t>(p)] = c;
  temporary_.clear();
  ++version_;
}

void Costmap::openEscape(int start, double radius, float cost) {
  closeEscape();
  const int sx = start % pw_, sy = start / pw_;
  const double pres = info_.resolution * k_;
  const int r = static_cast<int>(std::ceil(radius / pres));
  for (int py = std::max(0, sy - r); py <= std::min(ph_ - 1, sy + r); ++py)
    for (int px = std::max(0, sx - r); px <= std::min(pw_ - 1, sx + r); ++px) {
      if ((px - sx) * (px - sx) + (py - sy) * (py - sy) > r * r) continue;
      const int p = py * pw_ + px;
      if (pcost_[static_cast<std::size_t>(p)] < kLethal) continue;
      // Cells made lethal by a robot (pushTemporaryObstacles) stay lethal.
      bool occupied = std::any_of(temporary_.begin(), temporary_.end(),
                                  [p](const std::pair<int, float>& t) { return t.first == p; });
      for (int y = py * k_; y < std::min(info_.height, (py + 1) * k_) && !occupied; ++y)
        for (int x = px * k_; x < std::min(info_.width, (px + 1) * k_); ++x)
          if (state_[static_cast<std::size_t>(y) * info_.width + x] ==
              static_cast<std::int8_t>(Cell::Occupied)) {
            occupied = true;
            break;
          }
      if (occupied) continue;
      escape_.emplace_back(p, pcost_[static_cast<std::size_t>(p)]);
      pcost_[static_cast<std::size_t>(p)] = cost;
    }
  if (!escape_.empty()) {
    ++version_;
    max_cost_ = std::max(base_max_cost_, cost);
  }
}

void Costmap::closeEscape() {
  if (escape_.empty()) return;
  for (const auto& [p, c] : escape_) pcost_[static_cast<std::size_t>(p)] = c;
  escape_.clear();
  max_cost_ = base_max_cost_;
  ++version_;
}

bool Costmap::occupiedNear(double x, double y, double radius) const {
  const double res = info_.resolution;
  const int cx = static_cast<int>(std::floor((x - info_.origin_x) / res));
  const int cy = static_cast<int>(std::floor((y - info_.origin_y) / res));
  const int r = static_cast<int>(std::ceil(radius / res));
  for (int yy = cy - r; yy <= cy + r; ++yy)
    for (int xx = cx - r; xx <= cx + r; ++xx) {
      if (xx < 0 || yy < 0 || xx >= info_.width || yy >= info_.height) continue;
      if ((xx - cx) * (xx - cx) + (yy - cy) * (yy - cy) > r * r) continue;
      if (state_[static_cast<std::size_t>(yy) * info_.width + xx] ==
          static_cast<std::int8_t>(Cell::Occupied))
        return true;
    }
  return false;
}

}  // namespace tmrrt::sim
