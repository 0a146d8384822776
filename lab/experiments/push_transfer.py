#!/usr/bin/python3
"""Does the balance feedback's push gain hold on robots other than the one it was tuned on?
The worst-phase push envelope (push_bisect.py's bisection over six phases of the step, stepping in
place, 0.05 s pushes at base_link, t0 12 s) open loop and with each --feedbacks file, on the nominal
robot and with one factor of tune_gait's randomization changed at a time (envelope.py's files:
servo gain, latency, floor friction, link masses, trunk centre of mass, supply voltage, backlash,
floor tilt), or on the second robot (kidsize: urdf/kidsize.urdf with its own set config/kidsize.yaml).

  /usr/bin/python3 lab/experiments/push_transfer.py [--cases nominal,gain=0.75,latency=12,...]
      [--feedbacks config/feedback_balance.yaml,...] [--dirs forward,backward,left,right] [--json F]
Prints one line per case, feedback and direction (worst and best phase [N s]), then a table.
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

import envelope
import probe
import push_bisect

FACTORS = [f[0] for f in envelope.FACTORS]


KIDSIZE = ['--urdf', os.path.join(probe.PKG, 'urdf', 'kidsize.urdf'), '--robot', os.path.join(probe.PKG, 'urdf', 'kidsize.yaml'),
           '--servo', os.path.join(probe.PKG, 'config', 'kidsize_servo.yaml')]


def case_files(case, tmp, config):
    """'nominal', 'factor=value' or 'kidsize' (the second robot with its own set config/kidsize.yaml)
    -> (walk_probe's robot arguments, the gait config)."""
    if case == 'kidsize':
        return KIDSIZE, os.path.join(probe.PKG, 'config', 'kidsize.yaml')
    if case == 'nominal':
        servo, sim, urdf = envelope.servo_file(tmp), envelope.sim_file(tmp), envelope.URDF
    else:
        factor, _, value = case.partition('=')
        if factor not in FACTORS:
            raise SystemExit("push_transfer: unknown factor '%s' (known: %s)" % (factor, ', '.join(FACTORS)))
        try:
            v = float(value)
        except ValueError:
            raise SystemExit("push_transfer: case '%s': the value is not a number" % case)
        servo, sim, urdf = envelope.files_for(factor, v, tmp)
    return ['--servo', servo, '--sim', sim, '--urdf', urdf], config


def worst_phase(direction, robot_args, feedback, a):
    cfg_args = robot_args + (['--feedback', feedback] if feedback else [])
    times = push_bisect.push_times(a.t0, push_bisect.gait_cycle(a.config, cfg_args), a.phases)
    survived = [push_bisect.bisect(direction, t, a, cfg_args)[0] for t in times]
    return min(survived), max(survived)


def main():
    ap = push_bisect.arguments()
    ap.description = __doc__
    ap.set_defaults(t0=12.0)
    ap.add_argument('--cases', default='nominal,gain=0.75,gain=1.5,latency=12,mu=0.5,masses=1.1,com=1,com=-1')
    ap.add_argument('--feedbacks', default='config/feedback_balance.yaml',
                    help='comma-separated feedback files compared with open loop')
    a = ap.parse_args()
    a.walk = '0,0,0'
    # (walk_probe's --feedback file or '' for open loop, its label)
    feedbacks = [('', 'open loop')] + [(os.path.abspath(f), os.path.relpath(os.path.abspath(f), probe.PKG))
                                       for f in a.feedbacks.split(',') if f]
    for f, _ in feedbacks[1:]:
        if not os.path.isfile(f):
            raise SystemExit("push_transfer: no feedback file '%s'" % f)
    dirs = a.dirs.split(',')
    for d in dirs:
        if d not in push_bisect.DIRS:
            raise SystemExit("push_transfer: unknown direction '%s'" % d)
    cases = a.cases.split(',')
    rows = []
    for case in cases:
        tmp = tempfile.mkdtemp(prefix='omni_gait_push_transfer_')
        try:
            robot, config = case_files(case, tmp, a.config)
            ca = argparse.Namespace(**dict(vars(a), config=config))
            for fb, label in feedbacks:
                for d in dirs:
                    lo, hi = worst_phase(d, robot, fb, ca)
                    rows.append({'case': case, 'feedback': label, 'direction': d, 'worst': lo, 'best': hi})
                    print('%-12s %-32s %-9s worst %.2f  best %.2f N s' % (case, label, d, lo, hi), flush=True)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    cell = {(r['case'], r['feedback'], r['direction']): '%.1f (%.1f)' % (r['worst'], r['best']) for r in rows}
    print('\n| robot | feedback | ' + ' | '.join(dirs) + ' |')
    print('|---|---|' + '---|' * len(dirs))
    for case in cases:
        for _, label in feedbacks:
            print('| %s | %s | %s |' % (case, label, ' | '.join(cell[case, label, d] for d in dirs)))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump({'args': vars(a), 'rows': rows}, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
