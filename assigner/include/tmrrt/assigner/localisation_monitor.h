// Notices a robot whose map updates no longer agree with what it mapped before (a kidnap, a SLAM
// that lost track), from nothing but the robot's successive map snapshots in its own frame (what a
// RobotInterface gives), and decides which of its maps the merger may hold.
//
// Signal: between two snapshots of the same robot's map, the contradictions - confident state
// flips that no wall nearby explains: a cell that was free and now reads occupied with no wall of
// the old map within wall_margin, or a cell that was occupied and now reads free with no wall of
// the new map within wall_margin (a wall erased, not moved). A well-localised robot mostly turns
// unknown cells into known ones; localisation drift moves walls by a cell or two (flips next to
// walls); scans written at a wrong pose put walls into open floor and erase walls everywhere in
// view. doc/assigner.md ("Localisation failures") gives the measured figures and the choice.
//
// Rule (pipeline.relocalisation_*):
//  - an update with >= `contradictions` contradictions declares the robot mislocalised;
//  - the merger then holds the robot's newest snapshot that is at least `rollback` [s] older than
//    the conflicting one (the scans written at the wrong pose before the contradictions added up
//    are in the snapshots after it), so the merged map keeps what the robot mapped before and
//    gains nothing it mapped after;
//  - the robot is taken back when its current map agrees with the held one again (fewer than
//    `contradictions` between them) on every update for `recover_time` [s], e.g. after its SLAM
//    relocalised and rebuilt its map. Quiet updates alone are not enough: a robot standing still
//    at a wrong pose stops contradicting its (corrupted) map, which stays wrong.
//
// Snapshots must not change after they were handed out (the simulator's publisher copies a held
// snapshot, the ROS interface builds one per message); a snapshot seen again with a new revision
// cannot be compared with its past and restarts the robot's history from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Cell changes between two maps of the same frame (cells of the overlap only).
struct MapDiff {
  std::size_t occupied_to_free{0};
  std::size_t free_to_occupied{0};
  /// Flips that no wall nearby explains: free -> occupied with no occupied cell of `before`
  /// within the margin, occupied -> free with no occupied cell of `after` within it.
  std::size_t contradictions{0};
  std::size_t newly_known{0};  ///< unknown -> free or occupied
  std::size_t compared{0};     ///< cells compared (changed tiles only when the geometry is equal)
  bool comparable{true};       ///< false: resolutions differ or the grids are not aligned
  std::size_t flips() const { return occupied_to_free + free_to_occupied; }
};

/// Compare `after` with `before` (both in the same frame, e.g. two snapshots of one robot's map);
/// `margin` [cells] >= 0 is the distance (Chebyshev) within which a wall explains a flip. Grids
/// of the same resolution whose origins differ by whole cells are compared on their overlap; with
/// equal geometry only the tiles whose TileStamp differs are read.
MapDiff compareMaps(const map2d::Map2D& before, const map2d::Map2D& after, int margin = 2);

/// \brief Parameters of the monitor (pipeline.relocalisation_*).
struct LocalisationMonitorParams {
  bool enabled{true};
  /// Contradictions (MapDiff::contradictions) in one update that declare the robot mislocalised
  /// [cells].
  std::size_t contradictions{64};
  double wall_margin{0.1};    ///< [m] a wall this close explains a flip (drift moves walls)
  double rollback{2.0};       ///< [s] the held map is at least this much older than the conflict
  double recover_time{10.0};  ///< [s] agreeing updates needed to take the robot back

  void validate() const;  ///< std::invalid_argument naming the field
};

/// \brief Per-robot verdict on map consistency, and the map the merger may hold for each robot.
class LocalisationMonitor {
 public:
  /// What one update did for a robot.
  enum class Event { None, Mislocalised, Recovered };

  explicit LocalisationMonitor(LocalisationMonitorParams params = {}, std::size_t robots = 0);

  /// A snapshot of robot i's map at `stamp` [s] (null: none yet). Returns what changed; call
  /// mergeable(i) for the map the merger may hold.
  Event update(std::size_t i, const std::shared_ptr<const map2d::Map2D>& map, double stamp);

  /// The map the merger may hold for robot i: the latest snapshot while the robot is consistent,
  /// the held pre-conflict snapshot while it is mislocalised (null before the first map).
  std::shared_ptr<const map2d::Map2D> mergeable(std::size_t i) const;
  bool mislocalised(std::size_t i) const;
  /// Stamp [s] of the snapshot that declared robot i mislocalised (< 0 if it never was).
  double conflictStamp(std::size_t i) const;
  /// Robot i's last update against the previous snapshot (against the held map while it is
  /// mislocalised).
  const MapDiff& lastDiff(std::size_t i) const;
  /// Most contradictions of an update of robot i that did not declare it mislocalised [cells].
  std::size_t maxQuietContradictions(std::size_t i) const;
  std::size_t robotCount() const { return robots_.size(); }
  const LocalisationMonitorParams& params() const { return params_; }

 private:
  struct Stamped {
    std::shared_ptr<const map2d::Map2D> map;
    double stamp{-1.};
  };
  struct Robot {
    std::deque<Stamped> history;  ///< consistent snapshots, oldest first, spanning >= rollback
    bool seen{false};             ///< a snapshot arrived
    std::uint64_t identity{0}, revision{0};  ///< of the latest snapshot seen
    bool mislocalised{false};
    Stamped held;                ///< while mislocalised: the map the merger holds
    double agree_since{-1.};     ///< [s] first of the current run of agreeing updates, < 0 none
    double conflict_stamp{-1.};  ///< [s]
    MapDiff last;
    std::size_t max_quiet{0};  ///< [cells]
  };
  Robot& robot(std::size_t i);
  MapDiff diff(const map2d::Map2D& before, const map2d::Map2D& after) const;

  LocalisationMonitorParams params_;
  std::vector<Robot> robots_;
};

}  // namespace tmrrt::assigner
