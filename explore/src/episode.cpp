#include "tmrrt/explore/episode.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/explore/fault_schedule.h"
#include "tmrrt/explore/leftover.h"
#include "tmrrt/explore/pipeline_render.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::explore {

void splitConfig(const std::string& yaml, const std::string& file, assigner::PipelineConfig& config,
                 sim::SimConfig& sim) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw assigner::ParamError("", std::string("not valid YAML: ") + e.what(), file);
  }
  if (root.IsMap() && root["sim"]) {
    try {
      sim = sim::parseConfig(root["sim"]);
    } catch (const std::invalid_argument& e) {
      throw assigner::ParamError("sim", e.what(), file);
    }
    root.remove("sim");
    std::ostringstream rest;
    rest << root;
    config = assigner::pipelineConfigFromYamlString(root.size() == 0 ? "" : rest.str(), file);
  } else {
    config = assigner::pipelineConfigFromYamlString(yaml, file);
  }
}

namespace {

/// One line per aborted goal, world frame: time_s, robot (1-based), goal_x_m, goal_y_m, cause,
/// robot_x_m, robot_y_m, distance_m (robot to goal at the abort).
void writeAborts(const sim::Simulation& sim, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "time_s,robot,goal_x_m,goal_y_m,cause,robot_x_m,robot_y_m,distance_m\n";
  f.precision(3);
  f << std::fixed;
  for (std::size_t i = 0; i < sim.robotCount(); ++i) {
    const sim::SimRobot& r = sim.robot(i);
    for (const sim::AbortRecord& a : r.aborts) {
      const sim::Pose2D g = sim::compose(r.start, a.goal);
      f << a.time << "," << i + 1 << "," << g.x << "," << g.y << "," << sim::toString(a.cause)
        << "," << a.truth.x << "," << a.truth.y << ","
        << std::hypot(g.x - a.truth.x, g.y - a.truth.y) << "\n";
    }
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

octomap_merge::Pose2D toMerge(const sim::Pose2D& p) {
  return {p.x, p.y, p.yaw};
}

/// The final placement of every robot's map frame against the truth (its start pose).
void measurePlacements(const sim::Simulation& sim, const assigner::ExplorationSystem& system,
                       std::vector<RobotPlacement>& out) {
  const octomap_merge::MergeResult& merge = system.mergeResult();
  const octomap_merge::MapMerger& merger = system.merger();
  const std::optional<octomap_merge::Pose2D> truth_from_world = truthFromMerged(sim, system);
  for (std::size_t i = 0; i < out.size(); ++i) {
    RobotPlacement& p = out[i];
    if (i < merge.robots.size()) p.source = octomap_merge::toString(merge.robots[i].source);
    const auto w = merger.worldFromMap(i);
    if (!w || !truth_from_world) continue;
    const octomap_merge::Pose2D start = toMerge(sim.robot(i).start);
    const Eigen::Vector2d at(sim.robot(i).truth.x, sim.robot(i).truth.y);  // world frame
    const Eigen::Vector2d at_map = start.inverse().apply(at);
    p.error_m = ((*truth_from_world * *w).apply(at_map) - at).norm();
    p.error_deg =
        std::abs(octomap_merge::Pose2D::wrapAngle((*truth_from_world * *w).yaw - start.yaw)) *
        180. / M_PI;
  }
}

}  // namespace

EpisodeResult runEpisode(const EpisodeSpec& spec, bool stop_at_99,
                         const std::function<void(double)>& on_cycle) {
  sim::Scenario scenario =
      sim::makeScenario(spec.map, spec.maps_dir, spec.robots, spec.starts, spec.sim);
  sim::Simulation sim(scenario.world, scenario.config, spec.seed);
  if (!spec.video.empty()) sim.recordVideo(spec.video, spec.video_period);

  EpisodeResult result;
  result.seed = spec.seed;
  FaultSchedule faults = parseFaultSchedule(spec.faults, sim.robotCount());
  faults.install(sim, result.log);

  assigner::ExplorationSystem system(sim.interface(), spec.config,
                                     static_cast<std::uint32_t>(spec.seed * 2654435761u));
  const double period = 1. / spec.config.exploration.cycle_rate;
  result.placements.resize(sim.robotCount());
  double next_cycle = 0.;
  std::size_t lost_seen = 0, recovered_seen = 0;
  while (!sim.capReached()) {
    if (sim.time() + 1e-9 >= next_cycle) {
      next_cycle += period;
      const assigner::CycleReport report = system.cycle();
      const auto& merged = system.mergeResult().robots;
      bool all = merged.size() == result.placements.size();
      for (std::size_t i = 0; i < result.placements.size(); ++i) {
        const bool in = i < merged.size() && merged[i].merged;
        if (in && result.placements[i].merged_at_s < 0.)
          result.placements[i].merged_at_s = sim.time();
        all = all && in;
      }
      if (all && result.all_merged_s < 0.) result.all_merged_s = sim.time();
      for (const assigner::Decision& d : report.decisions)
        if (d.type == assigner::Decision::Type::Cancel &&
            d.reason == assigner::DecisionReason::Timeout)
          sim.countGoalTimeout(d.robot);
      const auto& c = system.counters();
      if (c.robots_lost != lost_seen || c.robots_recovered != recovered_seen) {
        for (const auto& r : system.robots()) {
          std::ostringstream line;
          line.precision(1);
          line << std::fixed << "t=" << sim.time() << " s: " << r.name
               << (r.lost ? " lost" : " ok");
          if (c.robots_lost != lost_seen && r.lost) result.log.push_back(line.str());
        }
        if (c.robots_recovered != recovered_seen) {
          std::ostringstream line;
          line.precision(1);
          line << std::fixed << "t=" << sim.time() << " s: a lost robot is back";
          result.log.push_back(line.str());
        }
        lost_seen = c.robots_lost;
        recovered_seen = c.robots_recovered;
      }
      if (on_cycle) on_cycle(sim.time());
      if (system.done()) {
        sim.markDone();
        break;
      }
      if (stop_at_99 && sim.t99() >= 0.) break;
    }
    sim.step();
  }

  result.metrics = sim.metrics();
  result.completed = result.metrics.t99 >= 0.;
  result.stuck = !result.completed && sim.capReached();
  result.done_s = system.doneTime();
  result.goals = system.counters().goals_sent;
  result.aborted = result.metrics.goals_aborted + result.metrics.goals_rejected;
  result.timeouts = system.counters().timeouts;
  result.invalid_left = system.invalidFrontiers().size();
  result.livelocks = system.counters().livelocks;
  result.swept = system.counters().swept_frontiers;
  measurePlacements(sim, system, result.placements);
  result.leftover = analyseLeftover(sim, system);
  if (!spec.png.empty()) sim.render(spec.png);
  if (!spec.aborts_csv.empty()) writeAborts(sim, spec.aborts_csv);
  if (!spec.pipeline_png.empty() && !system.cleanedMap().empty())
    renderPipelineState(system, spec.pipeline_png);
  return result;
}

}  // namespace tmrrt::explore
