#include "tmrrt/assigner/localisation_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tmrrt::assigner {
namespace {

using map2d::Cell;

/// Is there an occupied cell of `m` within `r` cells of (x, y) (Chebyshev distance)?
bool occupiedNear(const map2d::Map2D& m, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (m.get(x + dx, y + dy) == Cell::Occupied) return true;
  return false;
}

/// Counts one cell: (xb, yb) in `before`, (xa, ya) the same place in `after`.
void count(const map2d::Map2D& before, int xb, int yb, const map2d::Map2D& after, int xa, int ya,
           int margin, MapDiff& d) {
  ++d.compared;
  const Cell b = before.cellUnchecked(xb, yb), a = after.cellUnchecked(xa, ya);
  if (b == a) return;
  if (b == Cell::Free && a == Cell::Occupied) {
    ++d.free_to_occupied;
    // A wall where the robot had seen open floor, not next to a wall it had seen (a wall that
    // moved by a cell or two under localisation drift is).
    if (!occupiedNear(before, xb, yb, margin)) ++d.contradictions;
  } else if (b == Cell::Occupied && a == Cell::Free) {
    ++d.occupied_to_free;
    // A wall erased, not moved: no wall of the new map next to it.
    if (!occupiedNear(after, xa, ya, margin)) ++d.contradictions;
  } else if (b == Cell::Unknown) {
    ++d.newly_known;
  }
}

bool sameGeometry(const map2d::GridInfo& a, const map2d::GridInfo& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y;
}

}  // namespace

MapDiff compareMaps(const map2d::Map2D& before, const map2d::Map2D& after, int margin) {
  if (margin < 0) throw std::invalid_argument("compareMaps: margin must be >= 0 cells");
  MapDiff d;
  if (before.empty() || after.empty()) return d;
  if (sameGeometry(before.info(), after.info())) {
    // Equal stamps mean equal cells: read only the tiles written since the maps parted.
    const auto& sb = before.tileStamps();
    const auto& sa = after.tileStamps();
    const int w = after.width(), h = after.height(), k = map2d::Map2D::kTileSize;
    for (int ty = 0; ty < after.tilesY(); ++ty)
      for (int tx = 0; tx < after.tilesX(); ++tx) {
        const auto t = static_cast<std::size_t>(ty) * after.tilesX() + tx;
        if (sa[t] == sb[t]) continue;
        for (int y = ty * k; y < std::min(h, (ty + 1) * k); ++y)
          for (int x = tx * k; x < std::min(w, (tx + 1) * k); ++x)
            count(before, x, y, after, x, y, margin, d);
      }
    return d;
  }
  const double res = after.resolution();
  if (std::abs(before.resolution() - res) > 1e-9 * res) {
    d.comparable = false;
    return d;
  }
  // Cell (x, y) of `after` is cell (x + dx, y + dy) of `before`.
  const double fx = (after.info().origin_x - before.info().origin_x) / res;
  const double fy = (after.info().origin_y - before.info().origin_y) / res;
  const double rx = std::round(fx), ry = std::round(fy);
  if (std::abs(fx - rx) > 1e-3 || std::abs(fy - ry) > 1e-3 || std::abs(rx) > 1e7 ||
      std::abs(ry) > 1e7) {
    d.comparable = false;
    return d;
  }
  const int dx = static_cast<int>(rx), dy = static_cast<int>(ry);
  const int x0 = std::max(0, -dx), x1 = std::min(after.width(), before.width() - dx);
  const int y0 = std::max(0, -dy), y1 = std::min(after.height(), before.height() - dy);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) count(before, x + dx, y + dy, after, x, y, margin, d);
  return d;
}

void LocalisationMonitorParams::validate() const {
  if (contradictions < 1) throw std::invalid_argument("contradictions must be >= 1 [cells]");
  if (!(wall_margin >= 0.) || !std::isfinite(wall_margin))
    throw std::invalid_argument("wall_margin must be finite and >= 0 [m]");
  if (!(rollback >= 0.) || !std::isfinite(rollback))
    throw std::invalid_argument("rollback must be finite and >= 0 [s]");
  if (!(recover_time >= 0.) || !std::isfinite(recover_time))
    throw std::invalid_argument("recover_time must be finite and >= 0 [s]");
}

