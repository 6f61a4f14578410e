#!/usr/bin/python3
"""Writes a bag of a robot driving a loop through a rectangular room with a pillar, computed
analytically: /scan (LaserScan, 360 beams, seeded noise, a few NaN and inf beams), /tf
(odom -> base_footprint at 50 Hz) and /tf_static (base_footprint -> laser). Also defines the room,
so that a test can compare a map with it.

usage: make_room_bag.py OUT.bag [--seed N] [--truth BASE]
  --truth BASE also writes the room as a map_server map BASE.pgm + BASE.yaml (unknown outside).
"""
import argparse
import math
import random

import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

# Room inner faces and pillar [m] in the odom frame; walls are WALL thick. All on the 0.05 m lattice
# of a map whose origin is a multiple of 0.05.
ROOM = (-2.0, -1.5, 6.0, 3.5)
PILLAR = (1.5, 0.6, 2.5, 1.4)
WALL = 0.2
LASER_X = 0.1  # laser 0.1 m ahead of base_footprint
START = 1000.0  # [s] bag start time
DURATION = 30.0  # [s] one loop
SCAN_RATE = 10.0
TF_RATE = 50.0
BEAMS = 360
RANGE_MIN = 0.15
RANGE_MAX = 8.0


def base_pose(t):
    """Pose (x, y, yaw) of base_footprint in odom at time t [s] after the start: an ellipse."""
    a = 2.0 * math.pi * t / DURATION
    x = 2.0 + 2.5 * math.cos(a)
    y = 1.0 + 1.3 * math.sin(a)
    yaw = math.atan2(1.3 * math.cos(a), -2.5 * math.sin(a))
    return x, y, yaw


def _ray_box(ox, oy, dx, dy, box, inside):
    """Distance along (dx, dy) from (ox, oy) to the border of an axis-aligned box (slab method)."""
    tn, tf = -math.inf, math.inf
    for o, d, lo, hi in ((ox, dx, box[0], box[2]), (oy, dy, box[1], box[3])):
        if d == 0.0:
            continue
        ta, tb = (lo - o) / d, (hi - o) / d
        if ta > tb:
            ta, tb = tb, ta
        tn, tf = max(tn, ta), min(tf, tb)
    if inside:
        return tf
    return tn if 0.0 < tn <= tf else math.inf


def true_range(x, y, angle):
    dx, dy = math.cos(angle), math.sin(angle)
    return min(_ray_box(x, y, dx, dy, ROOM, True), _ray_box(x, y, dx, dy, PILLAR, False))


def classify(x, y):
    """Truth at a world point: 'free', 'occupied' or None (outside the building, never seen)."""
    in_room = ROOM[0] < x < ROOM[2] and ROOM[1] < y < ROOM[3]
    in_pillar = PILLAR[0] < x < PILLAR[2] and PILLAR[1] < y < PILLAR[3]
    in_outer = ROOM[0] - WALL < x < ROOM[2] + WALL and ROOM[1] - WALL < y < ROOM[3] + WALL
    if in_room:
        return 'occupied' if in_pillar else 'free'
    return 'occupied' if in_outer else None


def _tf(stamp, parent, child, x, y, yaw, z=0.0):
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x = x
    t.transform.translation.y = y
    t.transform.translation.z = z
    t.transform.rotation.z = math.sin(yaw / 2.0)
    t.transform.rotation.w = math.cos(yaw / 2.0)
    return t


def write_truth(base, resolution=0.05, margin=0.5):
    """The room as a trinary map_server map, cells classified at their centres."""
    ox = ROOM[0] - WALL - margin
    oy = ROOM[1] - WALL - margin
    w = int(round((ROOM[2] - ROOM[0] + 2 * (WALL + margin)) / resolution))
    h = int(round((ROOM[3] - ROOM[1] + 2 * (WALL + margin)) / resolution))
    pixel = {'free': 254, 'occupied': 0, None: 205}
    rows = []
    for r in range(h):  # image row 0 is the top
        y = oy + (h - 1 - r + 0.5) * resolution
        rows.append(bytes(pixel[classify(ox + (c + 0.5) * resolution, y)] for c in range(w)))
    with open(base + '.pgm', 'wb') as f:
        f.write(b'P5\n%d %d\n255\n' % (w, h))
        f.write(b''.join(rows))
    with open(base + '.yaml', 'w') as f:
        f.write('image: %s.pgm\nresolution: %g\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n'
                'occupied_thresh: 0.65\nfree_thresh: 0.196\n' % (base.rsplit('/', 1)[-1], resolution, ox, oy))
    return base + '.yaml'


