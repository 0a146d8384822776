# Source this (bash): `source scripts/env.sh` puts Debian's Python first on PATH and sources the
# built workspace, so that rosrun, roslaunch, rostopic and rosparam find omni_gait.
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
if [ -f "$omni_gait_ws/devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$omni_gait_ws/devel/setup.bash"
  echo "omni_gait workspace: $omni_gait_ws" >&2
else
  echo "omni_gait: no built workspace at $omni_gait_ws; run scripts/main.sh or scripts/setup.sh first" >&2
fi
