#include "tmrrt/assigner/coordinated_strategy.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::assigner {
namespace {

/// Frontier cells of a target's segment lie within this of its goal point [m]: a busy robot's
/// goal is still a target while some target lies this close to it.
constexpr double kSameTarget = 1.0;
/// An idle robot waits this long between re-plans when nothing could be assigned to it [s].
constexpr double kIdleReplan = 0.25;
/// Progress: the path cost to the goal must shrink by this much [m] within progress_timeout.
constexpr double kProgressStep = 0.5;

double visibility(double distance, double range) {
  return distance < range ? 1. - distance / range : 0.;
}

}  // namespace

void CoordinatedStrategy::configure(const ExplorationParams& params) {
  params.validate();
  p_ = params.coordinated;
  // A target's goal moves within its segment as the map grows: an invalid entry covers the
  // segment around it.
  invalid_distance_ = std::max(params.invalid_distance, 0.5 * p_.segment_length);
  cost_.setMode(p_.cost);
  reset();
}

void CoordinatedStrategy::reset() {
  cost_.reset();
  targets_.clear();
  targets_map_ = nullptr;
  targets_revision_ = 0;
  last_replan_ = -std::numeric_limits<double>::infinity();
  progress_.clear();
  open_ = 0;
}

double CoordinatedStrategy::cost(const AssignmentInput& input, std::size_t robot,
                                 const Eigen::Vector2d& to) {
  return cost_.cost(robot, input.robots[robot].position(), to, input.map);
}

void CoordinatedStrategy::refreshTargets(const AssignmentInput& input) {
  if (p_.frontiers == CoordinatedFrontiers::Detected) {
    targets_.clear();
    for (const Frontier& f : input.frontiers) targets_.push_back({f.position, f.info_gain, 0});
    return;
  }
  if (!input.map) {
    targets_.clear();
    return;
  }
  if (targets_map_ == input.map.get() && targets_revision_ == input.map->revision()) return;
  TargetParams tp;
  tp.segment_length = p_.segment_length;
  tp.min_cells = std::max(
      tp.min_cells, static_cast<int>(std::ceil(p_.min_frontier_size / input.map->resolution())));
  tp.sensor_range = p_.sensor_range;
  tp.visible_gain = p_.gain == CoordinatedGain::Visible;
  targets_ = frontierTargets(*input.map, tp);
  targets_map_ = input.map.get();
  targets_revision_ = input.map->revision();
}

int CoordinatedStrategy::targetNear(const Eigen::Vector2d& goal, double radius) const {
  int best = -1;
  double best_d = radius;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    const double d = (targets_[k].position - goal).norm();
    if (d <= best_d) best = static_cast<int>(k), best_d = d;
  }
  return best;
}

std::vector<Decision> CoordinatedStrategy::monitor(const AssignmentInput& input) {
  validateInput(input);
  if (progress_.size() < input.robots.size()) progress_.resize(input.robots.size());
  std::vector<Decision> out;
  for (std::size_t i = 0; i < input.robots.size(); ++i) {
    const RobotState& r = input.robots[i];
    if (!r.has_goal) continue;
    if (r.failed()) {  // the navigator gave up: the spot goes on the invalid list
      out.push_back(Decision::markInvalid(i, r.goal, DecisionReason::NavigatorFailure));
      out.push_back(Decision::cancel(i, DecisionReason::NavigatorFailure));
      continue;
    }
    // Reached, and its frontier is still there: it cannot be seen from where the navigator stops.
    if (r.statusIsCurrent() && r.status == GoalStatus::Succeeded) {
      const int k = targetNear(r.goal, invalid_distance_);
      if (k >= 0 && targets_[static_cast<std::size_t>(k)].gain >= p_.min_gain) {
        out.push_back(Decision::markInvalid(i, r.goal, DecisionReason::ReachedUnseen));
        out.push_back(Decision::cancel(i, DecisionReason::ReachedUnseen));
      }
      continue;
    }
    // Progress is measured at re-plans (assign), where the robot's path costs are computed anyway.
    const Progress& g = progress_[i];
    if (r.has_pose && r.busy() && g.goal_start == r.goal_start &&
        input.now - g.since > p_.progress_timeout) {
      out.push_back(Decision::markInvalid(i, r.goal, DecisionReason::Timeout));
      out.push_back(Decision::cancel(i, DecisionReason::Timeout));
    }
  }
  return out;
}

void CoordinatedStrategy::trackProgress(const AssignmentInput& input, std::size_t i) {
  const RobotState& r = input.robots[i];
  Progress& g = progress_[i];
  if (!r.has_pose || !r.busy()) {
    g = Progress{};
    return;
  }
  if (g.goal_start != r.goal_start)
    g = Progress{std::numeric_limits<double>::infinity(), input.now, r.goal_start};
  const double c = cost(input, i, r.goal);
  if (!std::isfinite(g.best_cost) || c < g.best_cost - kProgressStep) {
    g.best_cost = c;
    g.since = input.now;
  }
}

bool CoordinatedStrategy::isInvalid(const AssignmentInput& input, const Eigen::Vector2d& p) const {
  for (const auto& q : input.invalid)
    if ((q - p).norm() <= invalid_distance_) return true;
  return false;
}

