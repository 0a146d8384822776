"""The scenario of run_scenario: its file format and validation, the configs merged for a run and
the programs' own checks of them (gait_pattern, walk_probe's check), the in-process run's
description (probe_run, for the binding's walk_run) and the same run as walk_probe's command line.

Scenario (YAML; every field but duration and commands optional):
    duration: 30.0                      # simulated seconds
    gait_params: {C8: 0.28}             # overrides of the gait config
    servo: {compliance_slope: 32}       # overrides of every servo (keys of the servo file, config/servo.yaml)
    servo_scale: {stall_torque: 0.84}   # every servo's value (default, roles, joints, presets) times this
    sim: {mu: 0.6, floor_tilt_y: 0.017} # overrides of config/sim.yaml's scalars
    world:
      obstacles:                        # static boxes: size and centre [m] (optional rpy [rad], name)
        - {size: [0.3, 1.0, 0.02], position: [0.5, 0.0, 0.01]}
    commands:                           # piecewise-constant cmd_vel from time `at` on (SI)
      - {at: 0.0, vx: 0.2, vy: 0.0, wz: 0.0}
      - {at: 20.0, walk_in_place: true}
    pushes:                             # impulses on a link [N s], world frame (optional duration [s])
      - {at: 25.0, link: base_link, impulse: [0.0, 1.5, 0.0]}
    report: /tmp/report.json            # relative paths: relative to the scenario file
"""
import math
import os
import subprocess
import xml.etree.ElementTree as ET

import yaml

from .files import ScenarioError, _map, _num, _vec, read_yaml
from .robot import as_robot
from . import _omni_gait
from .tools import find_tool

DT = 0.01           # control period [s] (sim_node ~control_period, gait_node ~rate 100 Hz)
SETTLE = 1.5        # [s] a segment's "steady" mean velocity: whole strides (gait phase wraps), after SETTLE s
CMD_TIMEOUT = 3600.0
PROG = 'run_scenario'

GAIT_EXTRA_KEYS = ('Cs0', 'Cs1', 'Cs2', 'arm_halt_pitch', 'arm_halt_roll', 'arm_halt_extension', 'arm_swing')  # + Table I's


_servo_keys = None


def servo_keys():
    """The servo parameters the simulator accepts (walk_probe's `--servo-keys`, the simulator's own
    list, servoScalarKeys() in src/sim/sim_config.cpp)."""
    global _servo_keys
    if _servo_keys is None:
        out = _omni_gait.walk_probe(['--servo-keys'])['stdout']
        _servo_keys = tuple(l.strip() for l in out.splitlines() if l.strip())
    return _servo_keys


def urdf_links(path):
    return [l.get('name') for l in ET.parse(path).getroot().findall('link')]


def gait_param_names(pkg):
    with open(os.path.join(pkg, 'config', 'dynaped.yaml')) as f:
        return list(yaml.safe_load(f).keys()) + list(GAIT_EXTRA_KEYS)


