#include "tmrrt/sim/occupancy_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tmrrt/sim/grid_ray.h"

namespace tmrrt::sim {

using map2d::Cell;

namespace {
/// The return is taken this far [cells] beyond the measured range when choosing the hit cell: an
/// exact range ends on the obstacle cell's boundary, and without a tolerance the last bit of
/// rounding (a start yaw of 1.5708 instead of pi/2 is 4e-6 rad, 3e-4 cells at 3.5 m) would put the
/// hit in the free cell before the wall and mark it occupied. 0.1 cell = 5 mm at 0.05 m.
constexpr double kHitDepth = 0.1;
}  // namespace

OccupancyMapper::OccupancyMapper(const map2d::GridInfo& info, const MappingParams& params)
    : info_(info), params_(params) {
  info_.validate("robot map");
  const auto n = static_cast<std::size_t>(info_.width) * info_.height;
  logodds_.assign(n, 0.f);
  state_.assign(n, static_cast<std::int8_t>(Cell::Unknown));
  stamp_.assign(n, 0);
}

void OccupancyMapper::update(int index, float delta, std::vector<CellChange>& changes) {
  const auto i = static_cast<std::size_t>(index);
  float& l = logodds_[i];
  l = std::clamp(l + delta, static_cast<float>(params_.logodds_min), static_cast<float>(params_.logodds_max));
  const Cell s = l > params_.occupied_threshold ? Cell::Occupied : (l < params_.free_threshold ? Cell::Free : Cell::Unknown);
  const auto before = static_cast<Cell>(state_[i]);
  if (s != before) {
    state_[i] = static_cast<std::int8_t>(s);
    changes.push_back({index, before, s});
  }
}

void OccupancyMapper::integrate(const Pose2D& pose, const Scan& scan, std::vector<CellChange>& changes) {
  ++scan_id_;
  const double res = info_.resolution;
  const double ox = (pose.x - info_.origin_x) / res, oy = (pose.y - info_.origin_y) / res;
  const int w = info_.width, h = info_.height;
  const std::uint32_t hit_mark = 2 * scan_id_ + 1;  // odd: hit this scan; even: updated as free
  const std::uint32_t free_mark = 2 * scan_id_;
  hits_.clear();
  const std::size_t n = scan.ranges.size();
  if (cos_.size() != n || (n > 1 && std::abs(std::atan2(sin_[1], cos_[1]) - scan.angle_increment) > 1e-12)) {
    cos_.resize(n);
    sin_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cos_[i] = std::cos(static_cast<double>(i) * scan.angle_increment);
      sin_[i] = std::sin(static_cast<double>(i) * scan.angle_increment);
    }
  }
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  // Pass 1: hit cells.
  for (std::size_t i = 0; i < n; ++i) {
    if (!scan.hit[i]) continue;
    const double ca = cy * cos_[i] - sy * sin_[i], sa = sy * cos_[i] + cy * sin_[i];
    const double r = scan.ranges[i] / res + kHitDepth;  // past the cell boundary: inside the hit cell
    const int ix = static_cast<int>(std::floor(ox + r * ca));
    const int iy = static_cast<int>(std::floor(oy + r * sa));
    if (ix < 0 || iy < 0 || ix >= w || iy >= h) continue;
    const int idx = iy * w + ix;
    if (stamp_[static_cast<std::size_t>(idx)] != hit_mark) {
      stamp_[static_cast<std::size_t>(idx)] = hit_mark;
      hits_.push_back(idx);
    }
  }
  // Pass 2: free cells along each beam, before its end: the cells the beam crosses (Amanatides-Woo,
  // as traverseGrid), on row-major indices, without bounds checks when both ends are on the grid
  // (the cells crossed lie in the box of the end cells, give or take a tie). A cell already at the free clamp is left
  // alone (a miss cannot change it).
  const auto miss = static_cast<float>(params_.logodds_miss);
  const auto lmin = static_cast<float>(params_.logodds_min);
  std::uint32_t* const stamp = stamp_.data();
  const float* const lo = logodds_.data();
  const int ix0 = static_cast<int>(std::floor(ox)), iy0 = static_cast<int>(std::floor(oy));
  const bool origin_in = ix0 >= 0 && iy0 >= 0 && ix0 < w && iy0 < h;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double len = scan.ranges[i] / res;
    const double ca = cy * cos_[i] - sy * sin_[i], sa = sy * cos_[i] + cy * sin_[i];
    int stop = -1;  // the hit cell of this beam, never marked free
    if (scan.hit[i]) {
      const int ex = static_cast<int>(std::floor(ox + (len + kHitDepth) * ca));
      const int ey = static_cast<int>(std::floor(oy + (len + kHitDepth) * sa));
      stop = (ex >= 0 && ey >= 0 && ex < w && ey < h) ? ey * w + ex : -2;
    }
    const int fx = static_cast<int>(std::floor(ox + len * ca)), fy = static_cast<int>(std::floor(oy + len * sa));
    if (!origin_in || fx < 1 || fy < 1 || fx >= w - 1 || fy >= h - 1 || stop == -2) {  // 1-cell slack: ties
      // Slow path near the grid's edge.
      const int ex = stop >= 0 ? stop % w : -1, ey = stop >= 0 ? stop / w : -1;
      traverseGrid(ox, oy, ca, sa, len, [&](int ix, int iy, double) {
        if (ix < 0 || iy < 0 || ix >= w || iy >= h) return false;
        if (ix == ex && iy == ey) return false;
        const int idx = iy * w + ix;
        auto& st = stamp_[static_cast<std::size_t>(idx)];
        if (st != hit_mark && st != free_mark) {
          st = free_mark;
          update(idx, miss, changes);
        }
        return true;
      });
      continue;
    }
    const int step_x = ca > 0 ? 1 : -1, step_y = sa > 0 ? w : -w;
    const double tdx = ca != 0. ? std::abs(1. / ca) : kInf;
    const double tdy = sa != 0. ? std::abs(1. / sa) : kInf;
    double tx = ca != 0. ? ((ca > 0 ? (ix0 + 1 - ox) : (ox - ix0)) * tdx) : kInf;
    double ty = sa != 0. ? ((sa > 0 ? (iy0 + 1 - oy) : (oy - iy0)) * tdy) : kInf;
    int idx = iy0 * w + ix0;
    double t = 0.;
    while (t <= len && idx != stop) {
      if (stamp[idx] < free_mark) {  // neither hit nor updated in this scan
        stamp[idx] = free_mark;
        if (lo[idx] > lmin) update(idx, miss, changes);
      }
      if (tx < ty) {
        t = tx;
        tx += tdx;
        idx += step_x;
      } else {
        t = ty;
        ty += tdy;
        idx += step_y;
      }
    }
  }
  const auto hitv = static_cast<float>(params_.logodds_hit);
  for (int idx : hits_) update(idx, hitv, changes);
}

MapPublisher::MapPublisher(const map2d::GridInfo& info)
    : map_(std::make_shared<map2d::Map2D>(info, Cell::Unknown)),
      is_dirty_(static_cast<std::size_t>(info.width) * info.height, 0) {}

void MapPublisher::noteChanges(const std::vector<CellChange>& changes) {
  for (const auto& c : changes) {
    auto& d = is_dirty_[static_cast<std::size_t>(c.index)];
    if (!d) {
      d = 1;
      dirty_.push_back(c.index);
    }
  }
}

void MapPublisher::publish(const std::vector<std::int8_t>& states, double now) {
  stamp_ = now;
  if (dirty_.empty()) return;
  if (map_.use_count() > 1) {  // a reader holds the current snapshot: leave it alone
    map_ = std::make_shared<map2d::Map2D>(*map_);
    ++copies_;
  }
  const int w = map_->width();
  for (int idx : dirty_) {
    map_->set(idx % w, idx / w, static_cast<Cell>(states[static_cast<std::size_t>(idx)]));
    is_dirty_[static_cast<std::size_t>(idx)] = 0;
  }
  dirty_.clear();
}

}  // namespace tmrrt::sim
