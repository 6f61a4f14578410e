#!/usr/bin/python3
"""Scripted drive: follows the waypoints of ~route (YAML `waypoints: [[x, y], ...]`, world frame)
using base_pose_ground_truth, publishes cmd_vel, and publishes std_msgs/Bool true on ~done
(latched) when the last waypoint is reached (then exits if ~exit_when_done).

Control runs in the ground-truth callback, so it keeps pace with the simulator at any speed
factor: turn in place towards the waypoint when the heading error is large, otherwise drive with a
proportional heading correction, slowing down near the waypoint.
"""
import math
import sys

import rospy
import yaml
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool


def load_route(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    if not isinstance(doc, dict) or "waypoints" not in doc:
        raise ValueError("%s: waypoints: missing" % path)
    route = []
    for i, wp in enumerate(doc["waypoints"]):
        if not isinstance(wp, (list, tuple)) or len(wp) < 2:
            raise ValueError("%s: waypoints[%d]: expected [x, y], got %r" % (path, i, wp))
        x, y = float(wp[0]), float(wp[1])
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError("%s: waypoints[%d]: not finite: %r" % (path, i, wp))
        route.append((x, y))
    if not route:
        raise ValueError("%s: waypoints: empty" % path)
    return route


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


class WaypointDriver:
    def __init__(self):
        self.route = load_route(rospy.get_param("~route"))
        self.exit_when_done = rospy.get_param("~exit_when_done", False)
        self.max_linear = rospy.get_param("~max_linear_velocity", 0.3)     # [m/s]
        self.max_angular = rospy.get_param("~max_angular_velocity", 1.0)   # [rad/s]
        self.tolerance = rospy.get_param("~goal_tolerance", 0.1)           # [m]
        self.turn_in_place = rospy.get_param("~turn_in_place_angle", 0.6)  # [rad]
        self.heading_gain = rospy.get_param("~heading_gain", 2.0)          # [1/s]
        self.index = 0
        self.finished = False
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        self.done_pub = rospy.Publisher("~done", Bool, queue_size=1, latch=True)
        self.done_pub.publish(Bool(data=False))
        self.sub = rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_pose, queue_size=1)
        rospy.loginfo("waypoint_driver: %d waypoints, first (%.2f, %.2f)", len(self.route), *self.route[0])

    def on_pose(self, msg):
        if self.finished:
            return
        p = msg.pose.pose
        x, y, yaw = p.position.x, p.position.y, yaw_of(p.orientation)
        gx, gy = self.route[self.index]
        dist = math.hypot(gx - x, gy - y)
        while dist < self.tolerance:
            self.index += 1
            if self.index == len(self.route):
                self.finish()
                return
            rospy.loginfo("waypoint_driver: waypoint %d/%d", self.index, len(self.route))
            gx, gy = self.route[self.index]
            dist = math.hypot(gx - x, gy - y)
        err = wrap(math.atan2(gy - y, gx - x) - yaw)
        cmd = Twist()
        cmd.angular.z = max(-self.max_angular, min(self.max_angular, self.heading_gain * err))
        if abs(err) < self.turn_in_place:
            # Slow down within 0.5 m of the waypoint and when the heading is off.
            cmd.linear.x = self.max_linear * min(1.0, dist / 0.5 + 0.2) * math.cos(err)
        self.cmd_pub.publish(cmd)

    def finish(self):
        self.finished = True
        self.cmd_pub.publish(Twist())
        self.done_pub.publish(Bool(data=True))
        rospy.loginfo("waypoint_driver: route done")
        if self.exit_when_done:
            rospy.signal_shutdown("route done")


def main():
    rospy.init_node("waypoint_driver")
    try:
        WaypointDriver()
    except (OSError, ValueError, yaml.YAMLError, KeyError) as e:
        rospy.logfatal("waypoint_driver: %s", e)
        sys.exit(1)
    rospy.spin()


if __name__ == "__main__":
    main()
