"""The spec of tune_gait: its format and its validation (one error naming the field).

Spec (YAML; relative paths are relative to the spec file):
    study: nimbro_op_sim                 # optional, default: the spec's file name
    urdf: ../urdf/kidsize.urdf           # optional: the robot (default urdf/omni_gait.urdf), its robot
    robot: ../urdf/kidsize.yaml          #   description (default none: canonical names) and its servo
    servo_config: ../config/kidsize_servo.yaml   # file (default config/servo.yaml), as run_scenario's
                                         #   --urdf, --robot, --servo-config (which override them)
    storage: tune.db                     # SQLite file, or a database URL (sqlite:///F, postgresql://...)
    start_config: ../config/nimbro_op_sim.yaml
    feedback: ../config/feedback_balance.yaml    # optional: every trial closed loop with this feedback: map
                                         #   (as run_scenario --feedback); its parameters can then be
                                         #   searched as feedback/<action>/<gain>, feedback/<global>
    reference: my_reference.yaml   # optional, with the feedback on: every trial's
                                         #   feedback starts from this recorded limit-cycle reference
                                         #   (as run_scenario --reference; walk_probe --save-reference)
    parameters:                          # the search space: any of C1-C27, Ct0, Ct1, nominal_period,
      C17: {low: 0.03, high: 0.05}       #   max_velocity/x, max_velocity/y, max_velocity/phi;
      C25: {low: 0.06, high: 0.1, why: "..."}   # optional log: true, step: S, why (into the output)
    notes: {C8: "why the start config's C8 differs from Table I"}   # optional, into the output
    scenarios:
      - {file: ../scenarios/forward.yaml, duration: 12, weight: 1}   # duration, weight optional
    servo: {preset: stiff}               # optional: servo overrides of every scenario (and calibration)
    objective: {speed: 1.0, overshoot: 0.5, fall: 3.0, tilt: 0.5, heading: 0.5}   # all optional
    randomize:                           # optional: score every trial on several simulated robots
      draws: 4                           #   random robots per trial (besides the nominal one)
      include_nominal: true              #   also the robot as it is (default true)
      score: worst                       #   or quantile (with quantile: 0.25): how the robots combine
      seed: 7                            #   a trial's robots come from this seed and its parameters
      servo: {latency: [0.004, 0.012], backlash: [0.003, 0.009]}   # absolute: every servo gets the
                                         #   drawn value (roles' and presets' own values too)
      servo_scale: {compliance_slope: [0.69, 1.5]}   # factors: every servo's value times the drawn
                                         #   factor, so per-role differences (stiffer knees) stay
      voltage: [12.0, 14.8]              #   supply [V]: stall torque and no-load speed (MX-106 e-manual)
      sim: {mu: [0.5, 1.0]}              #   uniform ranges of config/sim.yaml scalars
      floor_tilt: 0.01745                #   floor tilted up to this [rad] in a random direction
      masses: 0.1                        #   each link's mass and inertia times U(0.9, 1.1)
      trunk_com: 0.01                    #   base_link's centre of mass moved by U(-1 cm, 1 cm) in x and y
    calibrate: [x, y, phi]               # optional: per trial, max_velocity = the speed at gait velocity 1
    min_max_velocity: {x: 0.25}          # optional: the best trial is the best without a fall whose
                                         #   calibrated speeds reach these [m/s, rad/s] (said in best.yaml)
    trials: 100
    workers: 2
    backend: in-process                  # or ros
    seed: 1
    sampler: tpe                         # or cmaes (from the start config, optional sigma0 [units])
    warm_start: {study: old, storage: old.db, best: 20}   # optional: first score the best trials of
                                         #   another study (e.g. with other scenarios) again
    verify: ros                          # after the search: start and best config through ROS (the
                                         #   nominal robot); the best
    verify_candidates: 3                 #   trial that falls there gives way to the next (at most 3)
    early_stop: false                    # or true (or --early-stop): stop a trial after the run that
                                         #   shows it can no longer be the chosen best (see below)
    output: tune_out                     # best.yaml, trials.csv, history.png, importances.png, ...

Checked before the study is opened (load_spec; a bad spec: one line naming the field, exit status
2, nothing run): the spec, its scenarios and the start config are readable, non-empty UTF-8 text;
the output folder and an SQLite storage file can be written; every scenario's servo and world values
pass the simulator's own validation (walk_probe --check, with the start config).
"""
import argparse
import csv
import hashlib
import math
import os
import subprocess

