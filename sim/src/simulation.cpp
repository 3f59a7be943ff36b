#include "tmrrt/sim/simulation.h"

#include <cmath>
#include <stdexcept>

#include "tmrrt/sim/render.h"
#include "tmrrt/sim/sim_interface.h"

namespace tmrrt::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

int periodSteps(double rate, double step) {
  return std::max(1, static_cast<int>(std::lround(1. / (rate * step))));
}

}  // namespace

Simulation::Simulation(std::shared_ptr<const World> world, SimConfig config)
    : Simulation(std::move(world), config, config.seed) {}

Simulation::Simulation(std::shared_ptr<const World> world, SimConfig config, std::uint64_t seed)
    : world_(std::move(world)), config_(std::move(config)), lidar_(config_.lidar) {
  if (!world_) throw std::invalid_argument("simulation: world is null");
  config_.seed = seed;
  config_.validate();
  if (config_.starts.empty())
    throw std::invalid_argument("sim config: parameter 'starts' must list at least one robot");
  if (config_.starts.size() > 250)
    throw std::invalid_argument("sim config: parameter 'starts' lists more than 250 robots");
  const double r = config_.robot.radius;
  for (std::size_t i = 0; i < config_.starts.size(); ++i) {
    const auto& s = config_.starts[i];
    if (world_->discCollides(s.x, s.y, r))
      throw std::invalid_argument("sim config: parameter 'starts[" + std::to_string(i) +
                                  "]' is in collision with world '" + world_->name() + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (std::hypot(s.x - config_.starts[j].x, s.y - config_.starts[j].y) < 2. * r)
        throw std::invalid_argument("sim config: parameter 'starts[" + std::to_string(i) +
                                    "]' overlaps starts[" + std::to_string(j) + "]");
  }
  ObservabilityOptions obs_options;
  obs_options.robot_radius = r;
  obs_options.reach_margin = config_.navigator.inflation_margin;
  obs_options.stride = config_.observable_stride;
  obs_options.robust_views = config_.observable_robust_views;
  obs_options.opening = config_.observable_opening;
  obs_options.cache_dir = config_.cache_dir;
  obs_ = computeObservability(*world_, config_.starts, config_.lidar, obs_options);
  for (std::size_t i = 0; i < config_.starts.size(); ++i)
    robots_.push_back(
        std::make_unique<SimRobot>(i, config_.starts[i], *world_, config_, splitmix64(seed + i)));
  coverage_ = std::make_unique<CoverageTracker>(*world_, obs_, robots_.size(), config_.lidar);
  interface_ = std::make_unique<SimRobotInterface>(*this);
  lidar_period_ = periodSteps(config_.lidar.rate, config_.step);
  publish_period_ = periodSteps(config_.mapping.publish_rate, config_.step);
  metrics_period_ = periodSteps(config_.metrics_rate, config_.step);
  for (auto& rb : robots_) sense(*rb);
  for (auto& rb : robots_) rb->publisher.publish(rb->mapper.states(), 0.);
  for (auto& rb : robots_) rb->reported_pose = rb->believed();
  updateCoverageEvents();
  curve_.emplace_back(0., coverage_->coverage());
}

Simulation::~Simulation() = default;

assigner::RobotInterface& Simulation::interface() {
  return *interface_;
}

bool Simulation::yieldsTo(const SimRobot& r) const {
  const double d2 = config_.navigator.yield_distance + 2. * config_.robot.radius;
  for (std::size_t j = 0; j < r.index; ++j) {
    const auto& o = robots_[j]->truth;
    if ((r.truth.x - o.x) * (r.truth.x - o.x) + (r.truth.y - o.y) * (r.truth.y - o.y) < d2 * d2)
      return true;
  }
  return false;
}

Twist Simulation::slideAlongContact(const SimRobot& r, const Twist& cmd, double dt) const {
  constexpr double kSlack = 0.02;  // contact distance beyond the radius [m]
  constexpr double kAway = 0.3;    // share of the wall normal in the slide direction
  const auto o = world_->nearestObstacle(r.truth.x, r.truth.y, config_.robot.radius + kSlack);
  Twist slide{0., cmd.w};
  if (o) {
    Eigen::Vector2d n(r.truth.x - o->x(), r.truth.y - o->y());
    const Eigen::Vector2d d(std::cos(r.truth.yaw), std::sin(r.truth.yaw));
    if (n.norm() > 1e-9) {
      n.normalize();
      const double into = d.dot(n);
      const Eigen::Vector2d t = into < 0. ? Eigen::Vector2d(d - into * n + kAway * n) : d;
      const double err = wrapAngle(std::atan2(t.y(), t.x()) - r.truth.yaw);
      slide.w = std::clamp(config_.navigator.heading_gain * err, -config_.robot.max_angular,
                           config_.robot.max_angular);
      slide.v = std::abs(err) < 0.5 ? cmd.v * std::cos(err) : 0.;
    }
  }
  Twist lim = limitTwist(slide, r.twist, config_.robot, dt, r.faults.speed_factor);
  if (r.faults.stopped) lim = {};
  return lim;
}

std::vector<Eigen::Vector2d> Simulation::visibleRobots(const SimRobot& r) const {
  std::vector<Eigen::Vector2d> out;
  const Pose2D me = r.believed();
  const double c = std::cos(me.yaw - r.truth.yaw), s = std::sin(me.yaw - r.truth.yaw);
  for (const auto& o : robots_) {
    if (o.get() == &r) continue;
    const double dx = o->truth.x - r.truth.x, dy = o->truth.y - r.truth.y;
    if (std::hypot(dx, dy) < 1e-9 || !seesOffset(r, dx, dy)) continue;
    // Where this robot believes it is: the offset seen from its true pose, turned into its map
    // frame.
    out.emplace_back(me.x + c * dx - s * dy, me.y + s * dx + c * dy);
  }
  return out;
}

bool Simulation::inSight(const SimRobot& r, const Eigen::Vector2d& q) const {
  // q is in r's map frame: the offset from the believed pose, turned into the world frame.
  const Pose2D me = r.believed();
  const double c = std::cos(r.truth.yaw - me.yaw), s = std::sin(r.truth.yaw - me.yaw);
  const double qx = q.x() - me.x, qy = q.y() - me.y;
  return seesOffset(r, c * qx - s * qy, s * qx + c * qy);
}

bool Simulation::seesOffset(const SimRobot& r, double dx, double dy) const {
  const double d = std::hypot(dx, dy);
  if (d > config_.lidar.range_max + config_.robot.radius) return false;
  if (d < 1e-9) return true;
  // In sight when the wall along the line of centres is farther than the other robot's near side.
  const auto& info = world_->info();
  const double res = info.resolution;
  return !std::isfinite(castRay(*world_, (r.truth.x - info.origin_x) / res,
                                (r.truth.y - info.origin_y) / res, dx / d, dy / d,
                                std::max(0., d - config_.robot.radius) / res));
}

bool Simulation::poseCollides(std::size_t i, double px, double py) const {
  const double r = config_.robot.radius;
  if (world_->discCollides(px, py, r)) return true;
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    if (j == i) continue;
    const auto& o = robots_[j]->truth;
    if ((px - o.x) * (px - o.x) + (py - o.y) * (py - o.y) < 4. * r * r) return true;
  }
  return false;
}

