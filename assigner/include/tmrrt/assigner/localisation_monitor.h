// Notices a robot whose map updates no longer agree with what it mapped before (a kidnap, a SLAM
// that lost track), from nothing but what a RobotInterface gives - the robot's successive map
// snapshots and its position, both in its own frame - and decides which of its maps the merger may
// hold. The measures are in map_consistency.h; doc/assigner.md ("Localisation failures") gives the
// figures the rule and its defaults come from.
//
// Rule (pipeline.relocalisation_*), for each new snapshot of a robot in good standing, against the
// newest snapshot of it at least `window` [s] older (a wall a log-odds mapper turns over in several
// scans is seen whole, not split over two updates):
//  - fewer than `contradictions` contradictions (flips with no wall within `wall_margin`): fine;
//  - else, when a rigid motion of at most `max_yaw` [rad] about the robot and `max_shift` [m]
//    explains at least `min_explained` of the flips, the robot's old map drifted (a SLAM would
//    correct it; the simulator's noise does this): fine - but when fewer than `min_near` of the
//    flips are next to a wall without any motion (drift turns walls about the robot, so some move
//    by a cell only; a wrong pose moves them all far), the motion must explain
//    `min_explained_far`;
//  - else the robot is mislocalised. The merger then holds its newest snapshot at least
//    `rollback` [s] older than the conflicting one (what it mapped before the conflict: the
//    contradictions of a kidnap add up over the scans after it), so the merged map keeps the
//    robot's data from before and gains nothing it mapped after.
// A mislocalised robot is taken back when its current map passes the same test against the held
// map on every update for `recover_time` [s] (e.g. its SLAM relocalised and rebuilt its map).
// Quiet updates alone are not enough: a robot standing still at a wrong pose stops contradicting
// its own corrupted map, which stays wrong.
//
// Snapshots must not change after they were handed out (the simulator's publisher copies a held
// snapshot, the ROS interface builds one per message); a snapshot seen again with a new revision
// cannot be compared with its past and restarts the robot's history from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/map_consistency.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Parameters of the monitor (pipeline.relocalisation_*).
struct LocalisationMonitorParams {
  bool enabled{true};
  double window{3.0};              ///< [s] age of the snapshot a new one is compared with
  std::size_t contradictions{50};  ///< [cells] fewer contradictions than this are fine
  double wall_margin{0.1};         ///< [m] a wall this close explains a flip
  double max_yaw{0.3};             ///< [rad] the pose corrections drift may need ...
  double max_shift{0.4};           ///< [m] ... (rotation about the robot, then shift)
  double min_explained{0.5};       ///< share of the flips a correction must explain, [0, 1]
  /// ... but when fewer than min_near of the flips are next to a wall without any correction (no
  /// wall moved by a cell only, unlike drift), it must explain min_explained_far; both in [0, 1].
  double min_near{0.1};
  double min_explained_far{0.7};
  double rollback{3.0};       ///< [s] the held map is at least this much older than the conflict
  double recover_time{10.0};  ///< [s] agreeing updates needed to take the robot back

  void validate() const;  ///< std::invalid_argument naming the field
};

/// \brief What the monitor found for one snapshot.
struct ConsistencyCheck {
  MapDiff diff;           ///< against the reference (without the cell lists)
  bool aligned{false};    ///< the alignment ran (enough contradictions)
  Alignment alignment;    ///< its best motion
  bool consistent{true};  ///< the verdict
};

/// \brief Per-robot verdict on map consistency, and the map the merger may hold for each robot.
class LocalisationMonitor {
 public:
  /// What one update did for a robot.
  enum class Event { None, Mislocalised, Recovered };

  explicit LocalisationMonitor(LocalisationMonitorParams params = {}, std::size_t robots = 0);

  /// A snapshot of robot i's map at `stamp` [s] (null: none yet), with the robot's position in its
  /// map frame [m] (the pivot of the alignment; without it, the centre of the flipped cells).
  /// Returns what changed; mergeable(i) is the map the merger may hold.
  Event update(std::size_t i, const std::shared_ptr<const map2d::Map2D>& map, double stamp,
               const std::optional<Eigen::Vector2d>& position = std::nullopt);

  /// The map the merger may hold for robot i: the latest snapshot while the robot is consistent,
  /// the held pre-conflict snapshot while it is mislocalised (null before the first map).
  std::shared_ptr<const map2d::Map2D> mergeable(std::size_t i) const;
  bool mislocalised(std::size_t i) const;
  /// Stamp [s] of the snapshot that last declared robot i mislocalised (< 0 if none ever did).
  double conflictStamp(std::size_t i) const;
  /// The check of robot i's last new snapshot (against its reference, or the held map while it is
  /// mislocalised); a default check when there was nothing to compare with.
  const ConsistencyCheck& lastCheck(std::size_t i) const;
  /// Most contradictions of a snapshot of robot i found consistent [cells] ...
  std::size_t maxQuietContradictions(std::size_t i) const;
  /// ... and the smallest explained share among those that needed the alignment (1 if none).
  double minQuietExplained(std::size_t i) const;
  std::size_t robotCount() const { return robots_.size(); }
  const LocalisationMonitorParams& params() const { return params_; }

 private:
  struct Stamped {
    std::shared_ptr<const map2d::Map2D> map;
    double stamp{-1.};
  };
  struct Robot {
    std::deque<Stamped> history;             ///< consistent snapshots, oldest first
    bool seen{false};                        ///< a snapshot arrived
    std::uint64_t identity{0}, revision{0};  ///< of the latest snapshot seen
    bool mislocalised{false};
    Stamped held;                ///< while mislocalised: the map the merger holds
    double agree_since{-1.};     ///< [s] first of the current run of agreeing updates, < 0 none
    double conflict_stamp{-1.};  ///< [s]
    ConsistencyCheck last;
    std::size_t max_quiet{0};  ///< [cells]
    double min_explained{1.};
  };
  Robot& robot(std::size_t i);
  ConsistencyCheck check(const map2d::Map2D& before, const map2d::Map2D& after,
                         const std::optional<Eigen::Vector2d>& position) const;

  LocalisationMonitorParams params_;
  std::vector<Robot> robots_;
};

}  // namespace tmrrt::assigner
