// Each robot's own occupancy grid: log-odds updates along LiDAR beams, in the robot's map frame.
#pragma once

#include <vector>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/sim/config.h"
#include "tmrrt/sim/lidar.h"

namespace tmrrt::sim {

/// \brief A cell whose trinary state changed (index into the row-major grid).
struct CellChange {
  int index{0};
  map2d::Cell before{map2d::Cell::Unknown};
  map2d::Cell after{map2d::Cell::Unknown};
};

/// \brief Log-odds occupancy grid. Per scan every cell is updated at most once: a hit cell
/// (beam end) is never also marked free by another beam of the same scan (as OctoMap does).
class OccupancyMapper {
 public:
  /// Throws std::invalid_argument on a bad geometry.
  OccupancyMapper(const map2d::GridInfo& info, const MappingParams& params);

  /// Integrate a scan taken at `pose` (map frame). Appends the cells whose trinary state changed.
  void integrate(const Pose2D& pose, const Scan& scan, std::vector<CellChange>& changes);

  const map2d::GridInfo& info() const { return info_; }
  map2d::Cell state(int index) const {
    return static_cast<map2d::Cell>(state_[static_cast<std::size_t>(index)]);
  }
  /// Trinary states, row-major, OccupancyGrid values.
  const std::vector<std::int8_t>& states() const { return state_; }
  float logOdds(int index) const { return logodds_[static_cast<std::size_t>(index)]; }

 private:
  void update(int index, float delta, std::vector<CellChange>& changes);

  map2d::GridInfo info_;
  MappingParams params_;
  std::vector<float> logodds_;
  std::vector<std::int8_t> state_;
  std::vector<std::uint32_t> stamp_;  ///< scan id of the last update of a cell
  std::vector<std::uint64_t>
      clamped_;  ///< bit per cell: log-odds at the free clamp (a miss is a no-op)
  static constexpr int kBlockBits = 3;  ///< blocks of open_: 8 x 8 cells
  int bw_{0};                           ///< blocks per row
  std::vector<std::uint8_t> open_;      ///< per block: cells not at the free clamp
  std::vector<int> hits_;
  std::vector<double> cos_, sin_;  ///< beam directions of the last scan layout at yaw 0
  std::vector<double> ca_, sa_;    ///< scratch: beam directions of the current scan (map frame)
  std::vector<int> stop_;          ///< scratch: each beam's hit cell (-1 none, -2 off the grid)
  struct FastBeam {
    double ca, sa;    ///< direction
    double tdx, tdy;  ///< ray parameter per cell in x and y [cells] (|1 / ca|, |1 / sa|; inf if 0)
    double len;       ///< length [cells]
    int stop;         ///< its hit cell, -1 none
    int ix, iy;       ///< the cell the traversal starts from (the origin's, or a later one)
  };
  std::vector<FastBeam> fast_;  ///< scratch: beams traversed without bounds checks (the first ones)
  std::uint32_t scan_id_{0};
};

/// \brief Hands out the robot's map as a Map2D at a fixed rate; only cells that changed since the
/// last publication are written (each write also updates the OcTree). A snapshot still held by a
/// reader is never modified: the next publication then copies it first.
class MapPublisher {
 public:
  explicit MapPublisher(const map2d::GridInfo& info);
  /// Record changed cells (deduplicated until the next publish()).
  void noteChanges(const std::vector<CellChange>& changes);
  /// Bring the Map2D up to date with `states`; stamp it with `now` [s].
  void publish(const std::vector<std::int8_t>& states, double now);
  std::shared_ptr<const map2d::Map2D> map() const { return map_; }
  double stamp() const { return stamp_; }
  std::size_t copies() const { return copies_; }

 private:
  std::shared_ptr<map2d::Map2D> map_;
  std::vector<int> dirty_;
  std::vector<std::uint8_t> is_dirty_;
  double stamp_{-1.};
  std::size_t copies_{0};
};

}  // namespace tmrrt::sim
