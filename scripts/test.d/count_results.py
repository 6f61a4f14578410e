#!/usr/bin/python3
"""Prints "PASSED FAILED": the test cases of every result XML under the folder given (catkin_test_results
counts gtest files twice); an unreadable XML counts as one failure.
With --failures, prints instead what each failed case said (file, case, the first lines of each
failure message), so that a CI log that keeps only the summary still names what failed and why."""
import pathlib
import sys
import xml.etree.ElementTree as ET

MAX_LINES = 12  # of one failure message
MAX_CASES = 20  # reported in full


def cases(folder):
    """Yields (xml file, testcase element or None for an unreadable file)."""
    for f in sorted(pathlib.Path(folder).rglob("*.xml")):
        try:
            root = ET.parse(f).getroot()
        except ET.ParseError as e:
            yield f, None, str(e)
            continue
        for case in root.iter("testcase"):
            yield f, case, None


def failed_case(case):
    """Whether a testcase element holds a failure or an error."""
    return case.find("failure") is not None or case.find("error") is not None


def file_failed(xml_file):
    """Whether a result file holds a failed case (an unreadable file counts as failed)."""
    try:
        root = ET.parse(xml_file).getroot()
    except ET.ParseError:
        return True
    return any(failed_case(c) for c in root.iter("testcase"))


def report_failures(folder):
    shown = 0
    for f, case, parse_error in cases(folder):
        if case is None:
            print(f"FAILED {f.parent.name}/{f.name}: unreadable result XML ({parse_error})")
            continue
        if not failed_case(case):
            continue
        problems = case.findall("failure") + case.findall("error")
        shown += 1
        if shown > MAX_CASES:
            continue
        print(f"FAILED {f.parent.name}/{f.name}: {case.get('classname', '')}.{case.get('name', '')}")
        for p in problems:
            text = (p.get("message") or "") + "\n" + (p.text or "")
            lines = [l.rstrip() for l in text.splitlines() if l.strip()]
            # gtest repeats the message in the element's text; keep each line once, in order.
            lines = list(dict.fromkeys(lines))
            for l in lines[:MAX_LINES]:
                print("    " + l[:300])
            if len(lines) > MAX_LINES:
                print(f"    ... ({len(lines) - MAX_LINES} more lines in {f})")
    if shown > MAX_CASES:
        print(f"... and {shown - MAX_CASES} more failed cases")


def count(folder):
    passed = failed = 0
    for _, case, _ in cases(folder):
        if case is None:
            failed += 1
        elif failed_case(case):
            failed += 1
        elif case.find("skipped") is None and case.get("status", "run") == "run":
            passed += 1
    print(passed, failed)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--failures":
        report_failures(sys.argv[2])
    elif len(sys.argv) == 2:
        count(sys.argv[1])
    else:
        sys.exit("usage: count_results.py [--failures] RESULTS_DIR")
