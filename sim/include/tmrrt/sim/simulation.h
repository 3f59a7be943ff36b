// A deterministic multi-robot simulation: fixed step, simulated clock, robots with LiDAR, their
// own maps and move_base-like navigators, driven through tmrrt::assigner::RobotInterface.
//
//   auto world = tmrrt::sim::loadWorld("maps/map_b.yaml");
//   tmrrt::sim::Simulation sim(world, config);          // config.starts, config.seed
//   auto& robots = sim.interface();                     // what an exploration system drives
//   while (!sim.capReached() && sim.metrics().t99 < 0) { explorer.update(); sim.step(); }
//   sim.render("episode.png");
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/sim/config.h"
#include "tmrrt/sim/coverage.h"
#include "tmrrt/sim/lidar.h"
#include "tmrrt/sim/metrics.h"
#include "tmrrt/sim/observability.h"
#include "tmrrt/sim/path_query.h"
#include "tmrrt/sim/robot.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {

class SimRobotInterface;
class VideoRecorder;

/// \brief Rendering options of an episode picture.
struct RenderOptions {
  int min_size{800};  ///< the longer image side is at least this many pixels
  bool draw_goals{true};
  bool draw_paths{true};
};

/// \brief The simulation. Same world, config and seed give the same episode bit for bit.
class Simulation {
 public:
  /// Throws std::invalid_argument naming the parameter on a bad config or a start pose in
  /// collision ("starts[i]").
  Simulation(std::shared_ptr<const World> world, SimConfig config);
  Simulation(std::shared_ptr<const World> world, SimConfig config, std::uint64_t seed);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advance one fixed step (config().step seconds).
  void step();
  /// Step until `seconds` more simulated time has passed.
  void runFor(double seconds);
  double time() const { return static_cast<double>(steps_) * config_.step; }
  std::uint64_t steps() const { return steps_; }
  bool capReached() const { return time() >= config_.time_cap - 1e-9; }
  /// Time coverage first reached 90 % / 99 % [s]; -1 before.
  double t90() const { return t90_; }
  double t99() const { return t99_; }

  /// The robot interface an exploration system drives (valid as long as the simulation).
  assigner::RobotInterface& interface();
  EpisodeMetrics metrics() const;
  /// PNG of the current state: ground truth light grey, merged explored map, paths, goals.
  void render(const std::string& png_path, const RenderOptions& options = {}) const;
  /// Record a video frame every `period` [s] of simulated time (OpenCV VideoWriter; .avi = MJPG).
  void recordVideo(const std::string& path, double period = 1., double fps = 10.);

  // --- reports from the exploration system ---------------------------------------------------
  /// The exploration system declares itself done (first call counts).
  void markDone();
  bool done() const { return done_time_ >= 0.; }
  /// The exploration system gave up on robot i's goal after its own timeout.
  void countGoalTimeout(std::size_t robot);

  // --- fault injection -------------------------------------------------------------------------
  RobotFaults& faults(std::size_t robot) { return robots_.at(robot)->faults; }
  /// Move robot i to a world pose (its navigator keeps its goal). False, and no move, on collision.
  bool teleport(std::size_t robot, const Pose2D& world_pose);
  /// Kidnap robot i: carry it to another collision-free pose far from its current one (reachable
  /// from there, at least half the farthest such distance away; drawn from a generator seeded by
  /// the seed, the robot and the kidnap count, so deterministic), keeping its yaw. Its localisation
  /// does not notice: the believed pose stays where it was and integrates odometry from there on
  /// (drift_error absorbs the jump), so its map gets a wrong pose; the navigator keeps its goal.
  /// False, and no move, when no such place exists.
  bool kidnap(std::size_t robot);
  /// Called at the start of every step (scripts that change faults over time).
  void addStepHook(std::function<void(Simulation&)> hook) { hooks_.push_back(std::move(hook)); }

  // --- inspection --------------------------------------------------------------------------------
  const World& world() const { return *world_; }
  const SimConfig& config() const { return config_; }
  std::size_t robotCount() const { return robots_.size(); }
  const SimRobot& robot(std::size_t i) const { return *robots_.at(i); }
  const Observability& observability() const { return obs_; }
  const CoverageTracker& coverage() const { return *coverage_; }
  /// A plan for robot i now, on its costmap and avoiding the robots in it, as its navigator plans
  /// (planPath of path_query.h; map frame [m], tolerance [m]); robots whose inflation covers the
  /// start are left out (the robot would stand there). The navigator's goal and path stay.
  PathQuery planPath(std::size_t robot, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     double tolerance);
  /// Is world cell (x, y) in collision with robot i's disc at world (px, py), or with another
  /// robot?
  bool poseCollides(std::size_t robot, double px, double py) const;

 private:
  friend class SimRobotInterface;
  void sense(SimRobot& r);
  /// A robot with a lower index (right of way) is within navigator.yield_distance of `r`.
  bool yieldsTo(const SimRobot& r) const;
  /// The other robots in `r`'s LiDAR range and line of sight, in `r`'s map frame [m].
  std::vector<Eigen::Vector2d> visibleRobots(const SimRobot& r) const;
  /// Is map-frame point q (robot r's frame) within r's LiDAR range and line of sight now?
  bool inSight(const SimRobot& r, const Eigen::Vector2d& q) const;
  /// The same for a world-frame offset (dx, dy) [m] from r's true pose: within LiDAR range (plus a
  /// robot radius) and no wall on the line before a robot's near side at that offset.
  bool seesOffset(const SimRobot& r, double dx, double dy) const;
  /// The velocity of robot `r` whose commanded step `cmd` would touch a wall: turn towards the
  /// wall's tangent (slightly away from it) and go on along it.
  Twist slideAlongContact(const SimRobot& r, const Twist& cmd, double dt) const;
  void updateCoverageEvents();
  void sendGoal(std::size_t i, const Pose2D& goal);
  void cancelGoal(std::size_t i);
  void noteStatus(SimRobot& r, GoalStatus before);

  std::shared_ptr<const World> world_;
  SimConfig config_;
  Lidar lidar_;
  std::vector<std::unique_ptr<SimRobot>> robots_;
  Observability obs_;
  std::unique_ptr<CoverageTracker> coverage_;
  std::unique_ptr<SimRobotInterface> interface_;
  std::unique_ptr<VideoRecorder> video_;
  double video_period_{1.}, next_frame_{0.};
  std::vector<std::function<void(Simulation&)>> hooks_;
  std::vector<Disc> discs_;  ///< scratch
  std::uint64_t steps_{0};
  int lidar_period_{4}, publish_period_{20}, metrics_period_{20};
  double t90_{-1.}, t99_{-1.}, done_time_{-1.};
  std::size_t goals_sent_{0}, goals_succeeded_{0}, goals_rejected_{0}, goals_preempted_{0},
      goals_timed_out_{0};
  std::vector<std::pair<double, double>> curve_;
};

}  // namespace tmrrt::sim
