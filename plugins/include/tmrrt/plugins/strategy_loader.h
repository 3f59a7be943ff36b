// Assignment strategies as pluginlib plugins of tmrrt::assigner::AssignmentStrategy
// (plugins/strategy_plugins.xml): "tmrrt", "rrt", "greedy", "utility" are short for
// "tmrrt_exploration/<name>"; a strategy of another package is loaded by its full lookup name
// ("other_pkg/my_strategy") once that package exports it for tmrrt_exploration.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tmrrt/assigner/strategy.h"

namespace pluginlib {
template <class T>
class ClassLoader;
}

namespace tmrrt::plugins {

/// \brief Owns the pluginlib class loader; it must outlive every strategy it created.
class StrategyLoader {
 public:
  StrategyLoader();
  ~StrategyLoader();
  StrategyLoader(const StrategyLoader&) = delete;
  StrategyLoader& operator=(const StrategyLoader&) = delete;

  /// "tmrrt" -> "tmrrt_exploration/tmrrt"; names with a '/' are kept.
  static std::string lookupName(const std::string& strategy);
  /// The declared lookup names (every package exporting strategies).
  std::vector<std::string> declared() const;
  /// A new, not yet configured strategy. Throws plugins::ParamError naming `param` (the ROS name
  /// of the strategy parameter) with the declared names when the plugin cannot be loaded.
  std::unique_ptr<assigner::AssignmentStrategy> create(const std::string& strategy,
                                                       const std::string& param = "strategy");

 private:
  std::unique_ptr<pluginlib::ClassLoader<assigner::AssignmentStrategy>> loader_;
};

}  // namespace tmrrt::plugins
