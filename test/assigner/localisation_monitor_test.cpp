// LocalisationMonitor and compareMaps on hand-made maps: what counts as a contradiction, which
// snapshot the merger may hold after a conflict, and when a robot is taken back.
#include "tmrrt/assigner/localisation_monitor.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_util.h"

namespace tmrrt::assigner {
namespace {

using map2d::Cell;
using test::fillRect;
using test::makeMap;
using Event = LocalisationMonitor::Event;

constexpr double kRes = 0.05;  // [m/cell]

/// A 10 x 6 m map: a room [1, 9] x [1, 5] m mapped free, walls 1 cell thick around it, the rest
/// unknown.
std::shared_ptr<map2d::Map2D> room() {
  auto m = makeMap(200, 120, kRes, Cell::Unknown);
  fillRect(*m, 0.95, 0.95, 9.05, 5.05, Cell::Occupied);
  fillRect(*m, 1.0, 1.0, 9.0, 5.0, Cell::Free);
  return m;
}

std::shared_ptr<map2d::Map2D> copy(const map2d::Map2D& m) {
  return std::make_shared<map2d::Map2D>(m);
}

TEST(CompareMaps, AWallMovedByACellFlipsCellsButContradictsNothing) {
  const auto before = room();
  auto after = copy(*before);
  // Drift: the top wall (row y = 5.0 m) is seen one cell lower.
  fillRect(*after, 1.0, 4.95, 9.0, 5.0, Cell::Occupied);
  fillRect(*after, 1.0, 5.0, 9.0, 5.05, Cell::Free);
  const MapDiff d = compareMaps(*before, *after, 2);
  EXPECT_EQ(d.free_to_occupied, 160u);
  EXPECT_EQ(d.occupied_to_free, 160u);
  EXPECT_EQ(d.flips(), 320u);
  EXPECT_EQ(d.contradictions, 0u);
  EXPECT_TRUE(d.comparable);
}

TEST(CompareMaps, AWallInOpenFloorAndAnErasedWallContradict) {
  const auto before = room();
  auto after = copy(*before);
  fillRect(*after, 3.0, 3.0, 5.0, 3.05, Cell::Occupied);  // 40 cells, 2 m from every wall
  fillRect(*after, 0.95, 2.0, 1.0, 3.0, Cell::Free);      // 20 cells of the left wall erased
  const MapDiff d = compareMaps(*before, *after, 2);
  EXPECT_EQ(d.free_to_occupied, 40u);
  EXPECT_EQ(d.occupied_to_free, 20u);
  // The 2 cells at either end of the erased piece are within 2 cells of the wall that stays.
  EXPECT_EQ(d.contradictions, 40u + 16u);
  EXPECT_EQ(compareMaps(*before, *after, 0).contradictions, 60u);  // every flip
  EXPECT_EQ(compareMaps(*before, *after, 100).contradictions, 0u);
  EXPECT_THROW(compareMaps(*before, *after, -1), std::invalid_argument);
}

TEST(CompareMaps, NewlyMappedCellsAreNoConflict) {
  const auto before = room();
  auto after = copy(*before);
  fillRect(*after, 9.05, 1.0, 9.5, 5.0, Cell::Free);  // beyond the right wall, was unknown
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_EQ(d.newly_known, 9u * 80u);
  EXPECT_EQ(d.flips(), 0u);
  EXPECT_EQ(d.contradictions, 0u);
}

TEST(CompareMaps, ReadsOnlyTheTilesWrittenSinceTheMapsParted) {
  const auto before = room();
  auto after = copy(*before);
  after->set(100, 60, Cell::Occupied);  // one cell, in tile (1, 0)
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_EQ(d.compared,
            static_cast<std::size_t>(map2d::Map2D::kTileSize * map2d::Map2D::kTileSize));
  EXPECT_EQ(d.free_to_occupied, 1u);
  EXPECT_EQ(d.contradictions, 1u);
  EXPECT_EQ(compareMaps(*before, *copy(*before)).compared, 0u);
}

TEST(CompareMaps, GridsOfDifferentExtentAreComparedOnTheirOverlap) {
  const auto before = room();
  // The same room in a grid that starts 1 m further right and is larger (a SLAM map that grew).
  map2d::GridInfo info = before->info();
  info.origin_x = 1.0;
  info.width = 300;
  auto after = std::make_shared<map2d::Map2D>(info, Cell::Unknown);
  fillRect(*after, 0.95, 0.95, 9.05, 5.05, Cell::Occupied);
  fillRect(*after, 1.0, 1.0, 9.0, 5.0, Cell::Free);
  fillRect(*after, 3.0, 3.0, 5.0, 3.05, Cell::Occupied);
  const MapDiff d = compareMaps(*before, *after);
  EXPECT_TRUE(d.comparable);
  EXPECT_EQ(d.compared, 180u * 120u);  // the overlap: x in [1, 10) m
  EXPECT_EQ(d.contradictions, 40u);
  EXPECT_EQ(d.newly_known, 0u);

  info.origin_x = 1.0 + 0.5 * kRes;  // half a cell: not aligned
  EXPECT_FALSE(compareMaps(*before, map2d::Map2D(info)).comparable);
  map2d::GridInfo coarse = before->info();
  coarse.resolution = 0.1;
  EXPECT_FALSE(compareMaps(*before, map2d::Map2D(coarse)).comparable);
}

/// The room as mapped up to x = 1 + 0.25 t [m] (a robot driving right at 0.25 m/s).
void mapUpTo(map2d::Map2D& m, double t) {
  const double x = 1.0 + 0.25 * t;
  fillRect(m, 0.95, 0.95, std::min(9.05, x), 5.05, Cell::Occupied);
  fillRect(m, 1.0, 1.0, std::min(9.0, x), 5.0, Cell::Free);
}

/// A robot that maps the room (one snapshot per call) and, from `kidnap` [s] on, writes walls
/// into the floor it mapped by 8 s and erases a piece of wall (what scans taken at a wrong pose
/// do): 30 + 18 + 16 contradictions.
class Mapping {
 public:
  std::shared_ptr<const map2d::Map2D> at(double t, double kidnap = 1e9) {
    auto next = copy(*current_);
    mapUpTo(*next, t);
    if (t >= kidnap) {
      fillRect(*next, 1.5, 2.5, 3.0, 2.55, Cell::Occupied);  // 30 cells of wall in open floor
      fillRect(*next, 1.2, 4.0, 2.1, 4.05, Cell::Occupied);  // 18 more
      fillRect(*next, 0.95, 2.0, 1.0, 3.0, Cell::Free);      // 20 wall cells erased (16 far)
    }
    current_ = next;
    return current_;
  }

