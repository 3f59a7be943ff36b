// The kidnap fault end to end on map_a (simulator + pipeline, fault-tolerant rules): the pipeline
// notices it from robot 2's map alone, frees and cancels its goal, keeps robot 2's map from before
// the kidnap in the merge and none of what it mapped at its wrong pose, and the others finish. No
// false detection without faults, nor with the simulator's localisation noise.
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"
#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/explore/fault_schedule.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::explore {
namespace {

using map2d::Cell;

/// Cells of the merged map (world frame) that contradict the world: occupied with no wall of
/// the world within 2 cells, or free inside the world's walls (a wall cell whose 8 neighbours
/// are walls too).
std::size_t wrongCells(const map2d::Map2D& merged, const sim::World& world) {
  const map2d::Map2D& truth = world.truth();
  std::size_t wrong = 0;
  for (int y = 0; y < merged.height(); ++y)
    for (int x = 0; x < merged.width(); ++x) {
      const Cell m = merged.cellUnchecked(x, y);
      if (m == Cell::Unknown) continue;
      const Eigen::Vector2d p = merged.cellToWorld(x, y);
      const map2d::CellIndex t = truth.worldToCellUnchecked(p.x(), p.y());
      int walls = 0, near = 0;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const bool wall = truth.get(t.x + dx, t.y + dy) == Cell::Occupied;
          near += wall;
          if (std::abs(dx) <= 1 && std::abs(dy) <= 1) walls += wall;
        }
      wrong += (m == Cell::Occupied && near == 0) || (m == Cell::Free && walls == 9);
    }
  return wrong;
}

/// One episode of mapASpec(seed, faults) with the pipeline in view.
struct KidnapRun {
  double lost{-1.};             ///< [s] robot 2 first declared lost
  double held_stamp{-1.};       ///< [s] stamp of the robot 2 map the merger held then
  bool goal_after{true};        ///< robot 2 had a goal in the pipeline right after
  double distance_at{0.};       ///< [m] robot 2's distance when it was declared lost ...
  double distance_end{0.};      ///< ... and at the end
  std::size_t wrong_before{0};  ///< wrongCells just before the fault [cells] ...
  std::size_t wrong_end{0};     ///< ... and at the end
  std::size_t lost_count{0}, recovered{0}, mislocalisations{0};
  double coverage{0.};
  double done{-1.};
};

KidnapRun run(std::uint64_t seed, const std::string& faults, double fault_time, bool check = true,
              bool noise = false) {
  EpisodeSpec spec = mapASpec(seed, faults);
  spec.config.pipeline.relocalisation_check = check;
  spec.sim.localisation_noise.enabled = noise;
  sim::Scenario scenario =
      sim::makeScenario(spec.map, spec.maps_dir, spec.robots, spec.starts, spec.sim);
  sim::Simulation sim(scenario.world, scenario.config, spec.seed);
  std::vector<std::string> log;
  parseFaultSchedule(spec.faults, sim.robotCount()).install(sim, log);
  assigner::ExplorationSystem system(sim.interface(), spec.config,
                                     static_cast<std::uint32_t>(spec.seed * 2654435761u));
  std::map<std::uint64_t, double> stamps;  // robot 2's snapshots (identity) and when they came
  KidnapRun r;
  const double period = 1. / spec.config.exploration.cycle_rate;
  double next = 0.;
  bool before_taken = false;
  while (!sim.capReached() && !system.done()) {
    if (sim.time() + 1e-9 >= next) {
      next += period;
      const assigner::MapSnapshot snap = sim.interface().map(1);
      if (snap.map) stamps.emplace(snap.map->identity(), snap.stamp);
      if (!before_taken && sim.time() >= fault_time - 0.5) {
        before_taken = true;
        r.wrong_before = wrongCells(system.mergedMap(), sim.world());
      }
      system.cycle();
      if (r.lost < 0. && system.robots()[1].lost) {
        r.lost = sim.time();
        const auto held = system.localisationMonitor().mergeable(1);
        r.held_stamp = held && stamps.count(held->identity()) ? stamps[held->identity()] : -1.;
        r.goal_after = system.currentGoal(1).has_value();
        r.distance_at = sim.robot(1).distance;
      }
    }
    sim.step();
  }
  r.distance_end = sim.robot(1).distance;
  r.wrong_end = wrongCells(system.mergedMap(), sim.world());
  r.lost_count = system.counters().robots_lost;
  r.recovered = system.counters().robots_recovered;
  r.mislocalisations = system.counters().mislocalisations;
  r.coverage = sim.metrics().coverage;
  r.done = system.doneTime();
  return r;
}

// Seed 1, kidnap at 40 s: noticed at the first merge after robot 2's first map of the kidnap
// (published at 1 Hz: 41 s).
TEST(Kidnap, NoticedGoalFreedMapBeforeKeptAndTheOthersFinish) {
  const KidnapRun r = run(1, "kidnap:2@40", 40.);
  ASSERT_GE(r.lost, 40.) << "the kidnap was not noticed";
  EXPECT_LE(r.lost, 40. + 3.);  // the stated time: within 3 s (doc/assigner.md)
  EXPECT_EQ(r.mislocalisations, 1u);
  EXPECT_EQ(r.lost_count, 1u);
  EXPECT_EQ(r.recovered, 0u);  // the simulator never relocalises it
  EXPECT_FALSE(r.goal_after);
  // The merger holds a map of robot 2 from before the kidnap, at most rollback + 1 s older.
  EXPECT_LE(r.held_stamp, 40.);
  EXPECT_GE(r.held_stamp, 40. - 3. - 1.);
  // Its goal was cancelled: it stopped (it may coast for a step).
  EXPECT_LT(r.distance_end - r.distance_at, 0.1);
  // The merged map gained no wrong cell from robot 2's wrong pose.
  EXPECT_LE(r.wrong_end, r.wrong_before + 5);
  EXPECT_GT(r.done, 0.);
  EXPECT_GE(r.coverage, 0.97);
}

// The same episode without the check: robot 2's map at its wrong pose goes into the merge.
TEST(Kidnap, WithoutTheCheckTheMergedMapGetsWrongCells) {
  const KidnapRun off = run(1, "kidnap:2@40", 40., false);
  EXPECT_LT(off.lost, 0.);
  EXPECT_GT(off.wrong_end, off.wrong_before + 100);
}

TEST(Kidnap, NoFalseDetectionWithoutFaults) {
  const KidnapRun r = run(1, "", 40.);
  EXPECT_EQ(r.lost_count, 0u);
  EXPECT_LE(r.wrong_end, 5u);
  EXPECT_GT(r.done, 0.);
}

TEST(Kidnap, NoFalseDetectionWithLocalisationNoise) {
  for (std::uint64_t seed : {1, 2}) {
    const KidnapRun r = run(seed, "", 40., true, true);
    EXPECT_EQ(r.mislocalisations, 0u) << "seed " << seed;
    EXPECT_EQ(r.lost_count, 0u) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tmrrt::explore
