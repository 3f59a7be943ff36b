// The coordinated strategy explores map_a to the end and ends by itself.
#include <gtest/gtest.h>

#include "map_a_spec.h"

namespace tmrrt::explore {
namespace {

TEST(Coordinated, ExploresMapAAndEndsByItself) {
  EpisodeSpec spec = mapASpec(1);
  spec.config.exploration.strategy = "coordinated";
  const EpisodeResult r = runEpisode(spec);
  EXPECT_TRUE(r.completed) << "coverage " << r.metrics.coverage << ", done at " << r.done_s;
  EXPECT_GE(r.done_s, 0.) << "it did not end by itself";
  EXPECT_FALSE(r.endedEarly());
  EXPECT_FALSE(r.stuck);
}

}  // namespace
}  // namespace tmrrt::explore
