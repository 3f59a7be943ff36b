#include "tmrrt/sim/coverage.h"

#include <cmath>

#include "tmrrt/sim/kinematics.h"

namespace tmrrt::sim {

CoverageTracker::CoverageTracker(const World& world, const Observability& obs, const std::vector<Pose2D>& starts,
                                 const std::vector<map2d::GridInfo>& maps) {
  for (std::size_t i = 0; i < obs.observable.size(); ++i)
    if (obs.observable[i]) cells_.push_back(static_cast<int>(i));
  total_ = cells_.size();
  for (std::size_t i = 0; i < obs.seen.size(); ++i)
    if (obs.seen[i] && !obs.observable[i]) cells_.push_back(static_cast<int>(i));
  seen_total_ = cells_.size();
  count_.assign(seen_total_, 0);
  robot_covered_.assign(starts.size(), 0);
  lookup_.resize(starts.size());
  const int w = world.width();
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const auto& g = maps[r];
    auto& lk = lookup_[r];
    lk.head.assign(static_cast<std::size_t>(g.width) * g.height, -1);
    lk.next.assign(seen_total_, -1);
    const Pose2D inv = inverse(starts[r]);
    for (std::size_t k = 0; k < seen_total_; ++k) {
      const auto c = world.truth().cellToWorld(cells_[k] % w, cells_[k] / w);
      const Pose2D p = compose(inv, {c.x(), c.y(), 0.});
      const double fx = std::floor((p.x - g.origin_x) / g.resolution), fy = std::floor((p.y - g.origin_y) / g.resolution);
      if (!(fx >= 0 && fy >= 0 && fx < g.width && fy < g.height)) continue;
      const auto m = static_cast<std::size_t>(fy) * g.width + static_cast<std::size_t>(fx);
      lk.next[k] = lk.head[m];
      lk.head[m] = static_cast<int>(k);
    }
  }
}

void CoverageTracker::apply(std::size_t r, const std::vector<CellChange>& changes) {
  const auto& lk = lookup_[r];
  for (const auto& ch : changes) {
    const bool was = ch.before == map2d::Cell::Free, is = ch.after == map2d::Cell::Free;
    if (was == is) continue;
    for (int k = lk.head[static_cast<std::size_t>(ch.index)]; k >= 0; k = lk.next[static_cast<std::size_t>(k)]) {
      auto& c = count_[static_cast<std::size_t>(k)];
      const bool observable = static_cast<std::size_t>(k) < total_;
      if (is) {
        if (c++ == 0) {
          ++seen_covered_;
          if (observable) ++covered_;
        }
        if (observable) ++robot_covered_[r];
      } else {
        if (--c == 0) {
          --seen_covered_;
          if (observable) --covered_;
        }
        if (observable) --robot_covered_[r];
      }
    }
  }
}

}  // namespace tmrrt::sim
