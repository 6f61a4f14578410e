#!/usr/bin/python3
"""rostest: nothing the robot mapped is lost when an exploration is stopped from outside.

explore_sim.launch explores the apartment; once it has written a checkpoint (summary.yaml with
outcome running, every checkpoint_period of sim time) the launch's process group gets SIGINT (as
Ctrl-C), SIGTERM, or SIGKILL, at a seeded moment after that. After SIGINT and SIGTERM the results
folder must hold map.pgm/map.yaml, summary.yaml with outcome stopped, coverage.csv and path.csv;
after SIGKILL at least the last checkpoint. In every case the files parse and the map agrees with
the world where it says free. Last, a run killed that way is resumed from its folder
(resume:=DIR): it must start from the saved map at the saved pose, carry the report on and
complete the exploration.
"""
import math
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'explorer', 'scripts'))
from plot_results import read_pgm  # noqa: E402
from process_group import descendants, kill_all, stop_group  # noqa: E402
from test_playback import WORLD, load_pgm_world  # noqa: E402

SEED = 13                # of the moments at which the signals are sent
CHECKPOINT_TIMEOUT = 90.0  # [wall s] for the first checkpoint
RESUME_TIMEOUT = 240.0     # [wall s] for a resumed run to complete
MIN_FREE_AGREEMENT = 0.97  # of the saved map's free cells, free in the world too


