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


def descendants(pid):
    """The pids of every process below `pid` (from /proc). roslaunch starts each node in a session
    of its own, so a signal to roslaunch's process group does not reach them."""
    children = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                ppid = int(f.read().rsplit(')', 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            out.append(child)
            todo.append(child)
    return out


def kill_all(pids):
    """SIGKILLs each of `pids` that still runs."""
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass

