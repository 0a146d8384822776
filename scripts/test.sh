#!/usr/bin/env bash
# Installs and builds (scripts/setup.sh), runs every test of the package (gtest and rostest,
# through catkin), then the sanitizer runs (scripts/sanitize.sh: the gtests under AddressSanitizer
# and UndefinedBehaviorSanitizer, the node's threaded parts under ThreadSanitizer, each in a build
# of its own), and ends with the line "N passed, N failed" of them all. Exit status 0 only when all
# passed. OMNI_GAIT_SANITIZE_RUNS=none skips the sanitizer runs (default: "asan tsan").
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
if [ "${OMNI_GAIT_SANITIZE_RUNS:-asan tsan}" != none ]; then
  # shellcheck disable=SC2086
  OMNI_GAIT_WS=$ws bash "$repo/scripts/sanitize.sh" ${OMNI_GAIT_SANITIZE_RUNS:-asan tsan}  # its failures are cases counted below
fi
set -e
/usr/bin/python3 "$repo/scripts/count_results.py" "$ws/build/test_results"
