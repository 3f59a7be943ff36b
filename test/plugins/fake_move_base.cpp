// A stand-in for move_base in tests: a move_base_msgs/MoveBase action server that accepts every
// goal, reports ACTIVE with feedback, and after `~delay` [s] succeeds, aborts, or keeps going until
// cancelled (`~result`: succeed | abort | hang). A cancel or a new goal preempts the current one.
//
//   rosrun tmrrt_exploration tmrrt_fake_move_base __ns:=robot_1 _delay:=0.5 _result:=succeed
// serves /robot_1/move_base (`~action` changes the name, relative to the node's namespace).
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>

namespace {

using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_move_base");
  ros::NodeHandle nh, pnh("~");
  const std::string action = pnh.param<std::string>("action", "move_base");
  const double delay = pnh.param("delay", 0.5);             // [s]
  const double rate_hz = pnh.param("feedback_rate", 10.0);  // [Hz]
  const std::string result = pnh.param<std::string>("result", "succeed");
  if (result != "succeed" && result != "abort" && result != "hang") {
    ROS_FATAL("parameter %s/result must be succeed, abort or hang (got '%s')",
              pnh.getNamespace().c_str(), result.c_str());
    return 2;
  }
  if (!(delay >= 0.) || !(rate_hz > 0.)) {
    ROS_FATAL("parameters %s/delay must be >= 0 [s] and feedback_rate > 0 [Hz]",
              pnh.getNamespace().c_str());
    return 2;
  }

  Server* server_ptr = nullptr;
  Server server(
      nh, action,
      [&](const move_base_msgs::MoveBaseGoalConstPtr& goal) {
        Server& s = *server_ptr;
        const auto& p = goal->target_pose;
        ROS_INFO("goal (%.3f, %.3f) in '%s'", p.pose.position.x, p.pose.position.y,
                 p.header.frame_id.c_str());
        const ros::Time start = ros::Time::now();
        ros::Rate rate(rate_hz);
        while (ros::ok()) {
          if (s.isPreemptRequested()) {
            ROS_INFO("goal preempted");
            s.setPreempted();
            return;
          }
          if (result != "hang" && (ros::Time::now() - start).toSec() >= delay) break;
          move_base_msgs::MoveBaseFeedback fb;
          fb.base_position = p;  // teleporting robot
          s.publishFeedback(fb);
          rate.sleep();
        }
        if (!ros::ok()) return;
        if (result == "succeed")
          s.setSucceeded();
        else
          s.setAborted(move_base_msgs::MoveBaseResult(), "fake_move_base: configured to abort");
      },
      false);
  server_ptr = &server;
  server.start();
  ROS_INFO("fake move_base on %s: %s after %.2f s", ros::names::resolve(action).c_str(),
           result.c_str(), delay);
  ros::spin();
  return 0;
}
