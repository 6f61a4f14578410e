#!/usr/bin/python3
"""rostest: a bag recorded from the simulator (make_sim_bag.py: a short scripted drive into the
apartment world, recorded by record.launch) is played through playback.launch (rosbag play --clock
into mapping and frontiers, use_sim_time). The /map must come out in the map frame, know a good
part of the apartment and agree with the world where it says free; the frontier detector must
publish a non-empty FrontierArray in the map frame with a reachable, selected goal on known free
space; tf must give map -> base_footprint.
"""
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import tf2_ros
from explorer_msgs.msg import FrontierArray
from nav_msgs.msg import OccupancyGrid

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from process_group import stop_group  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
WORLD = os.path.join(HERE, '..', 'maps', 'apartment.yaml')
MIN_KNOWN_M2 = 40.0       # the drive sees the living room and the hallway: 56 m2 known (2026-12-15)
MIN_FREE_AGREEMENT = 0.97  # of the map's free cells, free in the world too
TIMEOUT = 90.0             # [wall s] for the whole playback


def load_pgm_world(yaml_path):
    """(free(x, y) -> bool or None, resolution) of a map_server world: None outside the image."""
    import yaml
    with open(yaml_path) as f:
        meta = yaml.safe_load(f)
    with open(os.path.join(os.path.dirname(yaml_path), meta['image']), 'rb') as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; '#' comments between them
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b'P5', '%s: not a binary PGM' % meta['image']
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    pixels = data[pos + 1:pos + 1 + w * h]
    res, ox, oy = meta['resolution'], meta['origin'][0], meta['origin'][1]

    def free(x, y):
        cx, cy = int(math.floor((x - ox) / res)), int(math.floor((y - oy) / res))
        if not (0 <= cx < w and 0 <= cy < h):
            return None
        occ = (maxval - pixels[(h - 1 - cy) * w + cx]) / float(maxval)
        return occ < meta['free_thresh']
    return free, res


class Playback(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_playback')
        cls.dir = tempfile.mkdtemp(prefix='explorer_playback_')
        cls.bag = os.path.join(cls.dir, 'sim.bag')
        gen = subprocess.run(['/usr/bin/python3', os.path.join(HERE, 'make_sim_bag.py'), cls.bag, '--speed', '5'],
                             stdin=subprocess.DEVNULL, timeout=150)
        assert gen.returncode == 0, 'make_sim_bag.py exited with %d' % gen.returncode
        cls.maps, cls.frontiers = [], []
        rospy.Subscriber('/map', OccupancyGrid, cls.maps.append, queue_size=5)
        rospy.Subscriber('/frontiers/frontiers', FrontierArray, cls.frontiers.append, queue_size=5)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        # On this test's master; playback.launch sets use_sim_time and plays the bag at 2x.
        cls.launch = subprocess.Popen(
            ['roslaunch', 'explorer_bringup', 'playback.launch', 'bag:=' + cls.bag, 'rate:=2', 'delay:=2',
             'exit_at_end:=true', 'results_dir:=' + cls.dir],
            stdin=subprocess.DEVNULL, start_new_session=True)
        cls.transform = None
        deadline = time.time() + TIMEOUT
        while time.time() < deadline and cls.launch.poll() is None:
            if cls.transform is None:
                try:
                    cls.transform = cls.tf_buffer.lookup_transform('map', 'base_footprint', rospy.Time(0))
                except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                    pass
            time.sleep(0.2)
        cls.launch_rc = cls.launch.poll()
        time.sleep(1.0)  # the last latched messages

    @classmethod
    def tearDownClass(cls):
        stop_group(cls.launch, signal.SIGINT, 20)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_launch_played_the_bag_and_ended(self):
        self.assertEqual(self.launch_rc, 0, 'playback.launch still running or failed after %g s' % TIMEOUT)

    def test_map(self):
        self.assertTrue(self.maps, 'no /map received')
        m = self.maps[-1]
        self.assertEqual(m.header.frame_id, 'map')
        res = m.info.resolution
        known = sum(1 for v in m.data if v != -1)
        known_m2 = known * res * res
        rospy.loginfo('playback map: %d x %d cells, %.1f m2 known', m.info.width, m.info.height, known_m2)
        self.assertGreater(known_m2, MIN_KNOWN_M2)
        free, _ = load_pgm_world(WORLD)
        ox, oy, w = m.info.origin.position.x, m.info.origin.position.y, m.info.width
        free_cells = agree = 0
        for i, v in enumerate(m.data):
            if v != 0:
                continue
            truth = free(ox + (i % w + 0.5) * res, oy + (i // w + 0.5) * res)
            free_cells += 1
            agree += truth is True
        rospy.loginfo('playback map: %d free cells, %d free in the world', free_cells, agree)
        self.assertGreater(free_cells, 0)
        self.assertGreaterEqual(agree / float(free_cells), MIN_FREE_AGREEMENT)

    def test_frontiers(self):
        self.assertTrue(self.frontiers, 'no /frontiers/frontiers received')
        fa = self.frontiers[-1]
        self.assertEqual(fa.header.frame_id, 'map')
        self.assertGreater(len(fa.frontiers), 0)
        rospy.loginfo('playback frontiers: %d clusters, selected %d', len(fa.frontiers), fa.selected)
        self.assertTrue(any(f.reachable for f in fa.frontiers))
        self.assertGreaterEqual(fa.selected, 0)
        goal = fa.frontiers[fa.selected]
        self.assertTrue(goal.reachable)
        m = self.maps[-1]
        res, ox, oy = m.info.resolution, m.info.origin.position.x, m.info.origin.position.y
        cx = int(math.floor((goal.viewpoint.position.x - ox) / res))
        cy = int(math.floor((goal.viewpoint.position.y - oy) / res))
        self.assertTrue(0 <= cx < m.info.width and 0 <= cy < m.info.height)
        self.assertEqual(m.data[cy * m.info.width + cx], 0, 'the chosen viewpoint is not on known free space')

    def test_tf_map_to_base(self):
        self.assertIsNotNone(self.transform, 'no tf map -> base_footprint during playback')
        self.assertEqual(self.transform.header.frame_id, 'map')


if __name__ == '__main__':
    import rostest
    rostest.rosrun('explorer_bringup', 'playback', Playback, sys.argv)
