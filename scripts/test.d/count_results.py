#!/usr/bin/python3
"""Prints "PASSED FAILED": the test cases of every result XML under the folder given (catkin_test_results
counts gtest files twice); an unreadable XML counts as one failure."""
import pathlib
import sys
import xml.etree.ElementTree as ET

passed = failed = 0
for f in pathlib.Path(sys.argv[1]).rglob("*.xml"):
    try:
        root = ET.parse(f).getroot()
    except ET.ParseError:
        failed += 1
        continue
    for case in root.iter("testcase"):
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
        elif case.find("skipped") is None and case.get("status", "run") == "run":
            passed += 1
print(passed, failed)
