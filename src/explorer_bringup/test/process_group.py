"""Stopping a subprocess started with start_new_session=True, for the test scripts of this folder."""
import os
import signal
import subprocess


def stop_group(proc, sig=signal.SIGINT, timeout=20.0):
    """Sends `sig` to proc's process group if it still runs (SIGINT: as Ctrl-C would stop a
    roslaunch), waits up to `timeout` seconds, then SIGKILLs the group and reaps proc."""
    if proc.poll() is not None:
        return
    os.killpg(proc.pid, sig)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
