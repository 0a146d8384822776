#!/usr/bin/env bash
# The sanitizer runs of scripts/test.sh, after its catkin build and run_tests (or alone):
#   asan  the gtests built with -fsanitize=address,undefined: test_engine, test_gait_controller, test_node_units,
#         test_faults_units, test_sim, test_check_robot, test_gait_pattern_cli (and the programs
#         the last two run, gait_pattern and check_robot, built the same way); LeakSanitizer on.
#   tsan  the node's threaded parts built with -fsanitize=thread: test_node_units (RealtimeBuffer,
#         SpscQueue, Wakeup, InlineCallbackQueue across threads), and nodelet_host with
#         omni_gait/SimNodelet + omni_gait/GaitNodelet lock-stepped in one process
#         (test/sanitizers/tsan_nodelets.test), once with ~tick_on_clock (the tick in the thread
#         that delivers /clock) and once without (control thread, publisher thread, parameter
#         thread), test_sim_node checking them.
# Each variant is a second build of the same source in its own folders of the workspace
# ($ws/build_asan + $ws/devel_asan, $ws/build_tsan + $ws/devel_tsan), RelWithDebInfo with
# -DOMNI_GAIT_SANITIZE=... (CMakeLists.txt), of only the targets its runs need. RelWithDebInfo at
# -O1 -g1 (line tables: file and line in every report) instead of its -O2 -g: the largest test
# file then, test/engine/test_feedback.cpp (since split per header), compiled in 42 s of CPU instead of 109 s under
# address,undefined.
# Results go into the main results folder, $ws/build/test_results/omni_gait/, as asan-*.xml and
# tsan-*.xml (scripts/count_results.py counts them): each program's own test cases, and per run a
# case Sanitizer.<variant>_<run> that fails when the run's exit status is not 0 or any of its
# processes wrote a sanitizer report. The reports: $ws/sanitize/<variant>/<run>/report.<pid>.
# Suppressions (each with its reason): test/sanitizers/lsan.supp, test/sanitizers/tsan.supp.
#   bash scripts/sanitize.sh [asan] [tsan] [-- gtest arguments]   (default: asan tsan)
#   OMNI_GAIT_WS          the workspace (default: scripts/common.sh's), built by scripts/setup.sh first
#   OMNI_GAIT_CMAKE_ARGS  as for scripts/setup.sh (kept in the builds' caches, as there); the runs
#                         whose targets a configuration lacks (-DOMNI_GAIT_BUILD_SIM=OFF) are left out
#   OMNI_GAIT_{ASAN,LSAN,UBSAN,TSAN}_OPTIONS  appended to the sanitizers' options below
# Exit status 0 only when every run passed.
set -euo pipefail
# shellcheck source=scripts/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
repo=$omni_gait_repo
ws=$omni_gait_ws
results=$ws/build/test_results/omni_gait
supp=$repo/test/sanitizers

asan_tests=(test_engine test_gait_controller test_node_units test_faults_units test_sim test_check_robot test_gait_pattern_cli)
tsan_tests=(test_node_units)
# Left out under AddressSanitizer (as in the main run, not sanitized): 10 000 random parameter sets
# through the same engine code that the other Continuity and Properties cases run, 248 s under
# the sanitizers (126 s unsanitized) of test_engine's 286 s.
declare -A filters=([asan-test_engine]=-Continuity.NoJointFasterThanItsPhysicalBoundOnTenThousandAcceptedSets)
tsan_targets=(test_node_units nodelet_host omni_gait_nodelets test_sim_node)

variants=()
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    asan | tsan) variants+=("$1") ;;
    --) shift; extra=("$@"); break ;;
    *) echo "sanitize.sh: unknown argument '$1' (asan, tsan, -- gtest arguments)" >&2; exit 2 ;;
  esac
  shift
