// Parameters of a simulation: robots, LiDAR, mapping, navigator, noise and the clock.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::sim {

using assigner::Pose2D;

/// \brief Body and drive limits (TurtleBot3 Waffle Pi defaults).
struct RobotParams {
  double radius{0.22};        ///< footprint radius [m]
  double max_linear{0.26};    ///< [m/s]
  double max_angular{1.82};   ///< [rad/s]
  double accel_linear{2.5};   ///< [m/s^2]
  double accel_angular{3.2};  ///< [rad/s^2]
};

/// \brief 2D LiDAR (TurtleBot3 LDS-01 defaults).
struct LidarParams {
  int beams{360};              ///< beams over 360 deg
  double range_max{3.5};       ///< [m]
  double range_min{0.12};      ///< [m]
  double rate{5.};             ///< [Hz]
  double range_noise_std{0.};  ///< Gaussian range noise [m], 0 = exact
};

/// \brief Each robot's own occupancy grid (log-odds, in its start frame).
struct MappingParams {
  double resolution{0.05};         ///< [m/cell]
  double logodds_hit{0.85};        ///< added at the beam end
  double logodds_miss{-0.4};       ///< added along the beam
  double logodds_min{-2.};         ///< clamp
  double logodds_max{3.5};         ///< clamp
  double occupied_threshold{0.7};  ///< log-odds above which a cell reads occupied
  double free_threshold{-0.35};    ///< log-odds below which a cell reads free
  double publish_rate{1.};         ///< rate of the Map2D handed out at the interface [Hz]
  /// Beams that end on another robot mark free space up to it and no obstacle (a laser filter
  /// that removes the fleet's robots by their poses). Off, robots are mapped as obstacles and
  /// stay in the maps until seen again: two robots can then lock each other in for good.
  bool filter_robots{true};
};

/// \brief move_base-like navigator.
struct NavigatorParams {
  double inflation_margin{0.08};  ///< lethal radius = robot radius + margin [m]
  double caution_radius{0.5};     ///< cells within this distance of an obstacle cost extra [m]
  double caution_cost{4.};        ///< extra cost per cell in the caution band
  double unknown_cost{1.};        ///< extra cost per unknown cell (allow_unknown)
  int plan_downsample{2};         ///< planning grid cell = downsample x mapping cells
  double planner_frequency{1.};   ///< replanning rate [Hz]
  double planner_patience{5.};    ///< failing to plan for this long starts a recovery [s]
  /// Recoveries per goal before it is aborted, each followed by another planner_patience
  /// (move_base's defaults conservative_reset and aggressive_reset; its rotations add nothing for a
  /// 360 degree LiDAR): the first forgets the remembered robots farther than 3 m, the second every
  /// remembered robot out of sight. 0 = abort after the first planner_patience. Counted per goal,
  /// not reset by a plan found in between: a goal whose plan comes and goes (robots near it seen,
  /// forgotten and seen again) must still end.
  int recovery_behaviors{2};
  double goal_tolerance{0.3};  ///< xy goal tolerance [m]
  /// A goal that cannot be planned to is replaced by the reachable cell nearest to it within this
  /// distance [m] (navfn / global_planner default_tolerance; 0 = the goal or nothing).
  double plan_tolerance{0.5};
  double progress_timeout{15.};   ///< abort when not moved progress_distance for this long [s]
  double progress_distance{0.2};  ///< [m]
  double lookahead{0.4};          ///< path-following carrot distance [m]
  double heading_gain{2.5};       ///< angular velocity per heading error [1/s]
  double rotate_in_place{1.0};    ///< rotate in place above this heading error [rad]
  /// Robot-robot deadlocks (TEB/move_base avoid other robots; here a simple right-of-way rule): a
  /// robot that is blocked (no path, or its next step hits another robot) while a robot with a
  /// lower index is within yield_distance [m] backs off at yield_speed [m/s] for yield_time [s].
  double yield_distance{1.0};
  double yield_speed{0.1};
  double yield_time{2.0};
  /// A step that would touch a wall turns the robot to slide along it (what a local planner
  /// scoring its trajectories against the obstacles would do) instead of pressing on; off, the
  /// robot stops there and turns towards its path, and can stay wedged on a corner it cut.
  bool slide_on_contact{true};
};

/// \brief Localisation noise: the pose the robot believes drifts from the truth as a random walk.
struct LocalisationNoiseParams {
  bool enabled{false};
  double xy_std_per_m{0.01};      ///< drift std per metre travelled [m/sqrt(m)]
  double yaw_std_per_m{0.005};    ///< [rad/sqrt(m)]
  double yaw_std_per_rad{0.005};  ///< [rad/sqrt(rad)] per radian turned
};

/// \brief Everything a Simulation needs besides the world.
struct SimConfig {
  std::vector<Pose2D> starts;  ///< robots' start poses in the world; their count = robot count
  RobotParams robot;
  LidarParams lidar;
  MappingParams mapping;
  NavigatorParams navigator;
  LocalisationNoiseParams localisation_noise;
  double step{0.05};        ///< simulation step [s]
  double metrics_rate{1.};  ///< coverage sampling rate [Hz]
  double time_cap{1800.};   ///< episode time cap [s]
  std::uint64_t seed{1};
  double observable_stride{0.15};  ///< pose sampling of the observable-area computation [m]
  /// A cell is explorable only if a sampled pose and its neighbours one observable_stride away see
  /// it (a view that survives a small error in where the robot stops); false = any single pose
  /// (doc/sim.md "Observable area").
  bool observable_robust_views{true};
  /// Depth of the opening of the observable area [m], as the pipeline's cleanup (6 iterations at
  /// 0.05 m = 0.30 m): thin regions it removes count as not explorable; 0 = no opening.
  double observable_opening{0.30};
  std::string cache_dir;  ///< where observable areas are cached ("" = no cache)

  /// Throws std::invalid_argument naming the first bad parameter (e.g. "lidar.range_max").
  void validate() const;
};

/// Parse a config from YAML; unknown keys and bad values throw std::invalid_argument naming the
/// key path. Missing keys keep their defaults. The result is validated.
SimConfig parseConfig(const YAML::Node& node);
/// Load from a YAML file; errors name the file and the parameter.
SimConfig loadConfig(const std::string& path);

}  // namespace tmrrt::sim
