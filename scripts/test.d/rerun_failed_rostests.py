#!/usr/bin/python3
"""Reruns, once each, the rostests that failed in a catkin run_tests pass, and says so.

    rerun_failed_rostests.py BUILD_DIR RESULTS_DIR MAX_RERUNS

The whole-system rostests are closed loops (simulator, stack and test node in separate processes
sharing 2 cores); a rare one fails on timing alone. A test that fails on its rerun too stays failed;
one that passes on its rerun is reported as flaky, with what its first attempt said. The first
attempt's result files are kept under RESULTS_DIR/../test_results_first_attempt/<pkg>/, out of the
count. Gtests are never rerun, and when more than MAX_RERUNS rostests failed nothing is rerun: that
is a regression, not timing.

Prints one line per rerun and, last, "flaky=N rerun_failed=N".
"""
import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

from count_results import file_failed as failed  # (this script's folder is on sys.path)


def failed_rostests(results):
    """Yields (package, wrapper file, [inner result files]) for each rostest with a failure."""
    for wrapper in sorted(pathlib.Path(results).glob("*/rostest-*.xml")):
        try:
            out = "".join(e.text or "" for e in ET.parse(wrapper).getroot().iter("system-out"))
        except ET.ParseError:
            out = ""
        # rostest writes "rosunit-<test-name>.xml" for each <test> of the launch file.
        names = set(re.findall(r"Running test \[([^\]]+)\]", out))
        inner = [wrapper.parent / f"rosunit-{n}.xml" for n in sorted(names)]
        inner = [f for f in inner if f.exists()]
        if failed(wrapper) or any(failed(f) for f in inner):
            yield wrapper.parent.name, wrapper, inner


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: rerun_failed_rostests.py BUILD_DIR RESULTS_DIR MAX_RERUNS")
    build, results, max_reruns = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), int(sys.argv[3])
    todo = list(failed_rostests(results))
    if len(todo) > max_reruns:
        print(f"rerun: {len(todo)} rostests failed, more than {max_reruns}: none rerun")
        print(f"flaky=0 rerun_failed={len(todo)}")
        return
    kept = results.parent / "test_results_first_attempt"
    flaky = rerun_failed = 0
    for pkg, wrapper, inner in todo:
        # catkin's target for test/<x>.test is run_tests_<pkg>_rostest_test_<x>.test and its result
        # file rostest-test_<x>.xml.
        target = f"run_tests_{pkg}_rostest_{wrapper.stem[len('rostest-'):]}.test"
        (kept / pkg).mkdir(parents=True, exist_ok=True)
        for f in [wrapper] + inner:
            shutil.move(str(f), str(kept / pkg / f.name))
        with open(build / "rerun_tests.log", "a") as log:
            rc = subprocess.call(["make", target], cwd=build, stdout=log, stderr=subprocess.STDOUT)
        still = rc != 0 or any(not f.exists() or failed(f) for f in [wrapper] + inner)
        if still:
            rerun_failed += 1
            print(f"rerun: {pkg}/{wrapper.name} failed again (make {target}: log build/rerun_tests.log)")
        else:
            flaky += 1
            print(f"rerun: {pkg}/{wrapper.name} FLAKY: failed, then passed on its rerun "
                  f"(first attempt kept in {kept / pkg})")
    print(f"flaky={flaky} rerun_failed={rerun_failed}")


if __name__ == "__main__":
    main()
