#include "tmrrt/assigner/solo_explorer.h"

#include <algorithm>
#include <limits>

#include "tmrrt/ompl_frontier/frontier_extraction.h"

namespace tmrrt::assigner {

std::vector<Eigen::Vector2d> frontierTargets(const map2d::Map2D& map, const Eigen::Vector2d& from,
                                             int min_cells) {
  struct Target {
    double d2;  ///< [m^2] to `from`
    Eigen::Vector2d at;
  };
  std::vector<Target> targets;
  for (const ompl_frontier::FrontierCluster& c : ompl_frontier::extractFrontiers(map, min_cells)) {
    Target best{std::numeric_limits<double>::infinity(), c.centroid};
    for (const map2d::CellIndex& cell : c.cells) {
      const Eigen::Vector2d p = map.cellToWorld(cell.x, cell.y);
      const double d2 = (p - from).squaredNorm();
      if (d2 < best.d2) best = {d2, p};
    }
    targets.push_back(best);
  }
  std::stable_sort(targets.begin(), targets.end(),
                   [](const Target& a, const Target& b) { return a.d2 < b.d2; });
  std::vector<Eigen::Vector2d> out;
  out.reserve(targets.size());
  for (const Target& t : targets) out.push_back(t.at);
  return out;
}

SoloExplorer::SoloExplorer(const SoloParams& params, std::size_t robots)
    : params_(params), robots_(robots) {}

std::optional<Eigen::Vector2d> SoloExplorer::step(std::size_t i, const map2d::Map2D& own,
                                                  const Eigen::Vector2d& position,
                                                  GoalStatus status, double status_stamp,
                                                  double now) {
  Robot& r = robots_.at(i);
  if (r.has_goal) {
    const bool current = status_stamp > r.sent_at;  // a status from before the goal is not its
    const bool timed_out = now - r.sent_at > params_.goal_timeout;
    if ((current && isFailure(status)) || timed_out) {
      r.blacklist.push_back(r.goal);
      r.has_goal = false;
    } else if (current && !isBusy(status)) {
      r.has_goal = false;  // reached (or preempted): choose the next one
    } else {
      return std::nullopt;  // on its way
    }
  }
  const double r2 = params_.blacklist_radius * params_.blacklist_radius;
  const double near2 = params_.min_goal_distance * params_.min_goal_distance;
  for (const Eigen::Vector2d& t : frontierTargets(own, position, params_.min_frontier_cells)) {
    if ((t - position).squaredNorm() < near2) continue;
    const bool banned =
        std::any_of(r.blacklist.begin(), r.blacklist.end(),
                    [&](const Eigen::Vector2d& b) { return (b - t).squaredNorm() < r2; });
    if (banned) continue;
    r.has_goal = true;
    r.goal = t;
    r.sent_at = now;
    ++sent_;
    return t;
  }
  return std::nullopt;
}

}  // namespace tmrrt::assigner
