#!/usr/bin/env bash
# Installs what omni_gait needs from Debian 12 (apt; ROS 1 from Debian's own packages) when it is
# missing, then builds the catkin workspace. Prints the workspace path on its last line.
#   OMNI_GAIT_WS          workspace folder (default: ~/.cache/omni_gait/ws-<clone>, see common.sh)
#   OMNI_GAIT_CMAKE_ARGS  extra CMake arguments, e.g. -DOMNI_GAIT_BUILD_SIM=OFF
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$omni_gait_ws

pkgs=(g++ cmake make pkg-config ros-core-dev libroscpp-dev catkin python3-rostest librostest-dev
  rosbash python3-roslaunch python3-rostopic python3-rosparam python3-rosnode python3-rosservice
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev libstd-srvs-dev
  libros-rosgraph-msgs-dev libtf2-ros-dev libtf2-msgs-dev ros-message-generation ros-message-runtime
  libode-dev libassimp-dev liburdfdom-dev liburdfdom-tools libeigen3-dev libyaml-cpp-dev libgtest-dev
  libbenchmark-dev ros-robot-state-publisher python3-yaml python3-matplotlib python3-numpy
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-std-srvs python3-rosgraph-msgs
  python3-optuna python3-sqlalchemy python3-sklearn python3-psycopg2 pybind11-dev python3-dev python3-rosbag libnodeletlib-dev libnodeletlib-tools)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  aptlog=$(mktemp)
  if ! { $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq \
      --no-install-recommends "${missing[@]}"; } >"$aptlog" 2>&1; then
    tail -n 30 "$aptlog" >&2
    echo "setup: apt-get failed (log: $aptlog)" >&2
    exit 1
  fi
  echo "setup: installed (log: $aptlog)" >&2
fi

mkdir -p "$ws/src"
ln -sfn "$repo" "$ws/src/omni_gait"
cd "$ws"
log="$ws/build.log"
echo "setup: building $ws (log: $log)" >&2
# shellcheck disable=SC2086
if ! catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release ${OMNI_GAIT_CMAKE_ARGS:-} -j2 >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "setup: build failed (see $log)" >&2
  exit 1
fi
echo "$ws"
