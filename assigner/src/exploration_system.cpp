#include "tmrrt/assigner/exploration_system.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tmrrt/assigner/frontier_targets.h"
#include "tmrrt/assigner/map_queries.h"
#include "tmrrt/assigner/strategy_registry.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"

namespace tmrrt::assigner {
namespace {

octomap_merge::Pose2D toMerge(const Pose2D& p) {
  return {p.x, p.y, p.yaw};
}
Pose2D fromMerge(const octomap_merge::Pose2D& p) {
  return {p.x, p.y, p.yaw};
}

bool finitePose(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

}  // namespace

ExplorationSystem::ExplorationSystem(RobotInterface& robots, const PipelineConfig& config,
                                     std::uint32_t seed)
    : ExplorationSystem(robots, config, seed, makeStrategy(config.exploration.strategy)) {}

ExplorationSystem::ExplorationSystem(RobotInterface& robots, const PipelineConfig& config,
                                     std::uint32_t seed,
                                     std::unique_ptr<AssignmentStrategy> strategy)
    : robots_(robots), config_(config), seed_(seed), rng_(seed) {
  config_.exploration.validate();
  config_.pipeline.validate();
  merger_ = std::make_unique<octomap_merge::MapMerger>(config_.merge);
  filter_.configure(config_.exploration);
  configureStrategy(std::move(strategy));
  reset();
}

ExplorationSystem::~ExplorationSystem() = default;

void ExplorationSystem::configureStrategy(std::unique_ptr<AssignmentStrategy> strategy) {
  if (!strategy) throw std::invalid_argument("ExplorationSystem: no assignment strategy");
  strategy->configure(config_.exploration);
  strategy_ = std::move(strategy);
}

void ExplorationSystem::reset() {
  const std::size_t n = robots_.robotCount();
  merger_ = std::make_unique<octomap_merge::MapMerger>(config_.merge);
  global_.reset();
  locals_.clear();
  locals_.resize(n);
  filter_.reset();
  strategy_->reset();
  rng_.seed(seed_);
  states_.assign(n, RobotState{});
  for (std::size_t i = 0; i < n; ++i) states_[i].name = robots_.robotName(i);
  lost_.assign(n, false);
  world_poses_.assign(n, std::nullopt);
  fed_maps_.assign(n, nullptr);
  LocalisationMonitorParams mp;
  const PipelineParams& pp = config_.pipeline;
  mp.enabled = pp.relocalisation_check;
  mp.window = pp.relocalisation_window;
  mp.contradictions = static_cast<std::size_t>(pp.relocalisation_contradictions);
  mp.wall_margin = pp.relocalisation_wall_margin;
  mp.max_yaw = pp.relocalisation_max_yaw;
  mp.max_shift = pp.relocalisation_max_shift;
  mp.min_explained = pp.relocalisation_min_explained;
  mp.min_near = pp.relocalisation_min_near;
  mp.min_explained_far = pp.relocalisation_min_explained_far;
  mp.rollback = pp.relocalisation_rollback;
  mp.recover_time = pp.relocalisation_recover_time;
  monitor_ = LocalisationMonitor(mp, n);
  solo_ = SoloExplorer(pp.solo, n);
  local_budget_.assign(n, 0.);
  frontiers_.clear();
  invalid_.clear();
  lifetimes_ =
      InvalidLifetimes(strategy_->invalidEntriesExpire() ? config_.pipeline.invalid_ttl : 0.,
                       config_.pipeline.invalid_retries, config_.exploration.invalid_distance);
  GoalProgressParams gp;
  gp.strikes = config_.pipeline.livelock_strikes;
  gp.min_progress = config_.pipeline.livelock_min_progress;
  gp.approach_timeout = config_.pipeline.livelock_approach_timeout;
  gp.info_radius = config_.exploration.info_radius;
  gp.min_info_gain = config_.exploration.filter.min_info_gain;
  gp.spot_radius = config_.exploration.invalid_distance;
  progress_ = GoalProgressMonitor(gp, n);
  swept_.clear();
  last_sweep_ = -1e300;
  mappable_checked_ = -1e300;
  mappable_left_ = true;
  last_detections_.clear();
  counters_ = {};
  last_merge_ = -1e300;
  last_detect_ = -1.;
  global_budget_ = 0.;
  have_map_ = false;
  termination_ = Termination(config_.exploration.settle_time);
  done_time_ = -1.;
}

CycleReport ExplorationSystem::cycle() {
  const double now = robots_.now();
  CycleReport report;
  report.time = now;
  report.merged = updateMaps(now);
  const std::vector<Eigen::Vector2d> points = detect(now);
  report.detected = points.size();
  report.frontiers = filter(points, now).size();
  report.decisions = assign(now);
  report.left_out = merger_->result().left_out;
  ++counters_.cycles;
  return report;
}

bool ExplorationSystem::updateMaps(double now) {
  if (now - last_merge_ < 1. / config_.pipeline.merge_rate) return false;
  last_merge_ = now;
  for (std::size_t i = 0; i < fed_maps_.size(); ++i) {
    const MapSnapshot snap = robots_.map(i);
    // The monitor passes the latest map of a consistent robot and holds the last consistent one
    // of a mislocalised robot.
    std::shared_ptr<const map2d::Map2D> map = snap.map;
    if (config_.pipeline.relocalisation_check) {
      // The robot's position in its map frame: the pivot of the pose corrections tried.
      std::optional<Eigen::Vector2d> position;
      if (const std::optional<PoseStamped2D> pose = robots_.pose(i); pose && finitePose(pose->pose))
        position = Eigen::Vector2d(pose->pose.x, pose->pose.y);
      if (monitor_.update(i, snap.map, snap.stamp, position) ==
          LocalisationMonitor::Event::Mislocalised) {
        ++counters_.mislocalisations;
        // Its goal is in a frame it no longer knows: stop it rather than let it drive on. The
        // next refreshRobots() declares it lost and releases the goal for the others.
        if (isBusy(robots_.goalStatus(i).status)) robots_.cancelGoal(i);
      }
      map = monitor_.mergeable(i);
    }
    if (map && map.get() == fed_maps_[i]) continue;  // same object: revision tells
    std::optional<octomap_merge::Pose2D> init;
    if (config_.pipeline.poses == PoseMode::Known) {
      const std::optional<Pose2D> p = robots_.initialPose(i);
      if (p && finitePose(*p)) init = toMerge(*p);
    }
    merger_->setRobot(i, map, init);
    fed_maps_[i] = map.get();
  }
  const octomap_merge::MergeResult& result = merger_->merge(now);
  ++counters_.merges;
  if (result.grid_changed) {
    // The merged grid grew: the detectors' state spaces cover the old rectangle.
    global_.reset();
    for (auto& l : locals_) l.reset();
  }
  have_map_ = have_map_ || result.left_out.size() < result.robots.size();
  return true;
}

std::shared_ptr<const map2d::Map2D> ExplorationSystem::cleanedSnapshot() const {
  // Non-owning: the merger owns the map and updates it in place only inside updateMaps().
  return std::shared_ptr<const map2d::Map2D>(std::shared_ptr<const map2d::Map2D>(), &cleanedMap());
}

std::vector<Eigen::Vector2d> ExplorationSystem::detect(double now) {
  std::vector<Eigen::Vector2d> points;
  if (!have_map_ || cleanedMap().empty()) return points;
  if (!strategy_->usesDetectedFrontiers()) {  // it finds its frontiers in the map itself
    refreshRobots(now);
    return points;
  }
  const double dt = last_detect_ < 0. ? 1. / config_.exploration.cycle_rate : now - last_detect_;
  last_detect_ = now;
  if (dt <= 0.) return points;
  refreshRobots(now);
  const auto map = cleanedSnapshot();

  auto run = [&](std::unique_ptr<ompl_frontier::RRTFrontier>& det, bool local, double eta,
                 const Eigen::Vector2d& root, double& budget, double rate, std::uint32_t seed) {
    budget += rate * dt;
    const auto iterations = static_cast<std::size_t>(budget);
    budget -= static_cast<double>(iterations);
    if (!det) {
      det = std::make_unique<ompl_frontier::RRTFrontier>(map);
      det->setRange(eta);
      det->setLocal(local);
      det->setMaxFrontiers(0);
      det->setSeed(seed);
      det->setRobotPose(root);
    } else {
      det->setMap(map);
      if (local) det->setRobotPose(root);
    }
    if (iterations == 0) return;
    const std::vector<Eigen::Vector2d> found = det->detect(iterations);
    points.insert(points.end(), found.begin(), found.end());
  };

  const auto& d = config_.exploration.detector;
  for (std::size_t i = 0; i < world_poses_.size(); ++i) {
    if (!world_poses_[i] || lost_[i]) continue;
    const Eigen::Vector2d p(world_poses_[i]->x, world_poses_[i]->y);
    run(global_, false, d.global_eta, p, global_budget_, config_.pipeline.global_iterations_per_s,
        seed_ * 7919u + 1u);
    break;  // the global tree is rooted once, at the first robot with a pose
  }
  for (std::size_t i = 0; i < world_poses_.size(); ++i) {
    if (!world_poses_[i] || lost_[i]) continue;
    const Eigen::Vector2d p(world_poses_[i]->x, world_poses_[i]->y);
    run(locals_[i], true, d.local_eta, p, local_budget_[i], config_.pipeline.local_iterations_per_s,
        seed_ * 7919u + 101u + static_cast<std::uint32_t>(i));
  }
  last_detections_ = points;
  return points;
}

const std::vector<Frontier>& ExplorationSystem::filter(const std::vector<Eigen::Vector2d>& points,
                                                       double now) {
  if (!have_map_) return frontiers_;
  if (swept_.empty()) {
    frontiers_ = filter_.update(points, cleanedMap(), now, invalid_);
  } else {
    std::vector<Eigen::Vector2d> all = points;
    all.insert(all.end(), swept_.begin(), swept_.end());
    swept_.clear();
    frontiers_ = filter_.update(all, cleanedMap(), now, invalid_);
  }
  return frontiers_;
}

void ExplorationSystem::refreshRobots(double now) {
  for (std::size_t i = 0; i < states_.size(); ++i) {
    RobotState& s = states_[i];
    const std::optional<PoseStamped2D> pose = robots_.pose(i);
    const bool mislocalised = monitor_.mislocalised(i);
    const bool fresh = pose && finitePose(pose->pose) &&
                       now - pose->stamp <= config_.pipeline.robot_timeout &&
                       robots_.navigatorAvailable(i) && !mislocalised;
    world_poses_[i].reset();
    if (pose && finitePose(pose->pose) && !mislocalised) {
      const auto w = merger_->mapToWorld(i, toMerge(pose->pose));
      if (w) world_poses_[i] = fromMerge(*w);
    }
    if (!fresh && !lost_[i]) {
      lost_[i] = true;
      ++counters_.robots_lost;
      // Free its goal for the others; its map (the last consistent one) stays in the merge.
      if (s.has_goal) strategy_->releaseRobot(i, s.goal);
      s.has_goal = false;
    } else if (fresh && lost_[i]) {
      lost_[i] = false;
      ++counters_.robots_recovered;
    }
    const StatusStamped status = robots_.goalStatus(i);
    s.status = status.status;
    s.status_stamp = status.stamp;
    s.has_pose = !lost_[i] && world_poses_[i].has_value();
    if (world_poses_[i]) s.pose = *world_poses_[i];
  }
}

void ExplorationSystem::exploreSolo(double now) {
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (world_poses_[i] || lost_[i]) {
      // Placed (the strategy's next goal replaces a solo one) or lost: no solo goal of its own.
      solo_.release(i);
      continue;
    }
    if (!config_.pipeline.solo.enabled) continue;
    const std::optional<PoseStamped2D> pose = robots_.pose(i);
    const MapSnapshot snap = robots_.map(i);
    if (!pose || !finitePose(pose->pose) || !snap.map) continue;
    const StatusStamped status = robots_.goalStatus(i);
    const std::optional<Eigen::Vector2d> goal =
        solo_.step(i, *snap.map, Eigen::Vector2d(pose->pose.x, pose->pose.y), status.status,
                   status.stamp, now);
    if (!goal) continue;
    const Pose2D g{goal->x(), goal->y(),
                   std::atan2(goal->y() - pose->pose.y, goal->x() - pose->pose.x)};
    if (robots_.sendGoal(i, g))
      ++counters_.solo_goals;
    else
      ++counters_.send_failures;
  }
}

std::vector<Decision> ExplorationSystem::assign(double now) {
  refreshRobots(now);
  exploreSolo(now);
  if (!have_map_) return {};
  AssignmentInput input;
  input.now = now;
  input.robots = states_;
  input.frontiers = frontiers_;
  input.map = cleanedSnapshot();
  input.invalid = invalid_;
  input.rng = &rng_;
  const std::vector<Decision> decisions = strategy_->step(input);
  // Done when, for settle_time, no robot was working on a goal and the strategy had no frontier it
  // could still assign (tmrrt's memory may refuse the last frontiers to every robot), or nothing
  // is left that a LiDAR could map. A busy robot may still reveal new frontiers, so it holds
  // termination off; its strategy's own timeout (or none, as in rrt) decides how long.
  bool any_busy = false, busy_on_mappable = false;
  for (const RobotState& r : input.robots) {
    if (!r.has_pose || !r.busy()) continue;
    any_busy = true;
    busy_on_mappable = busy_on_mappable || explorable(r.goal);
  }
  bool solo = false;  // robots not in the merged map explore on their own maps
  for (std::size_t i = 0; i < input.robots.size(); ++i) solo = solo || solo_.active(i);
  std::size_t open = solo ? 1 : 0;
  // Only while a LiDAR can still map something: the specks of frontier that drifting maps leave at
  // walls mapped twice keep the detectors, the filter and the robots busy, not the system.
  if (busy_on_mappable || mappableFrontierLeft(now, input.robots)) {
    open = std::max(open, strategy_->openFrontiers(input));
    if (any_busy || frontierAwaitsRetry()) open = std::max<std::size_t>(open, 1);
    // Nothing open: make sure the detectors missed nothing before the settle time runs out.
    if (open == 0 && strategy_->usesDetectedFrontiers() && sweepForMissedFrontiers(now) > 0)
      open = 1;
  }
  if (termination_.update(now, open) && done_time_ < 0.) done_time_ = now;
  states_ = std::move(input.robots);
  invalid_ = std::move(input.invalid);
  counters_.livelocks += progress_.update(states_, cleanedMap(), invalid_);
  for (std::size_t i :
       progress_.stalled(states_, cleanedMap(), now, invalid_, counters_.livelocks)) {
    // Driving on without getting nearer: given up, as a strategy's own timeout would.
    if (isBusy(robots_.goalStatus(i).status)) robots_.cancelGoal(i);
    states_[i].has_goal = false;
    ++counters_.timeouts;
  }
  lifetimes_.update(invalid_, now);
  execute(decisions);
  return decisions;
}

std::size_t ExplorationSystem::sweepForMissedFrontiers(double now) {
  const double period = config_.pipeline.frontier_sweep_period;
  if (period <= 0. || !have_map_ || now - last_sweep_ < period) return swept_.size();
  last_sweep_ = now;
  swept_.clear();
  const map2d::Map2D& map = cleanedMap();
  if (map.empty()) return 0;
  constexpr std::size_t kTries = 16;  // cells of a cluster tried against the filter's rules
  const double near = config_.exploration.filter.bandwidth + map.resolution();
  for (const ompl_frontier::FrontierCluster& cluster : ompl_frontier::extractFrontiers(map)) {
    const std::size_t stride = std::max<std::size_t>(1, cluster.size() / kTries);
    bool covered = false;
    std::optional<Eigen::Vector2d> pick;
    for (std::size_t k = 0; k < cluster.size() && !covered; ++k) {
      const Eigen::Vector2d p = map.cellToWorld(cluster.cells[k]);
      for (const Frontier& f : frontiers_) covered = covered || (f.position - p).norm() <= near;
      if (!pick && k % stride == 0 && filter_.classify(p, map, invalid_) == DropReason::Count)
        pick = p;
    }
    if (!covered && pick) swept_.push_back(*pick);
  }
  counters_.swept_frontiers += swept_.size();
  return swept_.size();
}

bool ExplorationSystem::frontierAwaitsRetry() const {
  if (config_.pipeline.invalid_ttl <= 0. || !have_map_) return false;
  // An entry that will expire and still marks a frontier (the filter's gain test on the cleaned
  // map; the filter itself drops frontiers near invalid entries, so frontiers_ does not hold it).
  const auto& f = config_.exploration.filter;
  const map2d::Map2D& map = cleanedMap();
  for (std::size_t i = 0; i < invalid_.size(); ++i) {
    if (!lifetimes_.expires(i)) continue;
    const std::optional<bool> own = strategy_->frontierAt(invalid_[i]);
    if (own ? *own : informationGain(map, invalid_[i], f.gain_radius) >= f.min_info_gain)
      return true;
  }
  return false;
}

bool ExplorationSystem::mappableFrontierLeft(double now, const std::vector<RobotState>& robots) {
  // Looked for once per sweep period: a frontier cluster of the cleaned merged map that a robot
  // can drive up to, with a cell where explorable() holds.
  if (now - mappable_checked_ < config_.pipeline.frontier_sweep_period) return mappable_left_;
  mappable_checked_ = now;
  mappable_left_ = false;
  const map2d::Map2D& map = cleanedMap();
  if (map.empty()) return mappable_left_;
  // Drivable: free cells kClearance from every cell that is not free, connected to a robot. A gap
  // narrower than 2 kClearance (a robot needs 0.6 m between lethal cells) joins no region.
  constexpr double kClearance = 0.15;  // [m]
  const int k = std::max(1, static_cast<int>(std::lround(kClearance / map.resolution())));
  cv::Mat drivable(map.height(), map.width(), CV_8U);
  for (int y = 0; y < map.height(); ++y) {
    auto* row = drivable.ptr<std::uint8_t>(y);
    for (int x = 0; x < map.width(); ++x)
      row[x] = map.cellUnchecked(x, y) == map2d::Cell::Free ? 255 : 0;
  }
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * k + 1, 2 * k + 1));
  cv::erode(drivable, drivable, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  constexpr std::uint8_t kReached = 128;
  for (const RobotState& r : robots) {
    if (!r.has_pose) continue;
    const map2d::CellIndex c = map.worldToCellUnchecked(r.pose.x, r.pose.y);
    // The robot's cell, or the nearest drivable one within 2 k cells (it may stand by a wall).
    std::optional<cv::Point> seed;
    double best = std::numeric_limits<double>::infinity();
    for (int dy = -2 * k; dy <= 2 * k; ++dy)
      for (int dx = -2 * k; dx <= 2 * k; ++dx) {
        const int x = c.x + dx, y = c.y + dy;
        if (!map.inBounds(x, y) || drivable.at<std::uint8_t>(y, x) == 0) continue;
        if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, seed = cv::Point(x, y);
      }
    if (seed && drivable.at<std::uint8_t>(seed->y, seed->x) == 255)
      cv::floodFill(drivable, *seed, cv::Scalar(kReached), nullptr, cv::Scalar(0), cv::Scalar(0),
                    8);
  }
  cv::Mat reached = drivable == kReached;
  cv::dilate(reached, reached,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * k + 3, 2 * k + 3)));
  constexpr std::size_t kTries = 16;  // cells of a cluster tried
  for (const ompl_frontier::FrontierCluster& cluster : ompl_frontier::extractFrontiers(map)) {
    const std::size_t stride = std::max<std::size_t>(1, cluster.size() / kTries);
    for (std::size_t i = 0; i < cluster.size() && !mappable_left_; i += stride) {
      const map2d::CellIndex& c = cluster.cells[i];
      mappable_left_ = reached.at<std::uint8_t>(c.y, c.x) != 0 && explorable(map.cellToWorld(c));
    }
    if (mappable_left_) break;
  }
  return mappable_left_;
}

