// A 2D LiDAR: exact ray casting on the ground-truth grid, optionally seeing other robots' discs.
#pragma once

#include <random>
#include <vector>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {

/// \brief One scan: beam i points at `yaw + i * angle_increment` (robot-relative angles).
struct Scan {
  double angle_increment{0.};     ///< [rad]
  double range_max{0.};           ///< [m]
  std::vector<float> ranges;      ///< [m]; range_max where nothing was hit
  std::vector<std::uint8_t> hit;  ///< kHitObstacle / kHitRobot where the beam ended, else 0
  /// [m] where the beam really ended (no range noise; range_max where nothing was hit): the
  /// simulator's own bookkeeping of what was seen, not a sensor reading.
  std::vector<float> true_ranges;
};

constexpr std::uint8_t kHitObstacle = 1;  ///< a beam ended on the world
constexpr std::uint8_t kHitRobot = 2;     ///< a beam ended on another robot

/// \brief Another robot as the LiDAR sees it: a disc.
struct Disc {
  double x{0.}, y{0.}, radius{0.};  ///< [m] world frame
};

/// Ray parameter [cells] where a ray from (ox, oy) along the unit (dx, dy), in the truth's cell
/// units, enters the first blocked cell; infinity when none is entered up to max_t. The same cells
/// as traverseGrid on World::blocked, found by sphere tracing on World::clearance in open space.
double castRay(const World& world, double ox, double oy, double dx, double dy, double max_t);

/// \brief Casts `beams` rays over 360 deg up to range_max on the world's blocked cells.
class Lidar {
 public:
  explicit Lidar(const LidarParams& params);
  /// Scan from a world pose. `others` are discs the beams also stop at; `rng` (may be null) draws
  /// the Gaussian range noise of hits. Hits closer than range_min are reported as no return.
  void scan(const World& world, const Pose2D& pose, const std::vector<Disc>& others,
            std::mt19937_64* rng, Scan& out) const;

 private:
  LidarParams params_;
  std::vector<double> cos_, sin_;  ///< beam directions at yaw 0
};

}  // namespace tmrrt::sim