def load_scenario(path, pkg, robot):
    """The scenario file `path`, checked, for `robot` (a Robot, or a URDF path)."""
    robot = as_robot(robot, pkg)
    urdf = robot.urdf
    raw = read_yaml(path, 'the scenario')
    top = ('duration', 'gait_params', 'servo', 'servo_scale', 'sim', 'world', 'commands', 'pushes', 'report')
    _map(raw, '', top)
    s = {}
    if 'duration' not in raw:
        raise ScenarioError('duration: missing (simulated seconds)')
    s['duration'] = _num(raw['duration'], 'duration', 0.0, 3600.0, lo_open=True)
    dur = s['duration']

    gp = _map(raw.get('gait_params') or {}, 'gait_params', gait_param_names(pkg) + ['max_velocity'])
    s['gait_params'] = {}
    for k, v in gp.items():
        if k == 'max_velocity':
            mv = _map(v, 'gait_params.max_velocity', ('x', 'y', 'phi'))
            s['gait_params'][k] = {a: _num(x, 'gait_params.max_velocity.' + a, 0.0, lo_open=True)
                                   for a, x in mv.items()}
        else:
            s['gait_params'][k] = _num(v, 'gait_params.' + k)

    sv = _map(raw.get('servo') or {}, 'servo', servo_keys() + ('preset',)) if raw.get('servo') else {}
    s['servo'] = {}
    for k, v in sv.items():
        if k == 'preset':
            presets = robot.servo_presets()
            if v not in presets:
                raise ScenarioError('servo.preset: unknown preset %r (known: %s)' % (v, ', '.join(presets)))
            s['servo'][k] = v
        else:   # the range is the simulator's (check_simulation)
            s['servo'][k] = _num(v, 'servo.' + k)

    sc_ = _map(raw.get('servo_scale') or {}, 'servo_scale', servo_keys()) if raw.get('servo_scale') else {}
    s['servo_scale'] = {k: _num(v, 'servo_scale.' + k, 0.0, lo_open=True) for k, v in sc_.items()}

    sm = raw.get('sim') or {}
    if not isinstance(sm, dict):
        raise ScenarioError('sim: expected a mapping of config/sim.yaml scalars, got %r' % (sm,))
    s['sim'] = {}
    for k, v in sm.items():   # the keys and ranges are the simulator's (check_simulation)
        if k in ('start_positions', 'obstacles', 'solver'):
            raise ScenarioError('sim.%s: not a scalar of config/sim.yaml (use world.obstacles)' % k)
        s['sim'][k] = _num(v, 'sim.' + str(k))

    world = _map(raw.get('world') or {}, 'world', ('obstacles',))
    obstacles = world.get('obstacles') or []
    if not isinstance(obstacles, list):
        raise ScenarioError('world.obstacles: expected a list, got %r' % (obstacles,))
    s['obstacles'] = []
    for i, o in enumerate(obstacles):
        w = 'world.obstacles[%d]' % i
        _map(o, w, ('size', 'position', 'rpy', 'name'))
        for req in ('size', 'position'):
            if req not in o:
                raise ScenarioError('%s.%s: missing' % (w, req))
        size = _vec(o['size'], w + '.size')
        if min(size) <= 0:
            raise ScenarioError('%s.size: every side must be > 0, got %r' % (w, size))
        pos = _vec(o['position'], w + '.position')
        rpy = _vec(o['rpy'], w + '.rpy') if 'rpy' in o else [0.0, 0.0, 0.0]
        name = o.get('name', 'obstacle_%d' % i)
        if not isinstance(name, str):
            raise ScenarioError('%s.name: expected a string, got %r' % (w, name))
        s['obstacles'].append({'name': name, 'size': size, 'pose': pos + rpy})

    cmds = raw.get('commands')
    if not isinstance(cmds, list) or not cmds:
        raise ScenarioError('commands: expected a non-empty list, got %r' % (cmds,))
    s['commands'] = []
    last = -1.0
    for i, c in enumerate(cmds):
        w = 'commands[%d]' % i
        _map(c, w, ('at', 'vx', 'vy', 'wz', 'walk_in_place'))
        if 'at' not in c:
            raise ScenarioError('%s.at: missing' % w)
        at = _num(c['at'], w + '.at', 0.0)
        if at >= dur:
            raise ScenarioError('%s.at: %g is not before the end (duration %g)' % (w, at, dur))
        if at <= last:
            raise ScenarioError('%s.at: times must increase (%g after %g)' % (w, at, last))
        last = at
        wip = c.get('walk_in_place', False)
        if not isinstance(wip, bool):
            raise ScenarioError('%s.walk_in_place: expected true or false, got %r' % (w, wip))
        v = [_num(c.get(k, 0.0), '%s.%s' % (w, k)) for k in ('vx', 'vy', 'wz')]
        if wip and any(x != 0.0 for x in v):
            raise ScenarioError('%s.walk_in_place: only with a zero velocity (no vx, vy, wz)' % w)
        s['commands'].append({'at': at, 'vx': v[0], 'vy': v[1], 'wz': v[2], 'walk_in_place': wip})

    pushes = raw.get('pushes') or []
    if not isinstance(pushes, list):
        raise ScenarioError('pushes: expected a list, got %r' % (pushes,))
    links = urdf_links(urdf)
    s['pushes'] = []
    for i, p in enumerate(pushes):
        w = 'pushes[%d]' % i
        _map(p, w, ('at', 'link', 'impulse', 'duration'))
        for req in ('at', 'link', 'impulse'):
            if req not in p:
                raise ScenarioError('%s.%s: missing' % (w, req))
        at = _num(p['at'], w + '.at', 0.0)
        if at >= dur:
            raise ScenarioError('%s.at: %g is not before the end (duration %g)' % (w, at, dur))
        if not isinstance(p['link'], str) or p['link'] not in links:
            raise ScenarioError('%s.link: unknown link %r (links of %s: %s)' % (
                w, p['link'], os.path.basename(urdf), ', '.join(links)))
        imp = _vec(p['impulse'], w + '.impulse')
        if math.sqrt(sum(x * x for x in imp)) > 1000.0:
            raise ScenarioError('%s.impulse: at most 1000 N s' % w)
        d = _num(p.get('duration', 0.0), w + '.duration', 0.0, 10.0)
        s['pushes'].append({'at': at, 'link': p['link'], 'impulse': imp, 'duration': d})

    rep = raw.get('report')
    if rep is not None and not isinstance(rep, str):
        raise ScenarioError('report: expected a file path, got %r' % (rep,))
    if rep:
        rep = os.path.expanduser(rep)
        if not os.path.isabs(rep):
            rep = os.path.join(os.path.dirname(os.path.abspath(path)), rep)
    s['report'] = rep
    return s


