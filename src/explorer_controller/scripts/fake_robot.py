#!/usr/bin/python3
"""Tiny fake robot for the controller's rostest: integrates cmd_vel as an exact unicycle and
publishes odom, tf odom->base_footprint and a 360-beam scan of one virtual wall (x = ~wall_x in
the odom frame; none when ~wall_x is not set). ~odom_mode (std_msgs/String) injects faults:
"pause" stops the odometry messages, "nan" makes them non-finite, "freeze" makes them and the tf
repeat the pose of that moment (fresh stamps, zero twist) while the robot moves on, "normal"
restores them.
Not a simulator: explorer_sim is that."""
import math

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String


class FakeRobot:
    def __init__(self):
        self.rate = rospy.get_param("~rate", 50.0)
        self.x = rospy.get_param("~start_x", 0.0)
        self.y = rospy.get_param("~start_y", 0.0)
        self.yaw = rospy.get_param("~start_yaw", 0.0)
        self.wall_x = rospy.get_param("~wall_x", None)
        self.odom_frame = rospy.get_param("~odom_frame", "odom")
        self.base_frame = rospy.get_param("~base_frame", "base_footprint")
        self.cmd_timeout = rospy.get_param("~cmd_timeout", 0.5)
        self.v = 0.0
        self.w = 0.0
        self.last_cmd = rospy.Time(0)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=1)
        self.tf = tf2_ros.TransformBroadcaster()
        self.odom_mode = "normal"
        self.frozen = None  # (x, y, yaw) reported while the odometry is frozen
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=1)
        rospy.Subscriber("~odom_mode", String, self.on_mode, queue_size=1)

    def on_mode(self, msg):
        self.odom_mode = msg.data
        self.frozen = (self.x, self.y, self.yaw) if msg.data == "freeze" else None

    def on_cmd(self, msg):
        if math.isfinite(msg.linear.x) and math.isfinite(msg.angular.z):
            self.v, self.w = msg.linear.x, msg.angular.z
            self.last_cmd = rospy.Time.now()

    def step(self, dt):
        if (rospy.Time.now() - self.last_cmd).to_sec() > self.cmd_timeout:
            self.v = self.w = 0.0
        mid = self.yaw + 0.5 * self.w * dt
        self.x += self.v * dt * math.cos(mid)
        self.y += self.v * dt * math.sin(mid)
        self.yaw = math.atan2(math.sin(self.yaw + self.w * dt), math.cos(self.yaw + self.w * dt))

    def publish(self):
        now = rospy.Time.now()
        frozen = self.frozen
        ox, oy, oyaw = frozen if frozen else (self.x, self.y, self.yaw)
        qz, qw = math.sin(0.5 * oyaw), math.cos(0.5 * oyaw)
        odom = Odometry()
        odom.header.stamp = now
        odom.header.frame_id = self.odom_frame
        odom.child_frame_id = self.base_frame
        odom.pose.pose.position.x = ox
        odom.pose.pose.position.y = oy
        odom.pose.pose.orientation.z = qz
        odom.pose.pose.orientation.w = qw
        odom.twist.twist.linear.x = 0.0 if frozen else self.v
        odom.twist.twist.angular.z = 0.0 if frozen else self.w
        if self.odom_mode == "nan":
            odom.pose.pose.position.x = float("nan")
        if self.odom_mode != "pause":
            self.odom_pub.publish(odom)
        t = TransformStamped()
        t.header = odom.header
        t.child_frame_id = self.base_frame
        t.transform.translation.x = ox
        t.transform.translation.y = oy
        t.transform.rotation.z = qz
        t.transform.rotation.w = qw
        self.tf.sendTransform(t)
        scan = LaserScan()
        scan.header.stamp = now
        scan.header.frame_id = self.base_frame
        n = 360
        scan.angle_min = -math.pi
        scan.angle_increment = 2.0 * math.pi / n
        scan.angle_max = scan.angle_min + (n - 1) * scan.angle_increment
        scan.range_min = 0.05
        scan.range_max = 8.0
        ranges = []
        for i in range(n):
            a = self.yaw + scan.angle_min + i * scan.angle_increment
            r = float("inf")
            if self.wall_x is not None and math.cos(a) > 1e-6 and self.wall_x > self.x:
                d = (self.wall_x - self.x) / math.cos(a)
                if d <= scan.range_max:
                    r = d
            ranges.append(r)
        scan.ranges = ranges
        self.scan_pub.publish(scan)

    def run(self):
        period = 1.0 / self.rate
        r = rospy.Rate(self.rate)
        while not rospy.is_shutdown():
            self.step(period)
            self.publish()
            try:
                r.sleep()
            except rospy.ROSInterruptException:
                break


if __name__ == "__main__":
    rospy.init_node("fake_robot")
    FakeRobot().run()
