#!/bin/bash
# The README's direction check (walk_probe, open loop): 2 s stepping in place, then 30 s (forward 60 s)
# at gait velocity 1 in each direction, plus the curve.  [CONFIG=GAIT.yaml] lab/experiments/directions.sh [extra options]
set -u
here=$(cd "$(dirname "$0")" && pwd); pkg=$(cd "$here/../.." && pwd)
wp=${WALK_PROBE:-$(source "$pkg/scripts/common.sh" && echo "$omni_gait_ws")/devel/lib/omni_gait/walk_probe}
for v in "1,0,0,60" "-1,0,0,30" "0,1,0,30" "0,-1,0,30" "0,0,1,30" "0,0,-1,30" "1,0,0.5,30"; do
  out=$("$wp" --config "${CONFIG:-$pkg/config/nimbro_op_sim.yaml}" --segment 0,0,0,2 --segment "$v" "$@")
  seg=$(echo "$out" | grep "^segment 1" | sed 's/^segment 1  //'); fell=$(echo "$out" | sed -n 's/^summary: fell \([a-z]*\) .*/\1/p')
  echo "$v: $seg  fell $fell"
done
