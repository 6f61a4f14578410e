#!/usr/bin/python3
"""How close the robot drove to the walls, from `scripts/bench explore` output folders.

usage: scripts/path_clearance.py [--maps DIR] [--radius R] OUT_DIR [OUT_DIR ...]

For every run of each folder (OUT_DIR/runs.csv, OUT_DIR/runs/<world>-s<k>/path.csv, the simulator's
true poses) it takes the distance from each logged pose to the nearest occupied pixel of the world
file (DIR/<world>.yaml, default maps/corpus; pixel centre less half a pixel) minus the robot radius
R (default 0.177 m, the Kobuki), i.e. the clearance of the robot's edge, capped at 0.5 m. It prints
one line per folder, weighting each pose by the distance driven to it from the pose before (so a
robot standing still beside a wall does not count): the median and 5th percentile of that clearance,
its minimum, and the share of the distance driven with less than 0.05 m and less than 0.10 m.
The path is logged every 0.5 s of sim time; a graze between two poses can be missed.
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from demo_common import load_truth  # noqa: E402

CAP = 0.5  # [m] clearances beyond this are all "far"


def clearances(world_yaml, path_csv, radius, cache):
    if world_yaml not in cache:
        grid, res, origin = load_truth(world_yaml)
        cache[world_yaml] = (grid == 100, res, origin)
    occupied, res, origin = cache[world_yaml]
    reach = int(np.ceil((CAP + radius) / res)) + 1
    out, weights = [], []
    prev = None
    with open(path_csv) as f:
        for row in csv.DictReader(f):
            x, y = float(row["x"]), float(row["y"])
            step = 0.0 if prev is None else float(np.hypot(x - prev[0], y - prev[1]))
            prev = (x, y)
            cx, cy = int((x - origin[0]) / res), int((y - origin[1]) / res)
            y0, x0 = max(cy - reach, 0), max(cx - reach, 0)
            window = occupied[y0:cy + reach + 1, x0:cx + reach + 1]
            iy, ix = np.nonzero(window)
            if len(ix) == 0:
                d = CAP
            else:
                px = origin[0] + (ix + x0 + 0.5) * res
                py = origin[1] + (iy + y0 + 0.5) * res
                d = min(CAP, float(np.min(np.hypot(px - x, py - y))) - 0.5 * res - radius)
            out.append(d)
            weights.append(step)
    return out, weights


def weighted_quantile(values, weights, q):
    order = np.argsort(values)
    cum = np.cumsum(weights[order])
    return float(values[order][min(np.searchsorted(cum, q * cum[-1]), len(values) - 1)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--maps", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "maps", "corpus"))
    ap.add_argument("--radius", type=float, default=0.177)
    ap.add_argument("out_dirs", nargs="+")
    a = ap.parse_args()
    cache = {}
    for out_dir in a.out_dirs:
        values, weights = [], []
        with open(os.path.join(out_dir, "runs.csv")) as f:
            for run in csv.DictReader(f):
                path = os.path.join(out_dir, run["results_dir"], "path.csv")
                world = os.path.join(a.maps, run["world"] + ".yaml")
                if not (os.path.exists(path) and os.path.exists(world)):
                    print("path_clearance: skipped %s (no %s)" % (run["results_dir"],
                          path if not os.path.exists(path) else world), file=sys.stderr)
                    continue
                v, w = clearances(world, path, a.radius, cache)
                values += v
                weights += w
        if not values or sum(weights) <= 0.0:
            print("%s: no path driven" % out_dir)
            continue
        v, w = np.array(values), np.array(weights)
        print("%s: %.0f m driven, edge clearance median %.3f m, p5 %.3f m, min %.3f m, share < 0.05 m %.3f, "
              "< 0.10 m %.3f" % (out_dir, w.sum(), weighted_quantile(v, w, 0.5), weighted_quantile(v, w, 0.05),
                                 v[w > 0].min(), w[v < 0.05].sum() / w.sum(), w[v < 0.10].sum() / w.sum()))


if __name__ == "__main__":
    main()
