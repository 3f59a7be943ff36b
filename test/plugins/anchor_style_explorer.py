#!/usr/bin/env python3
"""A small frontier explorer written to the interfaces rrt_exploration and the TM-RRT code use.

It talks to the robots only as those stacks do: tf from the global frame to <robot>/base_link,
the move_base action <robot>/move_base with goals in the global frame, move_base's plan service
<robot>/move_base_node/NavfnROS/make_plan (waited for before anything else), the costmap
<robot>/move_base_node/global_costmap/costmap (costmap_2d's values) and the merged global map on
~map_topic. It never reads the simulator's own topics.

Frontiers are the known-free cells next to unknown ones of the global map, grouped in ~cluster
[m] squares; a group's goal is its cell nearest to the group's mean among those no robot's
costmap marks above ~costmap_threshold (rrt_exploration's filter drops centroids there), and the
group is dropped without such a cell or when its information gain (unknown area within
~info_radius [m], m^2) is below ~min_gain. An idle robot takes the group of highest
revenue info_multiplier * gain * (hysteresis_gain within hysteresis_radius) - path length
(make_plan); groups with no plan, and goals that were aborted or timed out, are blacklisted
within ~invalid_radius [m] for ~invalid_lifetime [s]. With no group left for ~done_after [s] it
publishes True on ~done_topic.
"""
import math

import actionlib
import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid
from nav_msgs.srv import GetPlan
from std_msgs.msg import Bool

BUSY = (GoalStatus.PENDING, GoalStatus.ACTIVE)


class Robot:
    """One robot as the anchors' `robot` class sees it."""

    def __init__(self, name, global_frame, tf_buffer, costmap_topic):
        self.name = name
        self.global_frame = global_frame
        self.tf = tf_buffer
        self.costmap = None
        self.goal = None
        self.goal_time = None
        rospy.loginfo("%s: waiting for make_plan", name)
        service = "/" + name + "/move_base_node/NavfnROS/make_plan"
        rospy.wait_for_service(service)
        self.make_plan = rospy.ServiceProxy(service, GetPlan)
        self.client = actionlib.SimpleActionClient("/" + name + "/move_base", MoveBaseAction)
        self.client.wait_for_server()
        rospy.Subscriber("/" + name + costmap_topic, OccupancyGrid, self.on_costmap, queue_size=1)

    def on_costmap(self, msg):
        self.costmap = msg

    def position(self):
        t = self.tf.lookup_transform(self.global_frame, self.name + "/base_link", rospy.Time(0))
        return np.array([t.transform.translation.x, t.transform.translation.y])

    def pose(self, point):
        p = PoseStamped()
        p.header.frame_id = self.global_frame
        p.header.stamp = rospy.Time.now()
        p.pose.position.x, p.pose.position.y = float(point[0]), float(point[1])
        p.pose.orientation.w = 1.0
        return p

    def plan_length(self, start, end):
        """Path length [m] by make_plan (start and goal in the global frame); inf without a plan."""
        plan = self.make_plan(start=self.pose(start), goal=self.pose(end), tolerance=0.0).plan.poses
        if len(plan) < 2:
            return math.inf
        xy = np.array([[p.pose.position.x, p.pose.position.y] for p in plan])
        return float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1)))

    def costmap_values(self, xs, ys):
        """The robot's costmap at global-frame points [m] (-1 while it has none; 100 outside)."""
        g = self.costmap
        if g is None:
            return np.full(len(xs), -1)
        t = self.tf.lookup_transform(g.header.frame_id, self.global_frame, rospy.Time(0))
        q = t.transform.rotation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        c, s = math.cos(yaw), math.sin(yaw)
        x = t.transform.translation.x + c * xs - s * ys
        y = t.transform.translation.y + s * xs + c * ys
        cx = np.floor((x - g.info.origin.position.x) / g.info.resolution).astype(int)
        cy = np.floor((y - g.info.origin.position.y) / g.info.resolution).astype(int)
        inside = (cx >= 0) & (cy >= 0) & (cx < g.info.width) & (cy < g.info.height)
        data = np.array(g.data, dtype=np.int16)
        out = np.full(len(xs), 100)
        out[inside] = data[cy[inside] * g.info.width + cx[inside]]
        return out

    def send(self, point):
        goal = MoveBaseGoal()
        goal.target_pose = self.pose(point)
        self.client.send_goal(goal)
        self.goal = np.array(point)
        self.goal_time = rospy.Time.now()

    def state(self):
        return self.client.get_state() if self.goal is not None else GoalStatus.LOST


