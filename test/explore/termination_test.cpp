// When the system may declare itself done, end to end: not before every frontier a robot can reach
// has been explored, and surely once only unreachable ones are left.
#include <string>

#include <gtest/gtest.h>

#include "map_a_spec.h"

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

}  // namespace
}  // namespace tmrrt::explore
