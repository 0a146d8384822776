#!/usr/bin/env bash
# The walking demo on the built workspace (scripts/main.sh builds it first): launch/demo.launch
# (simulator and gait node, lock-stepped, faster than real time, on a master of its own) with
# run_tour:=false, the scripted tour (scenarios/demo_tour.yaml) run here with run_scenario
# --attach, printing progress and ending with the tour's summary table; then the launch is stopped
# quietly, like Ctrl-C (its output is in $ROS_HOME/omni_gait_demo_launch.log), so the summary stays
# the last lines. Exit status: the tour's (0 when it ran, fallen or not). Arguments tour:=FILE,
# report:=FILE.json and trajectory:=FILE.csv go to the tour, the others to roslaunch (gui:=true,
# config:=GAIT.yaml).
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$omni_gait_ws
if [ ! -f "$ws/devel/setup.bash" ]; then
  echo "demo: no built workspace at $ws; run scripts/main.sh or scripts/setup.sh first" >&2
  exit 1
fi
set +u  # Debian's catkin profile scripts read unset variables
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
tour=$repo/scenarios/demo_tour.yaml
report=/tmp/omni_gait_demo_tour.json
trajectory=/tmp/omni_gait_demo_tour.csv
launch_args=()
for a in "$@"; do
  case $a in
    tour:=*) tour=${a#tour:=} ;;
    report:=*) report=${a#report:=} ;;
    trajectory:=*) trajectory=${a#trajectory:=} ;;
    *) launch_args+=("$a") ;;
  esac
done
mkdir -p "$ROS_HOME"
log=$ROS_HOME/omni_gait_demo_launch.log
echo "demo: walking demo (master on port $port, launch log $log); report $report, path $trajectory" >&2
roslaunch -p "$port" omni_gait demo.launch run_tour:=false ${launch_args[@]+"${launch_args[@]}"} >"$log" 2>&1 &
launch_pid=$!
stop_launch() {  # like Ctrl-C: roslaunch stops the nodes and the master; its output stays in the log
  if kill -0 "$launch_pid" 2>/dev/null; then
    kill -INT "$launch_pid" 2>/dev/null || true
    wait "$launch_pid" 2>/dev/null || true
  fi
}
trap stop_launch EXIT
for _ in $(seq 300); do
  /usr/bin/python3 -c 'import rosgraph, sys; sys.exit(0 if rosgraph.Master("/main").is_online() else 1)' 2>/dev/null && break
  if ! kill -0 "$launch_pid" 2>/dev/null; then
    tail -n 20 "$log" >&2
    echo "demo: roslaunch exited before the master came up (log: $log)" >&2
    exit 1
  fi
  sleep 0.1
done
set +e
rosrun omni_gait run_scenario "$tour" --attach --report "$report" --trajectory "$trajectory"
rc=$?
set -e
stop_launch
trap - EXIT
exit "$rc"
