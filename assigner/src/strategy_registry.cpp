#include "tmrrt/assigner/strategy_registry.h"

#include "tmrrt/assigner/coordinated_strategy.h"
#include "tmrrt/assigner/greedy_strategy.h"
#include "tmrrt/assigner/rrt_strategy.h"
#include "tmrrt/assigner/tmrrt_strategy.h"
#include "tmrrt/assigner/utility_strategy.h"

namespace tmrrt::assigner {

const std::vector<std::string>& strategyNames() {
  static const std::vector<std::string> names{"tmrrt", "rrt", "greedy", "utility", "coordinated"};
  return names;
}

std::unique_ptr<AssignmentStrategy> makeStrategy(const std::string& name) {
  if (name == "tmrrt") return std::make_unique<TmrrtStrategy>();
  if (name == "rrt") return std::make_unique<RrtStrategy>();
  if (name == "greedy") return std::make_unique<GreedyStrategy>();
  if (name == "utility") return std::make_unique<UtilityStrategy>();
  if (name == "coordinated") return std::make_unique<CoordinatedStrategy>();
  std::string known;
  for (const auto& n : strategyNames()) known += (known.empty() ? "" : " | ") + n;
  throw ParamError("strategy", "'" + name + "' is not one of " + known);
}

std::unique_ptr<AssignmentStrategy> makeStrategy(const ExplorationParams& params) {
  auto s = makeStrategy(params.strategy);
  s->configure(params);
  return s;
}

}  // namespace tmrrt::assigner
