#include "tmrrt/assigner/utility_strategy.h"

#include <cmath>
#include <limits>

namespace tmrrt::assigner {

double visibilityProbability(double distance, double max_range) {
  return distance < max_range ? 1. - distance / max_range : 0.;
}

void UtilityStrategy::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.utility;
  cost_.setMode(params.cost_mode);
}

void UtilityStrategy::discountAround(const AssignmentInput& input, const Eigen::Vector2d& t,
                                     std::vector<double>& utility) const {
  for (std::size_t k = 0; k < utility.size(); ++k) {
    const double P = visibilityProbability((input.frontiers[k].position - t).norm(), p_.max_range);
    if (p_.discount == UtilityDiscount::Subtract) {
      utility[k] -= P;
    } else {
      utility[k] *= 1. - P;
    }
  }
}

std::vector<double> UtilityStrategy::initialUtilities(const AssignmentInput& input) const {
  std::vector<double> U(input.frontiers.size());
  for (std::size_t k = 0; k < U.size(); ++k) {
    U[k] = p_.initial_utility == UtilityInit::One ? 1. : input.frontiers[k].info_gain;
  }
  for (const RobotState& r : input.robots) {
    if (r.busy()) discountAround(input, r.goal, U);
  }
  return U;
}

std::vector<Decision> UtilityStrategy::assign(const AssignmentInput& input) {
  validateInput(input);
  std::vector<std::size_t> idle;
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    if (input.robots[i].has_pose && !input.robots[i].busy()) idle.push_back(i);
  }
  std::vector<Decision> out;
  if (idle.empty() || input.frontiers.empty()) return out;

  std::vector<double> U = initialUtilities(input);
  // V_t^i for every idle robot and target.
  std::vector<std::vector<double>> V(input.robots.size());
  for (std::size_t i : idle) {
    V[i].resize(input.frontiers.size());
    for (std::size_t k = 0; k < input.frontiers.size(); ++k) {
      V[i][k] = cost_.cost(i, input.robots[i].position(), input.frontiers[k].position, input.map);
    }
  }
  std::vector<bool> robot_done(input.robots.size(), false);
  std::vector<bool> taken(input.frontiers.size(), false);
  for (std::size_t round = 0; round < idle.size(); ++round) {
    double best = -std::numeric_limits<double>::infinity();
    std::size_t bi = 0;
    std::size_t bk = 0;
    bool found = false;
    for (std::size_t i : idle) {
      if (robot_done[i]) continue;
      for (std::size_t k = 0; k < input.frontiers.size(); ++k) {
        if (taken[k] || !std::isfinite(V[i][k])) continue;
        const double score = U[k] - p_.beta * V[i][k];
        if (!found || score > best) {
          best = score;
          bi = i;
          bk = k;
          found = true;
        }
      }
    }
    if (!found) break;
    robot_done[bi] = true;
    taken[bk] = true;
    out.push_back(Decision::sendGoal(bi, input.frontiers[bk].position,
                                     std::numeric_limits<double>::infinity()));
    discountAround(input, input.frontiers[bk].position, U);
  }
  return out;
}

}  // namespace tmrrt::assigner
