"""tune_gait's command line (scripts/tune_gait); omni_gait.tune says what it does.

    rosrun omni_gait tune_gait SPEC.yaml [--trials N] [--workers N] [--storage URL] [--output DIR]
                                         [--verify ros|in-process|none] [--report-only] [--quiet] [--early-stop]
                                         [--urdf ROBOT.urdf] [--robot ROBOT.yaml] [--servo-config SERVO.yaml]

Exit status: 0 done, 1 the search failed (storage, every trial failed), 2 bad spec or options
(one line naming the field, nothing run). The checks before the study is opened:
omni_gait.tune.spec.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

from ..tools import find_script
from .output import fmt_time, monitor, verify, write_outputs
from .spec import PROG, SpecError, load_spec
from .study import counted, open_study, prepare, worker
from .trial import robot_arguments


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description='Tune the gait in simulation (see the file header).')
    ap.add_argument('spec')
    ap.add_argument('--trials', type=int, help='total number of trials of the study (overrides the spec)')
    ap.add_argument('--workers', type=int, help='worker processes on this machine (overrides the spec)')
    ap.add_argument('--storage', help='SQLite file or database URL (overrides the spec)')
    ap.add_argument('--output', help='output directory (overrides the spec)')
    ap.add_argument('--verify', help='ros, in-process or none (overrides the spec)')
    ap.add_argument('--report-only', action='store_true', help='write the outputs from the stored study, run nothing')
    ap.add_argument('--quiet', action='store_true', help='no progress lines')
    ap.add_argument('--urdf', help='the robot (overrides the spec\'s urdf; default urdf/omni_gait.urdf)')
    ap.add_argument('--robot', help='its robot description robot.yaml (overrides the spec\'s robot)')
    ap.add_argument('--servo-config', dest='servo_config',
                    help='its servo file (overrides the spec\'s servo_config; default config/servo.yaml)')
    ap.add_argument('--early-stop', dest='early_stop', action='store_true', default=None,
                    help='stop trials that can no longer become the best (overrides the spec\'s early_stop: false)')
    ap.add_argument('--worker-id', type=int, help=argparse.SUPPRESS)
    args, _ = ap.parse_known_args(argv)   # rosrun / roslaunch may add __name:= and __log:=
    try:
        spec = load_spec(args.spec, args)
    except SpecError as e:
        print('%s: %s: %s' % (PROG, args.spec, e), file=sys.stderr)
        return 2
    except (RuntimeError, subprocess.CalledProcessError) as e:
        print('%s: %s' % (PROG, e), file=sys.stderr)
        return 1

    if args.worker_id is not None:
        return worker(spec, args.worker_id)

    def on_term(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_term)

    try:
        study = open_study(spec, create=True)
    except Exception as e:  # noqa: BLE001 - cannot open or create the storage: one line
        print('%s: storage %s: %s' % (PROG, spec['storage'], str(e).splitlines()[0]), file=sys.stderr)
        return 1
    t0 = time.time()
    if not args.report_only:
        try:
            prepare(spec, study)
        except RuntimeError as e:
            print('%s: %s' % (PROG, e), file=sys.stderr)
            return 1
        n = sum(1 for t in study.get_trials(deepcopy=False) if counted(t))
        if not args.quiet:
            print('%s: study %r in %s: %d of %d trials done; %d worker%s, %s backend, %d scenarios, %d parameters' % (
                PROG, spec['study'], spec['storage'], n, spec['trials'], spec['workers'],
                '' if spec['workers'] == 1 else 's', spec['backend'], len(spec['scenarios']), len(spec['parameters'])),
                flush=True)
        os.makedirs(spec['output'], exist_ok=True)
        procs = []
        try:
            for i in range(spec['workers']):
                log = open(os.path.join(spec['output'], 'worker_%d.log' % i), 'a')
                cmd = [sys.executable, find_script('tune_gait'), spec['spec_path'], '--worker-id', str(i),
                       '--trials', str(spec['trials']), '--storage', spec['storage'], '--output', spec['output']] + \
                    robot_arguments(spec['base_robot']) + (['--early-stop'] if spec['early_stop'] else [])
                procs.append(subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT))
                time.sleep(0.5)   # staggered: the first worker takes the enqueued start config
            monitor(spec, procs, args.quiet, t0)
        except KeyboardInterrupt:
            # Ctrl-C reached the workers too (one process group); SIGTERM (to this process only) is
            # passed on. Each worker records its running trial as interrupted, to be run again.
            print('%s: interrupted; the study keeps its finished trials (run the command again to resume)' % PROG,
                  file=sys.stderr)
            for p in procs:
                if p.poll() is None:
                    p.send_signal(signal.SIGTERM)
            for p in procs:
                try:
                    p.wait(30)
                except subprocess.TimeoutExpired:
                    p.kill()
            return 130
    wall = time.time() - t0
    v = study.user_attrs.get('verified')
    if v and v['trials'] == len(study.get_trials(deepcopy=False)):   # verify's pick still stands
        best = write_outputs(spec, study, wall, chosen=study.trials[v['number']], note=v['note'])
    else:
        best = write_outputs(spec, study, wall)
    if best is None:
        print('%s: no trial was scored (see %s/trials.csv for the reasons)' % (PROG, spec['output']), file=sys.stderr)
        return 1
    if not args.quiet:
        print('%s: best trial #%d, score %.4f%s; outputs in %s (search %s)' % (
            PROG, best.number, best.value, '' if best.user_attrs.get('feasible') else ' (it fell: no trial without a fall)',
            spec['output'], fmt_time(wall)), flush=True)
    if spec['verify'] != 'none' and not args.report_only:
        verify(spec, study, spec['verify'], wall)
    return 0
