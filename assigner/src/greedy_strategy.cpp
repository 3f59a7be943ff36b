#include "tmrrt/assigner/greedy_strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "tmrrt/assigner/map_queries.h"

namespace tmrrt::assigner {

void GreedyStrategy::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.greedy;
  invalid_distance_ = params.invalid_distance;
}

void GreedyStrategy::reset() {
  robots_.clear();
}

std::size_t GreedyStrategy::frontierCount(std::size_t i) const {
  return robots_.at(i).frontiers;
}

std::size_t GreedyStrategy::frontierCount() const {
  std::size_t n = 0;
  for (const auto& m : robots_) n += m.frontiers;
  return n;
}

double GreedyStrategy::frontierCost(const GridFrontier& f) const {
  // explore_lite multiplies both terms by the resolution once more (min_distance is already in
  // metres); anchors.md's cost in metres is used: potential_scale * d [m] - gain_scale * size [m].
  return p_.potential_scale * f.min_distance - p_.gain_scale * f.size;
}

Eigen::Vector2d GreedyStrategy::goalOf(const GridFrontier& f, const Eigen::Vector2d& robot,
                                       const RobotMemory& m, const map2d::Map2D& map) const {
  // explore_lite drives to a frontier's centroid. When the frontier is a ring or a wide arc (an
  // open hall: every beam ends at full range), the centroid lies inside the known free space,
  // metres from the frontier - at the robot itself at the start -, and the robot stands still or,
  // once it moved, is sent back to where it came from (m-explore's maintained explore_lite then
  // takes a frontier point 1 m or more from the robot, which turns the robot back and forth as
  // the centroid follows it). When the frontier wraps around furniture, the centroid can lie in
  // it, where no plan goes. Such a frontier's goal is one of its cells clear of obstacles, 1 m or
  // more from the robot, the one nearest to the robot's previous goal (to the robot at first).
  constexpr double kOffFrontier = 1.0;  // [m] a centroid this far from every cell is off it
  constexpr double kClearance = 0.3;    // [m] the navigator's lethal radius
  double off = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : f.points) off = std::min(off, (p - f.centroid).norm());
  if (off <= kOffFrontier && !anyCellWithin(map, f.centroid, kClearance, map2d::Cell::Occupied))
    return f.centroid;
  const Eigen::Vector2d anchor = m.has_prev_goal ? m.prev_goal : robot;
  const Eigen::Vector2d* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : f.points) {
    const double d = (p - anchor).norm();
    if (d >= best_d || (p - robot).norm() < kOffFrontier) continue;
    if (anyCellWithin(map, p, kClearance, map2d::Cell::Occupied)) continue;
    best = &p, best_d = d;
  }
  return best ? *best : f.centroid;
}

std::optional<Eigen::Vector2d> GreedyStrategy::targetOf(const GridFrontier& f,
                                                        const Eigen::Vector2d& robot,
                                                        const RobotMemory& m,
                                                        const map2d::Map2D& map) const {
  const double res = map.resolution();
  const Eigen::Vector2d goal = goalOf(f, robot, m, map);
  if (!onBlacklist(m, goal, res) && !onBlacklist(m, f.centroid, res)) return goal;
  // Its goal failed: the frontier is tried once more at its cell nearest to the robot that is clear
  // of obstacles (explore_lite's "middle"), from where the robot sees past what hid it.
  constexpr double kClearance = 0.3;  // [m] the navigator's lethal radius
  const Eigen::Vector2d* near = nullptr;
  double near_d = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : f.points) {
    const double d = (p - robot).norm();
    if (d < near_d && !anyCellWithin(map, p, kClearance, map2d::Cell::Occupied))
      near = &p, near_d = d;
  }
  if (near && !onBlacklist(m, *near, res)) return *near;
  return std::nullopt;
}

bool GreedyStrategy::onBlacklist(const RobotMemory& m, const Eigen::Vector2d& p,
                                 double resolution) const {
  const double tolerance = 5. * resolution;  // explore_lite: 5 cells per axis
  for (const auto& b : m.blacklist) {
    if (std::abs(b.x() - p.x()) < tolerance && std::abs(b.y() - p.y()) < tolerance) return true;
  }
  return false;
}

void GreedyStrategy::plan(const AssignmentInput& input, std::size_t i, std::vector<Decision>& out) {
  RobotMemory& m = robots_[i];
  const RobotState& r = input.robots[i];
  const std::shared_ptr<const map2d::Map2D> map = r.own_map ? r.own_map : input.map;
  m.next_plan = input.now + 1. / p_.planner_frequency;
  if (!map) return;

  std::vector<GridFrontier> all = searchFrontiers(*map, r.position(), p_.min_frontier_size);
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return frontierCost(all[a]) < frontierCost(all[b]);
  });

  bool cancelled_for_timeout = false;
  for (std::size_t attempt = 0; attempt <= all.size(); ++attempt) {
    const GridFrontier* best = nullptr;
    Eigen::Vector2d target(0., 0.);
    m.frontiers = 0;
    for (std::size_t k : order) {
      const std::optional<Eigen::Vector2d> t = targetOf(all[k], r.position(), m, *map);
      if (!t) continue;
      bool invalid = false;
      for (const auto& q : input.invalid)
        invalid = invalid || (q - all[k].centroid).norm() <= invalid_distance_;
      if (invalid) continue;
      ++m.frontiers;
      if (!best) best = &all[k], target = *t;
    }
    if (!best) {
      // explore_lite stops: cancels the running goal.
      if (r.busy() && !cancelled_for_timeout)
        out.push_back(Decision::cancel(i, DecisionReason::NoFrontier));
      return;
    }
    const bool same_goal = m.has_prev_goal && m.prev_goal == target;
    m.prev_goal = target;
    m.has_prev_goal = true;
    if (!same_goal || m.prev_distance > best->min_distance) {
      m.last_progress = input.now;
      m.prev_distance = best->min_distance;
    }
    if (input.now - m.last_progress > p_.progress_timeout) {
      m.blacklist.push_back(target);
      if (r.busy() && !cancelled_for_timeout) {
        out.push_back(Decision::cancel(i, DecisionReason::Timeout));
        cancelled_for_timeout = true;
      }
      continue;  // makePlan() again with the goal blacklisted
    }
    if (same_goal) return;  // still pursuing the same goal
    out.push_back(
        Decision::sendGoal(i, target, std::numeric_limits<double>::infinity(),
                           r.busy() ? DecisionReason::Reassigned : DecisionReason::Assigned));
    return;
  }
}

std::vector<Decision> GreedyStrategy::assign(const AssignmentInput& input) {
  validateInput(input);
  if (robots_.size() < input.robots.size()) robots_.resize(input.robots.size());
  std::vector<Decision> out;
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    const RobotState& r = input.robots[i];
    if (!r.has_pose) continue;
    RobotMemory& m = robots_[i];
    bool plan_now = input.now >= m.next_plan;
    // Goal result callback: ABORTED (REJECTED, LOST) -> blacklist; any result -> plan at once.
    if (r.has_goal && r.statusIsCurrent() && !r.busy() && r.goal_start > m.handled_goal_start) {
      m.handled_goal_start = r.goal_start;
      if (r.failed()) {
        m.blacklist.push_back(r.goal);
        out.push_back(Decision::cancel(i, DecisionReason::NavigatorFailure));
      }
      plan_now = true;
    }
    if (plan_now) plan(input, i, out);
  }
  return out;
}

}  // namespace tmrrt::assigner
