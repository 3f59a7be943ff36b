#include "tmrrt/assigner/frontier_filter.h"

#include <algorithm>

#include "tmrrt/assigner/map_queries.h"
#include "tmrrt/assigner/mean_shift.h"

namespace tmrrt::assigner {

const char* toString(DropReason r) {
  switch (r) {
    case DropReason::Explored:
      return "explored";
    case DropReason::Obstacle:
      return "obstacle";
    case DropReason::Isolated:
      return "isolated";
    case DropReason::Invalid:
      return "invalid";
    case DropReason::LowGain:
      return "low_gain";
    case DropReason::Count:
      break;
  }
  return "kept";
}

void FrontierFilter::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.filter;
  info_radius_ = params.info_radius;
  invalid_distance_ = params.invalid_distance;
}

void FrontierFilter::reset() {
  centres_.clear();
  std::fill(std::begin(dropped_), std::end(dropped_), 0);
  rejected_points_ = 0;
  last_update_ = -1.;
}

DropReason FrontierFilter::classify(const Eigen::Vector2d& c, const map2d::Map2D& map,
                                    const std::vector<Eigen::Vector2d>& invalid) const {
  using map2d::Cell;
  if (anyCellWithin(map, c, p_.inflation_radius, Cell::Occupied)) return DropReason::Obstacle;
  if (!anyCellWithin(map, c, p_.window_radius, Cell::Unknown)) return DropReason::Explored;
  if (!anyCellWithin(map, c, p_.window_radius, Cell::Free)) return DropReason::Isolated;
  for (const auto& q : invalid) {
    if ((q - c).norm() <= invalid_distance_) return DropReason::Invalid;
  }
  if (informationGain(map, c, p_.gain_radius) < p_.min_info_gain) return DropReason::LowGain;
  return DropReason::Count;
}

std::vector<Frontier> FrontierFilter::update(const std::vector<Eigen::Vector2d>& points,
                                             const map2d::Map2D& map, double now,
                                             const std::vector<Eigen::Vector2d>& invalid) {
  last_update_ = now;
  std::fill(std::begin(dropped_), std::end(dropped_), 0);
  std::vector<Eigen::Vector2d> all = centres_;
  for (const auto& p : points) {
    if (p.allFinite()) {
      all.push_back(p);
    } else {
      ++rejected_points_;
    }
  }
  centres_.clear();
  std::vector<Frontier> out;
  for (const Cluster& cl : meanShift(all, p_.bandwidth, p_.kernel)) {
    const DropReason r = classify(cl.centre, map, invalid);
    if (r != DropReason::Count) {
      ++dropped_[static_cast<int>(r)];
      continue;
    }
    centres_.push_back(cl.centre);
    out.push_back({cl.centre, informationGain(map, cl.centre, info_radius_)});
  }
  return out;
}

}  // namespace tmrrt::assigner
