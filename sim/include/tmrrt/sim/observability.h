// The observable free area of a world for a start set, and the lower bound on exploration time.
#pragma once

#include <string>
#include <vector>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {

/// \brief Ground-truth free cells that a beam of the simulated LiDAR can mark free from some pose
/// reachable from the starts (a disc of the robot radius plus `reach_margin` collision-free,
/// 8-connected to a start; the simulator passes the navigator's inflation margin, so "reachable"
/// means reachable by a robot whose planner keeps that clearance), and
/// for each such cell the shortest path length [m] from the nearest start to a pose that sees it.
/// Poses are sampled every `stride` on the reachable cells (plus the start cells). From each pose
/// the LiDAR's own beams are cast (its beam count, range_min, range_max) at several yaw offsets,
/// enough that neighbouring beams are at most half a cell apart at full range (the robot turns, so
/// any yaw occurs); a beam marks free the cells it crosses before the obstacle cell it ends in, as
/// the robots' mappers do, and nothing when its return is closer than range_min.
///
/// Two sets come out. `seen`: every cell some sampled pose's beam marks free. `observable` (the
/// explorable area that coverage and T_99 are measured on): the seen cells that (1) with
/// `robust_views` are marked from a sampled pose whose reachable 4-neighbours on the pose lattice
/// (one stride away) mark them too - a view that is lost when the robot stands one stride off
/// (through a crack, at a grazing angle past a wall's end) is not one an exploring robot can be
/// expected to stop at; the start poses' own views count as they are - and (2) survive a
/// morphological opening of depth `opening`
/// shaped like the pipeline's cleanup (3 x 3 ellipse, opening / resolution iterations): the
/// thin regions that the cleanup turns back to unknown on purpose, so that no frontier leads into
/// them. See doc/sim.md "Observable area".
struct Observability {
  std::vector<std::uint8_t> observable;  ///< per world cell: in the explorable area
  std::vector<std::uint8_t> seen;        ///< per world cell: marked free from some sampled pose
  std::vector<float> reach_distance;     ///< [m] per world cell (infinity if not observable)
  std::size_t count{0};                  ///< observable cells
  std::size_t seen_count{0};             ///< seen cells (>= count)
  double max_reach_distance{0.};         ///< [m] maximum of reach_distance over observable cells

  /// Lower bound on the exploration time [s] at top speed `max_linear` [m/s].
  double lowerBound(double max_linear) const { return max_reach_distance / max_linear; }
};

/// \brief What computeObservability samples and keeps.
struct ObservabilityOptions {
  double robot_radius{0.22};  ///< [m]
  double reach_margin{0.};    ///< [m] extra clearance of the reachable poses (navigator's margin)
  double stride{0.15};        ///< [m] pose sampling on the reachable cells
  bool robust_views{false};   ///< a view must survive a shift of the pose by one stride (see above)
  double opening{0.};         ///< [m] depth of the opening of the observable set; 0 = none
  std::string cache_dir;      ///< "" = no cache
  /// Cast the beams of every sampled pose. By default a pose with no blocked cell within the
  /// LiDAR's range (and, with robust_views, its lattice neighbours too) is not cast: its view is
  /// the open-area template, spread over the map row by row - the same sets, found much faster
  /// in open space. For checking that equality; not part of the cache key.
  bool exhaustive{false};
};

/// Compute (or read from `options.cache_dir` when a matching file exists). Throws
/// std::invalid_argument naming the start ("starts[i]") when a start pose is in collision,
/// naming the option when one is negative or not finite, and giving the map's size and the limit
/// when the computation would need more memory than is available. A computation that takes more
/// than 2 s reports its progress on stderr every 5 s.
Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   const LidarParams& lidar, const ObservabilityOptions& options);

/// Compute (or read from `cache_dir` when a matching file exists; "" = no cache). Throws
/// std::invalid_argument naming the start ("starts[i]") when a start pose is in collision.
/// The start poses themselves need only clear the robot radius. Every seen cell is observable (no
/// view area, no opening).
Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   double robot_radius, const LidarParams& lidar, double stride,
                                   const std::string& cache_dir, double reach_margin = 0.);
/// The same with the default LiDAR (360 beams, range_min 0.12 m) and range_max = `sensor_range`
/// [m].
Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   double robot_radius, double sensor_range, double stride,
                                   const std::string& cache_dir);

/// Yaw offsets per beam the observable-area pass casts (>= 1): beams at most half a cell apart at
/// full range.
int observabilityYawOffsets(const LidarParams& lidar, double resolution);

}  // namespace tmrrt::sim
