#!/usr/bin/python3
"""Runs the scripted-drive mapping job: simulator + mapper + waypoint driver, headless.

Starts `roslaunch explorer_bringup scripted_mapping.launch` on the given master port, prints the
known area every few seconds, saves the map through the mapper's save service when the driver is
done, and writes summary.yaml with the agreement of the map with the world's ground truth and the
ATE: the RMS distance between the robot's position in the map frame (tf map -> base_footprint, i.e.
odometry plus the mapper's map -> odom) and the simulator's ground truth, sampled at 2 Hz of sim time.
"""
import argparse
import os
import signal
import sys
import time

import numpy as np
import rospy
import tf2_ros
import yaml
from explorer_msgs.srv import SaveMap
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import Bool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from demo_common import join_ros, load_truth, start_launch, stop_launch  # noqa: E402


def agreement(msg, truth, res, origin):
    """Fraction of cells known in both our map and the truth on which they agree (free/occupied)."""
    ours = np.array(msg.data, dtype=np.int8).reshape(msg.info.height, msg.info.width)
    # Our cell centres in the truth's grid (same resolution, origins on the same lattice or not).
    ys, xs = np.nonzero(ours >= 0)
    wx = msg.info.origin.position.x + (xs + 0.5) * msg.info.resolution
    wy = msg.info.origin.position.y + (ys + 0.5) * msg.info.resolution
    tx = np.floor((wx - origin[0]) / res).astype(int)
    ty = np.floor((wy - origin[1]) / res).astype(int)
    inside = (tx >= 0) & (ty >= 0) & (tx < truth.shape[1]) & (ty < truth.shape[0])
    o = ours[ys[inside], xs[inside]]
    t = truth[ty[inside], tx[inside]]
    both = t >= 0
    if not np.any(both):
        return 0.0, 0
    agree = np.count_nonzero((o[both] >= 65) == (t[both] == 100))
    return agree / np.count_nonzero(both), int(np.count_nonzero(both))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--route", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--speed", default="10.0", help="simulator speed factor")
    ap.add_argument("--timeout", type=float, default=900.0, help="wall-clock limit [s]")
    ap.add_argument("--odom-noise", default="", help="YAML of odometry error loaded over sim.yaml")
    ap.add_argument("--scan-matching", default="", choices=["", "true", "false"],
                    help="override mapping.yaml's scan_matching")
    ap.add_argument("--launch-arg", action="append", default=[], metavar="NAME:=VALUE",
                    help="more arguments for scripted_mapping.launch (e.g. config_dir:=DIR)")
    a = ap.parse_args()
    route = yaml.safe_load(open(a.route))["waypoints"]
    x, y = route[0][0], route[0][1]

    # A SIGTERM (timeout, kill) must still stop the launch in the finally below.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    launch, log = start_launch(a.port, "scripted_mapping.launch",
                               ["world:=" + a.world, "route:=" + a.route, "results_dir:=" + a.results,
                                "x:=%s" % x, "y:=%s" % y, "speed:=" + a.speed,
                                "odom_noise:=" + a.odom_noise, "scan_matching:=" + a.scan_matching]
                               + a.launch_arg, a.results)
    status = 1
    try:
        if not join_ros(launch, log):
            return 1
        state = {"done": False, "map": None}
        rospy.Subscriber("/driver/done", Bool, lambda m: state.update(done=m.data))
        rospy.Subscriber("/map", OccupancyGrid, lambda m: state.update(map=m), queue_size=1)
        # ATE: ground-truth samples (every 25th message: 2 Hz at odom_rate 50), compared with tf once
        # tf has caught up with their stamp.
        tf_buffer = tf2_ros.Buffer(rospy.Duration(60.0))
        tf_listener = tf2_ros.TransformListener(tf_buffer)  # noqa: F841 (kept alive: it fills the buffer)
        truth_samples, errors = [], []
        counter = {"n": 0}

        def on_truth(m):
            counter["n"] += 1
            if counter["n"] % 25 == 0:
                truth_samples.append((m.header.stamp, m.pose.pose.position.x, m.pose.pose.position.y))
        rospy.Subscriber("/base_pose_ground_truth", Odometry, on_truth, queue_size=100)

        def drain_truth(final=False):
            while truth_samples:
                stamp, tx, ty = truth_samples[0]
                try:
                    t = tf_buffer.lookup_transform("map", "base_footprint", stamp)
                except (tf2_ros.ExtrapolationException, tf2_ros.LookupException, tf2_ros.ConnectivityException):
                    if final or (rospy.get_rostime() - stamp).to_sec() > 5.0:
                        truth_samples.pop(0)  # tf never arrived for it: not counted
                        continue
                    return
                truth_samples.pop(0)
                errors.append(np.hypot(t.transform.translation.x - tx, t.transform.translation.y - ty))
        start = time.time()
        last_print = 0.0
        while not state["done"]:
            if launch.poll() is not None:
                print("[explorer] roslaunch ended early (log: %s)" % log.name, file=sys.stderr)
                return 1
            if time.time() - start > a.timeout:
                print("[explorer] scripted drive not done after %.0f s of wall time" % a.timeout, file=sys.stderr)
                break
            if time.time() - last_print > 5.0 and state["map"] is not None:
                m = state["map"]
                known = np.count_nonzero(np.array(m.data) >= 0) * m.info.resolution ** 2
                t = rospy.get_time()
                ate_now = float(np.sqrt(np.mean(np.square(errors)))) if errors else float("nan")
                print("[explorer] sim time %6.1f s: %7.1f m2 known, ATE so far %.3f m" % (t, known, ate_now))
                last_print = time.time()
            drain_truth()
            time.sleep(0.2)
        drain_truth(final=True)
        rospy.wait_for_service("/mapping/save_map", timeout=10.0)
        base = os.path.join(a.results, "map")
        reply = rospy.ServiceProxy("/mapping/save_map", SaveMap)(path=base)
        if not reply.success:
            print("[explorer] saving the map failed: %s" % reply.message, file=sys.stderr)
            return 1
        truth, res, origin = load_truth(a.world)
        time.sleep(1.0)
        frac, cells = agreement(state["map"], truth, res, origin)
        known = np.count_nonzero(np.array(state["map"].data) >= 0) * state["map"].info.resolution ** 2
        summary = {"world": a.world, "outcome": "route_done" if state["done"] else "timeout",
                   "sim_time_s": round(rospy.get_time(), 2), "known_m2": round(float(known), 2),
                   "agreement_with_ground_truth": round(float(frac), 4), "cells_compared": cells,
                   "ate_m": round(float(np.sqrt(np.mean(np.square(errors)))), 4) if errors else None,
                   "ate_max_m": round(float(np.max(errors)), 4) if errors else None, "ate_samples": len(errors),
                   "odom_noise": a.odom_noise, "scan_matching": a.scan_matching or "mapping.yaml"}
        with open(os.path.join(a.results, "summary.yaml"), "w") as f:
            yaml.safe_dump(summary, f, sort_keys=False)
        print("[explorer] %s: %.1f m2 known, %.2f %% of cells agree with the ground truth, ATE %s m (%d samples)" %
              (summary["outcome"], known, 100 * frac, summary["ate_m"], len(errors)))
        print("[explorer] results: %s (map.pgm, map.yaml, summary.yaml, roslaunch.log)" % a.results)
        status = 0 if state["done"] else 1
    finally:
        stop_launch(launch)
    return status


if __name__ == "__main__":
    sys.exit(main())
