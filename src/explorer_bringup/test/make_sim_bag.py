#!/usr/bin/python3
"""Records a bag of a scripted drive through the simulator (test/record_sim.launch, which records
with launch/record.launch): /scan, /odom, /tf and /tf_static as a robot's bag has them. The launch
runs on a ROS master of its own (a free port), so it can be called from inside a rostest.

usage: make_sim_bag.py OUT.bag [--speed X] [--timeout S] [--port N]
Exits non-zero, naming the reason, when the launch fails, times out or the bag lacks a topic.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys

import rosbag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from process_group import stop_group  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
NEEDED = ('/scan', '/odom', '/tf', '/tf_static')


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def record(out, speed, timeout, port):
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    cmd = ['roslaunch', '-p', str(port), os.path.join(HERE, 'record_sim.launch'), 'output:=' + out,
           'speed:=%g' % speed]
    proc = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        rc = proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        stop_group(proc, signal.SIGINT, 20)
        raise RuntimeError('make_sim_bag: %s did not end within %g s' % (' '.join(cmd), timeout))
    if rc != 0:
        raise RuntimeError('make_sim_bag: %s exited with %d' % (' '.join(cmd), rc))


def check(out):
    if not os.path.exists(out):
        raise RuntimeError('make_sim_bag: no bag at %s (the recorder did not close it)' % out)
    with rosbag.Bag(out) as bag:
        info = bag.get_type_and_topic_info().topics
        counts = {t: info[t].message_count if t in info else 0 for t in NEEDED}
        duration = bag.get_end_time() - bag.get_start_time()
    missing = [t for t, n in counts.items() if n == 0]
    if missing:
        raise RuntimeError('make_sim_bag: %s has no messages on %s (counts %s)' % (out, ', '.join(missing), counts))
    return counts, duration


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('out')
    parser.add_argument('--speed', type=float, default=5.0, help='sim seconds per wall second')
    parser.add_argument('--timeout', type=float, default=120.0, help='[wall s] for the whole recording')
    parser.add_argument('--port', type=int, default=0, help='ROS master port (0: a free one)')
    a = parser.parse_args()
    try:
        record(os.path.abspath(a.out), a.speed, a.timeout, a.port or free_port())
        counts, duration = check(os.path.abspath(a.out))
    except RuntimeError as e:
        print(e, file=sys.stderr)
        sys.exit(1)
    print('%s: %.1f s, %s' % (a.out, duration, ', '.join('%s %d' % kv for kv in sorted(counts.items()))))
