#!/usr/bin/python3
"""rostest: RViz with rviz/explorer.rviz, headless under Xvfb, shows the map and the markers.

The test node publishes a synthetic 8 x 6 m room whose right part is still unknown (so the frontier
nodelet of the .test file finds a frontier and publishes its markers), the tf of a robot in it, a
scan, a path, an RRT tree and a lookahead point, starts Xvfb (screen written to a file with -fbdir)
and rviz, and reads the screen until every element shows in its colour where it must be (or the time is
up). The last
screen is saved as a PNG (its path is logged) so that a person can look at it.
"""
import math
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np
import rospy
import tf2_ros
from explorer_msgs.msg import FrontierArray
from geometry_msgs.msg import Point, PoseStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid, Path
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from process_group import stop_group  # noqa: E402

RES = 0.05
W, H = 160, 120           # 8 x 6 m
KNOWN_W = 100             # columns 0..99 known, the rest unknown
ROBOT = (2.0, 3.0)        # [m] map frame
SCREEN = (1280, 800)
WAIT = 60.0               # [wall s] for rviz to show everything
BACKGROUND = (48, 48, 48)  # the config's background colour: marks the 3D view on the screen
SCAN_RANGE = 1.6          # [m] every beam of the published scan
PATH_MID = (3.3, 3.5)     # [m] the middle of the published path
MIN_PIXELS = 8
MIN_ROBOT_PIXELS = 5     # the base's dark rim shows as a thin arc (11 to 13 pixels) round the top plate


def room():
    grid = OccupancyGrid()
    grid.header.frame_id = 'map'
    grid.info.resolution = RES
    grid.info.width, grid.info.height = W, H
    grid.info.origin.orientation.w = 1.0
    data = []
    for y in range(H):
        for x in range(W):
            wall = x < 4 or y < 4 or y >= H - 4 or x >= W - 4
            data.append(100 if wall and x < KNOWN_W else (0 if x < KNOWN_W else -1))
    grid.data = data
    return grid


def transform(parent, child, x, y):
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.w = 1.0
    return t


