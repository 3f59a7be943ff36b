// The ground truth of a simulation: a map_server map plus what collision checks and ray casting
// need (blocked cells, clearance). Unknown ground-truth cells are neither traversable nor
// transparent.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/sim/config.h"

namespace tmrrt::sim {

/// \brief Ground-truth map with O(1) blocked lookup and an exact disc collision check.
class World {
 public:
  /// Throws std::invalid_argument when the map is empty.
  World(map2d::Map2D truth, std::string name);

  const std::string& name() const { return name_; }
  const map2d::Map2D& truth() const { return truth_; }
  const map2d::GridInfo& info() const { return truth_.info(); }
  double resolution() const { return truth_.resolution(); }
  int width() const { return truth_.width(); }
  int height() const { return truth_.height(); }

  /// Occupied or unknown, or outside the map.
  bool blocked(int x, int y) const {
    return !truth_.inBounds(x, y) || blocked_[static_cast<std::size_t>(y) * width() + x] != 0;
  }
  /// Distance [m] from the centre of cell (x, y) to the centre of the nearest blocked cell
  /// (0 for blocked or outside cells).
  double clearance(int x, int y) const {
    if (!truth_.inBounds(x, y)) return 0.;
    return clearance_[static_cast<std::size_t>(y + 1) * (width() + 2) + (x + 1)];
  }
  /// The clearance grid behind clearance(): (width + 2) x (height + 2), cell (x, y) at
  /// (y + 1) * (width + 2) + x + 1; the one-cell border is 0.
  const float* clearanceGrid() const { return clearance_.data(); }
  /// Row-major blocked flags of the cells (1 blocked), width x height.
  const std::uint8_t* blockedGrid() const { return blocked_.data(); }
  /// Does a disc of `radius` [m] centred at world (x, y) overlap a blocked cell (exact)?
  bool discCollides(double x, double y, double radius) const;
  /// The point of the blocked cells nearest to world (x, y) if one is within `max_distance` [m]
  /// (a bumper / proximity reading), else nullopt.
  std::optional<Eigen::Vector2d> nearestObstacle(double x, double y, double max_distance) const;

 private:
  std::string name_;
  map2d::Map2D truth_;
  std::vector<std::uint8_t> blocked_;
  std::vector<float> clearance_;  ///< [m], padded grid (width+2) x (height+2)
};

/// Load a map_server YAML as a world named after the file (without extension).
std::shared_ptr<const World> loadWorld(const std::string& yaml_path);

/// Named start sets ("close", "far", ...) of a map: a YAML map from set name to a list of
/// [x, y, yaw] in the world frame. Throws std::invalid_argument naming the file and the set.
std::map<std::string, std::vector<Pose2D>> loadStartSets(const std::string& path);

/// `count` start poses for a world. Uses `<map>.starts.yaml` next to the map's YAML when it has the
/// set with enough poses; otherwise places robots programmatically in the largest component of
/// cells whose clearance is at least the radius + 0.15 m (the footprint plus the navigator's
/// inflation, with slack; cells that clear the footprint only when no such cell exists): "close"
/// packs them `spacing` [m] apart around the most open cell, "far" spreads them by farthest-point
/// sampling. Throws std::invalid_argument for an unknown set or when not enough free poses exist.
std::vector<Pose2D> defaultStarts(const World& world, const std::string& map_yaml,
                                  std::size_t count, const std::string& set, double radius,
                                  double spacing = 2.05);

}  // namespace tmrrt::sim
