"""What the two demo jobs (run_exploration.py, run_scripted_mapping.py) share: reading a world's
ground truth, and starting, joining and stopping their roslaunch."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import yaml


def load_truth(world_yaml):
    """The world as a trinary grid (-1/0/100), row 0 at the origin, as map_server loads it;
    with its resolution and origin."""
    meta = yaml.safe_load(open(world_yaml))
    image = os.path.join(os.path.dirname(world_yaml), meta["image"])
    import matplotlib.image as mpimg
    img = mpimg.imread(image)
    if img.dtype != np.uint8:
        img = np.round(img * 255).astype(np.uint8)
    if img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    occ = (255.0 - img) / 255.0 if not meta.get("negate", 0) else img / 255.0
    grid = np.full(occ.shape, -1, dtype=np.int8)
    grid[occ > meta["occupied_thresh"]] = 100
    grid[occ < meta["free_thresh"]] = 0
    return np.flipud(grid), meta["resolution"], meta["origin"]


def start_launch(port, launch_file, args, results):
    """roslaunch explorer_bringup <launch_file> <args> on its own master port, logging into
    results/roslaunch.log, in its own process group."""
    log = open(os.path.join(results, "roslaunch.log"), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "explorer_bringup", launch_file] + list(args),
                              stdout=log, stderr=subprocess.STDOUT, preexec_fn=os.setsid)
    return launch, log


def join_ros(launch, log, name="explorer_demo", timeout=60.0):
    """Starts this process's ROS node once the launch has set /use_sim_time (before that, rospy's
    clock would be wall time). False when the launch did not come up."""
    import rosgraph
    import rospy
    master = rosgraph.Master("/" + name)
    deadline = time.time() + timeout
    while True:
        try:
            if master.hasParam("/use_sim_time"):
                break
        except (OSError, rosgraph.MasterException):
            pass
        if launch.poll() is not None or time.time() > deadline:
            print("[explorer] roslaunch did not come up (log: %s)" % log.name, file=sys.stderr)
            return False
        time.sleep(0.2)
    rospy.init_node(name, anonymous=True, disable_signals=True)
    return True


def stop_launch(launch, timeout=30.0):
    """SIGINT to the launch's process group (as Ctrl-C would), SIGKILL if it does not end."""
    if launch.poll() is not None:
        return
    os.killpg(os.getpgid(launch.pid), signal.SIGINT)
    try:
        launch.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(os.getpgid(launch.pid), signal.SIGKILL)