class Explorer:
    def __init__(self):
        p = rospy.get_param
        self.global_frame = p("~global_frame", "map").lstrip("/")
        self.info_radius = p("~info_radius", 1.0)
        self.info_multiplier = p("~info_multiplier", 3.0)
        self.hysteresis_radius = p("~hysteresis_radius", 3.0)
        self.hysteresis_gain = p("~hysteresis_gain", 2.0)
        self.cluster = p("~cluster", 0.5)
        self.min_gain = p("~min_gain", 0.02)
        self.costmap_threshold = p("~costmap_threshold", 70)
        self.invalid_radius = p("~invalid_radius", 0.3)
        self.invalid_lifetime = p("~invalid_lifetime", 30.0)
        self.goal_timeout = p("~goal_timeout", 40.0)
        self.done_after = p("~done_after", 45.0)
        self.rate = p("~rate", 2.0)
        self.map = None
        self.invalid = []
        rospy.Subscriber(p("~map_topic", "/map_merge/map"), OccupancyGrid, self.on_map,
                         queue_size=1)
        self.done_pub = rospy.Publisher(p("~done_topic", "exploration_done"), Bool, queue_size=1,
                                        latch=True)
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        prefix = p("~namespace", "robot_").lstrip("/")
        names = [prefix + str(i + 1) for i in range(p("~n_robots", 3))]
        costmap_topic = p("~costmap_topic", "/move_base_node/global_costmap/costmap")
        self.robots = [Robot(n, self.global_frame, self.tf, costmap_topic) for n in names]
        for r in self.robots:
            while not rospy.is_shutdown():
                try:
                    r.position()
                    break
                except tf2_ros.TransformException:
                    rospy.sleep(0.2)
        rospy.loginfo("exploring with %s", ", ".join(names))

    def on_map(self, msg):
        self.map = msg

    def frontiers(self):
        """Group centres (global frame [m]) and their information gains [m^2]."""
        g = self.map
        res = g.info.resolution
        d = np.array(g.data, dtype=np.int16).reshape(g.info.height, g.info.width)
        unknown = d < 0
        free = (d >= 0) & (d < 50)
        near_unknown = np.zeros_like(unknown)
        near_unknown[1:, :] |= unknown[:-1, :]
        near_unknown[:-1, :] |= unknown[1:, :]
        near_unknown[:, 1:] |= unknown[:, :-1]
        near_unknown[:, :-1] |= unknown[:, 1:]
        ys, xs = np.nonzero(free & near_unknown)
        if len(xs) == 0:
            return []
        px = g.info.origin.position.x + (xs + 0.5) * res
        py = g.info.origin.position.y + (ys + 0.5) * res
        keys = (np.floor(px / self.cluster).astype(int) * 100003 +
                np.floor(py / self.cluster).astype(int))
        # Frontier cells some robot's costmap marks costly (next to walls) are no goals, as
        # rrt_exploration's filter drops its centroids there.
        costly = np.zeros(len(xs), dtype=bool)
        for rb in self.robots:
            costly |= rb.costmap_values(px, py) > self.costmap_threshold
        r = int(math.ceil(self.info_radius / res))
        out = []
        for k in np.unique(keys):
            sel = np.nonzero((keys == k) & ~costly)[0]
            if len(sel) == 0:
                continue
            mx, my = px[sel].mean(), py[sel].mean()
            # The group's usable frontier cell nearest to its mean: a point on known free space.
            j = sel[np.argmin((px[sel] - mx) ** 2 + (py[sel] - my) ** 2)]
            c = np.array([px[j], py[j]])
            cx, cy = xs[j], ys[j]
            win = unknown[max(0, cy - r):cy + r + 1, max(0, cx - r):cx + r + 1]
            gy, gx = np.mgrid[max(0, cy - r):cy + r + 1, max(0, cx - r):cx + r + 1]
            inside = (gx - cx) ** 2 + (gy - cy) ** 2 <= r * r
            gain = float(np.count_nonzero(win & inside[:win.shape[0], :win.shape[1]])) * res * res
            out.append((c, gain))
        return out

    def forget(self, point):
        self.invalid.append((np.array(point), rospy.Time.now()))

    def valid(self, c, gain):
        if gain < self.min_gain:
            return False
        return not any(np.linalg.norm(c - q) < self.invalid_radius for q, _ in self.invalid)

    def step(self):
        now = rospy.Time.now()
        # Plans fail while another robot stands in the way: a blacklisted spot is retried later.
        self.invalid = [(q, t) for q, t in self.invalid
                        if (now - t).to_sec() < self.invalid_lifetime]
        for r in self.robots:
            s = r.state()
            if s in BUSY and (now - r.goal_time).to_sec() > self.goal_timeout:
                r.client.cancel_goal()
                self.forget(r.goal)
                r.goal = None
            elif s in (GoalStatus.ABORTED, GoalStatus.REJECTED) and r.goal is not None:
                self.forget(r.goal)
                r.goal = None
        candidates = [(c, g) for c, g in self.frontiers() if self.valid(c, g)]
        if not candidates:
            return False
        taken = [r.goal for r in self.robots if r.goal is not None and r.state() in BUSY]
        for r in self.robots:
            if r.state() in BUSY:
                continue
            pos = r.position()
            best, best_rev = None, -math.inf
            for c, gain in candidates:
                if any(np.linalg.norm(c - t) < self.hysteresis_radius / 2 for t in taken):
                    gain *= 0.25  # another robot is headed there
                if np.linalg.norm(c - pos) <= self.hysteresis_radius:
                    gain *= self.hysteresis_gain
                length = r.plan_length(pos, c)
                if math.isinf(length):
                    self.forget(c)
                    continue
                rev = self.info_multiplier * gain - length
                if rev > best_rev:
                    best, best_rev = c, rev
            if best is not None:
                r.send(best)
                taken.append(best)
                rospy.loginfo("%s -> (%.2f, %.2f)", r.name, best[0], best[1])
        return True

    def run(self):
        rate = rospy.Rate(self.rate)
        while self.map is None and not rospy.is_shutdown():
            rate.sleep()
        idle_since = None
        while not rospy.is_shutdown():
            try:
                active = self.step()
            except (tf2_ros.TransformException, rospy.ServiceException) as e:
                rospy.logwarn_throttle(5.0, str(e))
                active = True
            busy = any(r.state() in BUSY for r in self.robots)
            if active or busy:
                idle_since = None
            elif idle_since is None:
                idle_since = rospy.Time.now()
            elif (rospy.Time.now() - idle_since).to_sec() >= self.done_after:
                rospy.loginfo("no frontier left: done")
                self.done_pub.publish(Bool(data=True))
                idle_since = rospy.Time.now()
            rate.sleep()


if __name__ == "__main__":
    rospy.init_node("anchor_style_explorer")
    try:
        Explorer().run()
    except rospy.ROSInterruptException:
        pass
