#!/usr/bin/python3
"""Compares the robot trajectory that our mapper's map -> odom gives on a real bag with the one of
the localizer that ran while the bag was recorded (its map -> odom, kept in the original bag).

  bag_trajectory_vs_localizer.py ORIGINAL.bag OURS_TF.bag [--odom odom] [--base base_link]

ORIGINAL.bag holds odom -> base and the localizer's map -> odom on /tf; OURS_TF.bag is /tf recorded
while the filtered bag (without the localizer's map -> odom) was played into our mapper. Both
trajectories (and odometry alone) are aligned to the localizer's by the least-squares 2D rigid
transform (the map frames differ by one) and the RMS position difference is printed. The
localizer is a reference, not ground truth.
"""
import argparse
import bisect
import math

import numpy as np
import rosbag


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def read_tf(path, parent, child):
    out = []
    with rosbag.Bag(path) as bag:
        for _, m, _ in bag.read_messages(topics=["/tf"]):
            for t in m.transforms:
                if t.header.frame_id.lstrip("/") == parent and t.child_frame_id.lstrip("/") == child:
                    tr = t.transform
                    out.append((t.header.stamp.to_sec(), (tr.translation.x, tr.translation.y, yaw_of(tr.rotation))))
    out.sort(key=lambda e: e[0])
    return out


def nearest(series, stamps, t):
    i = bisect.bisect_left(stamps, t)
    if i == 0:
        return series[0][1]
    if i == len(series):
        return series[-1][1]
    return series[i][1] if series[i][0] - t < t - series[i - 1][0] else series[i - 1][1]


def aligned_rms(p, q):
    """RMS of |R p + t - q| after the best rigid 2D alignment of p onto q (Kabsch)."""
    p, q = np.asarray(p), np.asarray(q)
    pc, qc = p - p.mean(0), q - q.mean(0)
    u, _, vt = np.linalg.svd(pc.T @ qc)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, d]) @ u.T
    res = (r @ pc.T).T - qc
    return float(np.sqrt(np.mean(np.sum(res ** 2, axis=1)))), float(np.max(np.linalg.norm(res, axis=1)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("original")
    ap.add_argument("ours")
    ap.add_argument("--map", default="map")
    ap.add_argument("--odom", default="odom")
    ap.add_argument("--base", default="base_link")
    a = ap.parse_args()
    odom = read_tf(a.original, a.odom, a.base)
    loc = read_tf(a.original, a.map, a.odom)
    ours = read_tf(a.ours, a.map, a.odom)
    if not odom or not loc or not ours:
        raise SystemExit("missing tf: %d odom, %d localizer map -> odom, %d of ours" % (len(odom), len(loc), len(ours)))
    loc_t, ours_t = [e[0] for e in loc], [e[0] for e in ours]
    t_end = ours[-1][0]
    ref, est, raw = [], [], []
    for t, o in odom[::5]:
        if t < ours[0][0] or t > t_end:
            continue
        ref.append(compose(nearest(loc, loc_t, t), o)[:2])
        est.append(compose(nearest(ours, ours_t, t), o)[:2])
        raw.append(o[:2])
    rms, worst = aligned_rms(est, ref)
    rms_odom, worst_odom = aligned_rms(raw, ref)
    print("bag_samples=%d" % len(ref))
    print("bag_vs_localizer_rms_m=%.3f (max %.3f)" % (rms, worst))
    print("bag_odom_vs_localizer_rms_m=%.3f (max %.3f)" % (rms_odom, worst_odom))


if __name__ == "__main__":
    main()
