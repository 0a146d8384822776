#!/bin/bash
# Reproduces the walk_probe experiments of issue 5 and the figures docs/figures/fig5_tracking*.png and
# docs/figures/path_tour.png (open loop, in-process, deterministic; about 10 minutes of CPU on this machine).
#   bash lab/experiments/run_all.sh [OUTDIR]      (default OUTDIR /tmp/omni_gait_experiments)
# walk_probe: $WALK_PROBE, default the workspace of scripts/setup.sh (scripts/common.sh).
set -eu
export PATH=/usr/bin:$PATH
here=$(cd "$(dirname "$0")" && pwd); pkg=$(cd "$here/../.." && pwd); cd "$pkg"
out=${1:-/tmp/omni_gait_experiments}; mkdir -p "$out"
export WALK_PROBE=${WALK_PROBE:-$(source "$pkg/scripts/common.sh" && echo "$omni_gait_ws")/devel/lib/omni_gait/walk_probe}
wp=$WALK_PROBE; cfg=config/nimbro_op_sim.yaml

echo "== figures"
"$wp" --config $cfg --segment 0,0,0,2 --segment 1,0,0,10 --trace "$out/fig5.csv" --json "$out/fig5.json" | tail -2
scripts/plot_tracking.py "$out/fig5.csv" docs/figures/fig5_tracking.png --t0 9 --t1 12 \
  --title "Right leg during forward walking at full gait velocity (simulation, compliance slope 32, knees 8)"
"$wp" --config $cfg --preset stiff --segment 0,0,0,2 --segment 1,0,0,10 --trace "$out/fig5_stiff.csv" --json "$out/fig5_stiff.json" | tail -2
scripts/plot_tracking.py "$out/fig5_stiff.csv" docs/figures/fig5_tracking_stiff.png --t0 9 --t1 12 \
  --title "Right leg during forward walking at full gait velocity (simulation, stiff preset: slope 4, margin 0)"
"$wp" --config $cfg --segment 1,0,0,10 --segment 0,1,0,10 --segment 0,0,1,10 --segment 1,0,0.5,10 --segment stop,10 \
  --trace "$out/tour.csv" --json "$out/tour.json"
scripts/plot_path.py "$out/tour.csv" docs/figures/path_tour.png \
  --labels "forward V~ (1,0,0);sideways left (0,1,0);turn left (0,0,1);curve (1,0,0.5);stop" \
  --title "Trunk path, demo tour, 10 s per segment (walk_probe, open loop, nimbro_op_sim.yaml): no fall"

echo "== directions at gait velocity 1"
lab/experiments/directions.sh
echo "== pushes while walking in place (compliant, stiff, C6 = 0.005 + C3 = 0.01)"
/usr/bin/python3 lab/experiments/push_bisect.py --json "$out/push_compliant.json" | grep -E "min|command"
/usr/bin/python3 lab/experiments/push_bisect.py --preset stiff --json "$out/push_stiff.json" | grep -E "min|command"
/usr/bin/python3 lab/experiments/push_bisect.py --param C6=0.005 --param C3=0.01 --json "$out/push_c6c3.json" | grep -E "min|command"
lab/experiments/directions.sh --param C6=0.005 --param C3=0.01
echo "== 2 cm board"
for v in 0.25 0.5 0.75 1.0; do
  echo "V~ $v: $("$wp" --config $cfg --segment 0,0,0,1 --segment $v,0,0,15 --obstacle 0.3,1.0,0.02,0.5,0,0.01 | tail -1)" || true
done
echo "== 20 start/stop cycles: as is, then with the emulated engine changes"
CMDS="1,0,0 0.5,0,0" lab/experiments/start_stop.sh
CMDS="1,0,0 0.5,0,0" lab/experiments/start_stop.sh --soft-start --start-in-place --finish-stop
