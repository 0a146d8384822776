#!/usr/bin/env bash
# The main job: installs and builds (scripts/setup.sh), then prints the gait pattern of forward
# walking at full gait velocity as CSV (gait_pattern, two gait cycles at 100 Hz).
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$("$repo/scripts/setup.sh" | tail -n 1)
"$ws/devel/lib/omni_gait/gait_pattern" --config "$repo/config/dynaped.yaml" --gait-velocity 1,0,0 --ticks 140 "$@"