def write_bag(path, seed=1):
    rng = random.Random(seed)
    with rosbag.Bag(path, 'w') as bag:
        t0 = rospy.Time.from_sec(START)
        static = TFMessage([_tf(t0, 'base_footprint', 'laser', LASER_X, 0.0, 0.0, 0.2)])
        bag.write('/tf_static', static, t0, connection_header={
            'latching': '1', 'callerid': '/make_room_bag', 'topic': '/tf_static',
            'type': 'tf2_msgs/TFMessage', 'md5sum': TFMessage._md5sum,
            'message_definition': TFMessage._full_text})
        n_tf = int(DURATION * TF_RATE) + 1
        for k in range(n_tf):
            t = k / TF_RATE
            x, y, yaw = base_pose(t)
            stamp = rospy.Time.from_sec(START + t)
            bag.write('/tf', TFMessage([_tf(stamp, 'odom', 'base_footprint', x, y, yaw)]), stamp)
        n_scans = int(DURATION * SCAN_RATE)
        for k in range(1, n_scans):
            t = k / SCAN_RATE
            x, y, yaw = base_pose(t)
            lx, ly = x + LASER_X * math.cos(yaw), y + LASER_X * math.sin(yaw)
            s = LaserScan()
            s.header.stamp = rospy.Time.from_sec(START + t)
            s.header.frame_id = 'laser'
            s.angle_min = -math.pi
            s.angle_increment = 2.0 * math.pi / BEAMS
            s.angle_max = s.angle_min + (BEAMS - 1) * s.angle_increment
            s.scan_time = 1.0 / SCAN_RATE
            s.range_min = RANGE_MIN
            s.range_max = RANGE_MAX
            ranges = []
            for i in range(BEAMS):
                r = true_range(lx, ly, yaw + s.angle_min + i * s.angle_increment)
                r += rng.gauss(0.0, 0.01)
                u = rng.random()
                if r >= RANGE_MAX:
                    r = math.inf  # REP-117: no return
                elif u < 0.01:
                    r = math.nan  # erroneous reading
                elif u < 0.02:
                    r = math.inf  # dropout, e.g. a dark surface
                ranges.append(r)
            s.ranges = ranges
            if k == n_scans // 2:
                bad = LaserScan()
                bad.header = s.header
                bad.angle_min, bad.angle_max, bad.angle_increment = s.angle_min, s.angle_max, s.angle_increment
                bad.range_min, bad.range_max = s.range_min, s.range_max
                bad.ranges = ranges[:100]  # size mismatch: must be dropped with a warning
                bag.write('/scan', bad, s.header.stamp + rospy.Duration(0.002))
            if k == n_scans // 4:
                empty = LaserScan()  # 0 beams, as a driver that lost its device sends
                empty.header = s.header
                empty.angle_min, empty.angle_max, empty.angle_increment = s.angle_min, s.angle_max, s.angle_increment
                empty.range_min, empty.range_max = s.range_min, s.range_max
                bag.write('/scan', empty, s.header.stamp + rospy.Duration(0.002))
            if k == 3 * n_scans // 4:
                stranger = LaserScan()  # a frame nobody publishes a transform for
                stranger.header.stamp = s.header.stamp
                stranger.header.frame_id = 'nonexistent_laser'
                stranger.angle_min, stranger.angle_max = s.angle_min, s.angle_max
                stranger.angle_increment, stranger.range_min, stranger.range_max = (
                    s.angle_increment, s.range_min, s.range_max)
                stranger.ranges = [0.5] * BEAMS  # a wall all round: would ruin the map if integrated
                bag.write('/scan', stranger, s.header.stamp + rospy.Duration(0.002))
            # Recorded a little after the stamp, as a driver's message would be.
            bag.write('/scan', s, s.header.stamp + rospy.Duration(0.005))
    return path


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('out')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--truth', help='base path of the ground-truth map to write')
    a = parser.parse_args()
    print(write_bag(a.out, a.seed))
    if a.truth:
        print(write_truth(a.truth))
