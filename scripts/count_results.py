#!/usr/bin/env python3
"""Counts the test cases in catkin's JUnit result files and prints "N passed, N failed".

Exit status 1 when a case failed, a result file is missing or broken, or no case ran."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def main(results_dir):
    passed, failed = 0, 0
    failures = []
    files = sorted(Path(results_dir).rglob("*.xml"))
    for f in files:
        try:
            root = ET.parse(f).getroot()
        except ET.ParseError as e:
            failed += 1
            failures.append(f"{f.name}: unreadable result file ({e})")
            continue
        for case in root.iter("testcase"):
            name = f"{case.get('classname', '')}.{case.get('name', '')}"
            bad = case.find("failure") is not None or case.find("error") is not None
            if case.find("skipped") is not None or case.get("status") == "notrun":
                continue
            if bad:
                failed += 1
                failures.append(f"{f.name}: {name}")
            else:
                passed += 1
    for line in failures:
        print("FAILED:", line)
    if not files:
        print("no test result files under", results_dir)
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/test_results"))
