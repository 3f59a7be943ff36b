#include "tmrrt/assigner/rrt_strategy.h"

#include <limits>

#include "tmrrt/assigner/map_queries.h"

namespace tmrrt::assigner {

void RrtStrategy::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.rrt;
  info_radius_ = params.info_radius;
}

void RrtStrategy::reset() {
  next_assignment_ = -std::numeric_limits<double>::infinity();
  assigned_.clear();
  has_assigned_.clear();
}

bool RrtStrategy::busy(const RobotState& r) {
  if (!r.has_goal) return false;
  if (!r.statusIsCurrent()) return true;  // sent, navigator has not answered yet
  return r.status == GoalStatus::Active || r.status == GoalStatus::Pending;
}

std::vector<Eigen::Vector2d> RrtStrategy::assignedPoints(const AssignmentInput& input) {
  const std::size_t n = input.robots.size();
  if (assigned_.size() < n) {
    assigned_.resize(n, Eigen::Vector2d::Zero());
    has_assigned_.resize(n, false);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const RobotState& r = input.robots[i];
    if (r.has_goal) {
      assigned_[i] = r.goal;
      has_assigned_[i] = true;
    } else if (!has_assigned_[i] && r.has_pose) {
      assigned_[i] = r.position();  // the reference initialises assigned_point to the start pose
      has_assigned_[i] = true;
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (has_assigned_[i]) out.push_back(assigned_[i]);
  }
  return out;
}

std::vector<double> RrtStrategy::discountedGains(
    const AssignmentInput& input, const std::vector<Eigen::Vector2d>& assigned_points) const {
  std::vector<double> gains(input.frontiers.size());
  for (std::size_t k = 0; k < gains.size(); ++k) {
    gains[k] = input.frontiers[k].info_gain;
    if (!input.map) continue;
    for (const auto& g : assigned_points) {
      // Unit bug fixed: subtract the shared unknown AREA [m^2], not one per cell.
      gains[k] -= sharedUnknownArea(*input.map, input.frontiers[k].position, g, info_radius_);
    }
  }
  return gains;
}

std::vector<Decision> RrtStrategy::assign(const AssignmentInput& input) {
  validateInput(input);
  const std::vector<Eigen::Vector2d> points = assignedPoints(input);
  if (input.now < next_assignment_ || input.frontiers.empty()) return {};
  const std::vector<double> gains = discountedGains(input, points);

  std::vector<std::size_t> available;
  std::vector<std::size_t> busy_robots;
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    if (!input.robots[i].has_pose) continue;
    (busy(input.robots[i]) ? busy_robots : available).push_back(i);
  }
  const bool none_available = available.empty();
  const std::vector<std::size_t>& candidates = none_available ? busy_robots : available;

  double best = -std::numeric_limits<double>::infinity();
  std::size_t best_robot = 0;
  std::size_t best_frontier = 0;
  bool found = false;
  for (std::size_t i : candidates) {
    const RobotState& r = input.robots[i];
    for (std::size_t k = 0; k < input.frontiers.size(); ++k) {
      const Eigen::Vector2d& c = input.frontiers[k].position;
      const double cost = (r.position() - c).norm();
      double gain = gains[k];
      if (cost <= p_.hysteresis_radius) gain *= p_.hysteresis_gain;
      if (none_available && r.has_goal && (c - r.goal).norm() < p_.hysteresis_radius) {
        gain = input.frontiers[k].info_gain * p_.hysteresis_gain;
      }
      const double R = gain * p_.info_multiplier - cost;
      if (!found || R > best) {  // first maximum wins, as Python's list.index(max(...))
        best = R;
        best_robot = i;
        best_frontier = k;
        found = true;
      }
    }
  }
  if (!found) return {};
  next_assignment_ = input.now + p_.delay_after_assignment;
  const RobotState& winner = input.robots[best_robot];
  return {Decision::sendGoal(best_robot, input.frontiers[best_frontier].position,
                             std::numeric_limits<double>::infinity(),
                             busy(winner) ? DecisionReason::Reassigned : DecisionReason::Assigned)};
}

}  // namespace tmrrt::assigner
