#!/usr/bin/env bash
# What the engine tick costs besides its trigonometry (issue 14's floor ratio): builds
# bench_engine twice from this checkout, as it is and with every trigonometric function of the
# tick replaced by one or two multiply-adds (detail::sinPoly(x) -> x, cosPolyQuarter(x) -> 1 - x/2,
# the libm fallbacks of sinPhase/cosHalfTurn/sinCos(N) removed, and eq. (9)'s asin and atan and eq.
# (2)'s acos by their arguments), and runs the ticks and both floors of each, alternating.
# The second build computes wrong joint angles on purpose: it only times the rest of the tick
# (Control Interface, start/stop, pattern sums, Leg Interface algebra, limits, output).
#
#   benchmark/tick_without_trig.sh [ROUNDS] [FLAGS...]     default: 2 rounds, -O3 (the project's)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
shift || true
flags=("$@")
[ ${#flags[@]} -eq 0 ] && flags=(-O3)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r include "$tmp/as_is"
cp -r include "$tmp/no_trig"
/usr/bin/python3 - "$tmp/no_trig/omni_gait" <<'EOF'
import sys
root = sys.argv[1]
def patch(name, pairs):
    path = root + '/' + name
    s = open(path).read()
    for old, new in pairs:
        if old not in s:
            sys.exit('tick_without_trig.sh: %s no longer contains %r: update the script' % (name, old))
        s = s.replace(old, new)
    open(path, 'w').write(s)
patch('detail/fast_trig.h', [
    ('inline double sinPoly(double x) {', 'inline double sinPoly(double x) { return x;'),
    ('inline double cosPolyQuarter(double x) {', 'inline double cosPolyQuarter(double x) { return 1.0 - 0.5 * x;'),
    ('  if (!(a <= M_PI)) return std::sin(x);', ''),
    ('  if (!(x >= 0.0 && x <= M_PI)) return std::cos(x);', ''),
    ('  if (!(std::fabs(x) <= M_PI / 4)) {\n    *s = std::sin(x);\n    *c = std::cos(x);\n    return;\n  }', ''),
    ('  if (!small) {\n    for (int i = 0; i < N; ++i) sinCos(x[i], &s[i], &c[i]);\n    return;\n  }', ''),
])
patch('leg_interface.h', [
    ('*pitch_out = std::asin(std::clamp(-vpx, -1.0, 1.0));', '*pitch_out = std::clamp(-vpx, -1.0, 1.0);'),
    ('*roll_out = -vz > 0.0 ? std::atan(vpy / -vz) : std::atan2(vpy, -vz);', '*roll_out = vpy * -vz;'),
    ('alpha = beta = std::acos(1.0 - eta);', 'alpha = beta = (1.0 - eta);'),
])
EOF
for v in as_is no_trig; do
  g++ "${flags[@]}" -DNDEBUG -std=gnu++17 -I"$tmp/$v" -I/usr/include/eigen3 benchmark/bench_engine.cpp \
    -lbenchmark -lpthread -o "$tmp/bench_$v"
done
echo "flags: ${flags[*]}; load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; ++r)); do
  for v in as_is no_trig; do
    echo "round $r, $v:"
    "$tmp/bench_$v" --benchmark_filter='TickOmni|TickRandom|TickPure|TrigFloor' --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only 2>/dev/null | grep median | awk '{printf "  %-36s %8s %s\n", $1, $4, $5}'
  done
done
