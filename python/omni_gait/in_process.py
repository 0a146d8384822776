"""The in-process backend of run_scenario (--in-process, tune_gait): the scenario in walk_probe's run.

--in-process runs the same scenario without ROS in walk_probe's run (src/tools/walk_probe_run.cpp:
the gait engine and the simulator core, the same config loaders and overrides), called in this
process through the binding (omni_gait._omni_gait.walk_run, with the GIL released): the run is
handed over as data (scenario.probe_run: the merged configs as YAML text, the segments, pushes and
obstacles) and its trace comes back as columns (numpy arrays by name), its report as values; no
files unless asked (keep). Command i drives the engine from control tick max(1, tick_of(at)) on
with cmd_vel / max_velocity as gait velocity (gait_node's mapping; a zero command without
walk_in_place stops), pushes and obstacles as in sim_node. The report has the same schema
("backend": "in-process"); test_scenarios.py checks that both backends agree. About 2.3 times
faster than through ROS; tune_gait uses it.
"""
import json
import math
import os
import sys
import tempfile
import time

import yaml

from . import _omni_gait
from .report import Recorder
from .robot import as_robot
from .scenario import DT, MERGED_NAMES, PROG, merged_configs, probe_arguments, probe_run, tick_of


def keep_files(run, res, s, robot, configs):
    """run_scenario --keep-logs: the merged configs, the run description (run.json), the same run
    as walk_probe's command line (command.txt), trace.csv and probe.json in a new folder; returns it."""
    tmp = tempfile.mkdtemp(prefix='omni_gait_probe_')
    paths = [os.path.join(tmp, n) for n in MERGED_NAMES]
    for path, data in zip(paths, configs):
        with open(path, 'w') as f:
            yaml.safe_dump(data, f)
    servo_path, gait_path, sim_path = paths
    with open(os.path.join(tmp, 'command.txt'), 'w') as f:
        f.write(' '.join(['walk_probe'] + probe_arguments(s, gait_path, servo_path, sim_path, robot)) + '\n')
    # The description with the kept files in place of the texts: walk_run(json.load(...)) runs it again.
    files = {k: v for k, v in run.items() if not k.endswith('_text')}
    files.update(config=gait_path, servo=servo_path, sim=sim_path)
    if 'feedback' in files:
        files['feedback'] = gait_path
    with open(os.path.join(tmp, 'run.json'), 'w') as f:
        json.dump(files, f, indent=1)
    for name, key in (('trace.csv', 'csv'), ('probe.json', 'json')):
        with open(os.path.join(tmp, name), 'w') as f:
            f.write(res[key])
    return tmp


def recorder(s, fall, res):
    """The Recorder of the run's ground truth and gait states (walk_run's trace columns) and fall."""
    probe, tr = res['report'], res['trace']
    r = Recorder(s, fall[0], fall[1], True)
    K = tick_of(s['duration'])
    cols = [tr[c].tolist() for c in ('t', 'x', 'y', 'z', 'yaw', 'tilt', 'tau', 'state')]
    for t, x, y, z, yaw, tilt, tau, state in zip(*cols):
        k = int(round(t / DT))
        # Row k: the ground truth after k ticks, and the gait state of tick k - 1 (walk_probe's
        # step k - 1 ran from (k - 1) DT): gait_node's state of tick k - 1 in a ROS run.
        if k <= K:
            r.gt[k] = (x, y, z, yaw, tilt)
        r.states[k - 1] = (tau, int(state))
    if probe['fell'] and int(round(probe['fall_time'] / DT)) <= K:
        r.fall_k = int(round(probe['fall_time'] / DT))
        r.fall_reason = probe.get('fall_reason')
    return r


def run_in_process(s, pkg, robot, gait_config, quiet, timeout, fall, keep):
    """Runs scenario s on `robot` (a Robot, or a URDF path) in walk_probe's run (fall: fall_criteria());
    returns (report in run_scenario's schema, the Runner holding the ground truth). keep: the
    merged config files, the run description, walk_probe's command line, trace.csv and probe.json
    stay in a folder (named on standard error)."""
    robot = as_robot(robot, pkg)
    configs = merged_configs(pkg, s, gait_config, robot)
    run = probe_run(s, *configs, robot)
    t0 = time.time()
    try:
        res = _omni_gait.walk_run(run, timeout=timeout, csv=keep, json=keep)
    except ValueError as e:
        raise RuntimeError(str(e))
    wall = time.time() - t0
    if keep:
        print('%s: files kept in %s' % (PROG, keep_files(run, res, s, robot, configs)), file=sys.stderr)
    if not quiet:
        for line in res['stdout'].splitlines():
            print('%s: walk_probe: %s' % (PROG, line), flush=True)
    probe = res['report']
    r = recorder(s, fall, res)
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
    return rep, r
