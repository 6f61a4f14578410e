#!/usr/bin/python3
"""rostest: a bag generated from a known room is played with `rosbag play --clock` into the
mapping nodelet (use_sim_time); the published /map and the map saved by ~save_map must agree with
the room, map -> odom must be published, and the bad scan in the bag must not stop the mapper."""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from explorer_msgs.srv import SaveMap
from nav_msgs.msg import MapMetaData, OccupancyGrid

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_room_bag as room  # noqa: E402

PKG = 'explorer_mapping'
MIN_AGREEMENT = 0.98  # of the cells both the map and the truth know
MIN_FREE_SEEN = 0.90  # of the room's free cells, known free in the map


def compare(width, height, resolution, ox, oy, value_at):
    """Agreement of a map with the room. value_at(cx, cy) -> 'free' | 'occupied' | None."""
    known = agree = free_truth = free_seen = 0
    for cy in range(height):
        y = oy + (cy + 0.5) * resolution
        for cx in range(width):
            x = ox + (cx + 0.5) * resolution
            truth = room.classify(x, y)
            v = value_at(cx, cy)
            if truth == 'free':
                free_truth += 1
                free_seen += v == 'free'
            if v is None:
                continue
            known += 1
            agree += v == truth
    return known, agree, free_truth, free_seen


def read_pgm(path):
    with open(path, 'rb') as f:
        data = f.read()
    # P5\n<w> <h>\n<maxval>\n<bytes>, possibly with comment lines
    fields, pos = [], 0
    while len(fields) < 4:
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
    assert fields[0] == b'P5', fields[0]
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + w * h]


class BagMappingTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='explorer_mapping_bag_')
        self.map = None
        self.metadata = None

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def on_map(self, msg):
        self.map = msg

    def on_metadata(self, msg):
        self.metadata = msg

    def test_bag_playback_maps_the_room(self):
        bag = room.write_bag(os.path.join(self.tmp, 'room.bag'), seed=7)
        rospy.Subscriber('/map', OccupancyGrid, self.on_map)
        rospy.Subscriber('/map_metadata', MapMetaData, self.on_metadata)
        rospy.wait_for_service('/mapping/save_map', timeout=30.0)
        time.sleep(1.0)  # let the nodelet's subscriptions connect
        play = subprocess.run(['rosbag', 'play', '--clock', '-q', '-r', '5', bag],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=90)
        self.assertEqual(play.returncode, 0, play.stdout.decode(errors='replace'))

        deadline = time.time() + 10.0
        while time.time() < deadline and (self.map is None or self.metadata is None):
            time.sleep(0.1)
        self.assertIsNotNone(self.map, 'no /map received')
        self.assertIsNotNone(self.metadata, 'no /map_metadata received')
        m = self.map
        self.assertEqual(m.header.frame_id, 'map')
        # The latest map is from the last seconds of the bag (the bad scan at mid-bag did not stop it).
        self.assertGreater(m.header.stamp.to_sec(), room.START + 0.8 * room.DURATION)
        self.assertTrue(set(m.data) <= {-1, 0, 100}, set(m.data))
        w, h, res = m.info.width, m.info.height, m.info.resolution
        ox, oy = m.info.origin.position.x, m.info.origin.position.y
        names = {-1: None, 0: 'free', 100: 'occupied'}
        known, agree, free_truth, free_seen = compare(
            w, h, res, ox, oy, lambda cx, cy: names[m.data[cy * w + cx]])
        rospy.loginfo('/map: %d of %d known cells agree (%.4f), %d of %d free cells seen',
                      agree, known, agree / max(known, 1), free_seen, free_truth)
        self.assertGreater(known, 0)
        self.assertGreaterEqual(agree / known, MIN_AGREEMENT)
        self.assertGreaterEqual(free_seen / free_truth, MIN_FREE_SEEN)

        # map -> odom identity, as the map source.
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        t = buf.lookup_transform('map', 'odom', rospy.Time(0), rospy.Duration(5.0))
        self.assertAlmostEqual(t.transform.translation.x, 0.0)
        self.assertAlmostEqual(t.transform.rotation.w, 1.0)

        # ~save_map writes map_server files holding everything integrated, up to the last scan.
        base = os.path.join(self.tmp, 'saved')
        res_srv = rospy.ServiceProxy('/mapping/save_map', SaveMap)(path=base)
        self.assertTrue(res_srv.success, res_srv.message)
        with open(base + '.yaml') as f:
            meta = yaml.safe_load(f)
        self.assertAlmostEqual(meta['resolution'], res, places=6)
        pw, ph, pixels = read_pgm(os.path.join(os.path.dirname(base), meta['image']))
        self.assertEqual((pw, ph), (w, h))
        pix = {254: 'free', 0: 'occupied', 205: None}
        known, agree, free_truth, free_seen = compare(
            pw, ph, res, meta['origin'][0], meta['origin'][1],
            lambda cx, cy: pix[pixels[(ph - 1 - cy) * pw + cx]])
        rospy.loginfo('saved map: %d of %d known cells agree (%.4f), %d of %d free cells seen',
                      agree, known, agree / max(known, 1), free_seen, free_truth)
        self.assertGreaterEqual(agree / known, MIN_AGREEMENT)
        self.assertGreaterEqual(free_seen / free_truth, MIN_FREE_SEEN)

        # A bad path is reported, not fatal.
        res_bad = rospy.ServiceProxy('/mapping/save_map', SaveMap)(path='/nonexistent/dir/map')
        self.assertFalse(res_bad.success)
        self.assertIn('/nonexistent/dir/map', res_bad.message)


if __name__ == '__main__':
    rospy.init_node('test_bag_mapping')
    rostest.rosrun(PKG, 'bag_mapping', BagMappingTest)
