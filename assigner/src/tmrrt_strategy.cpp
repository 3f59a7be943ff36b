#include "tmrrt/assigner/tmrrt_strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "tmrrt/assigner/tmrrt_equations.h"

namespace tmrrt::assigner {

namespace {

bool within(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& c, double radius) {
  for (const auto& q : points) {
    if ((q - c).norm() <= radius) return true;
  }
  return false;
}

}  // namespace

void TmrrtStrategy::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.tmrrt;
  invalid_distance_ = params.invalid_distance;
  cost_.setMode(params.cost_mode);
}

void TmrrtStrategy::reset() {
  history_.clear();
  cost_.reset();
}

std::vector<Decision> TmrrtStrategy::monitor(const AssignmentInput& input) {
  validateInput(input);
  std::vector<Decision> out;
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    const RobotState& r = input.robots[i];
    if (!r.has_goal) continue;
    // Algorithm 1, first check: the expected duration (t_ge - now <= 0) while the goal is running.
    if (r.busy() && input.now >= r.goal_deadline) {
      out.push_back(Decision::markInvalid(i, r.goal, DecisionReason::Timeout));
      out.push_back(Decision::cancel(i, DecisionReason::Timeout));
      continue;
    }
    // Second check: move_base reported an error for this goal (the public code releases the robot
    // but does NOT blacklist the goal; the paper does).
    if (r.failed()) {
      out.push_back(Decision::markInvalid(i, r.goal, DecisionReason::NavigatorFailure));
      out.push_back(Decision::cancel(i, DecisionReason::NavigatorFailure));
    }
  }
  return out;
}

std::vector<double> TmrrtStrategy::revenues(const AssignmentInput& input, std::size_t robot,
                                            const std::vector<Eigen::Vector2d>& goals) {
  const RobotState& r = input.robots.at(robot);
  const Eigen::Vector2d xr = r.position();
  std::vector<Eigen::Vector2d> others;
  for (std::size_t j = 0; j < goals.size(); ++j) {
    if (j != robot) others.push_back(goals[j]);
  }
  std::vector<double> R(input.frontiers.size());
  for (std::size_t k = 0; k < input.frontiers.size(); ++k) {
    const Frontier& fr = input.frontiers[k];
    const double d = (xr - fr.position).norm();
    const double h = hysteresisGain(d, p_.h_rad, p_.h_gain);
    const double f = relativeDistanceFactor(fr.position, others, p_.rp_dist);
    const double c = cost_.cost(robot, xr, fr.position, input.map);
    R[k] = std::isfinite(c) ? revenue(p_.lambda, h, fr.info_gain, f, c)
                            : -std::numeric_limits<double>::infinity();
  }
  return R;
}

bool TmrrtStrategy::passesMemory(const AssignmentInput& input, std::size_t robot,
                                 const Eigen::Vector2d& candidate) const {
  // flag1: invalid_frontier_check
  if (within(input.invalid, candidate, invalid_distance_)) return false;
  // flag2: check_own_memory
  if (robot < history_.size() && within(history_[robot], candidate, p_.own_history_radius)) {
    return false;
  }
  // flag3: check_other_memory (histories hold every goal sent, including this cycle's; the open
  // goals of the input are checked too in case they were not sent by this instance).
  for (std::size_t j = 0; j < input.robots.size(); ++j) {
    if (j == robot) continue;
    if (j < history_.size() && within(history_[j], candidate, p_.other_history_radius))
      return false;
    const RobotState& o = input.robots[j];
    if (o.has_goal && (o.goal - candidate).norm() <= p_.other_history_radius) return false;
  }
  return true;
}

std::size_t TmrrtStrategy::openFrontiers(const AssignmentInput& input) const {
  std::size_t n = 0;
  for (const Frontier& f : input.frontiers) {
    if (p_.memory == TmrrtMemory::Fallback) {  // only the invalid list can close a frontier
      n += !within(input.invalid, f.position, invalid_distance_);
      continue;
    }
    for (std::size_t i = 0; i < input.robots.size(); ++i) {
      if (passesMemory(input, i, f.position)) {
        ++n;
        break;
      }
    }
  }
  return n;
}