void Simulation::sense(SimRobot& r) {
  discs_.clear();
  for (const auto& o : robots_)
    if (o.get() != &r) discs_.push_back({o->truth.x, o->truth.y, config_.robot.radius});
  lidar_.scan(*world_, r.truth, discs_, config_.lidar.range_noise_std > 0. ? &r.rng : nullptr,
              r.scan);
  if (config_.mapping.filter_robots)
    r.navigator.observeRobots(visibleRobots(r),
                              [this, &r](const Eigen::Vector2d& q) { return inSight(r, q); });
  r.changes.clear();
  r.mapper.integrate(r.believed(), r.scan, r.changes);
  r.costmap.apply(r.changes);
  r.publisher.noteChanges(r.changes);
  coverage_->observe(r.index, r.truth, r.scan);
  r.navigator.checkPathBlocked();
}

void Simulation::updateCoverageEvents() {
  const double c = coverage_->coverage();
  if (t90_ < 0. && c >= 0.90) t90_ = time();
  if (t99_ < 0. && c >= 0.99) t99_ = time();
}

void Simulation::noteStatus(SimRobot& r, GoalStatus before) {
  const GoalStatus now = r.navigator.status();
  if (now != before) {
    if (now == GoalStatus::Succeeded) ++goals_succeeded_;
    if (now == GoalStatus::Aborted)
      r.aborts.push_back({time(), r.navigator.goal(), r.navigator.abortCause(), r.truth});
  }
  if (!r.faults.status_muted) {
    r.reported_status = now;
    r.reported_stamp = time();
  }
}

