# Sourced by the other scripts: the repository, the catkin workspace and Debian's Python first.
# The workspace lives outside the repository (a workspace inside its own package makes a
# symlink loop for rosrun and rospack): $OMNI_GAIT_WS, or one per clone under ~/.cache/omni_gait.
omni_gait_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
omni_gait_ws=${OMNI_GAIT_WS:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/omni_gait/ws-$(basename "$omni_gait_repo")-$(printf '%s' "$omni_gait_repo" | md5sum | cut -c1-8)}
# ROS keeps its logs under ROS_HOME (default ~/.ros): also where HOME is unset.
export ROS_HOME=${ROS_HOME:-${HOME:-/tmp}/.ros}
# ROS tools must run on Debian's interpreter, not on a pyenv python3 earlier on PATH.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
