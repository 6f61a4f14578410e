#!/usr/bin/python3
"""Plots an exploration's results folder: coverage.png (area over time) and path.png (the final
map with the path travelled).

    plot_results.py DIR             plot now and exit
    plot_results.py --ros DIR       as a ROS node: wait for the loop's latched ~done, plot, exit
                                    (roslaunch marks it required, so the launch ends with it)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in (rows[0].keys() if rows else [])}


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    # P5 header: magic, optional comments, width height, maxval, then the bytes
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + w * h], dtype=np.uint8).reshape(h, w)


def plot(results):
    summary = {}
    if os.path.exists(os.path.join(results, "summary.yaml")):
        summary = yaml.safe_load(open(os.path.join(results, "summary.yaml"))) or {}
    cov = read_csv(os.path.join(results, "coverage.csv"))
    fig, ax = plt.subplots(figsize=(7, 4))
    if cov:
        ax.plot(cov["sim_time_s"], cov["known_m2"], label="known")
        ax.plot(cov["sim_time_s"], cov["known_free_m2"], label="known free")
        for key, style in (("t90_s", ":"), ("t99_s", "--")):
            t = summary.get(key, -1)
            if t is not None and t >= 0:
                ax.axvline(t, color="grey", linestyle=style, label="%s = %.0f s" % (key[:-2], t))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("area [m$^2$]")
    ax.set_title("coverage (%s)" % summary.get("outcome", "?"))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(results, "coverage.png"), dpi=100)
    plt.close(fig)

    meta = yaml.safe_load(open(os.path.join(results, "map.yaml")))
    img = read_pgm(os.path.join(results, meta["image"]))
    res, (ox, oy) = meta["resolution"], meta["origin"][:2]
    # Crop to the known part (a grown map keeps wide unknown margins), 1 m around it.
    known = np.argwhere(img != 205)
    if known.size:
        pad = int(round(1.0 / res))
        r0, c0 = np.maximum(known.min(axis=0) - pad, 0)
        r1, c1 = np.minimum(known.max(axis=0) + pad + 1, img.shape)
        oy += (img.shape[0] - r1) * res  # image row 0 is the top (max y)
        ox += c0 * res
        img = img[r0:r1, c0:c1]
    extent = [ox, ox + img.shape[1] * res, oy, oy + img.shape[0] * res]
    fig, ax = plt.subplots(figsize=(8, 8 * img.shape[0] / max(img.shape[1], 1) + 0.5))
    ax.imshow(img, cmap="gray", vmin=0, vmax=255, extent=extent, origin="upper")
    path = read_csv(os.path.join(results, "path.csv"))
    if path:
        ax.plot(path["x"], path["y"], "-", color="tab:blue", linewidth=1.2, label="path")
        ax.plot(path["x"][:1], path["y"][:1], "o", color="tab:green", label="start")
        ax.plot(path["x"][-1:], path["y"][-1:], "s", color="tab:red", label="end")
        ax.legend(loc="upper right")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("map and path: %.1f m in %.0f s" % (summary.get("distance_m", 0), summary.get("sim_time_s", 0)))
    fig.tight_layout()
    fig.savefig(os.path.join(results, "path.png"), dpi=100)
    plt.close(fig)


def main(argv):
    if len(argv) >= 2 and argv[1] == "--ros":
        import rospy
        from explorer_msgs.msg import ExplorationStatus
        rospy.init_node("results_plotter")
        results = rospy.get_param("~results_dir", argv[2] if len(argv) > 2 else "")
        msg = rospy.wait_for_message("done", ExplorationStatus)
        rospy.loginfo("results_plotter: exploration ended (%s); plotting into %s", msg.outcome, results)
        try:
            plot(results)
        except (OSError, ValueError, KeyError) as e:
            rospy.logerr("results_plotter: could not plot %s: %s", results, e)
            return 1
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    plot(argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main([a for a in sys.argv if not a.startswith("__")]))
