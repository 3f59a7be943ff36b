#include "tmrrt/sim/sim_interface.h"

#include "tmrrt/sim/simulation.h"

namespace tmrrt::sim {

double SimRobotInterface::now() const {
  return sim_.time();
}
std::size_t SimRobotInterface::robotCount() const {
  return sim_.robotCount();
}
std::string SimRobotInterface::robotName(std::size_t i) const {
  (void)sim_.robot(i);
  return "robot_" + std::to_string(i + 1);
}
std::optional<assigner::Pose2D> SimRobotInterface::initialPose(std::size_t i) const {
  return sim_.robot(i).start;
}
assigner::MapSnapshot SimRobotInterface::map(std::size_t i) const {
  const auto& r = sim_.robot(i);
  return {r.publisher.map(), r.publisher.stamp()};
}
std::optional<assigner::PoseStamped2D> SimRobotInterface::pose(std::size_t i) const {
  const auto& r = sim_.robot(i);
  if (r.faults.pose_muted) return assigner::PoseStamped2D{r.reported_pose, r.reported_pose_stamp};
  return assigner::PoseStamped2D{r.believed(), sim_.time()};
}
assigner::StatusStamped SimRobotInterface::goalStatus(std::size_t i) const {
  const auto& r = sim_.robot(i);
  return {r.reported_status, r.reported_stamp};
}
bool SimRobotInterface::sendGoal(std::size_t i, const assigner::Pose2D& goal) {
  if (sim_.robot(i).faults.navigator_down) return false;
  sim_.sendGoal(i, goal);
  return true;
}
void SimRobotInterface::cancelGoal(std::size_t i) {
  if (sim_.robot(i).faults.navigator_down) return;
  sim_.cancelGoal(i);
}
bool SimRobotInterface::navigatorAvailable(std::size_t i) const {
  return !sim_.robot(i).faults.navigator_down;
}

}  // namespace tmrrt::sim
