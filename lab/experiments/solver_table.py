#!/usr/bin/python3
"""Solver settings against accuracy and speed (docs/simulator.md, "Solver settings"): walk_probe
forward, sideways and turning at gait velocity 1 (2 s in place, then --seconds) with each setting,
the achieved speed against the reference (the exact solver `step` at 1 ms), whether it fell, and the
real-time factor on one core (simulated seconds per CPU second of the walk_probe process: user +
system time, so that other load on the machine changes it little).

  /usr/bin/python3 lab/experiments/solver_table.py [--config GAIT.yaml] [--seconds 20] [--json F]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import yaml

import probe

# name: sim.yaml overrides (the rest: config/sim.yaml)
SETTINGS = [
    ('step 1 ms (reference)', {'solver': 'step', 'physics_dt': 0.001}),
    ('step 2 ms (default)', {'solver': 'step', 'physics_dt': 0.002}),
    ('step 2 ms, no gear friction regularization', {'solver': 'step', 'physics_dt': 0.002, 'friction_speed': 0.0}),
    ('step 4 ms', {'solver': 'step', 'physics_dt': 0.004}),
    ('quick 20 it., 2 ms', {'solver': 'quick', 'iterations': 20, 'physics_dt': 0.002}),
    ('quick 50 it., 2 ms', {'solver': 'quick', 'iterations': 50, 'physics_dt': 0.002}),
    ('quick 100 it., 2 ms', {'solver': 'quick', 'iterations': 100, 'physics_dt': 0.002}),
    ('quick 20 it., 1 ms', {'solver': 'quick', 'iterations': 20, 'physics_dt': 0.001}),
]
DIRECTIONS = [('forward', '1,0,0', 'vx'), ('sideways', '0,1,0', 'vy'), ('turning', '0,0,1', 'wz')]


def sim_file(overrides, tmp):
    with open(os.path.join(probe.PKG, 'config', 'sim.yaml')) as f:
        sim = yaml.safe_load(f)
    sim.update(overrides)
    path = os.path.join(tmp, 'sim_%d.yaml' % abs(hash(json.dumps(overrides, sort_keys=True))))
    with open(path, 'w') as f:
        yaml.safe_dump(sim, f)
    return path


def run(config, sim, direction, seconds, tmp):
    report = os.path.join(tmp, 'r.json')
    cmd = probe.command(['--sim', sim, '--segment', '0,0,0,2', '--segment', '%s,%g' % (direction, seconds),
                         '--json', report], config)
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, universal_newlines=True)
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):
        raise SystemExit('walk_probe failed (%d): %s\n%s' % (code, ' '.join(cmd), err))
    with open(report) as f:
        r = json.load(f)
    r['cpu'] = usage.ru_utime + usage.ru_stime
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--config', default=probe.CONFIG)
    ap.add_argument('--seconds', type=float, default=20.0)
    ap.add_argument('--json', default='')
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix='omni_gait_solver_')
    rows = []
    for name, overrides in SETTINGS:
        sim = sim_file(overrides, tmp)
        row = {'setting': name, 'overrides': overrides}
        sim_s = cpu_s = 0.0
        for d, seg, key in DIRECTIONS:
            r = run(a.config, sim, seg, a.seconds, tmp)
            row[d] = {'speed': r['segments'][1][key], 'fell': r['fell'], 'fall_time': r.get('fall_time')}
            sim_s += r['sim_time']
            cpu_s += r['cpu']
        row['rtf'] = sim_s / cpu_s
        rows.append(row)
        print(name, json.dumps({k: row[k] for k in ('forward', 'sideways', 'turning', 'rtf')}), flush=True)
    ref = rows[0]
    print()
    print('| setting | forward [m/s] | sideways [m/s] | turning [rad/s] | fell | RTF (1 core) |')
    print('|---|---|---|---|---|---|')
    for row in rows:
        cells = []
        for d, _, _ in DIRECTIONS:
            v, v0 = row[d]['speed'], ref[d]['speed']
            cells.append('%.3f (%+.1f %%)' % (v, 100.0 * (v - v0) / abs(v0)) if row is not ref else '%.3f' % v)
        fell = ', '.join(d for d, _, _ in DIRECTIONS if row[d]['fell']) or 'no'
        print('| %s | %s | %.1f |' % (row['setting'], ' | '.join(cells + [fell]), row['rtf']))
    print()
    print('command: /usr/bin/python3 lab/experiments/solver_table.py --config %s --seconds %g' %
          (os.path.relpath(a.config, probe.PKG), a.seconds))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
