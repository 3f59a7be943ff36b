// The simulator seen through tmrrt::assigner::RobotInterface.
#pragma once

#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::sim {

class Simulation;

/// \brief RobotInterface over a Simulation: maps, poses and goals in each robot's map frame (origin
/// = its start pose), initial poses = the start poses in the world, simulated clock.
class SimRobotInterface : public assigner::RobotInterface {
 public:
  explicit SimRobotInterface(Simulation& sim) : sim_(sim) {}
  double now() const override;
  std::size_t robotCount() const override;
  std::string robotName(std::size_t i) const override;
  std::optional<assigner::Pose2D> initialPose(std::size_t i) const override;
  assigner::MapSnapshot map(std::size_t i) const override;
  std::optional<assigner::PoseStamped2D> pose(std::size_t i) const override;
  assigner::StatusStamped goalStatus(std::size_t i) const override;
  bool sendGoal(std::size_t i, const assigner::Pose2D& goal) override;
  void cancelGoal(std::size_t i) override;
  bool navigatorAvailable(std::size_t i) const override;

 private:
  Simulation& sim_;
};

}  // namespace tmrrt::sim