def fall_criteria(pkg):
    """(fall_tilt [rad], fall_height_ratio [1]) of config/sim.yaml, sim_node's ~fallen criterion."""
    with open(os.path.join(pkg, 'config', 'sim.yaml')) as f:
        simcfg = yaml.safe_load(f)
    return float(simcfg.get('fall_tilt', math.pi / 3)), float(simcfg.get('fall_height_ratio', 0.5))


def tick_of(t):
    """The first control tick k with k DT >= t."""
    return int(math.ceil(t / DT - 1e-6))



def load_feedback_map(path, label):
    """The feedback: map of file `path` (run_scenario --feedback, tune_gait's feedback:); one
    ScenarioError naming `label` and the file when it is missing, unreadable or has no such map."""
    if not os.path.lexists(path):
        raise ScenarioError('%s: no such file %s' % (label, path))
    fb = read_yaml(path, '%s %s' % (label, path))
    if not isinstance(fb, dict) or not isinstance(fb.get('feedback'), dict):
        raise ScenarioError('%s: %s has no feedback: map (see config/feedback.yaml)' % (label, path))
    return fb['feedback']


def merged_feedback(scenario, gait):
    """The feedback map a run of `scenario` uses with gait config `gait` (a dict): run_scenario
    --feedback's (scenario['feedback']) over the gait config's own."""
    if scenario.get('feedback') is not None:
        return scenario['feedback']
    return gait.get('feedback')


def feedback_on(gait):
    """Whether gait config `gait` (a dict) switches the balance feedback on, as gait_node reads
    ~feedback/enabled: true (or 1)."""
    fb = gait.get('feedback')
    return isinstance(fb, dict) and fb.get('enabled') == 1


def _servo_entries(servo):
    """Every map of servo parameters in a servo file's dict other than its default: each role's,
    each joint's, each preset's, and each role's within a preset's own `roles:`."""
    for section in ('roles', 'joints', 'presets'):
        for entry in (servo.get(section) or {}).values():
            yield entry
    for preset in (servo.get('presets') or {}).values():
        for entry in (preset.get('roles') or {}).values():
            yield entry