def read_xwd(path):
    """(rgb uint8 array h x w x 3) of the XWD file Xvfb keeps of its screen (-fbdir)."""
    with open(path, 'rb') as f:
        data = f.read()
    head = struct.unpack('>25I', data[:100])
    header_size, width, height, byte_order = head[0], head[4], head[5], head[7]
    bits_per_pixel, bytes_per_line, masks, ncolors = head[11], head[12], head[14:17], head[19]
    assert bits_per_pixel == 32, 'XWD: %d bits per pixel, expected 32' % bits_per_pixel
    offset = header_size + 12 * ncolors
    words = np.frombuffer(data, dtype=('<u4' if byte_order == 0 else '>u4'), count=height * bytes_per_line // 4,
                          offset=offset).reshape(height, bytes_per_line // 4)[:, :width]
    channels = []
    for mask in masks:
        shift = (mask & -mask).bit_length() - 1
        channels.append(((words & mask) >> shift).astype(np.uint8))
    return np.dstack(channels)


def minimum(name):
    return MIN_ROBOT_PIXELS if name.startswith('robot model') else MIN_PIXELS


def analyse(rgb):
    """Pixels of each expected element, counted by colour where it must be on the screen.

    The 3D view is where the background colour is; the map's walls (black) there give the map's
    position and scale on the screen (its known part spans [0, KNOWN_W * RES] x [0, H * RES] m). RViz
    draws the map at alpha 0.8 over the background and lights the markers, so the colour tests are on
    dominant channels, not exact values."""
    r, g, b = (rgb[:, :, i].astype(np.int32) for i in range(3))
    bg = (r == BACKGROUND[0]) & (g == BACKGROUND[1]) & (b == BACKGROUND[2])
    if bg.sum() < 1000:
        return {'3D view (background colour)': int(bg.sum())}
    # Rows and columns mostly of background: the 3D view (icons elsewhere share the colour).
    rows, cols = np.nonzero(bg.mean(axis=1) > 0.3)[0], np.nonzero(bg.mean(axis=0) > 0.3)[0]
    if not len(rows) or not len(cols):
        return {'3D view (background colour)': 0}
    view = np.zeros(bg.shape, bool)
    view[rows.min():rows.max() + 1, cols.min():cols.max() + 1] = True
    neutral = (abs(r - g) < 10) & (abs(g - b) < 10)
    walls = view & neutral & (r < 30)
    if walls.sum() < MIN_PIXELS:
        return {'map occupied (black)': int(walls.sum())}
    wy, wx = np.nonzero(walls)
    scale = (wx.max() + 1 - wx.min()) / (KNOWN_W * RES)  # px per m
    row, col = np.indices(bg.shape)
    x = (col + 0.5 - wx.min()) / scale  # map frame [m] of each pixel centre
    y = (wy.max() + 1 - row - 0.5) / scale
    def near(px, py, radius):
        return view & ((x - px) ** 2 + (y - py) ** 2 <= radius ** 2)
    d_robot = np.hypot(x - ROBOT[0], y - ROBOT[1])
    inside = view & (x > 0.5) & (x < KNOWN_W * RES - 0.5) & (y > 0.5) & (y < H * RES - 0.5)
    return {
        'map occupied (black)': int(walls.sum()),
        'map free (light grey) inside the room': int((inside & neutral & (r > 190)).sum()),
        'map unknown (grey-green) right of the room': int(
            (view & (x > KNOWN_W * RES + 0.3) & (x < W * RES - 0.3) & (y > 0.5) & (y < H * RES - 0.5)
             & (g > r + 8) & (r > 70) & (r < 140)).sum()),
        'scan (red) at its range': int((view & (abs(d_robot - SCAN_RANGE) < 0.2) & (r > 180) & (g < 100)
                                        & (b < 100)).sum()),
        'robot model (dark base) at the robot': int((view & (d_robot < 0.3) & neutral & (r > 40)
                                                     & (r < 140)).sum()),
        'RRT tree (light blue) round the robot': int((view & (d_robot > 0.3) & (d_robot < 1.1) & (b > 200)
                                                       & (b > r + 30) & (r > 90)).sum()),
        'path (green) at its middle': int((near(*PATH_MID, 0.3) & (g > 150) & (r < 120) & (b < 120)).sum()),
        'viewpoints (green) at the frontier': int((view & (abs(x - KNOWN_W * RES) < 0.7) & (g > 100)
                                                   & (r < 90) & (b < 90)).sum()),
        'chosen goal (blue) at the frontier': int((view & (abs(x - KNOWN_W * RES) < 0.7) & (b > 140)
                                                   & (r < 15) & (g < b - 60)).sum()),
    }


class RvizScreenshot(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='explorer_rviz_')
        self.procs = []

    def tearDown(self):
        for p in reversed(self.procs):
            stop_group(p, signal.SIGTERM, 10)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def start_xvfb(self):
        self.assertIsNotNone(shutil.which('Xvfb'), 'Xvfb is not installed (Debian package xvfb)')
        read_fd, write_fd = os.pipe()
        p = subprocess.Popen(['Xvfb', '-displayfd', str(write_fd), '-screen', '0', '%dx%dx24' % SCREEN,
                              '-fbdir', self.tmp, '-nolisten', 'tcp', '-nocursor'],
                             pass_fds=(write_fd,), stdin=subprocess.DEVNULL, start_new_session=True)
        self.procs.append(p)
        os.close(write_fd)
        with os.fdopen(read_fd) as f:
            display = f.readline().strip()
        self.assertTrue(display.isdigit(), 'Xvfb gave no display number (exit code %s)' % p.poll())
        return ':' + display

    def test_rviz_shows_map_and_markers(self):
        tf_static = tf2_ros.StaticTransformBroadcaster()
        tf_static.sendTransform([transform('map', 'odom', 0.0, 0.0), transform('odom', 'base_footprint', *ROBOT)])
        map_pub = rospy.Publisher('/map', OccupancyGrid, queue_size=1, latch=True)
        scan_pub = rospy.Publisher('/scan', LaserScan, queue_size=1)
        path_pub = rospy.Publisher('/planner/path', Path, queue_size=1, latch=True)
        tree_pub = rospy.Publisher('/planner/tree', MarkerArray, queue_size=1, latch=True)
        ctrl_pub = rospy.Publisher('/controller/markers', MarkerArray, queue_size=1, latch=True)
        frontiers = []
        rospy.Subscriber('/frontiers/frontiers', FrontierArray, frontiers.append)

        grid = room()
        goal = (4.6, 3.0)
        path = Path()
        path.header.frame_id = 'map'
        for i in range(21):
            ps = PoseStamped()
            ps.header.frame_id = 'map'
            ps.pose.position.x = ROBOT[0] + (goal[0] - ROBOT[0]) * i / 20.0
            ps.pose.position.y = ROBOT[1] + 0.5 * math.sin(math.pi * i / 20.0)
            ps.pose.orientation.w = 1.0
            path.poses.append(ps)
        tree = Marker(type=Marker.LINE_LIST, ns='tree', id=0, action=Marker.ADD)
        tree.header.frame_id = 'map'
        tree.pose.orientation.w = 1.0
        tree.scale.x = 0.02
        tree.color.r, tree.color.g, tree.color.b, tree.color.a = 0.3, 0.6, 1.0, 0.6
        for k in range(12):
            a = 2.0 * math.pi * k / 12
            tree.points += [Point(x=ROBOT[0], y=ROBOT[1]), Point(x=ROBOT[0] + math.cos(a), y=ROBOT[1] + math.sin(a))]
        carrot = Marker(type=Marker.SPHERE, ns='lookahead', id=0, action=Marker.ADD)
        carrot.header.frame_id = 'map'
        carrot.pose.position.x, carrot.pose.position.y = ROBOT[0] + 0.4, ROBOT[1] + 0.2
        carrot.pose.orientation.w = 1.0
        carrot.scale.x = carrot.scale.y = carrot.scale.z = 0.08
        carrot.color.g, carrot.color.a = 1.0, 1.0
        map_pub.publish(grid)
        path_pub.publish(path)
        tree_pub.publish(MarkerArray(markers=[tree]))
        ctrl_pub.publish(MarkerArray(markers=[carrot]))

        display = self.start_xvfb()
        env = dict(os.environ, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE='1')
        rviz = subprocess.Popen(['rviz', '-d', rospy.get_param('~rviz_config')], env=env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.DEVNULL, start_new_session=True)
        self.procs.append(rviz)
        screen = os.path.join(self.tmp, 'Xvfb_screen0')
        started = time.time()
        deadline = started + WAIT
        counts, rgb = {}, None
        while time.time() < deadline and not rospy.is_shutdown():
            # The frontier markers go out on each map update while someone listens: RViz joins late.
            grid.header.stamp = rospy.Time.now()
            map_pub.publish(grid)
            scan = LaserScan(angle_min=-math.pi, angle_increment=2 * math.pi / 360, range_min=0.1, range_max=8.0)
            scan.header.frame_id, scan.header.stamp = 'laser', rospy.Time.now()
            scan.angle_max = scan.angle_min + 359 * scan.angle_increment
            scan.ranges = [SCAN_RANGE] * 360
            scan_pub.publish(scan)
            time.sleep(1.0)
            self.assertIsNone(rviz.poll(), 'rviz exited with %s' % rviz.poll())
            rgb = read_xwd(screen)
            counts = analyse(rgb)
            if len(counts) > 2 and all(n >= minimum(name) for name, n in counts.items()):
                break
        if rgb is not None:
            import matplotlib
            matplotlib.use('Agg')
            import matplotlib.pyplot as plt
            shot = os.path.join(tempfile.gettempdir(), 'explorer_bringup_rviz_screenshot.png')
            plt.imsave(shot, rgb)
            rospy.loginfo('rviz screenshot after %.0f s: %s; pixels %s', time.time() - started, shot, counts)
        self.assertIsNotNone(rgb, 'no screen read')
        self.assertGreater(float(rgb.std()), 10.0, 'the screen is blank')
        self.assertTrue(frontiers and frontiers[-1].frontiers, 'the frontier nodelet found no frontier in the room')
        self.assertGreater(len(counts), 2, 'no map on the screen: %s' % counts)
        for name, n in counts.items():
            self.assertGreaterEqual(n, minimum(name), '%s: %d pixels on the screen (all: %s)' % (name, n, counts))


if __name__ == '__main__':
    import rostest
    rospy.init_node('test_rviz_screenshot')
    rostest.rosrun('explorer_bringup', 'rviz_screenshot', RvizScreenshot, sys.argv)
