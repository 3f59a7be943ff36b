#include "tmrrt/plugins/strategy_loader.h"

#include <pluginlib/class_loader.hpp>

#include "tmrrt/plugins/param_reader.h"

namespace tmrrt::plugins {

StrategyLoader::StrategyLoader()
    : loader_(std::make_unique<pluginlib::ClassLoader<assigner::AssignmentStrategy>>(
          "tmrrt_exploration", "tmrrt::assigner::AssignmentStrategy")) {}

StrategyLoader::~StrategyLoader() = default;

std::string StrategyLoader::lookupName(const std::string& strategy) {
  return strategy.find('/') == std::string::npos ? "tmrrt_exploration/" + strategy : strategy;
}

std::vector<std::string> StrategyLoader::declared() const {
  return loader_->getDeclaredClasses();
}

std::unique_ptr<assigner::AssignmentStrategy> StrategyLoader::create(const std::string& strategy,
                                                                     const std::string& param) {
  const std::string name = lookupName(strategy);
  try {
    // Unmanaged: ownership passes to the pipeline; the loader (this object) outlives it.
    return std::unique_ptr<assigner::AssignmentStrategy>(loader_->createUnmanagedInstance(name));
  } catch (const pluginlib::PluginlibException& e) {
    std::string known;
    for (const auto& d : declared()) known += (known.empty() ? "" : ", ") + d;
    throw ParamError(param, "'" + strategy + "' cannot be loaded as a strategy plugin (" +
                                e.what() + "); declared: " + known);
  }
}

}  // namespace tmrrt::plugins
