#include "tmrrt/assigner/localisation_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tmrrt::assigner {

void LocalisationMonitorParams::validate() const {
  auto finiteAtLeast0 = [](double v, const char* what) {
    if (!(v >= 0.) || !std::isfinite(v))
      throw std::invalid_argument(std::string(what) + " must be finite and >= 0");
  };
  finiteAtLeast0(window, "window [s]");
  if (contradictions < 1) throw std::invalid_argument("contradictions must be >= 1 [cells]");
  finiteAtLeast0(wall_margin, "wall_margin [m]");
  finiteAtLeast0(max_yaw, "max_yaw [rad]");
  finiteAtLeast0(max_shift, "max_shift [m]");
  for (const auto& [v, what] :
       {std::pair{min_explained, "min_explained"}, std::pair{min_near, "min_near"},
        std::pair{min_explained_far, "min_explained_far"}})
    if (!(v >= 0. && v <= 1.))
      throw std::invalid_argument(std::string(what) + " must be in [0, 1]");
  finiteAtLeast0(rollback, "rollback [s]");
  finiteAtLeast0(recover_time, "recover_time [s]");
}

LocalisationMonitor::LocalisationMonitor(LocalisationMonitorParams params, std::size_t robots)
    : params_(params), robots_(robots) {
  params_.validate();
}

LocalisationMonitor::Robot& LocalisationMonitor::robot(std::size_t i) {
  if (i >= robots_.size()) robots_.resize(i + 1);
  return robots_[i];
}

ConsistencyCheck LocalisationMonitor::check(const map2d::Map2D& before, const map2d::Map2D& after,
                                            const std::optional<Eigen::Vector2d>& position) const {
  ConsistencyCheck c;
  const double res = after.resolution();
  const int margin = static_cast<int>(std::min(100., std::round(params_.wall_margin / res)));
  c.diff = compareMaps(before, after, margin, true);
  if (c.diff.comparable && c.diff.contradictions >= params_.contradictions) {
    Eigen::Vector2d pivot = Eigen::Vector2d::Zero();
    if (position && position->allFinite()) {
      pivot = *position;
    } else {  // the centre of the flipped cells
      std::size_t n = 0;
      for (const auto* cells : {&c.diff.free_to_occupied_cells, &c.diff.occupied_to_free_cells})
        for (const map2d::CellIndex& q : *cells) {
          pivot += after.cellToWorld(q);
          ++n;
        }
      pivot /= static_cast<double>(std::max<std::size_t>(n, 1));
    }
    AlignmentParams a;
    a.max_yaw = params_.max_yaw;
    a.max_shift = params_.max_shift;
    // The verdict needs no better motion than that.
    a.enough = std::max(params_.min_explained, params_.min_explained_far);
    c.aligned = true;
    c.alignment = alignFlips(before, after, c.diff, pivot, a);
    const double needed = c.alignment.identityFraction() < params_.min_near
                              ? std::max(params_.min_explained, params_.min_explained_far)
                              : params_.min_explained;
    c.consistent = c.alignment.fraction() >= needed;
  }
  c.diff.free_to_occupied_cells.clear();
  c.diff.free_to_occupied_cells.shrink_to_fit();
  c.diff.occupied_to_free_cells.clear();
  c.diff.occupied_to_free_cells.shrink_to_fit();
  return c;
}

LocalisationMonitor::Event LocalisationMonitor::update(
    std::size_t i, const std::shared_ptr<const map2d::Map2D>& map, double stamp,
    const std::optional<Eigen::Vector2d>& position) {
  Robot& r = robot(i);
  if (!map) return Event::None;
  if (r.seen && map->identity() == r.identity && map->revision() == r.revision) return Event::None;
  const bool in_place = r.seen && map->identity() == r.identity;
  r.seen = true;
  r.identity = map->identity();
  r.revision = map->revision();

  if (r.mislocalised) {
    // Taken back only when the current map agrees with the held one again, for recover_time.
    r.last = check(*r.held.map, *map, position);
    if (!r.last.diff.comparable || !r.last.consistent) {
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
  // The reference: the newest snapshot at least `window` older (the oldest kept if none is).
  const Stamped* ref = &r.history.front();
  for (const Stamped& s : r.history)
    if (s.stamp <= stamp - params_.window) ref = &s;
  r.last = check(*ref->map, *map, position);
  if (!r.last.diff.comparable) {
    r.history.assign(1, Stamped{map, stamp});
    return Event::None;
  }
  if (params_.enabled && !r.last.consistent) {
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
  r.max_quiet = std::max(r.max_quiet, r.last.diff.contradictions);
  if (r.last.aligned) r.min_explained = std::min(r.min_explained, r.last.alignment.fraction());
  r.history.push_back({map, stamp});
  // Keep the newest snapshot at least max(window, rollback) old, and every newer one.
  const double keep = std::max(params_.window, params_.rollback);
  while (r.history.size() >= 2 && r.history[1].stamp <= stamp - keep) r.history.pop_front();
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

const ConsistencyCheck& LocalisationMonitor::lastCheck(std::size_t i) const {
  static const ConsistencyCheck kNone;
  return i < robots_.size() ? robots_[i].last : kNone;
}

std::size_t LocalisationMonitor::maxQuietContradictions(std::size_t i) const {
  return i < robots_.size() ? robots_[i].max_quiet : 0;
}

double LocalisationMonitor::minQuietExplained(std::size_t i) const {
  return i < robots_.size() ? robots_[i].min_explained : 1.;
}

}  // namespace tmrrt::assigner
