#!/usr/bin/env bash
# What the engine tick costs besides its trigonometry and its p-norm bound (issue 14's ratios):
# builds bench_engine from this checkout four times and runs the ticks and both floors of each,
# alternating:
#   as_is     the engine as it is;
#   no_trig   every trigonometric function of the tick replaced by one or two multiply-adds
#             (detail::sinPoly(x) -> x, cosPolyQuarter(x) -> 1 - x/2, the libm fallbacks of
#             sinPhase/cosHalfTurn/sinCos(N) removed, eq. (9)'s asin and atan and eq. (2)'s acos
#             by their arguments): the rest of the tick (Control Interface, start/stop, pattern
#             sums, Leg Interface algebra, limits, output);
#   no_root   the bound (20)'s p-th root s^(1/p) replaced by 0.7 + 0.3 s (a multiply-add);
#   no_bound  the whole bound (20) replaced by a clamp of the command to [-1, 1].
# All but as_is compute wrong joint angles or velocities on purpose: they only time what is left.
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
variants=(as_is no_trig no_root no_bound)
for v in "${variants[@]}"; do cp -r include "$tmp/$v"; done
/usr/bin/python3 - "$tmp" <<'EOF'
import sys
tmp = sys.argv[1]
def patch(variant, name, pairs):
    path = tmp + '/' + variant + '/omni_gait/' + name
    s = open(path).read()
    for old, new in pairs:
        if old not in s:
            sys.exit('tick_without_trig.sh: %s no longer contains %r: update the script' % (name, old))
        s = s.replace(old, new)
    open(path, 'w').write(s)
patch('no_trig', 'detail/fast_trig.h', [
    ('inline double sinPoly(double x) {', 'inline double sinPoly(double x) { return x;'),
    ('inline double cosPolyQuarter(double x) {', 'inline double cosPolyQuarter(double x) { return 1.0 - 0.5 * x;'),
    ('  if (!(a <= M_PI)) return std::sin(x);', ''),
    ('  if (!(x >= 0.0 && x <= M_PI)) return std::cos(x);', ''),
    ('  if (!(std::fabs(x) <= M_PI / 4)) {\n    *s = std::sin(x);\n    *c = std::cos(x);\n    return;\n  }', ''),
    ('  if (!small) {\n    for (int i = 0; i < N; ++i) sinCos(x[i], &s[i], &c[i]);\n    return;\n  }', ''),
])
patch('no_trig', 'leg_interface.h', [
    ('*pitch_out = std::asin(std::clamp(-vpx, -1.0, 1.0));', '*pitch_out = std::clamp(-vpx, -1.0, 1.0);'),
    ('*roll_out = -vz > 0.0 ? std::atan(vpy / -vz) : std::atan2(vpy, -vz);', '*roll_out = vpy * -vz;'),
    ('alpha = beta = std::acos(1.0 - eta);', 'alpha = beta = (1.0 - eta);'),
])
patch('no_root', 'control_interface.h', [
    ('p == 4.0 ? std::sqrt(std::sqrt(s)) : std::pow(s, 1.0 / p);', 'p == 4.0 ? std::sqrt(std::sqrt(s)) : (0.7 + 0.3 * s);'),
])
patch('no_bound', 'engine.h', [
    ('    bounded_target_ = boundVelocity(raw_target_, p);', '    bounded_target_ = raw_target_.cwiseMin(1.0).cwiseMax(-1.0);'),
])
EOF
for v in "${variants[@]}"; do
  g++ "${flags[@]}" -DNDEBUG -std=gnu++17 -I"$tmp/$v" -I/usr/include/eigen3 benchmark/bench_engine.cpp \
    -lbenchmark -lpthread -o "$tmp/bench_$v"
done
echo "flags: ${flags[*]}; load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; ++r)); do
  for v in "${variants[@]}"; do
    echo "round $r, $v:"
    "$tmp/bench_$v" --benchmark_filter='TickOmni|TickRandom|TickPure|TrigFloor' --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only 2>/dev/null | grep median | awk '{printf "  %-36s %8s %s\n", $1, $4, $5}'
  done
done
