#!/usr/bin/env bash
# The board experiment over the board's position: walk_probe, 2 s stepping in place, then
# DURATION s (default 16) forward at gait velocity VX, with a 0.3 m deep, 1 m wide board of height
# H [m] whose front edge is at each of EDGES [m]. A board counts as crossed when the trunk passes its
# far edge by 0.05 m while still over it sideways (|y| < 0.45 m) and before any fall.
#
#   lab/experiments/board_sweep.sh H VX [walk_probe options...]
#   e.g. lab/experiments/board_sweep.sh 0.02 0.4018 --feedback lab/studies/feedback_board/feedback_board.yaml \
#          --feedback-from 0.01 --reference lab/studies/feedback_board/feedback_board_reference.yaml
# Environment: EDGES (default "0.50 0.53 0.56 0.59 0.62 0.65 0.68 0.71 0.80 0.95"), DURATION,
# CONFIG (default config/nimbro_op_sim.yaml). Run after `source scripts/env.sh`.
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 2 ] || { sed -n 2,11p "$0"; exit 2; }
h=$1
vx=$2
shift 2
edges=${EDGES:-"0.50 0.53 0.56 0.59 0.62 0.65 0.68 0.71 0.80 0.95"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
crossed=0
n=0
for e in $edges; do
  c=$(/usr/bin/python3 -c "print($e + 0.15)")
  z=$(/usr/bin/python3 -c "print($h / 2)")
  rosrun omni_gait walk_probe --config "${CONFIG:-config/nimbro_op_sim.yaml}" --segment 0,0,0,2 --segment "$vx,0,0,${DURATION:-16}" \
    --obstacle "0.3,1.0,$h,$c,0,$z" --trace "$tmp/trace.csv" --json "$tmp/probe.json" "$@" > "$tmp/out.txt" ||
    grep -q '^summary: fell yes' "$tmp/out.txt" || { cat "$tmp/out.txt" >&2; exit 1; }  # a fall exits 1
  line=$(/usr/bin/python3 - "$tmp/trace.csv" "$tmp/probe.json" "$e" <<'EOF'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
r = json.load(open(sys.argv[2]))
edge = float(sys.argv[3])
past = next((row for row in rows if float(row['x']) > edge + 0.3 + 0.05), None)
ok = past is not None and abs(float(past['y'])) < 0.45
print('%d edge %.3f m: %s  fell %s  final x %.2f y %.2f yaw %.2f rad' % (
    ok, edge, 'crossed at t %s s' % past['t'] if ok else 'not crossed', 'yes' if r['fell'] else 'no',
    r['final_pose']['x'], r['final_pose']['y'], r['final_pose']['yaw']))
EOF
)
  echo "${line#? }"
  crossed=$((crossed + ${line%% *}))
  n=$((n + 1))
done
echo "board $h m at gait velocity $vx: crossed at $crossed of $n edges"
