"""A trial of tune_gait: its config, its runs (in-process or through ROS), its score.

Score of a trial: the weighted mean over its scenarios of
    speed * mean_r(min(r, 1) - overshoot * max(r - 1, 0))     r: achieved / commanded speed, per
                                                              moving segment and commanded axis
  - tilt * max_tilt [rad]  - heading * heading drift [rad] in segments without a turn command
  - fall * (1 + the part of the scenario not survived)        if it fell.
"Achieved" is the report's steady velocity (whole strides after 1.5 s) or the segment mean.
With `calibrate`, each trial first measures its speed at gait velocity 1 per listed axis and uses
it as max_velocity (issue 5's calibration), so the speed ratios are against calibrated speeds; each
calibration run also counts as a scenario of weight 1 with the fall and tilt terms only.
Every scenario must also pass its no-fall condition: the best trial is the best one without a fall
(the search reports when there is none).
With `randomize`, the score above is computed per robot (the calibration runs on the nominal robot
only: max_velocity is the config's) and the trial's score is the worst robot's (or the lower
quantile); a trial "falls" when any robot falls anywhere. The robots of a trial are drawn from
randomize.seed and the trial's parameters, so the same parameters always meet the same robots.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

import yaml

from ..files import ScenarioError
from ..in_process import run_in_process
from ..scenario import load_scenario
from ..tools import find_script
from .randomize import combine, draw_robots, nominal_robot, robot_scenario, robot_urdf
from .spec import AXIS_KEY, CALIBRATION_IN_PLACE, CALIBRATION_WALK, MAXV_KEYS, check_config


class TrialFailed(Exception):
    """The simulation of a trial failed (invalid parameter combination, walk_probe error): the trial
    counts as failed with this reason; the search goes on."""


def trial_config(spec, params):
    """The start config with `params` (a dict NAME: value) applied; a new dict."""
    cfg = json.loads(json.dumps(spec['start']))
    for k, v in params.items():
        if k in MAXV_KEYS:
            cfg.setdefault('max_velocity', {})[k.split('/')[1]] = float(v)
        elif k.startswith('feedback/'):   # feedback/<global> or feedback/<action>/<gain>, in the feedback map
            *path, key = k.split('/')[1:]
            d = cfg.setdefault('feedback', {})
            for p in path:
                d = d.setdefault(p, {})
            d[key] = float(v)
        else:
            cfg[k] = float(v)
    return cfg


def robot_arguments(robot):
    """run_scenario's (and a worker's) command-line arguments for omni_gait.robot.Robot `robot`."""
    return ['--urdf', robot.urdf, '--servo-config', robot.servo] + (['--robot', robot.description] if robot.description else [])


def run_scenario_ros(sc, cfg_path, tmp, name, robot):
    rep = os.path.join(tmp, name + '.json')
    cmd = [sys.executable, find_script('run_scenario'), sc['path'], '--config', cfg_path,
           '--report', rep, '--quiet', '--duration', '%.6f' % sc['duration']] + robot_arguments(robot)
    # Its own session: a Ctrl-C reaches the worker, which stops run_scenario (and its nodes) cleanly.
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, universal_newlines=True,
                         start_new_session=True)
    try:
        _, err = p.communicate()
    except KeyboardInterrupt:
        p.send_signal(signal.SIGINT)
        try:
            p.wait(30)
        except subprocess.TimeoutExpired:
            p.kill()
        raise
    if p.returncode != 0:
        raise TrialFailed('%s: %s' % (name, (err.strip().splitlines() or ['exit %d' % p.returncode])[-1]))
    with open(rep) as f:
        return json.load(f)


def run_one(spec, entry, cfg_path, backend, tmp, robot=None, files=None):
    """Scenario `entry` on the randomized `robot` (None: the nominal one), whose files (an omni_gait.robot.Robot,
    robot_urdf()) are `files` (None: the spec's)."""
    sc = entry['scenario'] if robot is None else robot_scenario(entry['scenario'], robot)
    name = entry['name'] if robot is None or robot['name'] == 'nominal' else '%s/%s' % (entry['name'], robot['name'])
    if backend == 'ros':
        if robot is not None and robot['name'] != 'nominal':
            raise TrialFailed('%s: randomized robots run in-process only' % name)
        return run_scenario_ros(sc, cfg_path, tmp, entry['name'], spec['base_robot'])
    pkg = spec['pkg']
    try:
        rep, _ = run_in_process(sc, pkg, files or spec['base_robot'], cfg_path, True,
                                   120.0 + 4.0 * sc['duration'], spec['fall'], False)
    except (RuntimeError, ScenarioError) as e:
        raise TrialFailed('%s: %s' % (name, e))
    return rep


def scenario_score(rep, obj):
    """(score, metrics) of one scenario report; see the module docstring."""
    terms, drift = [], 0.0
    for seg in rep['segments']:
        c = seg['command']
        a = seg.get('steady') or seg.get('achieved')
        if a is None or c['walk_in_place']:
            continue
        moving = False
        for axis in ('vx', 'vy', 'wz'):
            if c[axis] != 0.0:
                moving = True
                r = a[axis] / c[axis]
                terms.append(min(r, 1.0) - obj['overshoot'] * max(r - 1.0, 0.0))
        if moving and c['wz'] == 0.0 and seg.get('distance'):
            drift += abs(seg['distance']['yaw'])
    speed = sum(terms) / len(terms) if terms else None
    score = obj['speed'] * (speed if speed is not None else 0.0) - obj['tilt'] * rep['max_tilt'] \
        - obj['heading'] * drift
    if rep['fell']:
        score -= obj['fall'] * (1.0 + max(0.0, 1.0 - rep['fall_time'] / rep['duration']))
    m = {'score': score, 'fell': rep['fell'], 'fall_time': rep['fall_time'], 'max_tilt': rep['max_tilt'],
         'speed_ratio': speed, 'heading_drift': drift,
         'segments': [{'command': s['command'], 'steady': s.get('steady'), 'achieved': s.get('achieved')}
                      for s in rep['segments']]}
    return score, m


def calibrate(spec, cfg, cfg_path, backend, tmp):
    """max_velocity calibration (spec `calibrate`): per listed axis, the steady speed at gait velocity
    1 on that axis (CALIBRATION_IN_PLACE s stepping in place, then CALIBRATION_WALK s), measured
    with this trial's parameters and written into cfg and cfg_path. Returns ({axis: speed, or None
    when the run fell or did not move that way: then the config's value stays}, [(weight 1 score
    term of each run: fall and tilt only, as scenario_score without the speed)])."""
    if not spec['calibrate']:
        return {}, []
    mv = spec['base_robot'].max_velocity()
    mv.update(cfg.get('max_velocity') or {})
    out, terms = {}, []
    obj = dict(spec['objective'], speed=0.0, heading=0.0)
    for axis in spec['calibrate']:
        key = AXIS_KEY[axis]
        path = os.path.join(tmp, 'calibration_%s.yaml' % axis)
        with open(path, 'w') as f:
            yaml.safe_dump({'duration': CALIBRATION_IN_PLACE + CALIBRATION_WALK,
                            'commands': [{'at': 0.0, 'walk_in_place': True},
                                         {'at': CALIBRATION_IN_PLACE, key: float(mv[axis])}]}, f)
        sc = load_scenario(path, spec['pkg'], spec['base_robot'])
        sc['servo'] = dict(sc['servo'], **spec['servo'])
        sc['path'] = path
        rep = run_one(spec, {'scenario': sc, 'name': 'calibration_' + axis}, cfg_path, backend, tmp)
        terms.append(scenario_score(rep, obj)[0])
        seg = rep['segments'][-1]
        v = (seg.get('steady') or seg.get('achieved') or {}).get(key)
        out[axis] = round(v, 6) if (not rep['fell'] and v is not None and v > 0.0) else None
    cfg.setdefault('max_velocity', {}).update({a: v for a, v in out.items() if v is not None})
    with open(cfg_path, 'w') as f:
        yaml.safe_dump(cfg, f)
    return out, terms


def score_bound(spec, robots, partial, cal_terms):
    """The largest score a trial can still reach (evaluate()'s sums): `partial` holds (total, wsum)
    of the robots whose runs have started, in the order of `robots`; the nominal robot starts from
    its calibration runs (weight 1 each). A scenario not yet run scores at most objective.speed (its
    speed term is at most 1, every other term is a penalty >= 0). combine() grows with each robot's
    score, so its value at the robots' bounds bounds the trial's score."""
    w_all = sum(e['weight'] for e in spec['scenarios'])
    bounds = []
    for i, robot in enumerate(robots):
        n_cal = float(len(cal_terms)) if robot['name'] == 'nominal' else 0.0
        total, wsum = partial[i] if i < len(partial) else (sum(cal_terms) if n_cal else 0.0, n_cal)
        bounds.append((total + (n_cal + w_all - wsum) * spec['objective']['speed']) / (n_cal + w_all))
    return combine(bounds, spec['randomize'])


def evaluate(spec, params, backend=None, nominal_only=False, stop=None):
    """Runs a trial: (score, {scenario name: metrics}). Raises TrialFailed with a reason.
    nominal_only: the nominal robot alone (verify: the randomized robots were scored in-process).
    stop (early stop): called as stop(bound, fallen, calibrated, runs) after the calibration and after
    each scenario run but the last, with score_bound(), what the trial fell in so far (fallen_in()), the
    calibrated speeds and the number of runs so far; it raises to end the trial there."""
    backend = backend or spec['backend']
    tmp = tempfile.mkdtemp(prefix='omni_gait_trial_')
    try:
        cfg = trial_config(spec, params)
        cfg_path = os.path.join(tmp, 'gait.yaml')
        with open(cfg_path, 'w') as f:
            yaml.safe_dump(cfg, f)
        err = check_config(cfg_path)
        if err:
            raise TrialFailed('invalid parameter combination: %s' % err)
        calibrated, cal_terms = calibrate(spec, cfg, cfg_path, backend, tmp)
        robots = [nominal_robot()] if nominal_only else draw_robots(spec, params)
        per, robot_scores, robots_out = {}, [], []
        if calibrated:
            per['_calibration'] = calibrated
        partial, runs = [], len(cal_terms)
        if stop is not None and cal_terms:
            stop(score_bound(spec, robots, partial, cal_terms), fallen_in(per), calibrated, runs)
        last = len(cal_terms) + len(robots) * len(spec['scenarios'])   # a trial's runs
        for robot in robots:
            files = robot_urdf(spec, robot, tmp)
            nominal = robot['name'] == 'nominal'
            total, wsum, fell = (sum(cal_terms), float(len(cal_terms)), False) if nominal else (0.0, 0.0, False)
            partial.append((total, wsum))
            for e in spec['scenarios']:
                rep = run_one(spec, e, cfg_path, backend, tmp, robot, files)
                sc, m = scenario_score(rep, spec['objective'])
                if nominal:
                    per[e['name']] = m
                fell = fell or bool(rep['fell'])
                total += e['weight'] * sc
                wsum += e['weight']
                runs += 1
                if stop is not None and runs < last:   # after the last run: the score itself
                    partial[-1] = (total, wsum)
                    so_far = dict(per, _robots=robots_out + [{'name': robot['name'], 'fell': fell}])
                    stop(score_bound(spec, robots, partial, cal_terms), fallen_in(so_far), calibrated, runs)
            robot_scores.append(total / wsum)
            robots_out.append({'name': robot['name'], 'score': total / wsum, 'fell': fell,
                               'servo': robot['servo'], 'servo_scale': robot['servo_scale'], 'sim': robot['sim'],
                               'voltage': robot.get('voltage'), 'urdf_edit': robot['urdf_edit']})
        if spec['randomize']:
            per['_robots'] = robots_out
        return combine(robot_scores, spec['randomize']), per
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

def fallen_in(per):
    """The scenarios (and calibration axes, and randomized robots) of a trial's metrics in which the
    robot fell."""
    out = [k for k, m in per.items() if not k.startswith('_') and m['fell']]
    out += ['randomized %s' % r['name'] for r in per.get('_robots') or [] if r['fell'] and r['name'] != 'nominal']
    return out + ['calibration of max_velocity/%s' % a for a, v in (per.get('_calibration') or {}).items() if v is None]
