// A strategy plugin of another package: explore_lite's choice on every robot (GreedyStrategy of
// tmrrt_assigner) under its own name, loaded by the Assigner nodelet as external_strategy/nearest.
#include <pluginlib/class_list_macros.hpp>

#include "tmrrt/assigner/greedy_strategy.h"

namespace external_strategy {

class NearestStrategy : public tmrrt::assigner::GreedyStrategy {
 public:
  std::string name() const override { return "external_strategy/nearest"; }
};

}  // namespace external_strategy

PLUGINLIB_EXPORT_CLASS(external_strategy::NearestStrategy, tmrrt::assigner::AssignmentStrategy)
