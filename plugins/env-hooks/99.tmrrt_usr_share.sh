# Debian installs the ROS packages (nodelet, tf2_ros, ...) to /usr/share without a catkin workspace
# marker, so the generated ROS_PACKAGE_PATH misses them and rospack/roslaunch cannot find nodelet.
case ":${ROS_PACKAGE_PATH}:" in
  *:/usr/share:*) ;;
  *) export ROS_PACKAGE_PATH="${ROS_PACKAGE_PATH:+${ROS_PACKAGE_PATH}:}/usr/share" ;;
esac
