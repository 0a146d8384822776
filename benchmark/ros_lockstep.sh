#!/bin/bash
# Lock-step through ROS against the in-process backend, in alternating rounds (docs/benchmarks.md,
# "Simulation through ROS"): run_scenario's real-time factor in each mode of this checkout, and
# sim_node's split of a control period's wall time (physics, publishing, waiting).
#   benchmark/ros_lockstep.sh [ROUNDS] [SCENARIO] [BASELINE_CHECKOUT]
# ROUNDS default 3, SCENARIO default scenarios/forward.yaml; BASELINE_CHECKOUT: another built
# checkout (scripts/setup.sh run in it) whose default mode and in-process backend run in the same
# rounds, e.g. `git worktree add /tmp/base <commit> && (cd /tmp/base && bash scripts/setup.sh)`.

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rounds=${1:-3}
scenario=${2:-scenarios/forward.yaml}
base=${3:-}
run() {  # CHECKOUT [run_scenario options]: "(NN.Nx) physics ..., publishing ..., waiting ..."
  local dir=$1 tmp rtf per
  shift
  tmp=$(mktemp -d)
  rtf=$(cd "$dir" && source scripts/env.sh >/dev/null 2>&1 &&
        TMPDIR=$tmp scripts/run_scenario "$here/$scenario" "$@" --keep-logs --quiet --report "$tmp/report.json" 2>&1 |
        tail -1 | grep -o '([0-9.]*x)')
  per=$(grep -h "per period" "$tmp"/omni_gait_scenario_*/roslaunch.log 2>/dev/null | sed 's/.*per period //; s/ (lock-step.*//')
  rm -rf "$tmp"
  echo "${rtf:-failed} $per"
}
echo "load $(cut -d' ' -f1-3 /proc/loadavg)  $(basename "$scenario")"
for r in $(seq "$rounds"); do
  if [ -n "$base" ]; then
    echo "round $r: baseline default           $(run "$base")"
    echo "round $r: baseline --in-process      $(run "$base" --in-process)"
  fi
  echo "round $r: default                    $(run "$here")"
  echo "round $r: --in-process               $(run "$here" --in-process)"
  echo "round $r: --nodes nodelets-threaded  $(run "$here" --nodes nodelets-threaded)"
  echo "round $r: --nodes separate           $(run "$here" --nodes separate)"
done
echo "load $(cut -d' ' -f1-3 /proc/loadavg)"
