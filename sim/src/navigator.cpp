#include "tmrrt/sim/navigator.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::sim {

namespace {
constexpr double kEscapeExtraCost = 20.;  ///< per cell of inflation crossed while escaping
/// A failed plan that closed fewer planning cells than this started in a pocket (4 m^2 at 0.1 m):
/// only then is the escape through the inflation tried (a failed search in open space explored
/// the robot's whole, large component: repeating it with the escape cost 7x the expansions).
constexpr std::size_t kPocketCells = 400;
}  // namespace

Navigator::Navigator(const NavigatorParams& nav, const RobotParams& robot, Costmap& costmap)
    : nav_(nav), robot_(robot), costmap_(costmap) {}

const char* toString(AbortCause c) {
  switch (c) {
    case AbortCause::None:
      return "none";
    case AbortCause::NoPlan:
      return "no_plan";
    case AbortCause::NoProgress:
      return "no_progress";
    case AbortCause::Fault:
      return "fault";
  }
  return "?";
}

void Navigator::finish(GoalStatus s, double now, AbortCause cause) {
  status_ = s;
  abort_cause_ = cause;
  status_stamp_ = now;
  have_path_ = false;
  path_.clear();
  path_cells_.clear();
}

void Navigator::setGoal(const Pose2D& goal, double now) {
  goal_ = goal;
  substitute_ = -1;
  robots_cleared_ = false;
  recoveries_ = 0;
  path_.clear();
  path_cells_.clear();
  have_path_ = false;
  const bool finite = std::isfinite(goal.x) && std::isfinite(goal.y) && std::isfinite(goal.yaw);
  if (!finite || costmap_.planCellOf(goal.x, goal.y) < 0) {
    finish(GoalStatus::Rejected, now);
    return;
  }
  status_ = GoalStatus::Pending;
  status_stamp_ = now;
}

void Navigator::cancel(double now) {
  if (isBusy(status_)) finish(GoalStatus::Preempted, now);
}

void Navigator::abort(double now) {
  if (isBusy(status_)) finish(GoalStatus::Aborted, now, AbortCause::Fault);
}

void Navigator::observeRobots(const std::vector<Eigen::Vector2d>& seen,
                              const std::function<bool(const Eigen::Vector2d&)>& in_sight) {
  // A remembered spot is replaced by a robot seen near it, cleared when in sight without one.
  const double near2 = 4. * robot_.radius * robot_.radius;
  std::vector<Eigen::Vector2d> kept(seen);
  for (const auto& q : robots_) {
    bool replaced = false;
    for (const auto& v : seen) replaced = replaced || (q - v).squaredNorm() < near2;
    if (!replaced && !in_sight(q)) kept.push_back(q);
  }
  robots_seen_ = seen.size();
  robots_ = std::move(kept);
}

bool Navigator::replan(const Pose2D& pose) {
  costmap_.refresh();
  const int s = costmap_.planCellOf(pose.x, pose.y);
  const int g = costmap_.planCellOf(goal_.x, goal_.y);
  // The same costmap gives the same failure from any start in the same component: skip the search
  // (an exact shortcut - a failed search explored the start's whole component).
  if (!have_path_ && failed_version_ == costmap_.version() && s == failed_start_ &&
      failed_robots_ == robots_)
    return false;
  ++plans_;
  costmap_.pushTemporaryObstacles(robots_, robot_.radius);
  const double tolerance = nav_.plan_tolerance / costmap_.planResolution();
  // A substitute once chosen stays the target while it is reachable: a goal that flickers between
  // reachable and not (a door cell the scans mark and clear in turn, a robot in and out of sight)
  // would otherwise turn the robot back and forth between two paths for good.
  bool ok = substitute_ >= 0 && planner_.plan(costmap_, s, substitute_, cells_, 0.);
  if (!ok) ok = planner_.plan(costmap_, s, g, cells_, tolerance);
  if (!ok && s >= 0 && planner_.expanded() < kPocketCells) {
    // Pressed into an obstacle's inflation (by the slide, another robot, or a wall seen late):
    // cross the inflation around the robot at a high cost, never an occupied cell.
    costmap_.openEscape(s, robot_.radius + nav_.inflation_margin + costmap_.planResolution(),
                        static_cast<float>(1. + nav_.caution_cost + kEscapeExtraCost));
    ok = substitute_ >= 0 && planner_.plan(costmap_, s, substitute_, cells_, 0.);
    if (!ok) ok = planner_.plan(costmap_, s, g, cells_, tolerance);
    costmap_.closeEscape();
  }
  costmap_.popTemporaryObstacles();
  if (!ok) {
    failed_version_ = costmap_.version();  // after the pop: what the next replan compares
    failed_start_ = s;
    failed_robots_ = robots_;
    // Recovery, once per goal: forget the robots out of sight (they may have left) and replan
    // without them. Once only: a robot parked in the way is seen again on the way there.
    if (robots_.size() > robots_seen_ && !robots_cleared_) {
      robots_.resize(robots_seen_);
      robots_cleared_ = true;
      replan_now_ = true;
    }
  }
  expanded_ += planner_.expanded();
  path_.clear();
  path_cells_.clear();
  path_index_ = 0;
  have_path_ = ok;
  if (!ok) return false;
  for (std::size_t i = 1; i + 1 < cells_.size(); ++i) {
    double x, y;
    costmap_.planCellCentre(cells_[i], x, y);
    path_.emplace_back(x, y);
  }
  // The goal itself, or (plan_tolerance) the centre of the reachable cell nearest to it.
  target_ = {goal_.x, goal_.y};
  if (cells_.back() != g) {
    substitute_ = cells_.back();
    costmap_.planCellCentre(substitute_, target_.x(), target_.y());
  }
  path_.push_back(target_);
  // The path-blocked check reads these at every scan; the grid does not move between replans.
  for (const auto& q : path_) path_cells_.push_back(costmap_.planCellOf(q.x(), q.y()));
  return true;
}

