#!/usr/bin/python3
"""Runs an autonomous exploration in the simulator, headless, and reports on it.

Starts `roslaunch explorer_bringup explore_sim.launch` on the given master port, prints progress
every few seconds (the share of the world's free area known to be free, from the world file), and
waits for the launch to end by itself (exploration complete, failed or at max_time). The results
folder then holds map.pgm/.yaml, coverage.csv, path.csv, summary.yaml, coverage.png, path.png.
"""
import argparse
import os
import signal
import sys
import time

import numpy as np
import rospy
import yaml
from explorer_msgs.msg import ExplorationStatus

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from demo_common import join_ros, load_truth, start_launch, stop_launch  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--x", type=float, required=True)
    ap.add_argument("--y", type=float, required=True)
    ap.add_argument("--yaw", type=float, default=0.0)
    ap.add_argument("--results", required=True)
    ap.add_argument("--speed", default="5.0", help="simulator speed factor")
    ap.add_argument("--max-time", default="1800", help="[sim s] exploration time limit")
    ap.add_argument("--timeout", type=float, default=1800.0, help="wall-clock limit [s]")
    a = ap.parse_args()

    truth, res, _ = load_truth(a.world)
    world_free_m2 = np.count_nonzero(truth == 0) * res * res
    # A SIGTERM (timeout, kill) must still stop the launch in the finally below.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    launch, log = start_launch(a.port, "explore_sim.launch",
                               ["world:=" + a.world, "x:=%s" % a.x, "y:=%s" % a.y, "yaw:=%s" % a.yaw,
                                "speed:=" + a.speed, "max_time:=" + a.max_time, "results_dir:=" + a.results],
                               a.results)
    try:
        if not join_ros(launch, log):
            return 1
        latest = {}
        rospy.Subscriber("/explorer/status", ExplorationStatus, lambda m: latest.update(status=m), queue_size=1)
        start = time.time()
        last_print = 0.0
        while launch.poll() is None:
            if time.time() - start > a.timeout:
                print("[explorer] still running after %.0f s of wall time: stopping it" % a.timeout, file=sys.stderr)
                break
            s = latest.get("status")
            if s is not None and time.time() - last_print > 5.0:
                print("[explorer] sim time %6.0f s: %5.1f %% of the world's free area known, %6.1f m travelled, "
                      "%u frontiers left" % (s.elapsed_time, 100.0 * s.known_free_area / world_free_m2,
                                             s.distance_travelled, s.frontiers_left))
                last_print = time.time()
            time.sleep(0.2)
    finally:
        stop_launch(launch)
    summary_file = os.path.join(a.results, "summary.yaml")
    if not os.path.exists(summary_file):
        print("[explorer] no summary was written (log: %s)" % log.name, file=sys.stderr)
        return 1
    summary = yaml.safe_load(open(summary_file))
    print("[explorer] %s after %.0f s: %.1f m2 known free (%.1f %% of the world's free area), %.1f m travelled, "
          "%d collisions" % (summary["outcome"], summary["sim_time_s"], summary["known_free_m2"],
                             100.0 * summary["known_free_m2"] / world_free_m2, summary["distance_m"],
                             summary["collisions"]))
    print("[explorer] results: %s (map.pgm, map.yaml, coverage.csv, path.csv, summary.yaml, coverage.png, "
          "path.png, roslaunch.log)" % a.results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
