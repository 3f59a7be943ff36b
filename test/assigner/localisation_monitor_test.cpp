// LocalisationMonitor on hand-made maps: which updates declare a robot mislocalised, which snapshot
// the merger may hold after a conflict, and when a robot is taken back.
#include "tmrrt/assigner/localisation_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

using test::copyMap;
using test::roomMap;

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
    auto next = copyMap(*current_);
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

/// The monitor's parameters; window 0: each snapshot is compared with the previous one.
LocalisationMonitorParams params(std::size_t contradictions = 50, double rollback = 2.0,
                                 double recover = 10.0, double window = 0.0) {
  LocalisationMonitorParams p;
  p.contradictions = contradictions;
  p.rollback = rollback;
  p.recover_time = recover;
  p.window = window;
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
  EXPECT_EQ(monitor.lastCheck(0).diff.contradictions, kKidnap);
  EXPECT_TRUE(monitor.lastCheck(0).aligned);
  EXPECT_LT(monitor.lastCheck(0).alignment.fraction(), 0.5);
  EXPECT_FALSE(monitor.lastCheck(0).consistent);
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
  auto rebuilt = copyMap(*held);
  EXPECT_EQ(monitor.update(0, robot.at(19, 10.), 19.), Event::None);  // still corrupted
  for (int t = 20; t <= 30; ++t) {
    rebuilt = copyMap(*rebuilt);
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
  EXPECT_EQ(monitor.update(0, copyMap(*held), 20.), Event::None);
  EXPECT_EQ(monitor.update(0, robot.at(10, 10.), 23.), Event::None);  // wrong again
  EXPECT_EQ(monitor.update(0, copyMap(*held), 24.), Event::None);
  EXPECT_EQ(monitor.update(0, copyMap(*held), 28.), Event::None);  // 4 s only
  EXPECT_EQ(monitor.update(0, copyMap(*held), 29.), Event::Recovered);
}

TEST(LocalisationMonitor, AWallReobservedUnderDriftIsNoConflict) {
  LocalisationMonitor monitor(params(10), 1);
  const auto before = roomMap();
  EXPECT_EQ(monitor.update(0, before, 0.), Event::None);
  // The top wall's middle seen again turned by 0.15 rad about the robot at (5, 3) m.
  auto after = copyMap(*before);
  const Eigen::Vector2d robot(5., 3.);
  fillRect(*after, 3.0, 5.0, 7.0, 5.05, Cell::Free);
  for (double x = 3.0; x < 7.0; x += 0.01) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, 5.025) - robot;
    const double c = std::cos(0.15), s = std::sin(0.15);
    if (const auto q = after->worldToCell(robot.x() + c * d.x() - s * d.y(),
                                          robot.y() + s * d.x() + c * d.y()))
      after->set(*q, Cell::Occupied);
  }
  EXPECT_EQ(monitor.update(0, after, 1., robot), Event::None);
  const ConsistencyCheck& c = monitor.lastCheck(0);
  EXPECT_GE(c.diff.contradictions, 10u);
  EXPECT_TRUE(c.aligned);
  EXPECT_GE(c.alignment.fraction(), 0.5);
  EXPECT_TRUE(c.consistent);
  EXPECT_FALSE(monitor.mislocalised(0));
  EXPECT_DOUBLE_EQ(monitor.minQuietExplained(0), c.alignment.fraction());
  // No correction allowed: the same update is a conflict.
  LocalisationMonitorParams strict = params(10);
  strict.max_yaw = 0.;
  strict.max_shift = 0.;
  LocalisationMonitor rigid(strict, 1);
  rigid.update(0, before, 0.);
  EXPECT_EQ(rigid.update(0, after, 1., robot), Event::Mislocalised);
}

TEST(LocalisationMonitor, FlipsAllFarFromWallsNeedTheStricterShare) {
  // Any correction is enough (min_explained 0) - unless no flip is next to a wall without one,
  // as for walls written at a wrong pose: then it must explain everything (min_explained_far 1).
  LocalisationMonitorParams p = params(50);
  p.min_explained = 0.;
  p.min_explained_far = 1.;
  LocalisationMonitor monitor(p, 1);
  Mapping robot;
  for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
  EXPECT_EQ(monitor.update(0, robot.at(10, 10.), 10.), Event::Mislocalised);
  EXPECT_LT(monitor.lastCheck(0).alignment.identityFraction(), 0.1);
  p.min_near = 0.;  // the stricter share never applies
  LocalisationMonitor lenient(p, 1);
  Mapping again;
  for (int t = 0; t < 10; ++t) lenient.update(0, again.at(t), t);
  EXPECT_EQ(lenient.update(0, again.at(10, 10.), 10.), Event::None);
}

TEST(LocalisationMonitor, TheWindowSeesAFlipSplitOverTwoUpdates) {
  // A log-odds mapper turns a known cell over through unknown: free -> unknown in one update,
  // unknown -> occupied in the next. Neither update flips a cell; the two together do.
  auto split = [](LocalisationMonitor& monitor) {
    Mapping robot;
    for (int t = 0; t < 10; ++t) monitor.update(0, robot.at(t), t);
    auto half = copyMap(*robot.at(10));
    fillRect(*half, 1.5, 2.5, 3.0, 2.55, Cell::Unknown);
    fillRect(*half, 1.2, 4.0, 2.1, 4.05, Cell::Unknown);
    fillRect(*half, 0.95, 2.0, 1.0, 3.0, Cell::Unknown);
    EXPECT_EQ(monitor.update(0, half, 10.), Event::None);
    return monitor.update(0, robot.at(11, 11.), 11.);
  };
  LocalisationMonitor previous(params(50, 2., 10., 0.), 1);
  EXPECT_EQ(split(previous), Event::None);
  EXPECT_EQ(previous.lastCheck(0).diff.flips(), 0u);
  LocalisationMonitor window(params(50, 2., 10., 2.), 1);
  EXPECT_EQ(split(window), Event::Mislocalised);
  EXPECT_EQ(window.lastCheck(0).diff.contradictions, kKidnap);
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
  auto map = roomMap();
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
  EXPECT_THROW(LocalisationMonitor(params(64, 2., 10., -1.)), std::invalid_argument);
  LocalisationMonitorParams p;
  p.wall_margin = -0.1;
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
  p = {};
  p.min_explained = 1.1;
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
  p = {};
  p.min_near = -0.1;
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
  p = {};
  p.min_explained_far = std::nan("");
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
  p = {};
  p.max_yaw = std::numeric_limits<double>::infinity();
  EXPECT_THROW(LocalisationMonitor{p}, std::invalid_argument);
}

}  // namespace
}  // namespace tmrrt::assigner