def merged_configs(pkg, scenario, gait_config, robot=None):
    """The configs a run of `scenario` uses, as dicts: the servo file (the robot's,
    config/servo.yaml by default, with the scenario's servo overrides), the gait config
    (gait_config with the scenario's gait_params and feedback) and the simulator file
    (config/sim.yaml with the scenario's sim overrides); returns (servo, gait, sim)."""
    robot = as_robot(robot, pkg)
    servo = {}
    with open(robot.servo) as f:
        servo = yaml.safe_load(f)
    for k, v in scenario['servo'].items():
        if k == 'preset':
            servo['preset'] = v
            continue
        servo.setdefault('default', {})[k] = v
        for entry in _servo_entries(servo):
            if k in entry:
                entry[k] = v
    for k, f in (scenario.get('servo_scale') or {}).items():   # every servo's value times f
        if k not in (servo.get('default') or {}):
            raise ScenarioError('servo_scale.%s: %s\'s default has no %s to scale' % (k, os.path.basename(robot.servo), k))
        servo['default'][k] *= f
        for entry in _servo_entries(servo):
            if k in entry:
                entry[k] *= f
    with open(os.path.join(pkg, 'config', 'sim.yaml')) as f:
        simfile = yaml.safe_load(f)
    simfile.update(scenario.get('sim') or {})

    with open(gait_config) as f:
        gait = yaml.safe_load(f) or {}
    for k, v in scenario['gait_params'].items():
        if k == 'max_velocity':
            gait.setdefault('max_velocity', {}).update(v)
        else:
            gait[k] = v
    fb = merged_feedback(scenario, gait)   # run_scenario --feedback over the config's own
    if fb is not None:
        gait['feedback'] = fb
    if scenario.get('feedback_reference'):   # run_scenario --reference (an absolute path)
        gait['feedback_reference'] = scenario['feedback_reference']
    gait['cmd_timeout'] = CMD_TIMEOUT
    return servo, gait, simfile


# The merged configs' file names (write_merged_configs), also the names of their YAML texts in a
# run description (probe_run): walk_probe's error lines name them so.
MERGED_NAMES = ('servo.yaml', 'gait.yaml', 'sim_config.yaml')


def write_merged_configs(tmp, pkg, scenario, gait_config, robot=None):
    """Writes merged_configs() into tmp (servo.yaml, gait.yaml, sim_config.yaml); returns
    (servo_path, gait_path, sim_path)."""
    paths = []
    for name, data in zip(MERGED_NAMES, merged_configs(pkg, scenario, gait_config, robot)):
        paths.append(os.path.join(tmp, name))
        with open(paths[-1], 'w') as f:
            yaml.safe_dump(data, f)
    return tuple(paths)


def check_gait_config(path):
    """None when the engine accepts the gait config file (`gait_pattern --config`: the library's
    validation, relations included), else its one-line error."""
    p = subprocess.run([find_tool('gait_pattern', 'OMNI_GAIT_GAIT_PATTERN'), '--config', path, '--ticks', '1'],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, universal_newlines=True,
                       start_new_session=True)
    if p.returncode == 0:
        return None
    return (p.stderr.strip().splitlines() or ['gait_pattern exit status %d' % p.returncode])[-1].replace(
        'gait_pattern: error: ', '')


def check_simulation(s, pkg, robot, gait_config):
    """None when the simulator accepts what this scenario would start it with (the gait config with
    the scenario's gait_params, config/sim.yaml, the robot's servo file with the scenario's servo
    overrides and preset, the obstacles, the pushes): walk_probe's check (through the binding's
    walk_run, `check`) of the in-process run's description, which loads them as a run does and
    builds the simulator (omni_gait::sim::Simulator::create validates them with the simulator's own
    ranges). Else its one error line (the merged configs named servo.yaml, gait.yaml, sim_config.yaml)."""
    robot = as_robot(robot, pkg)
    run = probe_run(s, *merged_configs(pkg, s, gait_config, robot), robot)
    run['check'] = True
    try:
        _omni_gait.walk_run(run, trace=False, report=False)
        return None
    except ValueError as e:
        return str(e).replace('walk_probe: error: ', '')