 private:
  std::shared_ptr<map2d::Map2D> current_ = makeMap(200, 120, kRes, Cell::Unknown);
};

constexpr std::size_t kKidnap = 64;  // contradictions of Mapping's kidnap

LocalisationMonitorParams params(std::size_t contradictions = 50, double rollback = 2.0,
                                 double recover = 10.0) {
  LocalisationMonitorParams p;
  p.contradictions = contradictions;
  p.rollback = rollback;
  p.recover_time = recover;
  return p;
}

TEST(LocalisationMonitor, OrdinaryMappingIsNeverAConflict) {
  LocalisationMonitor monitor(params(1), 1);  // even the smallest threshold
  Mapping robot;
  for (int t = 0; t <= 40; ++t) {
    const auto map = robot.at(t);
    EXPECT_EQ(monitor.update(0, map, t), Event::None) << "t = " << t;
    EXPECT_EQ(monitor.mergeable(0), map);
  }
  EXPECT_FALSE(monitor.mislocalised(0));
  EXPECT_EQ(monitor.maxQuietContradictions(0), 0u);
  EXPECT_LT(monitor.conflictStamp(0), 0.);
}

TEST(LocalisationMonitor, AConflictHoldsTheMapFromRollbackBeforeIt) {
  LocalisationMonitor monitor(params(50, 2.0), 1);
  Mapping robot;
  std::shared_ptr<const map2d::Map2D> maps[20];
  for (int t = 0; t < 10; ++t) {
    maps[t] = robot.at(t);
    ASSERT_EQ(monitor.update(0, maps[t], t), Event::None);
  }
  maps[10] = robot.at(10, 10.);
  EXPECT_EQ(monitor.update(0, maps[10], 10.), Event::Mislocalised);
  EXPECT_EQ(monitor.lastDiff(0).contradictions, kKidnap);
  EXPECT_TRUE(monitor.mislocalised(0));
  EXPECT_DOUBLE_EQ(monitor.conflictStamp(0), 10.);
  EXPECT_EQ(monitor.mergeable(0), maps[8]);  // the newest at least 2 s older than the conflict
  // The corrupted map keeps coming (and stops changing): the held map stays.
  for (int t = 11; t < 40; ++t) {
    EXPECT_EQ(monitor.update(0, robot.at(10, 10.), t), Event::None);
    EXPECT_EQ(monitor.mergeable(0), maps[8]);
  }
  EXPECT_TRUE(monitor.mislocalised(0));
}

TEST(LocalisationMonitor, RollbackZeroHoldsTheLastMapBeforeTheConflict) {
  LocalisationMonitor monitor(params(50, 0.0), 1);
  Mapping robot;
  std::shared_ptr<const map2d::Map2D> last;
  for (int t = 0; t < 10; ++t) monitor.update(0, last = robot.at(t), t);
  EXPECT_EQ(monitor.update(0, robot.at(10, 10.), 10.), Event::Mislocalised);
  EXPECT_EQ(monitor.mergeable(0), last);
}

TEST(LocalisationMonitor, FewerContradictionsThanTheThresholdPass) {
  LocalisationMonitor monitor(params(kKidnap + 1), 1);
  Mapping robot;
  for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
  EXPECT_EQ(monitor.update(0, robot.at(10, 10.), 10.), Event::None);
  EXPECT_EQ(monitor.maxQuietContradictions(0), kKidnap);
  LocalisationMonitor exact(params(kKidnap), 1);  // >= the threshold declares it
  Mapping again;
  for (int t = 0; t < 10; ++t) exact.update(0, again.at(t), t);
  EXPECT_EQ(exact.update(0, again.at(10, 10.), 10.), Event::Mislocalised);
}

TEST(LocalisationMonitor, TakenBackOnlyAfterAgreeingForTheRecoverTime) {
  LocalisationMonitor monitor(params(50, 2.0, 5.0), 1);
  Mapping robot;
  for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
  ASSERT_EQ(monitor.update(0, robot.at(10, 10.), 10.), Event::Mislocalised);
  const auto held = monitor.mergeable(0);
  // The robot relocalises at 20 s and rebuilds its map: the held map and what it maps since.
  auto rebuilt = copy(*held);
  EXPECT_EQ(monitor.update(0, robot.at(19, 10.), 19.), Event::None);  // still corrupted
  for (int t = 20; t <= 30; ++t) {
    rebuilt = copy(*rebuilt);
    mapUpTo(*rebuilt, t);
    const Event e = monitor.update(0, rebuilt, t);
    if (t < 25) {
      EXPECT_EQ(e, Event::None) << "t = " << t;
      EXPECT_EQ(monitor.mergeable(0), held);
    } else if (t == 25) {
      EXPECT_EQ(e, Event::Recovered);  // agreeing since 20 s, for 5 s
    }
    if (t >= 25) {
      EXPECT_FALSE(monitor.mislocalised(0));
      EXPECT_EQ(monitor.mergeable(0), rebuilt);
    }
  }
}

TEST(LocalisationMonitor, AContradictingUpdateRestartsTheRecoverTime) {
  LocalisationMonitor monitor(params(50, 2.0, 5.0), 1);
  Mapping robot;
  for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
  ASSERT_EQ(monitor.update(0, robot.at(10, 10.), 10.), Event::Mislocalised);
  const auto held = monitor.mergeable(0);
  EXPECT_EQ(monitor.update(0, copy(*held), 20.), Event::None);
  EXPECT_EQ(monitor.update(0, robot.at(10, 10.), 23.), Event::None);  // wrong again
  EXPECT_EQ(monitor.update(0, copy(*held), 24.), Event::None);
  EXPECT_EQ(monitor.update(0, copy(*held), 28.), Event::None);  // 4 s only
  EXPECT_EQ(monitor.update(0, copy(*held), 29.), Event::Recovered);
}

TEST(LocalisationMonitor, DisabledNeverDeclaresAConflict) {
  LocalisationMonitorParams p = params(1);
  p.enabled = false;
  LocalisationMonitor monitor(p, 1);
  Mapping robot;
  for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
  const auto corrupted = robot.at(10, 10.);
  EXPECT_EQ(monitor.update(0, corrupted, 10.), Event::None);
  EXPECT_EQ(monitor.mergeable(0), corrupted);
}

TEST(LocalisationMonitor, ASnapshotChangedInPlaceRestartsTheHistory) {
  LocalisationMonitor monitor(params(1), 1);
  auto map = room();
  EXPECT_EQ(monitor.update(0, map, 0.), Event::None);
  fillRect(*map, 3.0, 3.0, 5.0, 3.05, Cell::Occupied);  // in place: the past is gone
  EXPECT_EQ(monitor.update(0, map, 1.), Event::None);
  EXPECT_EQ(monitor.update(0, map, 2.), Event::None);  // same revision: nothing new
  EXPECT_EQ(monitor.mergeable(0), map);
  EXPECT_EQ(monitor.update(0, nullptr, 3.), Event::None);
  EXPECT_EQ(monitor.mergeable(0), map);
  EXPECT_EQ(monitor.mergeable(5), nullptr);  // a robot never seen
}

TEST(LocalisationMonitor, BadParametersAreRefused) {
  EXPECT_THROW(LocalisationMonitor(params(0)), std::invalid_argument);
  EXPECT_THROW(LocalisationMonitor(params(64, -1.)), std::invalid_argument);
  EXPECT_THROW(LocalisationMonitor(params(64, 2., std::nan(""))), std::invalid_argument);
  LocalisationMonitorParams p;
  p.wall_margin = -0.1;
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::assigner