from ..files import ScenarioError, check_output_dir, check_output_file
from ..files import read_yaml as _read_yaml
from ..robot import Robot, package_dir
from ..scenario import (check_gait_config, check_simulation, fall_criteria, feedback_on, find_tool,
                        load_feedback_map, load_scenario, servo_keys)
from .randomize import robot_scenario

PROG = 'tune_gait'
MAXV_KEYS = ('max_velocity/x', 'max_velocity/y', 'max_velocity/phi')
OBJECTIVE_DEFAULTS = {'speed': 1.0, 'overshoot': 0.5, 'fall': 3.0, 'tilt': 0.5, 'heading': 0.5}
TOP_KEYS = ('study', 'urdf', 'robot', 'servo_config', 'storage', 'start_config', 'feedback', 'reference', 'parameters', 'notes', 'scenarios',
            'servo', 'objective', 'randomize',
            'trials',
            'workers', 'backend', 'seed', 'sampler', 'sigma0', 'calibrate', 'warm_start', 'verify',
            'verify_candidates', 'min_max_velocity', 'early_stop', 'output')
AXIS_KEY = {'x': 'vx', 'y': 'vy', 'phi': 'wz'}
CALIBRATION_IN_PLACE, CALIBRATION_WALK = 2.0, 6.0   # [s] stepping in place, then gait velocity 1
RANDOMIZE_KEYS = ('draws', 'include_nominal', 'score', 'quantile', 'seed', 'servo', 'servo_scale', 'voltage', 'sim',
                  'floor_tilt', 'masses', 'trunk_com')


class SpecError(Exception):
    pass

# ------------------------------------------------------------------------------------------------
# The engine's own parameter table and validation (gait_pattern, the library's validation)

check_config = check_gait_config



