// move_base's plan services for the simulated robots: nav_msgs/GetPlan at
// <robot>/move_base_node/NavfnROS/make_plan (navfn's, which rrt_exploration and the TM-RRT code
// wait for) and <robot>/move_base/make_plan (move_base's own), planned by the robot's simulated
// navigator on its costmap.
#pragma once

#include <string>
#include <vector>

#include <nav_msgs/GetPlan.h>
#include <ros/ros.h>

#include "tmrrt/plugins/sim/frame_resolver.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::plugins::sim {

/// \brief The plan services of every robot given to add(). Callbacks run in the thread that spins
/// the global queue (the simulation's own), so the simulation is never stepped meanwhile.
///
/// A request's start and goal may be in any frame tf can transform into the robot's map frame; an
/// empty start frame means the robot's current pose (move_base's rule). The plan is in the robot's
/// map frame (as navfn answers): the start, the planning-cell centres, then the goal, each pose
/// facing along the path and the last one the goal's orientation. `tolerance` [m] is honoured: an
/// unreachable goal is replaced by the reachable cell nearest to it within that distance. No plan
/// (or a frame tf cannot transform, logged) gives an empty plan, as navfn answers.
class PlanServices {
 public:
  PlanServices(ros::NodeHandle& nh, tmrrt::sim::Simulation& sim, const FrameResolver& frames);

  /// Advertise robot `robot`'s two services under /<name>.
  void add(std::size_t robot, const std::string& name);
  /// Requests answered so far (every service of every robot).
  std::size_t requests() const { return requests_; }

 private:
  bool onPlan(std::size_t robot, const std::string& service, nav_msgs::GetPlan::Request& req,
              nav_msgs::GetPlan::Response& res);

  ros::NodeHandle nh_;
  tmrrt::sim::Simulation& sim_;
  const FrameResolver& frames_;
  std::vector<std::string> names_;  ///< per robot index ("" = no services)
  std::vector<ros::ServiceServer> servers_;
  std::size_t requests_{0};
};

}  // namespace tmrrt::plugins::sim
