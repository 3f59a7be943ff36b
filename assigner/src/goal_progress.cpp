#include "tmrrt/assigner/goal_progress.h"

#include <algorithm>
#include <limits>

#include "tmrrt/assigner/map_queries.h"

namespace tmrrt::assigner {

GoalProgressMonitor::GoalProgressMonitor(const GoalProgressParams& params, std::size_t robots)
    : p_(params) {
  reset(robots);
}

void GoalProgressMonitor::reset(std::size_t robots) {
  active_.assign(robots, Active{});
  spots_.clear();
  listed_ = 0;
}

bool GoalProgressMonitor::progressed(const Active& a, const map2d::Map2D& map) const {
  // The unknown area must shrink: a spot with less than min_info_gain unknown around it that a
  // robot reaches again and again (a corner cell no beam can reach) is no progress either.
  const double now = informationGain(map, a.spot, p_.info_radius);
  return now < a.gain_at_start &&
         (now < p_.min_info_gain || now <= (1. - p_.min_progress) * a.gain_at_start);
}

void GoalProgressMonitor::strike(const Eigen::Vector2d& spot, std::vector<Eigen::Vector2d>& invalid,
                                 std::size_t& appended) {
  Spot* s = nullptr;
  for (Spot& o : spots_)
    if ((o.position - spot).norm() <= p_.spot_radius) {
      s = &o;
      break;
    }
  if (!s) {
    spots_.push_back({spot, 0});
    s = &spots_.back();
  }
  if (++s->strikes < p_.strikes) return;
  s->strikes = 0;
  invalid.push_back(s->position);
  ++appended;
  ++listed_;
}

std::size_t GoalProgressMonitor::update(const std::vector<RobotState>& robots,
                                        const map2d::Map2D& map,
                                        std::vector<Eigen::Vector2d>& invalid) {
  std::size_t appended = 0;
  if (p_.strikes <= 0 || map.empty()) return appended;
  if (active_.size() < robots.size()) active_.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotState& r = robots[i];
    Active& a = active_[i];
    if (a.open) {
      // The navigator's last report is about the open goal (the strategy may have sent the next
      // one this cycle already: its status comes with the next report).
      const bool reported = r.status_stamp >= a.start;
      const bool failed = reported && isFailure(r.status);
      const bool finished = reported && (failed || r.status == GoalStatus::Succeeded);
      const bool replaced = !r.has_goal || r.goal_start != a.start;
      if (!finished && !replaced) continue;  // still running
      if (!finished && r.has_goal && (r.goal - a.spot).norm() <= p_.spot_radius) {
        a.start = r.goal_start;  // sent again to the same spot while running: the same goal
        continue;
      }
      const bool reached = (r.position() - a.spot).norm() <= p_.reach_radius;
      if ((failed || reached) && !progressed(a, map)) strike(a.spot, invalid, appended);
      a.open = false;
    }
    if (r.has_goal && r.goal_start != a.start) {  // a goal not seen before
      a.open = true;
      a.spot = r.goal;
      a.gain_at_start = informationGain(map, r.goal, p_.info_radius);
      a.start = r.goal_start;
      a.closest = std::numeric_limits<double>::infinity();
    }
  }
  return appended;
}

std::vector<std::size_t> GoalProgressMonitor::stalled(const std::vector<RobotState>& robots,
                                                      const map2d::Map2D& map, double now,
                                                      std::vector<Eigen::Vector2d>& invalid,
                                                      std::size_t& listed) {
  std::vector<std::size_t> out;
  if (p_.approach_timeout <= 0. || map.empty()) return out;
  for (std::size_t i = 0; i < std::min(robots.size(), active_.size()); ++i) {
    const RobotState& r = robots[i];
    Active& a = active_[i];
    if (!a.open || !r.has_pose || !r.busy() || r.goal_start != a.start) continue;
    const double d = (r.position() - a.spot).norm();
    if (d <= a.closest - p_.approach_step) {  // always the first time it is seen
      a.closest = d;
      a.closest_time = now;
      continue;
    }
    if (now - a.closest_time < p_.approach_timeout) continue;
    if (!progressed(a, map)) strike(a.spot, invalid, listed);
    a.open = false;
    out.push_back(i);
  }
  return out;
}

}  // namespace tmrrt::assigner
