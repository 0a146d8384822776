#!/usr/bin/python3
"""Robustness envelope of a gait parameter set (walk_probe, open loop): for each factor of tune_gait's
randomization, one at a time (the others nominal), the values at which forward, sideways and turning
at full gait velocity all walk (2 s in place, then 10 s each, no fall).

Factors: servo gain (every servo's compliance slope / gain), floor friction mu, command latency, link masses
(all scaled together), supply voltage (stall torque and no-load speed, MX-106 e-manual), backlash,
trunk centre of mass shifted forward/back, floor tilt (downhill ahead / uphill).

  /usr/bin/python3 lab/experiments/envelope.py [--config A.yaml --config B.yaml:PRESET ...] [--json F]
                                                [--plot docs/figures/robustness_envelope.png]
Each --config gets its own row per factor; the walking range is the contiguous span of tested values
around the nominal one in which all three directions walk. A config followed by :PRESET runs with that
servo preset of config/servo.yaml (walk_probe --preset), e.g. config/nimbro_op_sim_compliant.yaml:compliant.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import yaml

import probe

PKG = probe.PKG
URDF = os.path.join(PKG, 'urdf', 'omni_gait.urdf')
DIRECTIONS = {'forward': '1,0,0', 'sideways': '0,1,0', 'turning': '0,0,1'}
# factor: (label, unit, values, nominal, kind)
FACTORS = [
    ('gain', 'servo gain (x, every slope / x)', [0.4, 0.5, 0.6, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5], 1.0),
    ('mu', 'floor friction mu', [0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.2, 1.5], 1.0),
    ('latency', 'latency [ms]', [0, 4, 8, 12, 15, 20, 25, 30], 4),
    ('masses', 'link masses (x)', [0.7, 0.8, 0.85, 0.9, 1.0, 1.1, 1.15, 1.2, 1.3], 1.0),
    ('voltage', 'supply [V]', [10.0, 11.1, 12.0, 14.8], 14.8),
    ('backlash', 'backlash [deg]', [0.0, 0.33, 0.66, 1.0, 1.5, 2.0], 0.33),
    ('com', 'trunk COM forward [cm]', [-3, -2, -1, 0, 1, 2, 3], 0),
    ('tilt', 'floor slope, downhill ahead [deg]', [-4, -3, -2, -1, 0, 1, 2, 3, 4], 0),
]
VOLTAGE = ((12.0, 8.4, 4.712), (14.8, 10.0, 5.760))   # MX-106: stall torque [N m], no-load speed [rad/s]


def servo_file(tmp, **scale_or_set):
    with open(os.path.join(PKG, 'config', 'servo.yaml')) as f:
        servo = yaml.safe_load(f)
    entries = [servo['default']] + [e for section in ('roles', 'joints', 'presets')
                                    for e in (servo.get(section) or {}).values()]
    for k, (op, v) in scale_or_set.items():
        for e in entries:
            if k in e:
                e[k] = e[k] * v if op == '*' else v
    path = os.path.join(tmp, 'servo.yaml')
    with open(path, 'w') as f:
        yaml.safe_dump(servo, f)
    return path


def sim_file(tmp, **values):
    with open(os.path.join(PKG, 'config', 'sim.yaml')) as f:
        sim = yaml.safe_load(f)
    sim.update(values)
    path = os.path.join(tmp, 'sim.yaml')
    with open(path, 'w') as f:
        yaml.safe_dump(sim, f)
    return path


def urdf_file(tmp, mass_scale=1.0, com_dx=0.0):
    tree = ET.parse(URDF)
    for link in tree.getroot().findall('link'):
        inertial = link.find('inertial')
        if inertial is None:
            continue
        m = inertial.find('mass')
        m.set('value', repr(float(m.get('value')) * mass_scale))
        inertia = inertial.find('inertia')
        for k in ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz'):
            if inertia.get(k) is not None:
                inertia.set(k, repr(float(inertia.get(k)) * mass_scale))
        if link.get('name') == 'base_link' and com_dx:
            o = inertial.find('origin')
            xyz = [float(x) for x in o.get('xyz').split()]
            xyz[0] += com_dx
            o.set('xyz', ' '.join(repr(x) for x in xyz))
    path = os.path.join(tmp, 'robot.urdf')
    tree.write(path)
    return path


def files_for(factor, value, tmp):
    """(--servo, --sim, --urdf) for one factor at one value."""
    servo, sim, urdf = servo_file(tmp), sim_file(tmp), URDF
    if factor == 'gain':
        servo = servo_file(tmp, compliance_slope=('*', 1.0 / value))
    elif factor == 'mu':
        sim = sim_file(tmp, mu=value)
    elif factor == 'latency':
        servo = servo_file(tmp, latency=('=', value / 1000.0))
    elif factor == 'masses':
        urdf = urdf_file(tmp, mass_scale=value)
    elif factor == 'voltage':
        (v0, t0, w0), (v1, t1, w1) = VOLTAGE
        x = (value - v0) / (v1 - v0)
        servo = servo_file(tmp, stall_torque=('*', (t0 + x * (t1 - t0)) / t1), no_load_speed=('*', (w0 + x * (w1 - w0)) / w1))
    elif factor == 'backlash':
        servo = servo_file(tmp, backlash=('=', value * 3.141592653589793 / 180.0))
    elif factor == 'com':
        urdf = urdf_file(tmp, com_dx=value / 100.0)
    elif factor == 'tilt':
        sim = sim_file(tmp, floor_tilt_y=value * 3.141592653589793 / 180.0)
    return servo, sim, urdf


def config_and_preset(c):
    """'A.yaml' -> ('A.yaml', None); 'A.yaml:compliant' -> ('A.yaml', 'compliant')."""
    path, _, preset = c.partition(':')
    return path, preset or None


def config_label(c):
    """'config/A.yaml:compliant' -> 'A (compliant)'."""
    path, preset = config_and_preset(c)
    name = os.path.splitext(os.path.basename(path))[0]
    return '%s (%s)' % (name, preset) if preset else name


def walks(config, factor, value):
    tmp = tempfile.mkdtemp(prefix='omni_gait_envelope_')
    try:
        servo, sim, urdf = files_for(factor, value, tmp)
        config, preset = config_and_preset(config)
        out = {}
        for name, v in DIRECTIONS.items():
            r = probe.run(['--servo', servo, '--sim', sim, '--urdf', urdf, '--segment', '0,0,0,2',
                           '--segment', v + ',10'] + (['--preset', preset] if preset else []), config)
            out[name] = not r['fell']
        return out
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def span(values, ok, nominal):
    """The contiguous range of values around the nominal one where ok[value] holds, or None."""
    i = values.index(nominal)
    if not ok[i]:
        return None
    lo = hi = i
    while lo > 0 and ok[lo - 1]:
        lo -= 1
    while hi < len(values) - 1 and ok[hi + 1]:
        hi += 1
    return [values[lo], values[hi]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--config', action='append', default=[])
    ap.add_argument('--factors', default=','.join(f[0] for f in FACTORS))
    ap.add_argument('--json', default='')
    ap.add_argument('--plot', default='')
    a = ap.parse_args()
    configs = a.config or [probe.CONFIG]
    result = {'configs': configs, 'factors': {}}
    for key, label, values, nominal in FACTORS:
        if key not in a.factors.split(','):
            continue
        result['factors'][key] = {'label': label, 'values': values, 'nominal': nominal, 'rows': {}}
        for c in configs:
            per = [walks(c, key, v) for v in values]
            ok = [all(p.values()) for p in per]
            sp = span(values, ok, nominal)
            result['factors'][key]['rows'][c] = {'walks': per, 'span': sp}
            print('%-34s %-40s %s   (%s)' % (label, os.path.basename(c), 'walks %s .. %s' % tuple(sp) if sp else 'falls at the nominal value',
                                            ' '.join('%g:%s' % (v, ''.join(d[0] for d, w in p.items() if not w) or 'ok')
                                                     for v, p in zip(values, per))), flush=True)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(result, f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        keys = list(result['factors'])
        fig, axes = plt.subplots(len(keys), 1, figsize=(8, 1.1 * len(keys) + 1))
        for ax, key in zip(axes, keys):
            f = result['factors'][key]
            vals = f['values']
            for row, c in enumerate(configs):
                per = f['rows'][c]['walks']
                for v, p in zip(vals, per):
                    ax.plot(v, row, 'o', color='tab:green' if all(p.values()) else 'tab:red', ms=6)
                sp = f['rows'][c]['span']
                if sp:
                    ax.plot(sp, [row, row], '-', color='tab:green', lw=3, alpha=0.5)
            ax.axvline(f['nominal'], color='0.6', lw=0.8)
            ax.set_yticks(range(len(configs)))
            ax.set_yticklabels([config_label(c) for c in configs], fontsize=7)
            ax.set_ylim(-0.7, len(configs) - 0.3)
            ax.set_title(f['label'], fontsize=8, loc='left')
            ax.tick_params(axis='x', labelsize=7)
        fig.suptitle('Walks forward, sideways and turning at full gait velocity (green) or falls (red)', fontsize=9)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
    return 0


if __name__ == '__main__':
    sys.exit(main())
