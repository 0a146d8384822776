#!/usr/bin/env bash
# The main job: installs and builds (scripts/setup.sh), then runs the walking demo headless
# (launch/demo.launch: simulator, gait node and the scripted tour forward, sideways, turning, a
# curve, stop; lock-stepped, faster than real time) on a master of its own, printing progress and a
# summary table. Extra arguments go to roslaunch (e.g. gui:=true with RViz installed).
# `scripts/main.sh --pattern` prints the gait pattern of forward walking as CSV instead.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$("$repo/scripts/setup.sh" | tail -n 1)
if [ "${1:-}" = "--pattern" ]; then
  exec "$ws/devel/lib/omni_gait/gait_pattern" --config "$repo/config/dynaped.yaml" --gait-velocity 1,0,0 --ticks 140
fi
set +u  # Debian's catkin profile scripts read unset variables
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
echo "main: walking demo (master on port $port); report /tmp/omni_gait_demo_tour.json, path /tmp/omni_gait_demo_tour.csv" >&2
roslaunch -p "$port" omni_gait demo.launch "$@"
