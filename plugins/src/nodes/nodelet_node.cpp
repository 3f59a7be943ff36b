// A tmrrt nodelet as a standalone node: loads TMRRT_NODELET_TYPE (a compile definition, e.g.
// "tmrrt_exploration/Assigner") through nodelet::Loader under the node's own name, so parameters,
// topics and services are exactly those of the nodelet in a manager. Exits 1 when the nodelet
// cannot be loaded or refuses its configuration (nodelet_status.h).
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>

#include "tmrrt/plugins/nodelet_status.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, TMRRT_NODE_NAME);
  nodelet::Loader loader(false);  // no load/unload services: this process runs one nodelet
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  if (!loader.load(ros::this_node::getName(), TMRRT_NODELET_TYPE, remappings, args)) {
    ROS_FATAL("could not load nodelet %s", TMRRT_NODELET_TYPE);
    return 1;
  }
  if (const auto error = tmrrt::plugins::fatalError()) {
    ROS_FATAL("%s", error->c_str());
    ros::shutdown();
    return 1;
  }
  ros::spin();
  return 0;
}
