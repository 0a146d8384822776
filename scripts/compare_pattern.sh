#!/bin/bash
# Compares two gait_pattern binaries bit for bit (%.17g CSV, stderr and exit status) over Table I
# and the shipped configs, nine gait velocities, start/stop, three tick lengths and --pure, e.g.
# the base commit's against a branch's, to show a change leaves the open-loop engine unchanged:
#   scripts/compare_pattern.sh OLD/gait_pattern NEW/gait_pattern
# Prints one line per run and "N runs, M different"; exit status 1 when any run differs.
set -u
[ $# -eq 2 ] || { echo "usage: $0 OLD_GAIT_PATTERN NEW_GAIT_PATTERN" >&2; exit 2; }
OLD=$1 NEW=$2
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
n=0 bad=0
run() {
  "$OLD" "$@" > "$TMP/a.csv" 2> "$TMP/a.err"; ra=$?
  "$NEW" "$@" > "$TMP/b.csv" 2> "$TMP/b.err"; rb=$?
  n=$((n + 1))
  if cmp -s "$TMP/a.csv" "$TMP/b.csv" && cmp -s "$TMP/a.err" "$TMP/b.err" && [ $ra = $rb ]; then
    echo "same ($(wc -l < "$TMP/b.csv") rows, md5 $(md5sum < "$TMP/b.csv" | cut -c1-12)): $*"
  else
    echo "DIFFERENT: $*"
    bad=$((bad + 1))
  fi
}
for cfg in "" "--config $SRC/config/dynaped.yaml" "--config $SRC/config/nimbro_op_sim.yaml" \
           "--config $SRC/config/nimbro_op_sim_compliant.yaml"; do
  for v in 0,0,0 1,0,0 -1,0,0 0,1,0 0,-1,0 0,0,1 0.5,0.2,-0.3 1,1,1 -0.7,0.4,0.9; do
    # shellcheck disable=SC2086
    {
      run $cfg --gait-velocity $v --ticks 3000
      run $cfg --gait-velocity $v --ticks 2000 --stop-at 900
      run $cfg --gait-velocity $v --ticks 1500 --dt 0.004
      run $cfg --gait-velocity $v --ticks 600 --dt 0.02 --stop-at 300
      run $cfg --pure --gait-velocity $v --ticks 1500
    }
  done
done
run --param-ranges
echo "$n runs, $bad different"
[ $bad -eq 0 ]