void Simulation::step() {
  for (auto& h : hooks_) h(*this);
  const double now = time();
  const double dt = config_.step;
  for (auto& rp : robots_) {
    SimRobot& r = *rp;
    const GoalStatus before = r.navigator.status();
    if (r.faults.abort_goals) r.navigator.abort(now);
    Twist cmd = r.navigator.update(r.believed(), now);
    noteStatus(r, before);
    if (now < r.yield_until && isBusy(r.navigator.status()))
      cmd = {-config_.navigator.yield_speed, 0.};
    Twist lim = limitTwist(cmd, r.twist, config_.robot, dt, r.faults.speed_factor);
    if (r.faults.stopped) lim = {};
    Pose2D next = integrateUnicycle(r.truth, lim, dt);
    bool hits = poseCollides(r.index, next.x, next.y);
    if (hits && lim.v > 0. && config_.navigator.slide_on_contact &&
        world_->discCollides(next.x, next.y, config_.robot.radius)) {
      lim = slideAlongContact(r, cmd, dt);
      next = integrateUnicycle(r.truth, lim, dt);
      hits = poseCollides(r.index, next.x, next.y);
    }
    if (now >= r.yield_until && r.navigator.status() == GoalStatus::Active &&
        (hits || !r.navigator.hasPath()) && yieldsTo(r))
      r.yield_until = now + config_.navigator.yield_time;
    if (hits) {  // blocked: turn on the spot, or wait
      next = {r.truth.x, r.truth.y, next.yaw};
      lim.v = 0.;
    }
    const double ds = std::hypot(next.x - r.truth.x, next.y - r.truth.y);
    const double dyaw = wrapAngle(next.yaw - r.truth.yaw);
    r.truth = next;
    r.twist = lim;
    r.distance += ds;
    r.drift(ds, dyaw);
    if ((r.trace.back() - Eigen::Vector2d(next.x, next.y)).norm() >= 0.05)
      r.trace.emplace_back(next.x, next.y);
  }
  ++steps_;
  for (auto& r : robots_)
    if (!r->faults.pose_muted) {
      r->reported_pose = r->believed();
      r->reported_pose_stamp = time();
    }
  if (steps_ % static_cast<std::uint64_t>(lidar_period_) == 0) {
    for (auto& r : robots_) sense(*r);
    updateCoverageEvents();
  }
  if (steps_ % static_cast<std::uint64_t>(publish_period_) == 0)
    for (auto& r : robots_)
      if (!r->faults.map_muted) r->publisher.publish(r->mapper.states(), time());
  if (steps_ % static_cast<std::uint64_t>(metrics_period_) == 0)
    curve_.emplace_back(time(), coverage_->coverage());
  if (video_ && time() >= next_frame_ - 1e-9) {
    video_->addFrame(*this);
    next_frame_ += video_period_;
  }
}

void Simulation::runFor(double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / config_.step));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

void Simulation::sendGoal(std::size_t i, const Pose2D& goal) {
  SimRobot& r = *robots_.at(i);
  if (isBusy(r.navigator.status())) ++goals_preempted_;
  ++goals_sent_;
  r.goals.push_back(goal);
  r.navigator.setGoal(goal, time());
  if (r.navigator.status() == GoalStatus::Rejected) ++goals_rejected_;
  if (r.faults.abort_goals && isBusy(r.navigator.status())) {
    r.navigator.abort(time());
    r.aborts.push_back({time(), goal, AbortCause::Fault, r.truth});
  }
  if (!r.faults.status_muted) {
    r.reported_status = r.navigator.status();
    r.reported_stamp = time();
  }
}

void Simulation::cancelGoal(std::size_t i) {
  SimRobot& r = *robots_.at(i);
  if (isBusy(r.navigator.status())) ++goals_preempted_;
  r.navigator.cancel(time());
  if (!r.faults.status_muted) {
    r.reported_status = r.navigator.status();
    r.reported_stamp = time();
  }
}

void Simulation::markDone() {
  if (done_time_ < 0.) done_time_ = time();
}

void Simulation::countGoalTimeout(std::size_t robot) {
  (void)robots_.at(robot);
  ++goals_timed_out_;
}

bool Simulation::teleport(std::size_t i, const Pose2D& p) {
  if (poseCollides(i, p.x, p.y)) return false;
  robots_.at(i)->truth = p;
  robots_.at(i)->trace.emplace_back(p.x, p.y);
  return true;
}