def param_ranges(option='--param-ranges'):
    """{name: (lo, hi, lo_open, hi_open, default, unit)} from `gait_pattern --param-ranges` (the
    gait's), or with option '--feedback-param-ranges' the balance feedback's (feedback/...)."""
    out = subprocess.run([find_tool('gait_pattern', 'OMNI_GAIT_GAIT_PATTERN'), option],
                         stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout
    rows = list(csv.DictReader(out.splitlines()))
    return {r['name']: (float(r['lo']), float(r['hi']), r['lo_open'] == '1', r['hi_open'] == '1',
                        float(r['default']), r['unit']) for r in rows}


# ------------------------------------------------------------------------------------------------
# Spec validation: one error naming the field

def _num(v, where, lo=None, hi=None, integer=False):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise SpecError('%s: expected a finite number, got %r' % (where, v))
    if integer and (not isinstance(v, int)):
        raise SpecError('%s: expected a whole number, got %r' % (where, v))
    if lo is not None and v < lo:
        raise SpecError('%s: must be >= %g, got %g' % (where, lo, v))
    if hi is not None and v > hi:
        raise SpecError('%s: must be <= %g, got %g' % (where, hi, v))
    return v


def _path(base, p, where):
    if not isinstance(p, str) or not p:
        raise SpecError('%s: expected a path, got %r' % (where, p))
    p = os.path.expanduser(p)
    return p if os.path.isabs(p) else os.path.normpath(os.path.join(base, p))


def storage_url(base, s, where='storage'):
    if not isinstance(s, str) or not s:
        raise SpecError('%s: expected an SQLite file or a database URL, got %r' % (where, s))
    if '://' in s:
        scheme = s.split('://', 1)[0].split('+', 1)[0]
        if scheme not in ('sqlite', 'postgresql', 'mysql'):
            raise SpecError('%s: unknown database scheme %r (sqlite, postgresql, mysql)' % (where, scheme))
        return s
    return 'sqlite:///' + _path(base, s, where)


def read_yaml(path, label):
    """run_scenario's read_yaml (one line naming the file and the problem: a directory, unreadable,
    empty, binary, not UTF-8, not YAML) as a SpecError."""
    try:
        return _read_yaml(path, label)
    except ScenarioError as e:
        raise SpecError(str(e))


# The command-line options load_spec() reads (tune_gait's --storage, --trials, ...; None: the spec's).
OVERRIDE_KEYS = ('storage', 'trials', 'workers', 'output', 'verify', 'urdf', 'robot', 'servo_config', 'early_stop')


def no_overrides(**given):
    """load_spec()'s `overrides` without a command line: none but `given` (tests, benchmarks)."""
    unknown = set(given) - set(OVERRIDE_KEYS)
    if unknown:
        raise ValueError('not an override of load_spec: %s' % ', '.join(sorted(unknown)))
    return argparse.Namespace(**dict({k: None for k in OVERRIDE_KEYS}, **given))


def _load_start(raw, base, s):
    """start_config, and the spec's feedback map and recorded reference on it: s['start_config'], s['start'], s['feedback']."""
    if 'start_config' not in raw:
        raise SpecError('start_config: missing (the gait config the search starts from)')
    s['start_config'] = _path(base, raw['start_config'], 'start_config')
    if not os.path.lexists(s['start_config']):
        raise SpecError('start_config: no such file %s' % s['start_config'])
    start = read_yaml(s['start_config'], 'start_config %s' % s['start_config']) or {}
    if not isinstance(start, dict):
        raise SpecError('start_config: expected a mapping of gait parameters')
    err = check_config(s['start_config'])
    if err:
        raise SpecError('start_config: %s' % err)
    s['start'] = start
    s['feedback'] = None
    if raw.get('feedback') is not None:   # closed loop: the map goes into every trial's config
        s['feedback'] = _path(base, raw['feedback'], 'feedback')
        try:
            start['feedback'] = load_feedback_map(s['feedback'], 'feedback')
        except ScenarioError as e:
            raise SpecError(str(e))
    if raw.get('reference') is not None:   # the feedback's recorded reference, in every trial's config
        path = _path(base, raw['reference'], 'reference')
        if not os.path.isfile(path):
            raise SpecError('reference: no such file %s' % path)
        if not feedback_on(start):
            raise SpecError('reference: the balance feedback is off (give feedback: FILE, a feedback: map with '
                            'enabled: true)')
        start['feedback_reference'] = path   # gait_node's ~feedback_reference, walk_probe --reference
    return start


def _load_robot(raw, base, overrides, s, pkg):
    """The robot: the spec's urdf, robot, servo_config (relative to the spec), the command line's on top."""
    files = {}
    for key, opt in (('urdf', 'urdf'), ('robot', 'robot'), ('servo_config', 'servo_config')):
        cli = getattr(overrides, opt, None)
        files[key] = os.path.abspath(cli) if cli else (_path(base, raw[key], key) if raw.get(key) else None)
    s['base_robot'] = Robot(pkg, files['urdf'], files['robot'], files['servo_config'])
    try:
        s['base_robot'].check_files()
        s['base_robot'].info()   # the robot layer's reading (check_robot): refused now
    except ScenarioError as e:
        raise SpecError(str(e))


def _load_parameters(raw, s, start):
    """The searched parameters: s['ranges'], s['feedback_ranges'], s['parameters']."""
    ranges = param_ranges()
    s['ranges'] = ranges
    fb_ranges = param_ranges('--feedback-param-ranges')   # feedback/<name>: searched closed loop only
    s['feedback_ranges'] = fb_ranges
    params = raw.get('parameters')
    if not isinstance(params, dict) or not params:
        raise SpecError('parameters: expected a non-empty mapping NAME: {low, high}')
    s['parameters'] = {}
    for name, b in params.items():
        s['parameters'][name] = _parameter(name, b, ranges, fb_ranges, start)


def _parameter(name, b, ranges, fb_ranges, start):
    """One searched parameter's {low, high, log, step, why}, checked against the engine's validated range."""
    w = 'parameters.%s' % name
    if name not in ranges and name not in MAXV_KEYS and name not in fb_ranges:
        raise SpecError('%s: unknown parameter (known: C1-C27, Ct0, Ct1, nominal_period, %s, '
                        'feedback/<action>/<gain>, feedback/<global>)' % (w, ', '.join(MAXV_KEYS)))
    if name in fb_ranges and not feedback_on(start):
        raise SpecError('%s: a feedback parameter is searched with the feedback off: give feedback: FILE '
                        '(a feedback: map with enabled: true, config/feedback_balance.yaml)' % w)
    if not isinstance(b, dict):
        raise SpecError('%s: expected {low: L, high: H}, got %r' % (w, b))
    for k in b:
        if k not in ('low', 'high', 'log', 'step', 'why'):
            raise SpecError('%s.%s: unknown field (allowed: low, high, log, step, why)' % (w, k))
    for k in ('low', 'high'):
        if k not in b:
            raise SpecError('%s.%s: missing' % (w, k))
    lo, hi = _num(b['low'], w + '.low'), _num(b['high'], w + '.high')
    if not lo < hi:
        raise SpecError('%s: low must be below high, got [%g, %g]' % (w, lo, hi))
    if name in ranges or name in fb_ranges:
        rlo, rhi, lo_open, hi_open = (ranges.get(name) or fb_ranges[name])[:4]
        rng = '%s%g, %g%s' % ('(' if lo_open else '[', rlo, rhi, ')' if hi_open else ']')
        for k, v in (('low', lo), ('high', hi)):
            if v < rlo or v > rhi or (lo_open and v == rlo) or (hi_open and v == rhi):
                raise SpecError('%s.%s: %g is outside the engine\'s validated range %s' % (w, k, v, rng))
    elif lo <= 0:
        raise SpecError('%s.low: max_velocity must be > 0, got %g' % (w, lo))
    log = b.get('log', False)
    if not isinstance(log, bool):
        raise SpecError('%s.log: expected true or false, got %r' % (w, log))
    if log and lo <= 0:
        raise SpecError('%s.log: a log scale needs low > 0' % w)
    step = b.get('step')
    if step is not None:
        step = _num(step, w + '.step', 0.0)
        if step <= 0 or log:
            raise SpecError('%s.step: must be > 0 and not with log' % w)
    why = b.get('why', '')
    if not isinstance(why, str):
        raise SpecError('%s.why: expected a text, got %r' % (w, why))
    return {'low': float(lo), 'high': float(hi), 'log': log, 'step': step, 'why': why}


def _load_notes(raw, s, ranges):
    """notes: NAME: text, into the output."""
    notes = raw.get('notes') or {}
    if not isinstance(notes, dict):
        raise SpecError('notes: expected a mapping NAME: text')
    for k, v in notes.items():
        if k not in ranges and k not in MAXV_KEYS:
            raise SpecError('notes.%s: unknown parameter' % k)
        if not isinstance(v, str):
            raise SpecError('notes.%s: expected a text, got %r' % (k, v))
    s['notes'] = notes


def _load_scenarios(raw, base, s, pkg, start):
    """servo overrides and the scenarios: s['servo'], s['scenarios']."""
    servo_all = raw.get('servo') or {}
    if not isinstance(servo_all, dict):
        raise SpecError('servo: expected a mapping of servo overrides (as a scenario\'s servo:), got %r' % (servo_all,))
    s['servo'] = servo_all

    scen = raw.get('scenarios')
    if not isinstance(scen, list) or not scen:
        raise SpecError('scenarios: expected a non-empty list of {file, duration, weight}')
    base_robot = s['base_robot']
    s['scenarios'] = []
    for i, e in enumerate(scen):
        s['scenarios'].append(_scenario_entry(i, e, base, pkg, base_robot, servo_all, start, s['start_config']))
    if sum(e['weight'] for e in s['scenarios']) <= 0:
        raise SpecError('scenarios: the weights sum to zero')
    names = [e['name'] for e in s['scenarios']]
    if len(set(names)) != len(names):
        raise SpecError('scenarios: two files with the same name (%s)' % ', '.join(names))


def _scenario_entry(i, e, base, pkg, base_robot, servo_all, start, start_config):
    """One scenarios[i] entry: its file loaded and checked as the simulator would, cut to its duration."""
    w = 'scenarios[%d]' % i
    if isinstance(e, str):
        e = {'file': e}
    if not isinstance(e, dict):
        raise SpecError('%s: expected {file, duration, weight}, got %r' % (w, e))
    for k in e:
        if k not in ('file', 'duration', 'weight'):
            raise SpecError('%s.%s: unknown field (allowed: file, duration, weight)' % (w, k))
    if 'file' not in e:
        raise SpecError('%s.file: missing' % w)
    f = _path(base, e['file'], w + '.file')
    if not os.path.lexists(f):
        raise SpecError('%s.file: no such scenario file %s' % (w, f))
    try:
        sc = load_scenario(f, pkg, base_robot)
    except ScenarioError as err:
        raise SpecError('%s.file: %s: %s' % (w, f, err))
    sc['servo'] = dict(sc['servo'], **servo_all)   # the spec's servo overrides on every scenario
    # What sim_node or walk_probe would be started with, checked by the simulator itself.
    # (With the spec's feedback map: walk_probe --feedback checks it as well.)
    err = check_simulation(dict(sc, feedback=start.get('feedback'), feedback_reference=start.get('feedback_reference')),
                           pkg, base_robot, start_config)
    if err and err.startswith('reference file '):   # walk_probe --check loads the reference too
        raise SpecError('reference: %s' % err)
    if err:
        raise SpecError('%s.file: %s: simulator configuration: %s' % (w, f, err))
    if sc['gait_params']:
        raise SpecError('%s.file: %s sets gait_params; the search owns the gait config' % (w, os.path.basename(f)))
    d = e.get('duration')
    if d is not None:
        d = _num(d, w + '.duration', 0.0)
        if d <= 0:
            raise SpecError('%s.duration: must be > 0, got %g' % (w, d))
        if d < sc['duration']:
            sc['duration'] = float(d)
            sc['commands'] = [c for c in sc['commands'] if c['at'] < d]
            sc['pushes'] = [p for p in sc['pushes'] if p['at'] < d]
            if not sc['commands']:
                raise SpecError('%s.duration: %g s ends before the first command' % (w, d))
    wt = _num(e.get('weight', 1.0), w + '.weight', 0.0)
    sc['path'] = f
    return {'file': f, 'name': os.path.splitext(os.path.basename(f))[0], 'duration': d,
            'weight': float(wt), 'scenario': sc}


def _load_objective(raw, s):
    """objective: the score's weights over OBJECTIVE_DEFAULTS."""
    obj = raw.get('objective') or {}
    if not isinstance(obj, dict):
        raise SpecError('objective: expected a mapping of weights')
    s['objective'] = dict(OBJECTIVE_DEFAULTS)
    for k, v in obj.items():
        if k not in OBJECTIVE_DEFAULTS:
            raise SpecError('objective.%s: unknown term (allowed: %s)' % (k, ', '.join(OBJECTIVE_DEFAULTS)))
        s['objective'][k] = float(_num(v, 'objective.' + k, 0.0))


def _load_run(raw, overrides, s):
    """trials, workers, backend, seed, sampler, sigma0 (the command line's trials and workers on top)."""
    s['trials'] = overrides.trials if overrides.trials is not None else raw.get('trials', 50)
    _num(s['trials'], '--trials' if overrides.trials is not None else 'trials', 1, 1000000, integer=True)
    s['workers'] = overrides.workers if overrides.workers is not None else raw.get('workers', 1)
    _num(s['workers'], '--workers' if overrides.workers is not None else 'workers', 1, 64, integer=True)
    s['backend'] = raw.get('backend', 'in-process')
    if s['backend'] not in ('in-process', 'ros'):
        raise SpecError('backend: expected in-process or ros, got %r' % (s['backend'],))
    s['seed'] = _num(raw.get('seed', 0), 'seed', 0, 2 ** 31 - 1, integer=True)
    s['sampler'] = raw.get('sampler', 'tpe')
    if s['sampler'] not in ('tpe', 'cmaes'):
        raise SpecError('sampler: expected tpe or cmaes, got %r' % (s['sampler'],))
    s['sigma0'] = raw.get('sigma0')
    if s['sigma0'] is not None:
        if s['sampler'] != 'cmaes':
            raise SpecError('sigma0: only with sampler: cmaes')
        s['sigma0'] = float(_num(s['sigma0'], 'sigma0', 0.0))
        if s['sigma0'] <= 0:
            raise SpecError('sigma0: must be > 0')


def _load_warm_start(raw, base, s):
    """warm_start: {study, storage, best}."""
    ws = raw.get('warm_start')
    if ws is not None:
        if not isinstance(ws, dict) or 'study' not in ws or not isinstance(ws['study'], str):
            raise SpecError('warm_start: expected {study: NAME, storage: FILE or URL, best: N}, got %r' % (ws,))
        for k in ws:
            if k not in ('study', 'storage', 'best'):
                raise SpecError('warm_start.%s: unknown field (allowed: study, storage, best)' % k)
        ws = {'study': ws['study'], 'storage': storage_url(base, ws.get('storage', s['storage']), 'warm_start.storage'),
              'best': _num(ws.get('best', 10), 'warm_start.best', 1, 10000, integer=True)}
        if ws['study'] == s['study'] and ws['storage'] == s['storage']:
            raise SpecError('warm_start: names this study itself')
    s['warm_start'] = ws


def _load_calibration(raw, s):
    """calibrate and min_max_velocity."""
    cal = raw.get('calibrate') or []
    if not isinstance(cal, list) or any(a not in AXIS_KEY for a in cal) or len(set(cal)) != len(cal):
        raise SpecError('calibrate: expected a list of axes out of x, y, phi, got %r' % (cal,))
    for a in cal:
        if 'max_velocity/' + a in s['parameters']:
            raise SpecError('calibrate: %s is calibrated, it cannot also be searched (parameters.max_velocity/%s)' % (a, a))
    s['calibrate'] = cal
    mmv = raw.get('min_max_velocity') or {}
    if not isinstance(mmv, dict):
        raise SpecError('min_max_velocity: expected a mapping of calibrated axes to speeds, got %r' % (mmv,))
    for a, v in mmv.items():
        if a not in cal:
            raise SpecError('min_max_velocity.%s: not a calibrated axis (calibrate: %s)' % (a, ', '.join(cal) or 'none'))
        _num(v, 'min_max_velocity.%s' % a, 0.0, 10.0)
    s['min_max_velocity'] = {a: float(v) for a, v in mmv.items()}


def _load_verify_and_output(raw, overrides, base, s):
    """verify, verify_candidates, early_stop and output (checked writable before the study database exists)."""
    s['verify'] = overrides.verify or raw.get('verify', 'ros')
    if s['verify'] not in ('ros', 'in-process', 'none'):
        raise SpecError('%s: expected ros, in-process or none, got %r' % (
            '--verify' if overrides.verify else 'verify', s['verify']))
    if s['servo'] and (s['backend'] == 'ros' or s['verify'] == 'ros'):
        raise SpecError('servo: the spec\'s servo overrides work with the in-process backend only '
                        '(backend: in-process, verify: in-process or none)')
    s['verify_candidates'] = _num(raw.get('verify_candidates', 3), 'verify_candidates', 1, 100, integer=True)
    s['early_stop'] = raw.get('early_stop', False) if not getattr(overrides, 'early_stop', None) else True
    if not isinstance(s['early_stop'], bool):
        raise SpecError('early_stop: expected true or false, got %r' % (s['early_stop'],))
    s['output'] = _path(base, overrides.output or raw.get('output', s['study'] + '_out'),
                        '--output' if overrides.output else 'output')
    # Where the results go, before the study database is created: one line now, not a traceback later.
    try:
        check_output_dir(s['output'], '--output' if overrides.output else 'output:')
        if s['storage'].startswith('sqlite:///'):
            check_output_file(s['storage'][len('sqlite:///'):], '--storage' if overrides.storage else 'storage:')
    except ScenarioError as e:
        raise SpecError(str(e))


def load_spec(path, overrides):
    """The spec at `path` (see the module's doc) with the command line's `overrides`, checked whole: a
    dict of every field, or SpecError naming the first bad field (nothing is written before)."""
    raw = read_yaml(path, 'the spec')
    if not isinstance(raw, dict):
        raise SpecError('expected a mapping of %s' % ', '.join(TOP_KEYS))
    for k in raw:
        if k not in TOP_KEYS:
            raise SpecError('%s: unknown field (allowed: %s)' % (k, ', '.join(TOP_KEYS)))
    base = os.path.dirname(os.path.abspath(path))
    pkg = package_dir()
    s = {'spec_path': os.path.abspath(path), 'pkg': pkg, 'fall': fall_criteria(pkg)}
    with open(path, 'rb') as f:
        s['spec_sha'] = hashlib.sha256(f.read()).hexdigest()[:12]
    s['study'] = raw.get('study', os.path.splitext(os.path.basename(path))[0])
    if not isinstance(s['study'], str) or not s['study']:
        raise SpecError('study: expected a name, got %r' % (s['study'],))
    s['storage'] = storage_url(base, overrides.storage or raw.get('storage', s['study'] + '.db'),
                               '--storage' if overrides.storage else 'storage')
    start = _load_start(raw, base, s)
    _load_robot(raw, base, overrides, s, pkg)
    _load_parameters(raw, s, start)
    _load_notes(raw, s, s['ranges'])
    _load_scenarios(raw, base, s, pkg, start)
    _load_objective(raw, s)
    s['randomize'] = load_randomize(raw.get('randomize'), s, pkg, s['base_robot'])
    _load_run(raw, overrides, s)
    _load_warm_start(raw, base, s)
    _load_calibration(raw, s)
    _load_verify_and_output(raw, overrides, base, s)
    return s


def _range(v, where, lo=None, hi=None):
    if not isinstance(v, list) or len(v) != 2:
        raise SpecError('%s: expected [low, high], got %r' % (where, v))
    a, b = float(_num(v[0], where + '[0]', lo, hi)), float(_num(v[1], where + '[1]', lo, hi))
    if a > b:
        raise SpecError('%s: low must not be above high, got [%g, %g]' % (where, a, b))
    return [a, b]


def load_randomize(r, s, pkg, robot):
    """The spec's randomize section (None when absent). The ranges' ends are checked with the
    simulator's own validation (walk_probe --check) on the first scenario."""
    if r is None:
        return None
    if not isinstance(r, dict):
        raise SpecError('randomize: expected a mapping of %s' % ', '.join(RANDOMIZE_KEYS))
    for k in r:
        if k not in RANDOMIZE_KEYS:
            raise SpecError('randomize.%s: unknown field (allowed: %s)' % (k, ', '.join(RANDOMIZE_KEYS)))
    out = {'draws': _num(r.get('draws', 4), 'randomize.draws', 1, 1000, integer=True),
           'include_nominal': r.get('include_nominal', True),
           'score': r.get('score', 'worst'), 'seed': _num(r.get('seed', 0), 'randomize.seed', 0, 2 ** 31 - 1, integer=True)}
    if not isinstance(out['include_nominal'], bool):
        raise SpecError('randomize.include_nominal: expected true or false, got %r' % (out['include_nominal'],))
    if out['score'] not in ('worst', 'quantile'):
        raise SpecError('randomize.score: expected worst or quantile, got %r' % (out['score'],))
    out['quantile'] = None
    if out['score'] == 'quantile':
        out['quantile'] = float(_num(r.get('quantile', 0.25), 'randomize.quantile', 0.0, 1.0))
    elif 'quantile' in r:
        raise SpecError('randomize.quantile: only with score: quantile')
    keys = servo_keys()
    out['servo'] = {}
    for k, v in (r.get('servo') or {}).items():
        if k not in keys:
            raise SpecError('randomize.servo.%s: unknown servo parameter (known: %s)' % (k, ', '.join(keys)))
        out['servo'][k] = _range(v, 'randomize.servo.' + k)
    out['servo_scale'] = {}
    if not isinstance(r.get('servo_scale') or {}, dict):
        raise SpecError('randomize.servo_scale: expected a mapping of servo parameter: [low, high] factors')
    for k, v in (r.get('servo_scale') or {}).items():
        if k not in keys:
            raise SpecError('randomize.servo_scale.%s: unknown servo parameter (known: %s)' % (k, ', '.join(keys)))
        out['servo_scale'][k] = _range(v, 'randomize.servo_scale.' + k)
        if out['servo_scale'][k][0] <= 0.0:
            raise SpecError('randomize.servo_scale.%s: factors must be > 0, got %r' % (k, out['servo_scale'][k][0]))
    out['voltage'] = _range(r['voltage'], 'randomize.voltage', 10.0, 16.0) if 'voltage' in r else None
    out['sim'] = {}
    for k, v in (r.get('sim') or {}).items():
        out['sim'][k] = _range(v, 'randomize.sim.' + str(k))
    out['floor_tilt'] = float(_num(r.get('floor_tilt', 0.0), 'randomize.floor_tilt', 0.0, 0.2))
    out['masses'] = float(_num(r.get('masses', 0.0), 'randomize.masses', 0.0, 0.5))
    out['trunk_com'] = float(_num(r.get('trunk_com', 0.0), 'randomize.trunk_com', 0.0, 0.05))
    # Both ends of every range through the simulator's own checks.
    for end in (0, 1):
        sc = robot_scenario(s['scenarios'][0]['scenario'], {   # a robot at that end of every range
            'servo': {k: v[end] for k, v in out['servo'].items()},
            'servo_scale': {k: v[end] for k, v in out['servo_scale'].items()},
            'sim': {k: v[end] for k, v in out['sim'].items()}})
        if out['floor_tilt']:
            sc['sim']['floor_tilt_x'] = out['floor_tilt']
        try:
            err = check_simulation(sc, pkg, robot, s['start_config'])
        except ScenarioError as e:
            err = str(e)
        if err:
            raise SpecError('randomize: the %s ends of the ranges: simulator configuration: %s' % (
                ('low', 'high')[end], err))
    return out
