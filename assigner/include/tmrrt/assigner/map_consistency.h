// Does a robot's new map agree with its old one? Two measures on two snapshots of the same robot's
// map (same frame), used by LocalisationMonitor:
//  - compareMaps: the cells that changed, and among the confident flips (occupied <-> free) the
//    contradictions - flips that no wall nearby explains;
//  - alignFlips: the small rigid motion (a pose correction a drifting SLAM could still make) that
//    explains the most flips: a free -> occupied cell is explained when the old map has a wall
//    where the motion takes it back from, an occupied -> free cell when the new map has a wall
//    where the motion takes it. Walls re-observed under drift come back shifted and turned by one
//    motion, which explains most of their flips; scans written at a wrong pose (a kidnap) do not
//    match the old map under any small motion.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Cell changes from `before` to `after` (two maps of one frame), on their overlap.
struct MapDiff {
  std::size_t occupied_to_free{0};
  std::size_t free_to_occupied{0};
  /// Flips that no wall nearby explains: free -> occupied with no occupied cell of `before`
  /// within the margin, occupied -> free with no occupied cell of `after` within it.
  std::size_t contradictions{0};
  std::size_t newly_known{0};  ///< unknown -> free or occupied
  std::size_t compared{0};     ///< cells compared (changed tiles only when the geometry is equal)
  bool comparable{true};       ///< false: resolutions differ or the grids are not aligned
  /// Cell (x, y) of `after` is cell (x + before_dx, y + before_dy) of `before`.
  int before_dx{0}, before_dy{0};
  /// With keep_cells: the flipped cells, in `after`'s cells.
  std::vector<map2d::CellIndex> free_to_occupied_cells, occupied_to_free_cells;
  std::size_t flips() const { return occupied_to_free + free_to_occupied; }
};

/// Compare `after` with `before`; `margin` [cells] >= 0 is the distance (Chebyshev) within which a
/// wall explains a flip. Grids of the same resolution whose origins differ by whole cells are
/// compared on their overlap; with equal geometry only the tiles whose TileStamp differs are read.
MapDiff compareMaps(const map2d::Map2D& before, const map2d::Map2D& after, int margin = 2,
                    bool keep_cells = false);

/// \brief The motions alignFlips tries.
struct AlignmentParams {
  double max_yaw{0.3};         ///< [rad] rotations about the pivot in [-max_yaw, max_yaw]
  double yaw_step{0.01};       ///< [rad]
  double max_shift{0.4};       ///< [m] shifts in [-max_shift, max_shift]^2, by whole cells
  std::size_t max_cells{600};  ///< more flips than this are subsampled evenly
  /// Stop at the first motion explaining at least this share of the flips (1 = search all).
  double enough{1.0};
};

/// \brief The best motion found: new map = R(yaw) (old map - pivot) + pivot + shift.
struct Alignment {
  std::size_t cells{0};      ///< flips tried (after subsampling)
  std::size_t explained{0};  ///< of them, explained by the motion (a wall within one cell)
  /// Of them, explained without any motion: flips next to a wall (a wall moved by a cell). Drift
  /// turns walls about the robot, so the walls near it barely move and some of its flips are of
  /// this kind; scans written at a wrong pose have almost none.
  std::size_t identity{0};
  double yaw{0.};                 ///< [rad]
  Eigen::Vector2d shift{0., 0.};  ///< [m]
  /// Share of the flips explained; 1 when there were none.
  double fraction() const {
    return cells == 0 ? 1. : static_cast<double>(explained) / static_cast<double>(cells);
  }
  /// Share of the flips explained without motion; 1 when there were none.
  double identityFraction() const {
    return cells == 0 ? 1. : static_cast<double>(identity) / static_cast<double>(cells);
  }
};

/// The small rigid motion about `pivot` [m, the maps' frame; e.g. the robot's position] that
/// explains the most of `diff`'s flipped cells (compareMaps with keep_cells). Motions are tried
/// from the identity outwards. Throws std::invalid_argument on a non-finite pivot or bad params.
Alignment alignFlips(const map2d::Map2D& before, const map2d::Map2D& after, const MapDiff& diff,
                     const Eigen::Vector2d& pivot, const AlignmentParams& params = {});

}  // namespace tmrrt::assigner
