#!/usr/bin/env bash
# Client side of the ros_netns_exploration test (run by netns_test.sh in namespace B): starts the
# exploration pipeline (sim_exploration.launch sim:=false) against the simulator node running in
# namespace A, and succeeds once the simulator's own metrics - published in A - report goals that
# the pipeline in B sent (>= 2) and that the robots drove (>= 1 m in total). (TM-RRT re-assigns
# robots near their goals, so "goals reached" can take long on a loaded machine.)
set -uo pipefail
log="${TMRRT_NETNS_TMP:-/tmp}/pipeline.log"
roslaunch tmrrt_exploration sim_exploration.launch sim:=false robots:=2 map:=map_a >"$log" 2>&1 &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null; wait $launch_pid 2>/dev/null' EXIT
for _ in $(seq 1 60); do
  succeeded="$(timeout 10 python3 -c '
import json, rospy
from std_msgs.msg import String
rospy.init_node("netns_check", anonymous=True, disable_signals=True)
m = rospy.wait_for_message("/tmrrt_sim/metrics", String, timeout=5)
d = json.loads(m.data)
# goals the pipeline in B sent that the simulator in A accepted, and the robots drove them
print(1 if d.get("goals_sent", 0) >= 2 and d.get("total_distance", 0.0) >= 1.0 else 0)' 2>/dev/null | tail -n 1)"
  if [ "$succeeded" = 1 ]; then
    echo "[netns_client] the simulator in the other namespace received goals and its robots drove them"
    exit 0
  fi
  sleep 1
done
echo "[netns_client] no goals reached; pipeline log:"
tail -n 30 "$log"
exit 1