LocalisationMonitor::LocalisationMonitor(LocalisationMonitorParams params, std::size_t robots)
    : params_(params), robots_(robots) {
  params_.validate();
}

MapDiff LocalisationMonitor::diff(const map2d::Map2D& before, const map2d::Map2D& after) const {
  const double res = after.resolution();
  const int margin = static_cast<int>(std::min(100., std::round(params_.wall_margin / res)));
  return compareMaps(before, after, margin);
}

LocalisationMonitor::Robot& LocalisationMonitor::robot(std::size_t i) {
  if (i >= robots_.size()) robots_.resize(i + 1);
  return robots_[i];
}

LocalisationMonitor::Event LocalisationMonitor::update(
    std::size_t i, const std::shared_ptr<const map2d::Map2D>& map, double stamp) {
  Robot& r = robot(i);
  if (!map) return Event::None;
  if (r.seen && map->identity() == r.identity && map->revision() == r.revision) return Event::None;
  const bool in_place = r.seen && map->identity() == r.identity;
  r.seen = true;
  r.identity = map->identity();
  r.revision = map->revision();

  if (r.mislocalised) {
    // Taken back only when the current map agrees with the held one again, for recover_time.
    r.last = diff(*r.held.map, *map);
    if (!r.last.comparable || r.last.contradictions >= params_.contradictions) {
      r.agree_since = -1.;
      return Event::None;
    }
    if (r.agree_since < 0.) r.agree_since = stamp;
    if (stamp - r.agree_since < params_.recover_time) return Event::None;
    r.mislocalised = false;
    r.held = {};
    r.agree_since = -1.;
    r.history.assign(1, Stamped{map, stamp});
    return Event::Recovered;
  }

  if (r.history.empty() || in_place) {
    // Nothing to compare with (first map, or a snapshot changed in place): a new baseline.
    r.last = {};
    r.history.assign(1, Stamped{map, stamp});
    return Event::None;
  }
  r.last = diff(*r.history.back().map, *map);
  if (!r.last.comparable) {
    r.history.assign(1, Stamped{map, stamp});
    return Event::None;
  }
  if (params_.enabled && r.last.contradictions >= params_.contradictions) {
    // Hold the newest snapshot at least `rollback` older than the conflicting one (the oldest
    // kept when none is that old: the robot's first maps).
    r.held = r.history.front();
    for (const Stamped& s : r.history)
      if (s.stamp <= stamp - params_.rollback) r.held = s;
    r.history.clear();
    r.mislocalised = true;
    r.conflict_stamp = stamp;
    r.agree_since = -1.;
    return Event::Mislocalised;
  }
  r.max_quiet = std::max(r.max_quiet, r.last.contradictions);
  r.history.push_back({map, stamp});
  // Keep one snapshot at least `rollback` old, and every newer one.
  while (r.history.size() >= 2 && r.history[1].stamp <= stamp - params_.rollback)
    r.history.pop_front();
  return Event::None;
}

std::shared_ptr<const map2d::Map2D> LocalisationMonitor::mergeable(std::size_t i) const {
  if (i >= robots_.size()) return nullptr;
  const Robot& r = robots_[i];
  if (r.mislocalised) return r.held.map;
  return r.history.empty() ? nullptr : r.history.back().map;
}

bool LocalisationMonitor::mislocalised(std::size_t i) const {
  return i < robots_.size() && robots_[i].mislocalised;
}

double LocalisationMonitor::conflictStamp(std::size_t i) const {
  return i < robots_.size() ? robots_[i].conflict_stamp : -1.;
}

const MapDiff& LocalisationMonitor::lastDiff(std::size_t i) const {
  static const MapDiff kNone;
  return i < robots_.size() ? robots_[i].last : kNone;
}

std::size_t LocalisationMonitor::maxQuietContradictions(std::size_t i) const {
  return i < robots_.size() ? robots_[i].max_quiet : 0;
}

}  // namespace tmrrt::assigner
