"""The randomized robots of a trial (the spec's randomize: the format in omni_gait.tune.spec): the
robots drawn from randomize.seed and the trial's parameters, their URDF, their scenarios, and how
their scores combine."""
import hashlib
import json
import math
import os

from ..robot import Robot

# MX-106 (e-manual) at 12 V and 14.8 V: stall torque [N m], no-load speed [rad/s] (45, 55 rpm); between
# them linear. config/servo.yaml's defaults are the 14.8 V figures: a draw scales every servo by these.
VOLTAGE_FIGURES = ((12.0, 8.4, 4.712), (14.8, 10.0, 5.760))


def nominal_robot():
    """The robot as the spec names it: no servo, sim or URDF changes."""
    return {'name': 'nominal', 'servo': {}, 'servo_scale': {}, 'sim': {}, 'urdf_edit': None}


def draw_robots(spec, params):
    """The robots of a trial: [{'name', 'servo', 'servo_scale', 'sim', 'urdf_edit'}] (the nominal one
    first when included). Drawn from randomize.seed and the trial's parameters: the same
    parameters always get the same robots."""
    import random
    r = spec['randomize']
    nominal = nominal_robot()
    if not r:
        return [nominal]
    key = '%d|%s' % (r['seed'], json.dumps({k: float(params[k]) for k in sorted(params)}, sort_keys=True))
    rng = random.Random(int(hashlib.sha256(key.encode()).hexdigest()[:16], 16))
    robots = [nominal] if r['include_nominal'] else []
    for i in range(r['draws']):
        rob = {'name': 'robot%d' % (i + 1), 'servo': {}, 'servo_scale': {}, 'sim': {}, 'urdf_edit': None}
        for k in sorted(r['servo']):
            lo, hi = r['servo'][k]
            rob['servo'][k] = rng.uniform(lo, hi)
        if r['voltage']:
            v = rng.uniform(*r['voltage'])
            (v0, t0, w0), (v1, t1, w1) = VOLTAGE_FIGURES
            x = (v - v0) / (v1 - v0)
            rob['voltage'] = v
            rob['servo_scale'] = {'stall_torque': (t0 + x * (t1 - t0)) / t1, 'no_load_speed': (w0 + x * (w1 - w0)) / w1}
        for k in sorted(r['sim']):
            lo, hi = r['sim'][k]
            rob['sim'][k] = rng.uniform(lo, hi)
        if r['floor_tilt']:
            a, d = r['floor_tilt'] * math.sqrt(rng.random()), rng.uniform(-math.pi, math.pi)
            rob['sim']['floor_tilt_x'], rob['sim']['floor_tilt_y'] = a * math.cos(d), a * math.sin(d)
        if r['masses'] or r['trunk_com']:
            rob['urdf_edit'] = {'masses': r['masses'], 'trunk_com': r['trunk_com'],
                                'seed': rng.getrandbits(32)}
        for k in sorted(r['servo_scale']):   # after the robot's other draws: specs without it draw as before
            lo, hi = r['servo_scale'][k]
            rob['servo_scale'][k] = rob['servo_scale'].get(k, 1.0) * rng.uniform(lo, hi)
        robots.append(rob)
    return robots


def robot_urdf(spec, robot, tmp):
    """The robot (an omni_gait.robot.Robot) of the randomized `robot`: the spec's, or one whose URDF is a copy of
    the spec's with each link's mass and inertia scaled by U(1 - m, 1 + m) and the root link's
    centre of mass moved by U(-c, c) in x and y (names and description unchanged)."""
    import random
    import xml.etree.ElementTree as ET
    base = spec['base_robot']
    edit = robot['urdf_edit']
    if not edit:
        return base
    rng = random.Random(edit['seed'])
    tree = ET.parse(base.urdf)
    children = {c.get('link') for c in tree.getroot().iter('child')}
    root_link = next((l.get('name') for l in tree.getroot().findall('link') if l.get('name') not in children), None)
    for link in tree.getroot().findall('link'):
        inertial = link.find('inertial')
        if inertial is None:
            continue
        f = rng.uniform(1.0 - edit['masses'], 1.0 + edit['masses'])
        m = inertial.find('mass')
        m.set('value', repr(float(m.get('value')) * f))
        inertia = inertial.find('inertia')
        for k in ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz'):
            if inertia is not None and inertia.get(k) is not None:
                inertia.set(k, repr(float(inertia.get(k)) * f))
        if link.get('name') == root_link and edit['trunk_com']:
            o = inertial.find('origin')
            xyz = [float(x) for x in (o.get('xyz') if o is not None else '0 0 0').split()]
            xyz[0] += rng.uniform(-edit['trunk_com'], edit['trunk_com'])
            xyz[1] += rng.uniform(-edit['trunk_com'], edit['trunk_com'])
            if o is None:
                o = ET.SubElement(inertial, 'origin')
            o.set('xyz', ' '.join(repr(x) for x in xyz))
    path = os.path.join(tmp, robot['name'] + '.urdf')
    tree.write(path)
    edited = Robot(spec['pkg'], path, base.description, base.servo)
    edited._info = base.info()   # masses do not change the names or the command mapping
    return edited


def robot_scenario(sc, robot):
    """Scenario `sc` on `robot`: its servo, servo_scale and sim values on top of the scenario's."""
    out = dict(sc)
    out['servo'] = dict(sc['servo'], **robot['servo'])
    out['servo_scale'] = dict(sc.get('servo_scale') or {})
    for k, f in robot['servo_scale'].items():
        out['servo_scale'][k] = out['servo_scale'].get(k, 1.0) * f
    out['sim'] = dict(sc.get('sim') or {}, **robot['sim'])
    return out


def combine(scores, r):
    """The trial's score from its robots' scores (randomize.score)."""
    if not r or r['score'] == 'worst':
        return min(scores)
    ordered = sorted(scores)
    return ordered[int(math.floor(r['quantile'] * (len(ordered) - 1)))]
