#include "tmrrt/plugins/sim/plan_services.h"

#include <cmath>

#include "tmrrt/plugins/conversions.h"

namespace tmrrt::plugins::sim {

PlanServices::PlanServices(ros::NodeHandle& nh, tmrrt::sim::Simulation& sim,
                           const FrameResolver& frames)
    : nh_(nh), sim_(sim), frames_(frames) {}

void PlanServices::add(std::size_t robot, const std::string& name) {
  if (names_.size() <= robot) names_.resize(robot + 1);
  names_[robot] = name;
  for (const std::string& service :
       {"/" + name + "/move_base_node/NavfnROS/make_plan", "/" + name + "/move_base/make_plan"}) {
    servers_.push_back(
        nh_.advertiseService<nav_msgs::GetPlan::Request, nav_msgs::GetPlan::Response>(
            service, [this, robot, service](nav_msgs::GetPlan::Request& req,
                                            nav_msgs::GetPlan::Response& res) {
              return onPlan(robot, service, req, res);
            }));
  }
}

bool PlanServices::onPlan(std::size_t robot, const std::string& service,
                          nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  ++requests_;
  const std::string frame = names_[robot] + "/map";
  const ros::Time now(sim_.time());
  res.plan.header.frame_id = frame;
  res.plan.header.stamp = now;
  std::string error;
  std::optional<assigner::Pose2D> start;
  if (bareFrame(req.start.header.frame_id).empty()) {
    if (const auto p = sim_.interface().pose(robot))
      start = p->pose;
    else
      error = service + ": no pose of " + names_[robot] + " yet";
  } else {
    start = frames_.toFrame(req.start, frame, service + " start", error);
  }
  const auto goal = start ? frames_.toFrame(req.goal, frame, service + " goal", error)
                          : std::optional<assigner::Pose2D>();
  if (!start || !goal) {
    ROS_WARN_THROTTLE(5., "%s", error.c_str());
    return true;  // an empty plan, as navfn answers a request it cannot plan
  }
  if (!std::isfinite(req.tolerance) || req.tolerance < 0.f) {
    ROS_WARN_THROTTLE(5., "%s: tolerance %g must be finite and >= 0 [m]; planning with 0",
                      service.c_str(), static_cast<double>(req.tolerance));
    req.tolerance = 0.f;
  }
  const auto q = sim_.planPath(robot, {start->x, start->y}, {goal->x, goal->y},
                               static_cast<double>(req.tolerance));
  for (std::size_t k = 0; k < q.path.size(); ++k) {
    geometry_msgs::PoseStamped p;
    p.header = res.plan.header;
    double yaw = goal->yaw;
    if (k + 1 < q.path.size()) {
      const Eigen::Vector2d d = q.path[k + 1] - q.path[k];
      yaw = d.squaredNorm() > 0. ? std::atan2(d.y(), d.x()) : start->yaw;
    }
    p.pose = toMsg(assigner::Pose2D{q.path[k].x(), q.path[k].y(), yaw});
    res.plan.poses.push_back(p);
  }
  return true;
}

}  // namespace tmrrt::plugins::sim
