// The assignment strategies of tmrrt::assigner exported as pluginlib plugins of
// tmrrt::assigner::AssignmentStrategy (declared in plugins/strategy_plugins.xml).
#include <pluginlib/class_list_macros.hpp>

#include "tmrrt/assigner/coordinated_strategy.h"
#include "tmrrt/assigner/greedy_strategy.h"
#include "tmrrt/assigner/rrt_strategy.h"
#include "tmrrt/assigner/strategy.h"
#include "tmrrt/assigner/tmrrt_strategy.h"
#include "tmrrt/assigner/utility_strategy.h"

PLUGINLIB_EXPORT_CLASS(tmrrt::assigner::TmrrtStrategy, tmrrt::assigner::AssignmentStrategy)
PLUGINLIB_EXPORT_CLASS(tmrrt::assigner::RrtStrategy, tmrrt::assigner::AssignmentStrategy)
PLUGINLIB_EXPORT_CLASS(tmrrt::assigner::GreedyStrategy, tmrrt::assigner::AssignmentStrategy)
PLUGINLIB_EXPORT_CLASS(tmrrt::assigner::UtilityStrategy, tmrrt::assigner::AssignmentStrategy)
PLUGINLIB_EXPORT_CLASS(tmrrt::assigner::CoordinatedStrategy, tmrrt::assigner::AssignmentStrategy)
