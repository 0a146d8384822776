#!/usr/bin/env bash
# Installs and builds (scripts/setup.sh), runs every test of the package (gtest and rostest,
# through catkin), and ends with the line "N passed, N failed". Exit status 0 only when all passed.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$("$repo/scripts/setup.sh" | tail -n 1)
cd "$ws"
rm -rf "$ws/build/test_results"
set +e
catkin_make run_tests -DPYTHON_EXECUTABLE=/usr/bin/python3 ${OMNI_GAIT_CMAKE_ARGS:-} -j2 2>&1 | tee "$ws/test.log" |
  grep -E "^\[ *(RUN|OK|FAILED|PASSED|  FAILED) *\]|^\[(ROSTEST|ROSUNIT)\]|FAILURE|Error" || true
set -e
/usr/bin/python3 "$repo/scripts/count_results.py" "$ws/build/test_results"