def probe_segments(s, gait, robot):
    """The segments of scenario s's in-process run, [(V~ (3) or None for a stop, seconds)]: commands
    become segments of whole control ticks (command i from gait tick max(1, tick_of(at)) on, as
    through ROS), the gait velocity V~ from cmd_vel by the controller's command mapping (the
    binding's normalize_command, gait_node's own: the robot description's max_velocity or the
    default, the gait config's (a dict) on top), a zero command without walk_in_place a stop."""
    mv = robot.max_velocity()
    mv.update(gait.get('max_velocity') or {})
    max_velocity = (mv['x'], mv['y'], mv['phi'])
    K = tick_of(s['duration'])
    starts = {}   # walk_probe runs K + 1 ticks: the report uses the gait state of tick K too
    for i, c in enumerate(s['commands']):
        starts[min(K, max(1, tick_of(c['at'])))] = i
    bounds = sorted(starts)
    segs = []
    if bounds and bounds[0] > 0:
        segs.append((None, bounds[0] * DT))
    for n, k0 in enumerate(bounds):
        k1 = bounds[n + 1] if n + 1 < len(bounds) else K + 1   # one tick more: the gait state of tick K
        if k1 <= k0:
            continue
        c = s['commands'][starts[k0]]
        v = _omni_gait.normalize_command((c['vx'], c['vy'], c['wz']), max_velocity)
        T = (k1 - k0) * DT
        segs.append((v if any(x != 0.0 for x in v) or c['walk_in_place'] else None, T))
    return segs


def probe_run(s, servo, gait, sim, robot):
    """The in-process run of scenario s on `robot` (a Robot) as walk_run's run description (a dict,
    the binding's ProbeRun): the merged configs (dicts, merged_configs()) as YAML text, the segments
    (probe_segments), the pushes and obstacles; the closed loop as gait_node's with this config."""
    servo_name, gait_name, sim_name = MERGED_NAMES
    run = {'config': gait_name, 'config_text': yaml.safe_dump(gait), 'servo': servo_name,
           'servo_text': yaml.safe_dump(servo), 'sim': sim_name, 'sim_text': yaml.safe_dump(sim),
           'urdf': robot.urdf, 'rate': 1.0 / DT}
    if robot.description:
        run['robot'] = robot.description
    if feedback_on(gait):   # closed loop, as gait_node with this config
        # From tick 1: gait_node's first tick is the first /clock after 0 (tick 0 has none there).
        run.update(feedback=gait_name, feedback_text=run['config_text'], feedback_from=round(DT, 6))
        if gait.get('feedback_reference'):   # as gait_node's ~feedback_reference
            run['reference'] = gait['feedback_reference']
    # The durations and push times as walk_probe's command line gives them (6 decimals).
    run['segments'] = [{'velocity': v or (0.0, 0.0, 0.0), 'walk': v is not None, 'duration': round(T, 6)}
                       for v, T in probe_segments(s, gait, robot)]
    run['pushes'] = [{'time': round(tick_of(p['at']) * DT, 6), 'link': p['link'], 'impulse': list(p['impulse']),
                      'duration': p['duration']} for p in s['pushes']]   # duration 0: one physics step
    run['obstacles'] = [{'size': list(o['size']), 'pose': list(o['pose'])} for o in s['obstacles']]
    return run


def probe_arguments(s, gait_path, servo_path, sim_path, robot):
    """walk_probe's command line for scenario s on `robot` (a Robot), the merged configs in files
    (write_merged_configs), without --trace and --json: the same run as probe_run's description
    (run_scenario --keep-logs writes it beside the files)."""
    with open(gait_path) as f:
        gait = yaml.safe_load(f) or {}
    args = ['--config', gait_path, '--servo', servo_path, '--sim', sim_path, '--urdf', robot.urdf,
            '--rate', str(1.0 / DT)]
    if robot.description:
        args += ['--robot', robot.description]
    if feedback_on(gait):   # closed loop, as gait_node with this config
        args += ['--feedback', gait_path, '--feedback-from', '%.6f' % DT]
        if gait.get('feedback_reference'):   # as gait_node's ~feedback_reference
            args += ['--reference', gait['feedback_reference']]
    for v, T in probe_segments(s, gait, robot):
        args += ['--segment', '%.17g,%.17g,%.17g,%.6f' % (v[0], v[1], v[2], T) if v else 'stop,%.6f' % T]
    for p in s['pushes']:
        args += ['--push', '%.6f,%s,%.17g,%.17g,%.17g,%.17g' % (   # duration 0: one physics step
            tick_of(p['at']) * DT, p['link'], p['impulse'][0], p['impulse'][1], p['impulse'][2], p['duration'])]
    for o in s['obstacles']:
        args += ['--obstacle', ','.join('%.17g' % x for x in o['size'] + o['pose'])]
    return args
