#include "tmrrt/assigner/strategy.h"

#include <cmath>
#include <stdexcept>

namespace tmrrt::assigner {

const char* toString(DecisionReason r) {
  switch (r) {
    case DecisionReason::Assigned:
      return "assigned";
    case DecisionReason::Reassigned:
      return "reassigned";
    case DecisionReason::Timeout:
      return "timeout";
    case DecisionReason::NavigatorFailure:
      return "navigator_failure";
    case DecisionReason::NoFrontier:
      return "no_frontier";
    case DecisionReason::ReachedUnseen:
      return "reached_unseen";
  }
  return "?";
}

Decision Decision::sendGoal(std::size_t robot, const Eigen::Vector2d& point, double deadline,
                            DecisionReason reason) {
  Decision d;
  d.type = Type::SendGoal;
  d.robot = robot;
  d.point = point;
  d.deadline = deadline;
  d.reason = reason;
  return d;
}

Decision Decision::cancel(std::size_t robot, DecisionReason reason) {
  Decision d;
  d.type = Type::Cancel;
  d.robot = robot;
  d.reason = reason;
  return d;
}

Decision Decision::markInvalid(std::size_t robot, const Eigen::Vector2d& point,
                               DecisionReason reason) {
  Decision d;
  d.type = Type::MarkInvalid;
  d.robot = robot;
  d.point = point;
  d.reason = reason;
  return d;
}

void applyDecisions(AssignmentInput& input, const std::vector<Decision>& decisions) {
  for (const Decision& d : decisions) {
    if (d.type == Decision::Type::MarkInvalid) {
      input.invalid.push_back(d.point);
      continue;
    }
    if (d.robot >= input.robots.size()) {
      throw std::out_of_range("applyDecisions: robot index " + std::to_string(d.robot) +
                              " >= robot count " + std::to_string(input.robots.size()));
    }
    RobotState& r = input.robots[d.robot];
    if (d.type == Decision::Type::SendGoal) {
      r.has_goal = true;
      r.goal = d.point;
      r.goal_start = input.now;
      r.goal_deadline = d.deadline;
    } else {
      r.has_goal = false;
      r.goal_deadline = std::numeric_limits<double>::infinity();
    }
  }
}

void validateInput(const AssignmentInput& input) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("AssignmentInput: " + what);
  };
  if (!input.rng) fail("rng is null");
  if (!std::isfinite(input.now)) fail("now is not finite");
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    const RobotState& r = input.robots[i];
    const std::string who = "robots[" + std::to_string(i) + "] (" + r.name + ")";
    if (r.has_pose && !(std::isfinite(r.pose.x) && std::isfinite(r.pose.y))) {
      fail(who + ".pose is not finite");
    }
    if (r.has_goal && !r.goal.allFinite()) fail(who + ".goal is not finite");
  }
  for (std::size_t j = 0; j < input.frontiers.size(); ++j) {
    const Frontier& f = input.frontiers[j];
    if (!f.position.allFinite() || !std::isfinite(f.info_gain) || f.info_gain < 0.) {
      fail("frontiers[" + std::to_string(j) + "] has a non-finite position or a bad info_gain");
    }
  }
  for (std::size_t j = 0; j < input.invalid.size(); ++j) {
    if (!input.invalid[j].allFinite()) fail("invalid[" + std::to_string(j) + "] is not finite");
  }
}

std::vector<Decision> AssignmentStrategy::monitor(const AssignmentInput&) {
  return {};
}

std::size_t AssignmentStrategy::openFrontiers(const AssignmentInput& input) const {
  return input.frontiers.size();
}

std::vector<Decision> AssignmentStrategy::step(AssignmentInput& input) {
  if (!input.rng) throw std::invalid_argument("AssignmentStrategy::step: input.rng is null");
  std::vector<Decision> all = monitor(input);
  applyDecisions(input, all);
  std::vector<Decision> assigned = assign(input);
  applyDecisions(input, assigned);
  all.insert(all.end(), assigned.begin(), assigned.end());
  return all;
}

}  // namespace tmrrt::assigner
