// The observable free area of a world for a start set, and the lower bound on exploration time.
#pragma once

#include <string>
#include <vector>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {

/// \brief Ground-truth free cells visible within sensor range from some pose reachable from the
/// starts (disc of the robot radius collision-free, 8-connected to a start), and for each such cell
/// the shortest path length [m] from the nearest start to a pose that sees it.
/// Poses are sampled every `stride` on the reachable cells (plus the start cells); rays are cast
/// densely enough (half a cell at full range) to touch every visible cell.
struct Observability {
  std::vector<std::uint8_t> observable;  ///< per world cell
  std::vector<float> reach_distance;     ///< [m] per world cell (infinity if not observable)
  std::size_t count{0};                  ///< observable cells
  double max_reach_distance{0.};         ///< [m] maximum of reach_distance over observable cells

  /// Lower bound on the exploration time [s] at top speed `max_linear` [m/s].
  double lowerBound(double max_linear) const { return max_reach_distance / max_linear; }
};

/// Compute (or read from `cache_dir` when a matching file exists; "" = no cache). Throws
/// std::invalid_argument naming the start ("starts[i]") when a start pose is in collision.
Observability computeObservability(const World& world, const std::vector<Pose2D>& starts, double robot_radius,
                                   double sensor_range, double stride, const std::string& cache_dir);

}  // namespace tmrrt::sim
