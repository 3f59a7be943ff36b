// When the system may declare itself done, end to end: not before every frontier a robot can reach
// has been explored, and surely once only unreachable ones are left.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/sim/layout_generator.h"

namespace tmrrt::explore {
namespace {

// The RRT detectors switched off: nothing is ever detected, yet the system does not declare itself
// done after its settle time (10 s), but explores map_a from the exhaustive frontier sweep alone.
TEST(Termination, NoFrontierDetectedIsNotDone) {
  EpisodeSpec spec = mapASpec(1);
  spec.config.pipeline.global_iterations_per_s = 0.;
  spec.config.pipeline.local_iterations_per_s = 0.;
  const EpisodeResult r = runEpisode(spec);
  EXPECT_TRUE(r.completed) << "coverage " << r.metrics.coverage << ", done at " << r.done_s;
  EXPECT_FALSE(r.endedEarly());
  EXPECT_FALSE(r.stuck);
  EXPECT_GT(r.done_s, r.metrics.t99);
}

// Every goal of every robot is aborted at once (the navigator's abort fault). rrt, which keeps no
// blacklist (as rrt_exploration), sends the same frontiers again after every abort and, without
// the livelock guard, runs to the time cap. The guard lists each spot after three aborts (for good
// here: pipeline.invalid_retries 0) and the system ends by itself, long before the cap.
TEST(Termination, GoalsAbortedInALoopAreGivenUpAndTheRunEnds) {
  EpisodeSpec spec = mapASpec(1, "abort:1@0-600,abort:2@0-600,abort:3@0-600");
  spec.config.exploration.strategy = "rrt";
  spec.config.pipeline.invalid_retries = 0;
  spec.sim.time_cap = 600.;
  const EpisodeResult r = runEpisode(spec);
  EXPECT_FALSE(r.stuck) << "aborted " << r.aborted << ", goals " << r.goals;
  EXPECT_GT(r.done_s, 0.);
  EXPECT_LT(r.done_s, 300.);
  EXPECT_GE(r.aborted, 3u);
  EpisodeSpec unguarded = spec;
  unguarded.config.pipeline.livelock_strikes = 0;
  const EpisodeResult u = runEpisode(unguarded);
  EXPECT_TRUE(u.stuck) << "without the guard rrt loops to the cap (done at " << u.done_s << ")";
  EXPECT_GT(u.aborted, r.aborted);
}

// A small office shaped like a tree (a spine corridor, side corridors, rooms at their dead ends;
// the layout generator's seed 3, 400 m^2). TM-RRT's published memory refuses for good every
// frontier once given to a robot: after the printed rule's interruptions only refused frontiers
// are left, and the run ends with branches never entered (52 % here). The default memory
// (tmrrt.memory fallback) lets an idle robot take a refused frontier and explores the whole tree.
TEST(Termination, TreeBranchesThePapersMemoryClosesAreExploredByDefault) {
  sim::LayoutSpec layout;
  layout.kind = sim::LayoutKind::Tree;
  layout.seed = 3;
  layout.area = 400.;
  const sim::Layout tree = sim::generateLayout(layout);
  const std::string dir = std::string(TMRRT_BINARY_DIR) + "/test_maps";
  std::filesystem::create_directories(dir);
  map2d::saveMap(tree.map, dir + "/tree_3");
  EpisodeSpec spec = mapASpec(1);
  spec.map = dir + "/tree_3.yaml";
  spec.sim.starts.assign(tree.close.begin(), tree.close.begin() + 3);
  spec.sim.time_cap = 1800.;
  const EpisodeResult full = runEpisode(spec, /*stop_at_99=*/true);
  EXPECT_TRUE(full.completed) << "coverage " << full.metrics.coverage << ", done at "
                              << full.done_s;
  EXPECT_FALSE(full.endedEarly());
  spec.config.exploration.tmrrt.memory = assigner::TmrrtMemory::Paper;
  spec.config.exploration.tmrrt.interruption = assigner::Interruption::Paper;
  const EpisodeResult paper = runEpisode(spec);
  EXPECT_TRUE(paper.endedEarly()) << "the paper's memory explored it all: "
                                  << paper.metrics.coverage;
  EXPECT_LT(paper.metrics.coverage, 0.9);
}

}  // namespace
}  // namespace tmrrt::explore