void Navigator::recover(const Eigen::Vector2d& position, int step) {
  // robots_ holds the robots in sight first, then the remembered ones.
  constexpr double kConservativeResetDistance = 3.;  // [m], move_base's default reset_distance
  std::vector<Eigen::Vector2d> kept(robots_.begin(), robots_.begin() + robots_seen_);
  if (step == 0)
    for (std::size_t i = robots_seen_; i < robots_.size(); ++i)
      if ((robots_[i] - position).norm() <= kConservativeResetDistance) kept.push_back(robots_[i]);
  robots_ = std::move(kept);
}

void Navigator::checkPathBlocked() {
  if (status_ != GoalStatus::Active || !have_path_) return;
  costmap_.refresh();
  for (std::size_t i = path_index_; i < path_cells_.size(); ++i) {
    const int p = path_cells_[i];
    if (p >= 0 && costmap_.planCost(p) >= Costmap::kLethal) {
      replan_now_ = true;
      return;
    }
  }
}

Twist Navigator::update(const Pose2D& pose, double now) {
  if (status_ == GoalStatus::Pending) {
    status_ = GoalStatus::Active;
    status_stamp_ = now;
    replan_now_ = true;
    fail_since_ = -1.;
    failed_version_ = ~0ull;
    progress_pos_ = {pose.x, pose.y};
    progress_time_ = now;
    progress_stamp_ = now;
  }
  if (status_ != GoalStatus::Active) return {};
  // The progress clock runs only while a path is followed (move_base checks oscillation in its
  // controlling state only): time without a path since the last update does not count.
  if (!have_path_) progress_time_ += now - progress_stamp_;
  progress_stamp_ = now;
  const Eigen::Vector2d p(pose.x, pose.y);
  if ((p - Eigen::Vector2d(goal_.x, goal_.y)).norm() <= nav_.goal_tolerance ||
      (have_path_ && (p - target_).norm() <= nav_.goal_tolerance)) {
    finish(GoalStatus::Succeeded, now);
    return {};
  }
  if ((p - progress_pos_).norm() >= nav_.progress_distance) {
    progress_pos_ = p;
    progress_time_ = now;
  } else if (have_path_ && now - progress_time_ >= nav_.progress_timeout) {
    // Only while following a path (move_base's oscillation check runs in its controlling state):
    // while no plan is found, the planner's patience and the recoveries decide.
    finish(GoalStatus::Aborted, now, AbortCause::NoProgress);
    return {};
  }
  if (replan_now_ || now >= next_plan_) {
    replan_now_ = false;
    next_plan_ = now + 1. / nav_.planner_frequency;
    if (replan(pose)) {
      fail_since_ = -1.;
    } else {
      if (fail_since_ < 0.) fail_since_ = now;
      if (now - fail_since_ >= nav_.planner_patience) {
        if (recoveries_ >= nav_.recovery_behaviors) {
          finish(GoalStatus::Aborted, now, AbortCause::NoPlan);
          return {};
        }
        recover({pose.x, pose.y}, recoveries_++);
        fail_since_ = now;
        replan_now_ = true;
      }
    }
  }
  if (!have_path_) return {};
  return follow(pose);
}

Twist Navigator::follow(const Pose2D& pose) {
  const Eigen::Vector2d p(pose.x, pose.y);
  // Advance along the path to the point closest to the robot (search a short window ahead).
  std::size_t best = path_index_;
  double best_d = (path_[best] - p).squaredNorm();
  for (std::size_t i = path_index_ + 1; i < std::min(path_.size(), path_index_ + 20); ++i) {
    const double d = (path_[i] - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  path_index_ = best;
  std::size_t carrot = best;
  while (carrot + 1 < path_.size() && (path_[carrot] - p).norm() < nav_.lookahead) ++carrot;
  const Eigen::Vector2d d = path_[carrot] - p;
  const double err = wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw);
  Twist cmd;
  cmd.w = std::clamp(nav_.heading_gain * err, -robot_.max_angular, robot_.max_angular);
  if (std::abs(err) < nav_.rotate_in_place) {
    const double to_goal = (target_ - p).norm();
    const double v_stop =
        std::sqrt(2. * robot_.accel_linear * std::max(0., to_goal - 0.5 * nav_.goal_tolerance));
    cmd.v = std::min({robot_.max_linear * (1. - std::abs(err) / nav_.rotate_in_place) + 0.05,
                      robot_.max_linear, v_stop});
  }
  return cmd;
}

}  // namespace tmrrt::sim
