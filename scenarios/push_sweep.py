#!/usr/bin/env python3
"""Largest push survived while walking in place, per direction, by bisection with run_scenario.

    scenarios/push_sweep.py [--servo compliant|stiff|both] [--hi 6] [--steps 5] [--at 4.0] [--jobs 2]

Each trial: step in place, at `at` s an impulse on base_link (world frame; the robot faces +x), then
4 s more; survived = no fall. Bisection assumes that a larger push is never easier, which holds only
roughly (the gait phase at the push matters); every trial is printed. Needs the built workspace
(source scripts/env.sh).
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.realpath(__file__))
RUNNER = os.path.join(os.path.dirname(os.path.dirname(HERE)), 'scripts', 'run_scenario')
DIRS = {'forward': (1, 0), 'backward': (-1, 0), 'left': (0, 1), 'right': (0, -1)}
SERVO = {'compliant': '', 'stiff': 'servo: {compliance_slope: 4, compliance_margin: 0}\n'}


def trial(servo, direction, impulse, at, tmp):
    ux, uy = DIRS[direction]
    name = '%s_%s_%.3f' % (servo, direction, impulse)
    path = os.path.join(tmp, name + '.yaml')
    with open(path, 'w') as f:
        f.write('duration: %g\n%scommands:\n  - {at: 0.0, walk_in_place: true}\n'
                'pushes:\n  - {at: %g, link: base_link, impulse: [%g, %g, 0.0]}\n' % (
                    at + 4.0, SERVO[servo], at, ux * impulse, uy * impulse))
    report = os.path.join(tmp, name + '.json')
    p = subprocess.run([sys.executable, RUNNER, path, '--report', report, '--quiet'],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        raise RuntimeError('%s: %s' % (name, p.stderr))
    with open(report) as f:
        r = json.load(f)
    return not r['fell'], r


def sweep(servo, direction, args, tmp):
    lo, hi = 0.0, args.hi
    log = []
    for _ in range(args.steps):
        mid = 0.5 * (lo + hi)
        ok, r = trial(servo, direction, mid, args.at, tmp)
        log.append((mid, ok, r['fall_time'], r['max_tilt']))
        if ok:
            lo = mid
        else:
            hi = mid
    return servo, direction, lo, hi, log


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--servo', default='both', choices=['compliant', 'stiff', 'both'])
    ap.add_argument('--hi', type=float, default=6.0)
    ap.add_argument('--steps', type=int, default=5)
    ap.add_argument('--at', type=float, default=4.0)
    ap.add_argument('--jobs', type=int, default=2)
    args = ap.parse_args()
    servos = ['compliant', 'stiff'] if args.servo == 'both' else [args.servo]
    tmp = tempfile.mkdtemp(prefix='omni_gait_push_sweep_')
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        futs = [ex.submit(sweep, s, d, args, tmp) for s in servos for d in DIRS]
        results = [f.result() for f in futs]
    print('servo      direction  largest survived [N s]  first fall [N s]  trials (impulse: survived / fall time)')
    for servo, direction, lo, hi, log in results:
        trials = ', '.join('%.3f: %s' % (m, 'ok' if ok else 'fell %.2f s' % ft) for m, ok, ft, _ in log)
        print('%-10s %-10s %8.3f                %8.3f          %s' % (servo, direction, lo, hi, trials))


if __name__ == '__main__':
    main()