bool Simulation::kidnap(std::size_t i) {
  SimRobot& r = *robots_.at(i);
  const World& w = *world_;
  const int W = w.width(), H = w.height();
  const auto c0 = w.truth().worldToCell(r.truth.x, r.truth.y);
  if (!c0) return false;
  // Collision-free cells reachable from the robot's cell (8-connected BFS; other robots ignored for
  // reachability, checked at the chosen cell).
  const double rad = config_.robot.radius;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(W) * H, 0);
  std::vector<int> cells{c0->y * W + c0->x};
  seen[static_cast<std::size_t>(cells[0])] = 1;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const int cx = cells[k] % W, cy = cells[k] / W;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx, ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
        const auto ni = static_cast<std::size_t>(ny) * W + nx;
        if (seen[ni]) continue;
        seen[ni] = 1;
        const auto p = w.truth().cellToWorld(nx, ny);
        if (w.blocked(nx, ny) || w.discCollides(p.x(), p.y(), rad)) continue;
        cells.push_back(static_cast<int>(ni));
      }
  }
  auto dist = [&](int c) {
    const auto p = w.truth().cellToWorld(c % W, c / W);
    return std::hypot(p.x() - r.truth.x, p.y() - r.truth.y);
  };
  double far = 0.;
  for (int c : cells) far = std::max(far, dist(c));
  std::vector<int> candidates;
  for (int c : cells) {
    if (dist(c) < 0.5 * far || dist(c) < 2. * rad) continue;
    const auto p = w.truth().cellToWorld(c % W, c / W);
    if (!poseCollides(i, p.x(), p.y())) candidates.push_back(c);
  }
  if (candidates.empty()) return false;
  std::mt19937_64 gen(splitmix64(config_.seed ^ (0x6b69646e6170ull + 0x10000ull * r.kidnaps + i)));
  const int c =
      candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(gen)];
  const auto p = w.truth().cellToWorld(c % W, c / W);
  const Pose2D believed = r.believed();
  r.truth = {p.x(), p.y(), r.truth.yaw};
  r.twist = {};
  // believed() = local(truth) + drift_error: keep it where it was.
  const Pose2D local = compose(inverse(r.start), r.truth);
  r.drift_error = {believed.x - local.x, believed.y - local.y, wrapAngle(believed.yaw - local.yaw)};
  r.trace.emplace_back(p.x(), p.y());
  ++r.kidnaps;
  return true;
}

EpisodeMetrics Simulation::metrics() const {
  EpisodeMetrics m;
  m.time = time();
  m.coverage = coverage_->coverage();
  m.seen_coverage = coverage_->seenCoverage();
  m.t90 = t90_;
  m.t99 = t99_;
  m.done_time = done_time_;
  for (const auto& r : robots_) {
    m.robot_coverage.push_back(coverage_->robotCoverage(r->index));
    m.distance.push_back(r->distance);
    m.total_distance += r->distance;
  }
  m.overlap = coverage_->overlap();
  m.goals_sent = goals_sent_;
  m.goals_succeeded = goals_succeeded_;
  for (const auto& r : robots_)
    for (const AbortRecord& a : r->aborts) {
      ++m.goals_aborted;
      m.goals_aborted_no_plan += a.cause == AbortCause::NoPlan;
      m.goals_aborted_no_progress += a.cause == AbortCause::NoProgress;
    }
  m.goals_rejected = goals_rejected_;
  m.goals_preempted = goals_preempted_;
  m.goals_timed_out = goals_timed_out_;
  m.stuck = capReached() && t99_ < 0.;
  m.observable_cells = coverage_->observableCells();
  m.seen_cells = coverage_->seenCells();
  m.lower_bound = obs_.lowerBound(config_.robot.max_linear);
  m.t99_over_bound = (t99_ >= 0. && m.lower_bound > 0.) ? t99_ / m.lower_bound : -1.;
  m.coverage_curve = curve_;
  return m;
}

void Simulation::render(const std::string& png_path, const RenderOptions& options) const {
  renderPng(*this, png_path, options);
}

void Simulation::recordVideo(const std::string& path, double period, double fps) {
  if (!(period > 0.)) throw std::invalid_argument("recordVideo: period must be > 0");
  video_ = std::make_unique<VideoRecorder>(path, fps);
  video_period_ = period;
  next_frame_ = time();
}

}  // namespace tmrrt::sim
