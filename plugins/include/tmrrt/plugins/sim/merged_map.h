// The global map a multi-robot SLAM stack would publish: the robots' maps merged at their known
// start poses (octomap_merge::MapMerger), on one or more topics, with the global frame in tf.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::plugins::sim {

/// \brief What publish_merged_map asks for.
struct MergedMapParams {
  std::vector<std::string> topics{"/map"};  ///< e.g. /map, /map_merge/map (rrt_exploration's)
  std::string frame{"map"};                 ///< the global frame: the world's
  double rate{1.};                          ///< [Hz, simulated time]
};

/// \brief Publishes the merged map (nav_msgs/OccupancyGrid, latched, frame `frame`) and the static
/// transforms frame -> <robot>/map (each robot's start pose in the world), as map_merge with
/// known initial poses and the static transforms of rrt_exploration's launch files provide.
class MergedMapPublisher {
 public:
  /// `names[i]` is robot i's name; the static transforms are sent here.
  MergedMapPublisher(ros::NodeHandle& nh, const MergedMapParams& params,
                     const tmrrt::sim::Simulation& sim, const std::vector<std::string>& names);

  /// Merge and publish when 1 / rate [s] passed since the last merge.
  void update(tmrrt::sim::Simulation& sim);

 private:
  MergedMapParams params_;
  std::vector<ros::Publisher> pubs_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::unique_ptr<octomap_merge::MapMerger> merger_;
  std::vector<const map2d::Map2D*> fed_;
  double next_{0.};  ///< [s] simulated time of the next merge
};

}  // namespace tmrrt::plugins::sim
