#!/bin/bash
# 20 start/stop cycles (walk_probe, open loop): V~ = (vx, vy, vphi) for WALK s, then stop for STOP s, 20 times.
#   lab/experiments/start_stop.sh [extra walk_probe options, e.g. --soft-start]
# env: CONFIG (default config/nimbro_op_sim.yaml), WALK_PROBE (default: the workspace of scripts/setup.sh), CMDS (default "1,0,0 0.5,0,0"),
#      STOPS (default "1.5 2 2.3 2.5 3"), WALK (default 3)
set -u
here=$(cd "$(dirname "$0")" && pwd); pkg=$(cd "$here/../.." && pwd)
wp=${WALK_PROBE:-$(source "$pkg/scripts/common.sh" && echo "$omni_gait_ws")/devel/lib/omni_gait/walk_probe}
for cmd in ${CMDS:-1,0,0 0.5,0,0}; do
  for stop in ${STOPS:-1.5 2 2.3 2.5 3}; do
    args=""; for i in $(seq 20); do args="$args --segment $cmd,${WALK:-3} --segment stop,$stop"; done
    res=$("$wp" --config "${CONFIG:-$pkg/config/nimbro_op_sim.yaml}" $args "$@" | grep -E "^summary")
    fell=$(echo "$res" | sed -n 's/.*fell \([a-z]*\) .*/\1/p'); ft=$(echo "$res" | sed -n 's/.*fall_time \([-0-9.]*\) .*/\1/p')
    mt=$(echo "$res" | sed -n 's/.*max_tilt \([0-9.]*\) rad.*/\1/p')
    if [ "$fell" = yes ]; then
      cyc=$(awk -v t="$ft" -v w="${WALK:-3}" -v s="$stop" 'BEGIN{printf "%d", int(t/(w+s))+1}')
      echo "V~ $cmd walk ${WALK:-3} s stop $stop s $*: FELL at $ft s (cycle $cyc of 20)"
    else
      echo "V~ $cmd walk ${WALK:-3} s stop $stop s $*: 20/20 cycles, no fall, max_tilt $mt rad"
    fi
  done
done
