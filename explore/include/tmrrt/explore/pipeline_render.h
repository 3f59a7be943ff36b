// A picture of what the exploration pipeline sees: the cleaned merged map with the filtered
// frontiers, the invalid list, the robots and their goals. For debugging strategies (why did a
// robot go there?) next to the simulator's picture of the episode.
#pragma once

#include <string>

#include "tmrrt/assigner/exploration_system.h"

namespace tmrrt::explore {

/// Write a PNG of `system`'s cleaned merged map (free white, occupied black, unknown grey, light
/// blue where the cleanup removed free cells of the merged map; north up) with the filtered
/// frontiers (red discs, radius growing with the information gain), the invalid frontiers (blue
/// crosses), each robot (green disc) and a line to its goal (orange). Throws std::runtime_error
/// when the file cannot be written or there is no merged map yet.
void renderPipelineState(const assigner::ExplorationSystem& system, const std::string& png_path);

}  // namespace tmrrt::explore
