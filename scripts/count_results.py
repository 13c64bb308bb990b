#!/usr/bin/env python3
"""Counts test cases in JUnit XML result files (gtest, rostest, the repository checks) and prints 'N passed, N failed[, N skipped]'.

Usage: count_results.py DIR...   Exit status 1 when anything failed or errored, or no test ran.
A result file that cannot be parsed counts as one failure (named on stderr), never as a pass.
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def count(paths):
    passed = failed = skipped = 0
    failures = []
    for root in paths:
        for f in sorted(pathlib.Path(root).rglob("*.xml")):
            try:
                tree = ET.parse(f)
            except ET.ParseError as e:
                failed += 1
                failures.append(f"{f}: unreadable result file ({e})")
                continue
            # rostest writes a wrapper file (rostest-*.xml) with one case for the whole launch
            # beside the test node's own results: it counts only when it reports a failure
            # (the node crashed, or wrote no results), so no test is counted twice.
            wrapper = f.name.startswith("rostest-")
            for case in tree.iter("testcase"):
                name = f"{case.get('classname', '')}.{case.get('name', '')}"
                if case.find("failure") is not None or case.find("error") is not None:
                    failed += 1
                    failures.append(f"{f.name}: {name}")
                elif wrapper:
                    continue
                elif case.find("skipped") is not None or case.get("status") == "notrun":
                    skipped += 1
                else:
                    passed += 1
    return passed, failed, skipped, failures


def main():
    passed, failed, skipped, failures = count(sys.argv[1:])
    for line in failures:
        print(f"FAILED: {line}", file=sys.stderr)
    tail = f", {skipped} skipped" if skipped else ""
    print(f"{passed} passed, {failed} failed{tail}")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
