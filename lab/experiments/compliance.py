#!/usr/bin/python3
"""Compliant against stiff servos, each with a parameter set tuned for it (walk_probe, open loop):
the push envelope (largest impulse survived over six phases of stepping in place, four directions),
the tracking error, heating (sum of the leg motors' squared torque per metre walked, a copper-loss
proxy) and gear shock (the largest leg motor torque rate within 50 ms after a touch-down).

  /usr/bin/python3 lab/experiments/compliance.py [--compliant config/nimbro_op_sim_compliant.yaml]
      [--compliant-preset compliant] --stiff config/nimbro_op_sim_stiff.yaml [--speed 0.2] [--json F]
The compliant runs use the servo preset --compliant-preset (default `compliant`: slope 32 on every
leg servo, the knees too; '' for the robot's default servos, whose knees are at slope 8), the stiff
runs the preset `stiff` (slope 4, margin 0). Walking metrics: forward at --speed
m/s (the config's max_velocity maps it to gait velocity) for 20 s after 2 s in place.
"""
import argparse
import json
import os
import sys

import yaml

import probe
import push_bisect


def gait_velocity(config, speed):
    with open(config) as f:
        c = yaml.safe_load(f)
    return speed / float((c.get('max_velocity') or {}).get('x', 0.3))


def walking(config, preset, speed):
    args = (['--preset', preset] if preset else []) + ['--segment', '0,0,0,2', '--segment',
                                                       '%.6f,0,0,20' % gait_velocity(config, speed)]
    r = probe.run(args, config)
    legs = r['tracking_error_walking']
    return {'fell': r['fell'], 'distance': r['distance'], 'heating_per_m': r['heating_per_m'],
            'gear_shock': r['gear_shock'], 'tracking_rms': legs, 'command': args}


def envelope(config, preset, a):
    opts = push_bisect.arguments().parse_args([])   # its defaults: 0.05 s pushes while stepping in place
    opts.config, opts.after, opts.max, opts.resolution = config, a.after, a.max, a.resolution
    cfg_args = ['--preset', preset] if preset else []
    cycle = push_bisect.gait_cycle(config, cfg_args)
    times = push_bisect.push_times(a.t0, cycle, a.phases)
    out = {}
    for d in ('forward', 'backward', 'left', 'right'):
        s = [push_bisect.bisect(d, t, opts, cfg_args)[0] for t in times]
        out[d] = {'worst': min(s), 'best': max(s), 'per_phase': s}
        print('  %-8s worst phase %.2f N s, best %.2f N s' % (d, min(s), max(s)), flush=True)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--compliant', default=os.path.join(probe.PKG, 'config', 'nimbro_op_sim_compliant.yaml'))
    ap.add_argument('--compliant-preset', default='compliant')
    ap.add_argument('--stiff', required=True)
    ap.add_argument('--speed', type=float, default=0.2)
    ap.add_argument('--phases', type=int, default=6)
    ap.add_argument('--t0', type=float, default=4.0)
    ap.add_argument('--after', type=float, default=5.0)
    ap.add_argument('--max', type=float, default=8.0)
    ap.add_argument('--resolution', type=float, default=0.1)
    ap.add_argument('--json', default='')
    a = ap.parse_args()
    result = {}
    for name, config, preset in (('compliant', a.compliant, a.compliant_preset), ('stiff', a.stiff, 'stiff')):
        print('%s (%s%s):' % (name, config, ', preset ' + preset if preset else ''), flush=True)
        w = walking(config, preset, a.speed)
        print('  forward %.2f m/s: fell %s, heating %.1f N^2 m^2 s/m, gear shock mean %.0f max %.0f N m/s' % (
            a.speed, w['fell'], w['heating_per_m'] or float('nan'), w['gear_shock']['mean'], w['gear_shock']['max']),
            flush=True)
        result[name] = {'config': config, 'preset': preset, 'walking': w, 'pushes': envelope(config, preset, a)}
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