std::vector<Decision> TmrrtStrategy::assign(const AssignmentInput& input) {
  validateInput(input);
  const std::size_t n = input.robots.size();
  if (history_.size() < n) history_.resize(n);
  std::vector<Decision> out;
  if (input.frontiers.empty()) return out;  // Algorithm 2: while len(frontier_list) > 0

  // Current goals x_G: an open running goal, else the robot's own position (public code).
  std::vector<Eigen::Vector2d> goals(n);
  for (std::size_t j = 0; j < n; ++j) {
    const RobotState& r = input.robots[j];
    goals[j] = r.busy() ? r.goal : r.position();
  }

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), *input.rng);
  std::vector<bool> taken(input.frontiers.size(), false);
  // Robots with a goal to work on: busy ones, and those assigned earlier in this cycle.
  std::vector<bool> working(n, false);
  for (std::size_t j = 0; j < n; ++j) working[j] = input.robots[j].busy();

  for (std::size_t i : order) {
    const RobotState& r = input.robots[i];
    if (!r.has_pose) continue;
    const bool busy = r.busy();
    if (busy) {
      const double d_goal = (r.position() - r.goal).norm();
      if (p_.interruption == Interruption::Code) {
        if (!interruptibleAsCode(d_goal, input.now - r.goal_start, p_)) continue;
      } else {
        if (input.now - r.goal_start < p_.non_interrupt_time) continue;
        // Algorithm 2: skip_Assign when dist > 1.5 h_rad and dist <= 1.5 rp_dist, i.e. a busy
        // robot is interrupted only when very close to or very far from its goal (the text agrees).
        if (!interruptible(d_goal, p_)) continue;
      }
    }
    const std::vector<double> R = revenues(input, i, goals);
    std::vector<std::size_t> ranked(R.size());
    std::iota(ranked.begin(), ranked.end(), 0);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [&](std::size_t a, std::size_t b) { return R[a] > R[b]; });
    bool assigned = false;
    for (std::size_t k : ranked) {
      if (!std::isfinite(R[k]) || taken[k]) continue;
      const Eigen::Vector2d& c = input.frontiers[k].position;
      if (!passesMemory(input, i, c)) continue;
      // Code rule: a busy robot's new goal must lie within 2 h_rad of its current goal.
      if (busy && p_.interruption == Interruption::Code && (c - r.goal).norm() >= 2. * p_.h_rad)
        continue;
      const double d = (r.position() - c).norm();
      const double deadline = input.now + adaptiveDuration(d, p_);  // Eq. 5, real seconds
      history_[i].push_back(c);
      goals[i] = c;
      working[i] = true;
      taken[k] = true;
      out.push_back(Decision::sendGoal(
          i, c, deadline, busy ? DecisionReason::Reassigned : DecisionReason::Assigned));
      assigned = true;
      break;
    }
    // tmrrt.memory: fallback: an idle robot whose every candidate was refused by the memory takes
    // the best one that is not invalid, so that frontiers abandoned by an interruption cannot end
    // the exploration early.
    if (!assigned && !busy && p_.memory == TmrrtMemory::Fallback) {
      for (std::size_t k : ranked) {
        if (!std::isfinite(R[k]) || taken[k]) continue;
        const Eigen::Vector2d& c = input.frontiers[k].position;
        if (within(input.invalid, c, invalid_distance_)) continue;
        // Never the frontier another robot works on or was just given.
        bool held = false;
        for (std::size_t j = 0; j < n; ++j)
          held = held || (j != i && working[j] && (goals[j] - c).norm() <= p_.other_history_radius);
        if (held) continue;
        history_[i].push_back(c);
        goals[i] = c;
        working[i] = true;
        taken[k] = true;
        out.push_back(
            Decision::sendGoal(i, c, input.now + adaptiveDuration((r.position() - c).norm(), p_),
                               DecisionReason::Assigned));
        break;
      }
    }
  }
  return out;
}

void TmrrtStrategy::releaseRobot(std::size_t robot, const Eigen::Vector2d& goal) {
  if (robot >= history_.size()) return;
  auto& h = history_[robot];
  h.erase(std::remove(h.begin(), h.end(), goal), h.end());
}

}  // namespace tmrrt::assigner