bool ExplorationSystem::explorable(const Eigen::Vector2d& p) const {
  constexpr int kRays = 72;
  return have_map_ && visibleDeepUnknownArea(cleanedMap(), p, config_.exploration.info_radius,
                                             kRays, TargetParams{}.unknown_depth) >=
                          config_.exploration.filter.min_info_gain;
}

void ExplorationSystem::execute(const std::vector<Decision>& decisions) {
  for (const Decision& d : decisions) {
    if (d.robot >= states_.size()) continue;
    RobotState& s = states_[d.robot];
    switch (d.type) {
      case Decision::Type::SendGoal: {
        const auto goal = merger_->worldToMap(
            d.robot,
            octomap_merge::Pose2D{d.point.x(), d.point.y(),
                                  std::atan2(d.point.y() - s.pose.y, d.point.x() - s.pose.x)});
        if (!goal || !robots_.sendGoal(d.robot, fromMerge(*goal))) {
          ++counters_.send_failures;
          s.has_goal = false;
          break;
        }
        ++counters_.goals_sent;
        if (d.reason == DecisionReason::Reassigned) ++counters_.reassignments;
        break;
      }
      case Decision::Type::Cancel:
        if (isBusy(robots_.goalStatus(d.robot).status)) robots_.cancelGoal(d.robot);  // real cancel
        if (d.reason == DecisionReason::Timeout) ++counters_.timeouts;
        if (d.reason == DecisionReason::NavigatorFailure) ++counters_.navigator_failures;
        break;
      case Decision::Type::MarkInvalid:
        break;  // applyDecisions already appended it to the invalid list
    }
  }
}

const map2d::Map2D& ExplorationSystem::mergedMap() const {
  return merger_->map();
}

const map2d::Map2D& ExplorationSystem::cleanedMap() const {
  const map2d::Map2D* cleaned = merger_->cleanedMap();
  return cleaned != nullptr ? *cleaned : merger_->map();
}

const octomap_merge::MergeResult& ExplorationSystem::mergeResult() const {
  return merger_->result();
}

std::vector<RobotView> ExplorationSystem::robots() const {
  std::vector<RobotView> out(states_.size());
  for (std::size_t i = 0; i < states_.size(); ++i) {
    out[i].name = states_[i].name;
    out[i].lost = lost_[i];
    out[i].mislocalised = monitor_.mislocalised(i);
    out[i].world_pose = world_poses_[i];
    out[i].state = states_[i];
  }
  return out;
}

const ompl_frontier::RRTFrontier* ExplorationSystem::localDetector(std::size_t i) const {
  return i < locals_.size() ? locals_[i].get() : nullptr;
}

std::optional<Eigen::Vector2d> ExplorationSystem::currentGoal(std::size_t i) const {
  if (i >= states_.size() || !states_[i].has_goal) return std::nullopt;
  return states_[i].goal;
}

}  // namespace tmrrt::assigner
