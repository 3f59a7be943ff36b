#include "tmrrt/plugins/sim/merged_map.h"

#include <nav_msgs/OccupancyGrid.h>

#include "tmrrt/plugins/conversions.h"

namespace tmrrt::plugins::sim {

MergedMapPublisher::MergedMapPublisher(ros::NodeHandle& nh, const MergedMapParams& params,
                                       const tmrrt::sim::Simulation& sim,
                                       const std::vector<std::string>& names)
    : params_(params) {
  for (const auto& t : params_.topics)
    pubs_.push_back(nh.advertise<nav_msgs::OccupancyGrid>(t, 1, true));
  octomap_merge::MergeParams merge;
  merge.resolution = sim.config().mapping.resolution;
  merge.cleanup.enabled = false;  // the raw merge, as map_merge publishes it
  merger_ = std::make_unique<octomap_merge::MapMerger>(merge);
  fed_.assign(sim.robotCount(), nullptr);
  std::vector<geometry_msgs::TransformStamped> tfs;
  const ros::Time t(std::max(sim.time(), 1e-3));
  for (std::size_t i = 0; i < sim.robotCount() && i < names.size(); ++i) {
    const auto& s = sim.robot(i).start;
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = t;
    tf.header.frame_id = params_.frame;
    tf.child_frame_id = names[i] + "/map";
    const geometry_msgs::Pose p = toMsg(s);
    tf.transform.translation.x = p.position.x;
    tf.transform.translation.y = p.position.y;
    tf.transform.rotation = p.orientation;
    tfs.push_back(tf);
  }
  static_tf_.sendTransform(tfs);
}

void MergedMapPublisher::update(tmrrt::sim::Simulation& sim) {
  if (sim.time() < next_ - 1e-9) return;
  next_ = sim.time() + 1. / params_.rate;
  auto& iface = sim.interface();
  bool changed = false;
  for (std::size_t i = 0; i < sim.robotCount(); ++i) {
    const auto snap = iface.map(i);
    if (!snap.map || snap.map.get() == fed_[i]) continue;
    const auto& s = sim.robot(i).start;
    merger_->setRobot(i, snap.map, octomap_merge::Pose2D{s.x, s.y, s.yaw});
    fed_[i] = snap.map.get();
    changed = true;
  }
  if (!changed) return;
  const auto& result = merger_->merge(sim.time());
  if (!result.map || result.map->empty()) return;
  const auto msg = toMsg(*result.map, params_.frame, ros::Time(sim.time()));
  for (auto& p : pubs_) p.publish(msg);
}

}  // namespace tmrrt::plugins::sim
