#!/bin/bash
# bumps_sweep.sh [HEIGHT...]: the bumps scenario (scenarios/make_bumps.py) for seeds 1-10 at
# each maximum bump height [m] (default 0.005 0.003), in-process, open loop and with
# lab/studies/feedback_sagittal/feedback_sagittal.yaml (or $FEEDBACK, a file with a feedback: map); one line per run, then
# per height and mode how many fell.
# Run from the repository root after `source scripts/env.sh`. About 2 s per run.
set -u
heights=("$@"); [ ${#heights[@]} -gt 0 ] || heights=(0.005 0.003)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for h in "${heights[@]}"; do
  for mode in open feedback; do
    fell=()
    for seed in $(seq 1 10); do
      f=$tmp/bumps_${h}_$seed.yaml
      python3 scenarios/make_bumps.py --seed "$seed" --max-height "$h" > "$f"
      extra=(); [ $mode = feedback ] && extra=(--feedback "${FEEDBACK:-test/fixtures/feedback_sagittal.yaml}")
      line=$(python3 scripts/run_scenario "$f" --in-process --quiet --report "$tmp/r.json" "${extra[@]}" | grep '^fell')
      echo "height $h m, seed $seed, $mode: ${line%%   sim*}"
      case $line in "fell: YES"*) fell+=("$seed");; esac
    done
    echo "== height $h m, $mode: fell ${#fell[@]} of 10 (seeds ${fell[*]:-none})"
  done
done
