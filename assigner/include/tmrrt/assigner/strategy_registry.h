// Strategies by name, for the tmrrt_explore tool (the pluginlib wrappers export the same classes).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// The registered names: "tmrrt", "rrt", "greedy", "utility".
const std::vector<std::string>& strategyNames();

/// A default-constructed (not yet configured) strategy. Throws ParamError (key "strategy") for an
/// unknown name, listing the known ones.
std::unique_ptr<AssignmentStrategy> makeStrategy(const std::string& name);

/// makeStrategy(params.strategy) then configure(params).
std::unique_ptr<AssignmentStrategy> makeStrategy(const ExplorationParams& params);

}  // namespace tmrrt::assigner