std::vector<Decision> CoordinatedStrategy::assign(const AssignmentInput& input) {
  validateInput(input);
  std::vector<Decision> out;
  const std::size_t n = input.robots.size();
  if (progress_.size() < n) progress_.resize(n);
  // Re-plan every replan_period, and soon after a robot became idle. The targets are made anew
  // only then: the map changes every cycle, a target list per cycle would cost 20 per second.
  bool someone_idle = false;
  for (const RobotState& r : input.robots) someone_idle = someone_idle || (r.has_pose && !r.busy());
  const double since = input.now - last_replan_;
  if (!(since >= p_.replan_period || (someone_idle && since >= kIdleReplan))) return out;
  last_replan_ = input.now;
  refreshTargets(input);
  // A busy robot's target: the one within kSameTarget of its goal; none once its area was seen.
  std::vector<int> current(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (input.robots[i].has_pose && input.robots[i].busy())
      current[i] = targetNear(input.robots[i].goal, kSameTarget);

  // Live targets: enough to see, not on the invalid list.
  std::vector<std::size_t> live;
  for (std::size_t k = 0; k < targets_.size(); ++k)
    if (targets_[k].gain >= p_.min_gain && !isInvalid(input, targets_[k].position))
      live.push_back(k);
  std::vector<double> U(targets_.size(), 0.);
  for (std::size_t k : live) U[k] = targets_[k].gain;
  // C_rt for every robot with a pose; the live targets no robot can reach are not open.
  std::vector<std::vector<double>> C(n);
  std::vector<std::size_t> robots;
  std::vector<bool> reachable(targets_.size(), false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!input.robots[i].has_pose) continue;
    trackProgress(input, i);
    robots.push_back(i);
    C[i].resize(targets_.size(), std::numeric_limits<double>::infinity());
    for (std::size_t k : live) {
      C[i][k] = cost(input, i, targets_[k].position);
      reachable[k] = reachable[k] || std::isfinite(C[i][k]);
    }
  }
  open_ = 0;
  for (std::size_t k : live) open_ += reachable[k];

  std::vector<int> choice(n, -1);
  auto score = [&](std::size_t i, std::size_t k) {
    if (!std::isfinite(C[i][k])) return -std::numeric_limits<double>::infinity();
    const double keep = static_cast<int>(k) == current[i] ? p_.switch_margin : 0.;
    return p_.gain_weight * U[k] - C[i][k] + keep;
  };
  if (p_.assignment == CoordinatedAssignment::MinPos) {
    // Bautin et al.: robot i takes the target where the fewest other robots are nearer by path.
    for (std::size_t i : robots) {
      double best_rank = std::numeric_limits<double>::infinity(), best = best_rank;
      for (std::size_t k : live) {
        if (!std::isfinite(C[i][k])) continue;
        // A robot's own target counts it switch_margin nearer, so two robots do not swap ranks
        // (and goals) every re-plan as they drive.
        const double mine = C[i][k] - (static_cast<int>(k) == current[i] ? p_.switch_margin : 0.);
        double rank = 0.;
        for (std::size_t j : robots) rank += j != i && C[j][k] < mine;
        const double s = -score(i, k);
        if (rank < best_rank || (rank == best_rank && s < best))
          best_rank = rank, best = s, choice[i] = static_cast<int>(k);
      }
    }
  }
  std::vector<bool> decided(n, false);
  std::vector<bool> taken(targets_.size(), false);
  const bool joint = p_.assignment == CoordinatedAssignment::Joint;
  for (std::size_t round = 0;
       p_.assignment != CoordinatedAssignment::MinPos && round < robots.size(); ++round) {
    // Exclusive targets first; once every live target is taken, they may be shared.
    bool any_free = false;
    for (std::size_t k : live) any_free = any_free || (!taken[k] && reachable[k]);
    double best = -std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bk = 0;
    for (std::size_t i : robots) {
      if (decided[i]) continue;
      for (std::size_t k : live) {
        if (joint && any_free && taken[k]) continue;
        const double s = score(i, k);
        if (s > best) best = s, bi = i, bk = k;
      }
    }
    if (!std::isfinite(best)) break;
    decided[bi] = true;
    choice[bi] = static_cast<int>(bk);
    if (!joint) continue;
    taken[bk] = true;
    for (std::size_t k : live)  // Burgard et al.'s discount around the chosen target
      U[k] *=
          1. - visibility((targets_[k].position - targets_[bk].position).norm(), p_.sensor_range);
  }
  for (std::size_t i : robots) {
    const RobotState& r = input.robots[i];
    if (choice[i] < 0) {  // nothing left for it: a goal whose area was seen is not driven to
      if (r.busy() && current[i] < 0)
        out.push_back(Decision::cancel(i, DecisionReason::NoFrontier));
      continue;
    }
    const Eigen::Vector2d& goal = targets_[static_cast<std::size_t>(choice[i])].position;
    if (r.busy() && (goal - r.goal).norm() <= kSameTarget) continue;  // the goal it has
    out.push_back(
        Decision::sendGoal(i, goal, std::numeric_limits<double>::infinity(),
                           r.busy() ? DecisionReason::Reassigned : DecisionReason::Assigned));
  }
  return out;
}

std::optional<bool> CoordinatedStrategy::frontierAt(const Eigen::Vector2d& p) const {
  for (const FrontierTarget& t : targets_)
    if (t.gain >= p_.min_gain && (t.position - p).norm() <= invalid_distance_) return true;
  return false;
}

std::size_t CoordinatedStrategy::openFrontiers(const AssignmentInput&) const {
  return open_;
}

}  // namespace tmrrt::assigner
