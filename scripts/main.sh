#!/usr/bin/env bash
# The main job: installs and builds (scripts/setup.sh), then prints the gait pattern of forward
# walking at full gait velocity as CSV (gait_pattern, two gait cycles at 100 Hz).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ws=$("$repo/scripts/setup.sh" | tail -n 1)
"$ws/devel/lib/omni_gait/gait_pattern" --config "$repo/config/dynaped.yaml" --gait-velocity 1,0,0 --ticks 140 "$@"
