"""The in-process backend of run_scenario (--in-process, tune_gait): the scenario in walk_probe's run.

--in-process runs the same scenario without ROS in walk_probe's run (src/tools/walk_probe_run.cpp:
the gait engine and the simulator core, the same config files and overrides), called in this
process through the binding (omni_gait._omni_gait.walk_probe, with the GIL released): command i
drives the engine from control tick max(1, tick_of(at)) on with cmd_vel / max_velocity as gait
velocity (gait_node's mapping; a zero command without walk_in_place stops), pushes and obstacles
as in sim_node. The report has the same schema ("backend": "in-process"); test_scenarios.py checks
that both backends agree. About 2.3 times faster than through ROS; tune_gait uses it.
"""
import json
import math
import os
import shutil
import sys
import tempfile
import time

from . import _omni_gait
from .report import Recorder
from .robot import as_robot
from .scenario import DT, PROG, probe_arguments, tick_of, write_merged_configs


def run_in_process(s, pkg, robot, gait_config, quiet, timeout, fall, keep):
    """Runs scenario s on `robot` (a Robot, or a URDF path) in walk_probe's run (fall: fall_criteria());
    returns (report in run_scenario's schema, the Runner holding the ground truth). keep: the
    merged config files, walk_probe's command line, trace.csv and probe.json stay in a folder."""
    robot = as_robot(robot, pkg)
    tmp = tempfile.mkdtemp(prefix='omni_gait_probe_')
    ok = False
    try:
        servo_path, gait_path, sim_path = write_merged_configs(tmp, pkg, s, gait_config, robot)
        args = probe_arguments(s, gait_path, servo_path, sim_path, robot)
        with open(os.path.join(tmp, 'command.txt'), 'w') as f:
            f.write(' '.join(['walk_probe'] + args) + '\n')
        t0 = time.time()
        try:
            res = _omni_gait.walk_probe(args, trace=True, report=True, timeout=timeout)
        except ValueError as e:
            raise RuntimeError(str(e))
        wall = time.time() - t0
        if keep:
            for name, key in (('trace.csv', 'trace'), ('probe.json', 'json')):
                with open(os.path.join(tmp, name), 'w') as f:
                    f.write(res[key])
        if not quiet:
            for line in res['stdout'].splitlines():
                print('%s: walk_probe: %s' % (PROG, line), flush=True)
        probe = json.loads(res['json'])
        r = Recorder(s, fall[0], fall[1], True)
        K = tick_of(s['duration'])
        for line in res['trace'].splitlines():
            c = line.split(',')
            if c[0] == 't':      # the header
                continue
            k = int(round(float(c[0]) / DT))
            # Row k: the ground truth after k ticks, and the gait state of tick k - 1 (walk_probe's
            # step k - 1 ran from (k - 1) DT): gait_node's state of tick k - 1 in a ROS run.
            if k <= K:
                r.gt[k] = (float(c[1]), float(c[2]), float(c[3]), float(c[4]), float(c[5]))
            r.states[k - 1] = (float(c[6]), int(c[14]))
        if probe['fell'] and int(round(probe['fall_time'] / DT)) <= K:
            r.fall_k = int(round(probe['fall_time'] / DT))
            r.fall_reason = probe.get('fall_reason')
        last = max(r.gt)
        if last not in r.states:   # fell: no step after the fall
            r.states[last] = r.states[last - 1]
        r.relayed = list(range(0, last))
        for p in probe['pushes']:
            r.push_results.append({'at': p['time'], 'link': p['link'], 'impulse': p['impulse'],
                                   'duration': p['duration'], 'applied_at': p['applied_at'],
                                   'success': bool(p['applied']), 'message': ''})
        rep = r.report(last, wall)
        te = probe['tracking_error']
        worst = max(te, key=lambda n: te[n]['max'])
        rep['tracking'] = {'rms': round(math.sqrt(sum(v['rms'] ** 2 for v in te.values()) / len(te)), 6),
                           'max': round(te[worst]['max'], 6), 'max_joint': worst,
                           'samples': last * len(te)}
        rep['backend'] = 'in-process'
        ok = True
        return rep, r
    finally:
        if ok and not keep:
            shutil.rmtree(tmp, ignore_errors=True)
        elif not ok:
            print('%s: files kept in %s' % (PROG, tmp), file=sys.stderr)