class Shutdown(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rng = random.Random(SEED)
        cls.world = load_pgm_world(WORLD)  # (free(x, y), resolution); a tuple, not a method
        cls.dirs = []

    @classmethod
    def tearDownClass(cls):
        for d in cls.dirs:
            shutil.rmtree(d, ignore_errors=True)

    def explore_then(self, sig):
        """Starts an exploration, waits for its first checkpoint and a seeded while more, sends `sig`
        to the launch's process group; returns the results folder."""
        results = tempfile.mkdtemp(prefix='explorer_shutdown_')
        self.dirs.append(results)
        launch = subprocess.Popen(
            ['roslaunch', 'explorer_bringup', 'explore_sim.launch', 'world:=' + WORLD, 'x:=1.0', 'y:=3.0',
             'speed:=6', 'max_time:=900', 'end_on_done:=false', 'results_dir:=' + results],
            stdin=subprocess.DEVNULL, start_new_session=True)
        nodes = []
        try:
            summary = os.path.join(results, 'summary.yaml')
            deadline = time.time() + CHECKPOINT_TIMEOUT
            while time.time() < deadline and not os.path.exists(summary) and launch.poll() is None:
                time.sleep(0.2)
            self.assertTrue(os.path.exists(summary), 'no checkpoint within %.0f s (roslaunch exit code %s)' %
                            (CHECKPOINT_TIMEOUT, launch.poll()))
            with open(summary) as f:
                self.assertEqual(yaml.safe_load(f)['outcome'], 'running')
            time.sleep(self.rng.uniform(0.5, 6.0))  # a random moment of the run
            nodes = descendants(launch.pid)
            if sig == signal.SIGKILL:
                # The launch and its nodes die at once, as in a crash of the machine's session; the
                # nodes live in sessions of their own, so they are killed by pid (else orphans that
                # load the machine for the rest of the suite).
                os.killpg(launch.pid, signal.SIGKILL)
                kill_all(nodes)
                launch.wait()
            else:
                stop_group(launch, sig, 30)
        finally:
            stop_group(launch, signal.SIGKILL, 5)
            kill_all(descendants(launch.pid) + nodes)
        return results

    @staticmethod
    def read_rows(path):
        with open(path) as f:
            return [[float(v) for v in r.split(',')] for r in f.read().splitlines()[1:] if r.strip()]

    def read_report(self, results):
        with open(os.path.join(results, 'summary.yaml')) as f:
            summary = yaml.safe_load(f)
        return (summary, self.read_rows(os.path.join(results, 'coverage.csv')),
                self.read_rows(os.path.join(results, 'path.csv')))

    def check_files(self, results, outcome):
        with open(os.path.join(results, 'summary.yaml')) as f:
            summary = yaml.safe_load(f)
        self.assertIn(summary['outcome'], outcome)
        self.assertGreater(summary['known_m2'], 5.0)
        for name in ('coverage.csv', 'path.csv'):
            with open(os.path.join(results, name)) as f:
                rows = [r for r in f.read().splitlines() if r.strip()]
            self.assertGreater(len(rows), 2, name)
            for r in rows[1:]:
                [float(v) for v in r.split(',')]
        with open(os.path.join(results, 'map.yaml')) as f:
            meta = yaml.safe_load(f)
        image = read_pgm(os.path.join(results, meta['image']))  # raises on a truncated file
        h, w = image.shape
        res, ox, oy = meta['resolution'], meta['origin'][0], meta['origin'][1]
        free = agree = 0
        for cy in range(h):
            for cx in range(w):
                if image[h - 1 - cy, cx] != 254:  # saveMap writes free cells as 254; row 0 is the top
                    continue
                free += 1
                agree += self.world[0](ox + (cx + 0.5) * res, oy + (cy + 0.5) * res) is True
        self.assertGreater(free, 100)
        self.assertGreaterEqual(agree / float(free), MIN_FREE_AGREEMENT)

    # Numbered: unittest runs them in name order, and the SIGKILL goes last (the nodes it kills stay
    # registered with this test's master for a while, which a launch right after trips over).
    def test_1_sigint(self):
        self.check_files(self.explore_then(signal.SIGINT), ('stopped',))

    def test_2_sigterm(self):
        self.check_files(self.explore_then(signal.SIGTERM), ('stopped',))

    def test_3_sigkill(self):
        # Nothing runs after a SIGKILL: the last checkpoint is what is left, whole.
        self.check_files(self.explore_then(signal.SIGKILL), ('running',))

    def test_4_resume_after_sigkill(self):
        results = self.explore_then(signal.SIGKILL)
        before, coverage0, path0 = self.read_report(results)
        self.assertEqual(before['outcome'], 'running')
        # No pose is given: the robot must stand at the checkpoint's last pose, not at the default start.
        launch = subprocess.Popen(
            ['roslaunch', 'explorer_bringup', 'explore_sim.launch', 'world:=' + WORLD, 'speed:=6',
             'max_time:=900', 'resume:=' + results],
            stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            deadline = time.time() + RESUME_TIMEOUT
            while time.time() < deadline and launch.poll() is None:
                time.sleep(0.5)
            self.assertIsNotNone(launch.poll(), 'the resumed run did not end within %.0f s' % RESUME_TIMEOUT)
        finally:
            stop_group(launch, signal.SIGKILL, 5)
            kill_all(descendants(launch.pid))
        # The earlier run's files are kept as they were.
        kept = os.path.join(results, 'before_resume_1')
        with open(os.path.join(kept, 'summary.yaml')) as f:
            self.assertEqual(yaml.safe_load(f), before)
        self.assertEqual(self.read_rows(os.path.join(kept, 'path.csv')), path0)

        after, coverage, path = self.read_report(results)
        self.assertEqual(after['outcome'], 'complete')
        self.check_files(results, ('complete',))
        # The report goes on: the earlier rows first, as they were, then later times.
        self.assertEqual(coverage[:len(coverage0)], coverage0)
        self.assertEqual(path[:len(path0)], path0)
        self.assertGreater(len(path), len(path0))
        times = [r[0] for r in coverage]
        self.assertEqual(times, sorted(times))
        self.assertGreater(after['sim_time_s'], before['sim_time_s'])
        self.assertGreaterEqual(after['distance_m'], before['distance_m'])
        self.assertGreaterEqual(after['goals'], before['goals'])
        # It went on from the saved pose ...
        first_new = path[len(path0)]
        self.assertLess(math.hypot(first_new[1] - path0[-1][1], first_new[2] - path0[-1][2]), 0.3,
                        'the resumed run started at (%.2f, %.2f), the checkpoint ended at (%.2f, %.2f)' %
                        (first_new[1], first_new[2], path0[-1][1], path0[-1][2]))
        # ... with the saved map: its first map already knew what the checkpoint knew (an empty
        # mapper would start from one scan).
        first_sample = coverage[len(coverage0)]
        self.assertGreaterEqual(first_sample[2], 0.9 * coverage0[-1][2],
                                'the resumed run knew %.1f m2 at first, the checkpoint %.1f m2' %
                                (first_sample[2], coverage0[-1][2]))


if __name__ == '__main__':
    import rostest
    rostest.rosrun('explorer_bringup', 'shutdown', Shutdown, sys.argv)