done
[ ${#variants[@]} -gt 0 ] || variants=(asan tsan)
if [ ! -d "$ws/src/omni_gait" ]; then
  echo "sanitize.sh: no workspace at $ws (run scripts/setup.sh first)" >&2
  exit 2
fi
mkdir -p "$results"
failed=0

# build VARIANT SANITIZERS TARGET...: configures (when needed) $ws/build_VARIANT and builds those
# TARGETs that the configuration has (OMNI_GAIT_CMAKE_ARGS as for the main build, e.g.
# -DOMNI_GAIT_BUILD_SIM=OFF), which become $built.
built=()
build() {
  local variant=$1 sanitizers=$2
  shift 2
  local log=$ws/sanitize/$variant/build/output.log t0 status=0 t
  t0=$(date +%s)
  mkdir -p "$ws/sanitize/$variant/build"
  # Its own build and devel space; nothing of the main build's devel space on the prefix path.
  # shellcheck disable=SC2206
  local cmd=(env -u CMAKE_PREFIX_PATH -u ROS_PACKAGE_PATH catkin_make --source "$ws/src"
    --build "$ws/build_$variant" -DCATKIN_DEVEL_PREFIX="$ws/devel_$variant"
    -DCMAKE_INSTALL_PREFIX="$ws/install_$variant" -DPYTHON_EXECUTABLE=/usr/bin/python3
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
    -DOMNI_GAIT_SANITIZE="$sanitizers" -DCATKIN_ENABLE_TESTING=ON ${OMNI_GAIT_CMAKE_ARGS:-})
  built=()
  if (cd "$ws" && "${cmd[@]}" help) >"$log" 2>&1; then
    for t in "$@"; do
      grep -qx "\.\.\. $t" "$log" && built+=("$t")
    done
    echo "sanitize: building $variant (-fsanitize=$sanitizers): ${built[*]} (log: $log)" >&2
    [ ${#built[@]} -eq 0 ] || (cd "$ws" && "${cmd[@]}" -j2 "${built[@]}") >>"$log" 2>&1 || status=$?
  else
    status=$?
  fi
  if [ "$status" != 0 ]; then
    tail -n 40 "$log" >&2
    echo "sanitize: the $variant build failed (see $log)" >&2
    verdict "$variant" build "$status" "$(($(date +%s) - t0))"  # a failed case: the run counts as failed
    return 1
  fi
  echo "sanitize: $variant built in $(($(date +%s) - t0)) s" >&2
}

# The options of every sanitizer run; reports go to files under $1 (also from child processes).
# OMNI_GAIT_ASAN_OPTIONS etc. are appended (a later option wins: halt_on_error=0 shows them all).
sanitizer_env() {
  local dir=$1
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:log_path=$dir/report${OMNI_GAIT_ASAN_OPTIONS:+:$OMNI_GAIT_ASAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${OMNI_GAIT_LSAN_OPTIONS:+:$OMNI_GAIT_LSAN_OPTIONS}"
  # UndefinedBehaviorSanitizer beside AddressSanitizer (GCC: two runtimes) ignores log_path and
  # writes to stderr: its exit status 86 tells the CLI tests' runs of gait_pattern and check_robot
  # apart from theirs, verdict() finds the test program's own report in its output.
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=$dir/report${OMNI_GAIT_UBSAN_OPTIONS:+:$OMNI_GAIT_UBSAN_OPTIONS}"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$dir/report${OMNI_GAIT_TSAN_OPTIONS:+:$OMNI_GAIT_TSAN_OPTIONS}"
}

# verdict VARIANT RUN STATUS SECONDS: writes the case Sanitizer.VARIANT_RUN (failed on a non-zero
# STATUS or a report) into $results/VARIANT-RUN-sanitizer.xml and says how the run went.
verdict() {
  local variant=$1 run=$2 status=$3 seconds=$4 dir=$ws/sanitize/$1/$2
  local reports=()
  grep -A 30 "runtime error:" "$dir/output.log" >"$dir/report.ubsan" 2>/dev/null || rm -f "$dir/report.ubsan"
  mapfile -t reports < <(find "$dir" -maxdepth 1 -name 'report.*' | sort)
  /usr/bin/python3 - "$results/$variant-$run-sanitizer.xml" "$variant" "$run" "$status" "$seconds" \
    "$dir/output.log" "${reports[@]}" <<'EOF'
import sys
from xml.sax.saxutils import escape, quoteattr
out, variant, run, status, seconds, output, *reports = sys.argv[1:]
text = ""
for r in reports:
    with open(r, errors="replace") as f:
        text += f"--- {r}\n" + "".join(f.readlines()[:80])
if status != "0" and not reports:
    with open(output, errors="replace") as f:
        text = f"exit status {status}, no sanitizer report; the run's last lines:\n" + "".join(f.readlines()[-40:])
name = quoteattr(f"{variant}_{run}")
bad = status != "0" or reports
case = f'<testcase classname="Sanitizer" name={name} time="{seconds}"'
case += f'><failure message={quoteattr(f"exit status {status}, {len(reports)} report file(s)")}>{escape(text)}</failure></testcase>' if bad else "/>"
with open(out, "w") as f:
    f.write(f'<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="Sanitizer" tests="1" failures="{int(bool(bad))}">{case}</testsuite>\n')
EOF
  if [ "$status" = 0 ] && [ ${#reports[@]} -eq 0 ]; then
    echo "sanitize: $variant $run passed in $seconds s" >&2
  else
    echo "sanitize: $variant $run FAILED (exit status $status, ${#reports[@]} report(s) in $dir, output: $dir/output.log)" >&2
    [ ${#reports[@]} -eq 0 ] || head -n 30 "${reports[0]}" >&2
    failed=1
  fi
}

# run VARIANT RUN COMMAND...: COMMAND in the variant's devel space under the sanitizers' options.
run() {
  local variant=$1 run=$2
  shift 2
  local dir=$ws/sanitize/$variant/$run t0 status=0
  t0=$(date +%s)
  rm -rf "$dir"
  mkdir -p "$dir"
  (
    set +u
    # shellcheck disable=SC1090,SC1091
    source "$ws/devel_$variant/setup.bash"
    set -u
    sanitizer_env "$dir"
    cd "$dir"
    "$@"
  ) >"$dir/output.log" 2>&1 || status=$?
  verdict "$variant" "$run" "$status" "$(($(date +%s) - t0))"
}

gtests() {
  local variant=$1 t
  shift
  for t in "$@"; do
    local filter=${filters[$variant-$t]:-}
    run "$variant" "$t" "$ws/devel_$variant/lib/omni_gait/$t" --gtest_output="xml:$results/$variant-$t.xml" \
      ${filter:+--gtest_filter=$filter} ${extra[@]+"${extra[@]}"}
  done
}

for v in "${variants[@]}"; do
  t0=$(date +%s)
  case $v in
    asan)
      if build asan address,undefined "${asan_tests[@]}" && [ ${#built[@]} -gt 0 ]; then gtests asan "${built[@]}"; fi ;;
    tsan)
      if build tsan thread "${tsan_targets[@]}"; then
        [[ " ${built[*]} " != *" test_node_units "* ]] || gtests tsan "${tsan_tests[@]}"
        if [ ${#built[@]} -ne ${#tsan_targets[@]} ]; then
          echo "sanitize: tsan: no nodelets in this configuration (OMNI_GAIT_CMAKE_ARGS): their runs left out" >&2
          continue
        fi
        for t in tsan_nodelets_tick_on_clock tsan_nodelets_threads; do
          # rostest's own case (the launch) as tsan-<run>.xml, test_sim_node's as rosunit-<run>.xml
          run tsan "${t#tsan_}" rostest --results-base-dir "$ws/build/test_results" \
            --results-filename "$t.xml" "$repo/test/sanitizers/$t.test"
        done
      fi ;;
  esac
  echo "sanitize: $v took $(($(date +%s) - t0)) s" >&2
done
exit $failed
