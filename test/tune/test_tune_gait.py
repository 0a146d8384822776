#!/usr/bin/env python3
"""Tests of tune_gait (scripts/tune_gait), small searches on short scenarios (in-process backend).

    test_tune_gait.py search      a deliberately bad start config (Table I's step height and
                                  frequency, which falls) is improved by an 8-trial search; outputs; failed trials;
                                  early stop scores what it completes bit for bit and stops only losers
    test_tune_gait.py resume      a search interrupted like Ctrl-C keeps its trials and finishes when
                                  run again; the interrupted trial is run again; trial determinism
    test_tune_gait.py spec        malformed specs: exit status 2, one line naming the field, nothing run;
                                  the early stop's rules and score bound
"""
import csv
import glob
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
TUNE = os.path.join(PKG, 'scripts', 'tune_gait')
# A set that walks in the simulator's physics and stays as it is (the robust search's start config).
START = os.path.join(PKG, 'test', 'fixtures', 'nimbro_op_sim_robust_start.yaml')


def env():
    e = dict(os.environ)
    e['PATH'] = '/usr/bin:' + e.get('PATH', '')
    return e


def write(path, data):
    with open(path, 'w') as f:
        if isinstance(data, str):
            f.write(data)
        else:
            yaml.safe_dump(data, f)
    return path


def scenario(tmp, duration=5.0):
    return write(os.path.join(tmp, 'fwd.yaml'), {
        'duration': duration, 'commands': [{'at': 0.0, 'walk_in_place': True}, {'at': 1.5, 'vx': 0.2}]})


def push_scenario(tmp):
    """Stepping in place for 6 s, a 1.5 N s forward push on the trunk at 4 s."""
    return write(os.path.join(tmp, 'push.yaml'), {
        'duration': 6.0, 'commands': [{'at': 0.0, 'walk_in_place': True}],
        'pushes': [{'at': 4.0, 'link': 'base_link', 'impulse': [1.5, 0.0, 0.0]}]})


def bad_start(tmp):
    """START with Table I's step height C8 0.3: falls within 4 s (walk_probe, 0.7 forward after 1.5 s
    in place: C8 0.04-0.13 walks at 0.12-0.26 m/s, 0.14-0.3 falls but at 0.2)."""
    with open(START) as f:
        cfg = yaml.safe_load(f)
    cfg['C8'] = 0.3
    return write(os.path.join(tmp, 'bad_start.yaml'), cfg)


def run(spec, *extra, timeout=600.0):
    t0 = time.time()
    p = subprocess.run([sys.executable, TUNE, spec] + list(extra), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, env=env(), timeout=timeout)
    return p, time.time() - t0


def load_tune():
    """tune_gait's modules (the package omni_gait.tune) as one namespace: tune.load_spec, tune.evaluate, ..."""
    import types
    from omni_gait.tune import output, randomize, spec, study, trial
    ns = {}
    for mod in (spec, randomize, trial, study, output):
        ns.update((k, v) for k, v in vars(mod).items() if not k.startswith('__'))
    return types.SimpleNamespace(**ns)


def study_trials(db, name):
    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna.load_study(study_name=name, storage='sqlite:///' + db).get_trials()


class Search(unittest.TestCase):
    def test_improves_a_bad_start_config(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_')
        spec = write(os.path.join(tmp, 'spec.yaml'), {
            'study': 'improve', 'storage': 'improve.db', 'start_config': bad_start(tmp),
            'parameters': {'C8': {'low': 0.04, 'high': 0.3, 'why': 'step height'}},
            'scenarios': [{'file': scenario(tmp)}], 'trials': 16, 'workers': 2, 'seed': 3,
            'verify': 'none', 'output': 'out'})
        p, wall = run(spec)
        print(p.stdout)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(tmp, 'out', 'summary.json')) as f:
            s = json.load(f)
        start, best = s['start'], s['best']
        print('start C8 %.3f score %.3f fell %s | best C8 %.3f score %.3f (%.1f s wall)' % (
            start['params']['C8'], start['score'], start['scenarios']['fwd']['fell'], best['params']['C8'],
            best['score'], wall))
        self.assertEqual(start['number'], 0)
        self.assertEqual(start['params'], {'C8': 0.3})
        self.assertTrue(start['scenarios']['fwd']['fell'], 'the bad start config should fall')
        self.assertTrue(best['feasible'])
        self.assertFalse(best['scenarios']['fwd']['fell'])
        self.assertGreater(best['score'], start['score'] + 1.0)
        # Walks at least 30 % of the command: C8 0.04-0.13 does (walk_probe: 0.21-0.26 m/s at 0.04-0.09,
        # 0.12 m/s at 0.13, falls from 0.14 on but at 0.2), 37 % of the range; 15 random trials miss it
        # with a probability of about 0.1 % (which trials two workers draw is not fixed).
        self.assertGreater(best['scenarios']['fwd']['speed_ratio'], 0.3)
        # Two workers may both start the last trial: 16, or 17 when they finished at the same moment.
        self.assertIn(s['trials_complete'], (16, 17))
        # Progress lines: one per trial with the best so far and the time left.
        lines = [l for l in p.stdout.splitlines() if re.match(r'tune_gait: trial +\d+ ', l)]
        self.assertEqual(len(lines), s['trials_complete'], p.stdout)
        self.assertTrue(all('left' in l and 's/trial' in l for l in lines))
        # best.yaml: the engine loads it; header; the tuned value with its comment.
        out = os.path.join(tmp, 'out')
        best_yaml = os.path.join(out, 'best.yaml')
        with open(best_yaml) as f:
            text = f.read()
        self.assertIn('produced by tune_gait', text)
        self.assertIn('best trial #%d' % best['number'], text)
        self.assertIn('sha256', text)
        self.assertIn('date: ', text)
        cfg = yaml.safe_load(text)
        self.assertEqual(cfg['C8'], best['params']['C8'])   # to the last bit: the shipped set is the scored trial
        self.assertIn('tuned in [0.04, 0.3], start 0.3, Table I 0.3: step height', text)
        self.assertIn('C4: 0.03        # Table I\n', text)   # a value the search left as started
        self.assertEqual(cfg['max_velocity'], {'x': 0.292088, 'y': 0.203834, 'phi': 0.86766})   # as started
        gp = subprocess.run(['rosrun', 'omni_gait', 'gait_pattern', '--config', best_yaml, '--ticks', '3'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, env=env())
        self.assertEqual(gp.returncode, 0, gp.stderr)
        with open(os.path.join(out, 'trials.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), s['trials_complete'])
        self.assertEqual({r['state'] for r in rows}, {'COMPLETE'})
        self.assertEqual(sorted(int(r['number']) for r in rows), list(range(len(rows))))
        for name in ('history.png', 'importances.png'):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 5000, name)
        self.assertEqual({r['worker'].split('/')[-1] for r in rows}, {'0', '1'}, 'both workers ran trials')

        # warm_start: a second study first scores the first study's 2 best trials again.
        spec2 = write(os.path.join(tmp, 'spec2.yaml'), {
            'study': 'warm', 'storage': 'warm.db', 'start_config': bad_start(tmp),
            'parameters': {'C8': {'low': 0.04, 'high': 0.3}}, 'scenarios': [{'file': scenario(tmp)}],
            'trials': 3, 'workers': 1, 'warm_start': {'study': 'improve', 'storage': 'improve.db', 'best': 2},
            'verify': 'none', 'output': 'out2'})
        p2, _ = run(spec2)
        self.assertEqual(p2.returncode, 0, p2.stderr)
        first = sorted((t for t in study_trials(os.path.join(tmp, 'improve.db'), 'improve') if t.value is not None),
                       key=lambda t: -t.value)[:2]
        warm = {t.number: t for t in study_trials(os.path.join(tmp, 'warm.db'), 'warm')}
        self.assertEqual(warm[0].params, {'C8': 0.3})
        self.assertEqual([warm[1].params, warm[2].params], [first[0].params, first[1].params])
        self.assertEqual([warm[1].value, warm[2].value], [first[0].value, first[1].value])   # same scenario: same score

    def test_failed_trials_do_not_stop_the_search(self):
        # C6 must stay <= C1 (0.08): most samples of [0, 0.5] are refused by the engine's validation.
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_fail_')
        spec = write(os.path.join(tmp, 'spec.yaml'), {
            'study': 'fail', 'start_config': START, 'parameters': {'C6': {'low': 0.0, 'high': 0.5}},
            'scenarios': [{'file': scenario(tmp, 2.5)}], 'trials': 5, 'seed': 1, 'verify': 'none',
            'output': 'out'})
        p, _ = run(spec)
        print(p.stdout)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(tmp, 'out', 'trials.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 5)
        failed = [r for r in rows if r['state'] == 'FAIL']
        self.assertGreaterEqual(len(failed), 2)
        for r in failed:
            self.assertGreater(float(r['C6']), 0.08)
            self.assertIn('invalid parameter combination', r['fail_reason'])
            self.assertIn('C6', r['fail_reason'])
        self.assertEqual(rows[0]['state'], 'COMPLETE')   # the start config
        self.assertIn('failed: invalid parameter combination', p.stdout)


    def test_early_stop_scores_what_it_completes_bit_for_bit_and_stops_only_losers(self):
        """early_stop: trials stop after a fall or when their bound is below the best; every trial is then
        scored again in full (evaluate() without early stop): the completed ones get the same score to
        the last bit, each stopped one fell while a trial without a fall was done, or scores below the
        best, and the chosen best is the best of the full scores."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_early_')
        left = write(os.path.join(tmp, 'left.yaml'), {
            'duration': 4.0, 'commands': [{'at': 0.0, 'walk_in_place': True}, {'at': 1.5, 'vy': 0.1}]})
        spec_path = write(os.path.join(tmp, 'spec.yaml'), {
            'study': 'early', 'storage': 'early.db', 'start_config': bad_start(tmp),
            'parameters': {'C8': {'low': 0.04, 'high': 0.3}},
            'scenarios': [{'file': scenario(tmp, 4.0)}, {'file': left}], 'trials': 12, 'workers': 1, 'seed': 3,
            'verify': 'none', 'output': 'out', 'early_stop': True})
        tune = load_tune()
        spec = tune.load_spec(spec_path, tune.no_overrides())
        self.assertTrue(spec['early_stop'])
        # The trials' parameters queued in this order (a worker's sampler is seeded with its pid, so
        # sampled ones would differ from run to run): the start config (C8 0.3, falls), then step
        # heights that walk (0.04-0.13) and that fall (0.14-0.3 but about 0.2) mixed, so that trials
        # run after one without a fall is done.
        study = tune.open_study(spec, create=True)
        study.enqueue_trial(tune.start_values(spec), user_attrs={'start_config': True})
        for c8 in (0.08, 0.27, 0.05, 0.25, 0.11, 0.29, 0.06, 0.16, 0.13, 0.28, 0.09):
            study.enqueue_trial({'C8': c8})
        p, wall = run(spec_path)
        print(p.stdout)
        self.assertEqual(p.returncode, 0, p.stderr)
        trials = study_trials(os.path.join(tmp, 'early.db'), 'early')
        self.assertEqual(len(trials), 12)
        states = [t.state.name for t in trials]
        self.assertEqual(trials[0].state.name, 'COMPLETE')            # the start config is never stopped
        self.assertGreaterEqual(states.count('PRUNED'), 2, states)
        self.assertGreaterEqual(states.count('COMPLETE'), 2, states)
        full = {}
        for t in trials:
            full[t.number] = tune.evaluate(spec, t.params)
        feasible_full = [n for n, (v, per) in full.items() if not tune.fallen_in(per)]
        best_full = max(feasible_full, key=lambda n: (full[n][0], -n))
        done_before = []   # the complete trials before each stopped one (one worker: in number order)
        for t in trials:
            score, per = full[t.number]
            if t.state.name == 'COMPLETE':
                self.assertEqual(t.value, score, 'trial %d: not the same score' % t.number)
                self.assertEqual(bool(t.user_attrs['feasible']), not tune.fallen_in(per))
                done_before.append(t)
                continue
            self.assertEqual(t.state.name, 'PRUNED')
            why = t.user_attrs['fail_reason']
            self.assertTrue(why.startswith('stopped early after 1 run: '), why)   # 2 scenarios: after the first
            ok = [d for d in done_before if d.user_attrs['feasible']]
            if 'fell' in why:
                self.assertTrue(tune.fallen_in(per), 'trial %d stopped for a fall it did not have' % t.number)
                self.assertTrue(ok, 'trial %d stopped for a fall before any trial without one' % t.number)
            else:
                self.assertIn('can reach at most', why)
                top = max(ok or done_before, key=lambda d: d.value)
                bound = float(why.split('at most ')[1].split(',')[0])
                self.assertLess(score, top.value, 'trial %d scores %r in full, not below #%d' % (t.number, score, top.number))
                self.assertLessEqual(score, bound + 1e-4, 'trial %d: the bound %r is below its score %r' % (
                    t.number, bound, score))
            self.assertNotEqual(t.number, best_full)
        with open(os.path.join(tmp, 'out', 'summary.json')) as f:
            summ = json.load(f)
        self.assertEqual(summ['best']['number'], best_full)
        self.assertEqual(summ['trials_stopped_early'], states.count('PRUNED'))
        with open(os.path.join(tmp, 'out', 'best.yaml')) as f:
            self.assertIn('%d stopped early' % states.count('PRUNED'), f.read())
        self.assertIn('stopped early after 1 run', p.stdout)


class Resume(unittest.TestCase):
    def test_interrupted_search_resumes_without_losing_a_trial(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_resume_')
        db = os.path.join(tmp, 'resume.db')
        spec = write(os.path.join(tmp, 'spec.yaml'), {
            'study': 'resume', 'storage': db, 'start_config': START,
            'parameters': {'C17': {'low': 0.03, 'high': 0.05}, 'C25': {'low': 0.065, 'high': 0.085}},
            'scenarios': [{'file': scenario(tmp, 6.0)}], 'trials': 6, 'workers': 1, 'seed': 5,
            'calibrate': ['x'], 'verify': 'none', 'output': 'out'})
        # Like Ctrl-C in a terminal: SIGINT to the process group, once 2 trials are done.
        proc = subprocess.Popen([sys.executable, TUNE, spec], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                universal_newlines=True, env=env(), start_new_session=True)
        deadline = time.time() + 300
        done = []
        while time.time() < deadline:
            time.sleep(0.2)
            if os.path.exists(db):
                try:
                    done = [t for t in study_trials(db, 'resume') if t.state.name == 'COMPLETE']
                except Exception:  # noqa: BLE001 - the study is being created
                    continue
            if len(done) >= 2:
                break
        self.assertGreaterEqual(len(done), 2, 'no two trials within 300 s')
        time.sleep(0.25)   # into the next trial
        os.killpg(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=120)
        print(out, err)
        self.assertNotEqual(proc.returncode, 0, 'the search was not interrupted')
        before = {t.number: t for t in study_trials(db, 'resume')}
        complete = {n: t for n, t in before.items() if t.state.name == 'COMPLETE'}
        interrupted = [t for t in before.values() if t.state.name == 'FAIL' and
                       t.user_attrs.get('fail_reason') == 'interrupted']
        self.assertLess(len(complete), 6, 'the search ended before the interruption')
        self.assertEqual([t for t in before.values() if t.state.name == 'RUNNING'], [])
        print('interrupted after %d complete trials; interrupted trials: %s' % (
            len(complete), [t.number for t in interrupted]))

        p, _ = run(spec)
        print(p.stdout)
        self.assertEqual(p.returncode, 0, p.stderr)
        after = {t.number: t for t in study_trials(db, 'resume')}
        for n, t in complete.items():   # nothing lost, nothing changed
            self.assertEqual(after[n].state.name, 'COMPLETE')
            self.assertEqual(after[n].params, t.params)
            self.assertEqual(after[n].value, t.value)
        self.assertEqual(sum(1 for t in after.values() if t.state.name == 'COMPLETE'), 6)
        for t in interrupted:   # run again with the same parameters
            again = [a for a in after.values() if a.user_attrs.get('retry_of') == t.number]
            self.assertEqual(len(again), 1, 'interrupted trial %d not run again' % t.number)
            self.assertEqual(again[0].params, t.params)
            self.assertEqual(again[0].state.name, 'COMPLETE')
        self.assertEqual(sum(1 for t in after.values() if t.user_attrs.get('start_config')
                             and t.state.name == 'COMPLETE'), 1)

        # max_velocity/x calibrated in each trial (its speed at gait velocity 1); best.yaml has the
        # best trial's, y and phi as started.
        with open(os.path.join(tmp, 'out', 'summary.json')) as f:
            best = json.load(f)['best']
        with open(os.path.join(tmp, 'out', 'best.yaml')) as f:
            text = f.read()
        cfg = yaml.safe_load(text)
        cal = best['scenarios']['_calibration']['x']
        self.assertGreater(cal, 0.2)
        self.assertAlmostEqual(cfg['max_velocity']['x'], cal, places=5)
        self.assertEqual((cfg['max_velocity']['y'], cfg['max_velocity']['phi']), (0.203834, 0.86766))
        self.assertIn('calibrated: the speed at gait velocity 1', text)
        self.assertEqual(len({t.user_attrs['scenarios']['_calibration']['x'] for t in after.values()
                              if t.state.name == 'COMPLETE'}) > 1, True, 'calibration does not depend on the trial')

        # Determinism: a trial's parameters scored again give the same score, to the last bit.
        tune = load_tune()

        class Args:
            storage = trials = workers = output = verify = None
        s = tune.load_spec(spec, Args())
        t = complete[max(complete)]
        score, per = tune.evaluate(s, t.params)
        score2, per2 = tune.evaluate(s, t.params)
        print('trial %d: stored %r, scored again %r and %r' % (t.number, t.value, score, score2))
        self.assertEqual(score, t.value)
        self.assertEqual(score2, t.value)
        self.assertEqual(per, per2)
        other = dict(t.params, C17=0.03 if t.params['C17'] > 0.04 else 0.05)
        self.assertNotEqual(tune.evaluate(s, other)[0], t.value)


GOOD = {'study': 'bad', 'start_config': START, 'parameters': {'C17': {'low': 0.03, 'high': 0.05}},
        'scenarios': [{'file': os.path.join(PKG, 'scenarios', 'forward.yaml'), 'duration': 4}],
        'trials': 2, 'verify': 'none', 'output': 'out'}


class Spec(unittest.TestCase):
    def bad(self, mutate, field, raw=None):
        import copy
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_spec_')
        s = copy.deepcopy(GOOD)
        mutate(s, tmp)
        path = write(os.path.join(tmp, 'spec.yaml'), raw if raw is not None else s)
        p, wall = run(path, timeout=60.0)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        print('%s -> %s' % (field, lines))
        self.assertEqual(p.returncode, 2, 'exit status %d for %s:\n%s' % (p.returncode, field, p.stderr))
        self.assertEqual(len(lines), 1, 'not one error line: %r' % lines)
        self.assertIn(field, lines[0])
        self.assertEqual(p.stdout, '')
        self.assertEqual(set(os.listdir(tmp)) - {'spec.yaml', 'extra.yaml'}, set(), 'something was run or created')

    def test_unknown_parameter(self):
        self.bad(lambda s, t: s['parameters'].update(C99={'low': 0, 'high': 1}), 'parameters.C99')

    def test_bound_outside_the_engine_range(self):
        self.bad(lambda s, t: s['parameters'].update(C17={'low': 0.03, 'high': 0.9}), 'parameters.C17.high')

    def test_open_bound(self):   # Ct1 in (0, pi): 0 itself is refused
        self.bad(lambda s, t: s['parameters'].update(Ct1={'low': 0.0, 'high': 2.0}), 'parameters.Ct1.low')

    def test_low_not_below_high(self):
        self.bad(lambda s, t: s['parameters'].update(C17={'low': 0.05, 'high': 0.03}), 'parameters.C17')

    def test_missing_bound(self):
        self.bad(lambda s, t: s['parameters'].update(C17={'low': 0.03}), 'parameters.C17.high')

    def test_missing_scenario_file(self):
        self.bad(lambda s, t: s['scenarios'].append({'file': 'nowhere.yaml'}), 'scenarios[1].file')

    def test_malformed_scenario(self):
        def m(s, t):
            write(os.path.join(t, 'extra.yaml'), {'duration': 2.0, 'commands': [{'at': 0.0, 'vz': 1.0}]})
            s['scenarios'].append({'file': 'extra.yaml'})
        self.bad(m, 'scenarios[1].file')

    def test_unknown_field(self):
        self.bad(lambda s, t: s.update(budget=3), 'budget')

    def test_unknown_objective_term(self):
        self.bad(lambda s, t: s.update(objective={'beauty': 1.0}), 'objective.beauty')

    def test_missing_start_config(self):
        self.bad(lambda s, t: s.update(start_config='nowhere.yaml'), 'start_config')

    def test_invalid_start_config(self):
        def m(s, t):
            write(os.path.join(t, 'extra.yaml'), {'C6': 0.5})   # C6 > C1
            s['start_config'] = 'extra.yaml'
        self.bad(m, 'start_config')

    def test_bad_storage(self):
        self.bad(lambda s, t: s.update(storage='redis://localhost/0'), 'storage')

    def test_bad_trials(self):
        self.bad(lambda s, t: s.update(trials=0), 'trials')

    def test_warm_start_from_itself(self):
        self.bad(lambda s, t: s.update(storage='x.db', warm_start={'study': 'bad', 'storage': 'x.db'}), 'warm_start')

    def test_searched_max_velocity_starts_from_the_robot_without_one_in_the_start_config(self):
        """A max_velocity axis searched while the start config has none starts at the robot's own
        (its description's, else gait_node's defaults); was: an AttributeError traceback."""
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_maxv_')
        with open(START) as f:
            cfg = yaml.safe_load(f)
        cfg.pop('max_velocity', None)
        start = write(os.path.join(tmp, 'start.yaml'), cfg)
        d = dict(GOOD, start_config=start, parameters={'max_velocity/x': {'low': 0.1, 'high': 0.5}})
        none = tune.no_overrides()
        spec = tune.load_spec(write(os.path.join(tmp, 'spec.yaml'), d), none)
        self.assertEqual(tune.start_values(spec), {'max_velocity/x': spec['base_robot'].max_velocity()['x']})
        self.assertGreater(spec['base_robot'].max_velocity()['x'], 0.1)

    def test_feedback_closes_the_loop_of_every_trial(self):
        """feedback: FILE puts its feedback: map into every trial's config (closed loop in-process,
        as run_scenario --feedback): the same parameters score otherwise than open loop; a file
        without the map or with a value the feedback refuses is one error before anything runs."""
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_fb_')
        push = push_scenario(tmp)
        none = tune.no_overrides()
        d = dict(GOOD, scenarios=[{'file': push}])
        open_loop = tune.load_spec(write(os.path.join(tmp, 'ol.yaml'), d), none)
        closed = tune.load_spec(write(os.path.join(tmp, 'fb.yaml'), dict(
            d, feedback=os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml'))), none)
        params = tune.start_values(closed)
        self.assertTrue(tune.trial_config(closed, params)['feedback']['enabled'])
        self.assertNotIn('feedback', tune.trial_config(open_loop, params))
        a, _ = tune.evaluate(open_loop, params)
        b, _ = tune.evaluate(closed, params)
        print('score open loop %r, closed loop %r' % (a, b))
        self.assertNotEqual(a, b)
        self.assertEqual(tune.evaluate(closed, params)[0], b)   # deterministic, closed loop too
        bad = write(os.path.join(tmp, 'nofb.yaml'), {'C8': 0.1})
        worse = write(os.path.join(tmp, 'badfb.yaml'), {'feedback': {'enabled': True, 'hip_pitch': {'kp': 50.0}}})
        for f, msg in ((bad, 'has no feedback: map'), (worse, 'feedback/hip_pitch/kp')):
            with self.assertRaises(tune.SpecError) as e:
                tune.load_spec(write(os.path.join(tmp, 'x.yaml'), dict(d, feedback=f)), none)
            self.assertIn(msg, str(e.exception))

    def test_reference_gives_every_trial_the_recorded_reference(self):
        """reference: FILE (with the feedback on) puts the recorded limit-cycle reference into every
        trial's config (gait_node's ~feedback_reference, walk_probe --reference): the corrections act
        from the start, so the same parameters score otherwise than with the reference still to be
        learned; a missing file, the feedback off, or a malformed reference: one error naming
        reference, before anything runs."""
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_ref_')
        push = push_scenario(tmp)
        none = tune.no_overrides()
        ref = os.path.join(PKG, 'test', 'fixtures', 'feedback_board_reference.yaml')
        d = dict(GOOD, scenarios=[{'file': push}], feedback=os.path.join(PKG, 'test', 'fixtures', 'feedback_board_recorded.yaml'))
        learning = tune.load_spec(write(os.path.join(tmp, 'learn.yaml'), d), none)
        recorded = tune.load_spec(write(os.path.join(tmp, 'ref.yaml'), dict(d, reference=ref)), none)
        params = tune.start_values(recorded)
        self.assertEqual(tune.trial_config(recorded, params)['feedback_reference'], ref)
        self.assertNotIn('feedback_reference', tune.trial_config(learning, params))
        a, _ = tune.evaluate(learning, params)
        b, _ = tune.evaluate(recorded, params)
        print('score learning the reference %r, with the recorded one %r' % (a, b))
        self.assertNotEqual(a, b)
        self.assertEqual(tune.evaluate(recorded, params)[0], b)   # deterministic
        malformed = write(os.path.join(tmp, 'bad_ref.yaml'), {'reference': {'phase_bins': 3}})
        for extra, msg in (({'reference': os.path.join(tmp, 'none.yaml')}, 'reference: no such file'),
                           ({'reference': ref, 'feedback': None}, 'reference: the balance feedback is off'),
                           ({'reference': malformed}, 'reference: reference file')):
            bad = dict(d, **extra)
            if bad['feedback'] is None:
                bad.pop('feedback')
            with self.assertRaises(tune.SpecError) as e:
                tune.load_spec(write(os.path.join(tmp, 'bad.yaml'), bad), none)
            print('%s -> %s' % (extra, e.exception))
            self.assertIn(msg, str(e.exception))

    def test_feedback_gains_are_searched_in_the_feedback_map(self):
        """parameters feedback/<action>/<gain> (ranges from gait_pattern --feedback-param-ranges): each
        trial's value goes into its config's feedback map and changes the closed-loop score; searched
        with the feedback off, or outside its range: one error naming the parameter."""
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_gains_')
        push = push_scenario(tmp)
        none = tune.no_overrides()
        fb = os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml')
        gains = {'feedback/hip_pitch/kp': {'low': 0.0, 'high': 1.0}, 'feedback/learn_strides': {'low': 5.0, 'high': 40.0}}
        d = dict(GOOD, scenarios=[{'file': push}], feedback=fb, parameters=gains)
        spec = tune.load_spec(write(os.path.join(tmp, 'spec.yaml'), d), none)
        with open(fb) as f:
            sagittal = yaml.safe_load(f)['feedback']
        self.assertEqual(tune.start_values(spec), {'feedback/hip_pitch/kp': sagittal['hip_pitch']['kp'],
                                                   'feedback/learn_strides': sagittal['learn_strides']})
        cfg = tune.trial_config(spec, {'feedback/hip_pitch/kp': 0.9, 'feedback/learn_strides': 5.0})
        self.assertEqual(cfg['feedback']['hip_pitch']['kp'], 0.9)
        self.assertEqual(cfg['feedback']['learn_strides'], 5.0)
        self.assertEqual(cfg['feedback']['hip_pitch']['kd'], sagittal['hip_pitch']['kd'])   # the rest as the file
        a, _ = tune.evaluate(spec, {'feedback/hip_pitch/kp': 0.0, 'feedback/learn_strides': 5.0})
        b, _ = tune.evaluate(spec, {'feedback/hip_pitch/kp': 1.0, 'feedback/learn_strides': 5.0})
        print('score with hip pitch kp 0: %r, kp 1: %r' % (a, b))
        self.assertNotEqual(a, b)
        for extra, msg in (({'feedback': None}, 'searched with the feedback off'),
                           ({'parameters': {'feedback/hip_pitch/kp': {'low': 0.0, 'high': 30.0}}}, 'outside'),
                           ({'parameters': {'feedback/hip_pitch/kq': {'low': 0.0, 'high': 1.0}}}, 'unknown parameter')):
            bad = dict(d, **extra)
            if bad['feedback'] is None:
                bad.pop('feedback')
            with self.assertRaises(tune.SpecError) as e:
                tune.load_spec(write(os.path.join(tmp, 'bad.yaml'), bad), none)
            self.assertIn(msg, str(e.exception))

    def test_bad_early_stop(self):
        self.bad(lambda s, t: s.update(early_stop='yes'), 'early_stop')

    def test_bad_backend(self):
        self.bad(lambda s, t: s.update(backend='gazebo'), 'backend')

    def test_not_yaml(self):
        self.bad(lambda s, t: None, 'YAML', raw='parameters: [1, 2\n')

    def test_the_worked_spec_loads(self):
        """The worked tuning spec of the product (tune/kidsize.yaml, the second robot's search) stays a
        valid spec: its scenarios, start config and ranges load as tune_gait loads them. (The studies'
        specs in lab/ are loaded by lab's own smoke test, lab/test_lab.py.)"""
        tune = load_tune()
        specs = sorted(glob.glob(os.path.join(PKG, 'tune', '*.yaml')))
        self.assertEqual(specs, [os.path.join(PKG, 'tune', 'kidsize.yaml')])
        s = tune.load_spec(specs[0], tune.no_overrides())
        self.assertEqual(len(s['scenarios']), 11)
        self.assertTrue(all(os.path.isfile(e['file']) for e in s['scenarios']))

    def test_robot_without_its_description(self):
        # The second robot's URDF with the canonical names: check_robot's line with the names to write.
        self.bad(lambda s, t: s.update(urdf=os.path.join(PKG, 'urdf', 'kidsize.urdf')),
                 'joint_names: {right_hip_yaw: r_hip_yaw_joint')

    def test_robot_description_with_swapped_names(self):
        def m(s, t):
            with open(os.path.join(PKG, 'urdf', 'kidsize.yaml')) as f:
                d = yaml.safe_load(f)
            d['joint_names']['left_hip_roll'], d['joint_names']['left_hip_pitch'] = 'LHipPitch', 'LHipRoll'
            s.update(urdf=os.path.join(PKG, 'urdf', 'kidsize.urdf'), robot=write(os.path.join(t, 'extra.yaml'), d))
        self.bad(m, 'joint_names: {left_hip_roll: LHipRoll, left_hip_pitch: LHipPitch}')

    def test_the_second_robot_by_spec_and_by_command_line(self):
        """urdf, robot, servo_config in the spec (relative to it), or --urdf, --robot, --servo-config
        on top: the same robot reaches the scenarios' checks, the runs and the workers."""
        import argparse
        import copy
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_robot_')
        s = copy.deepcopy(GOOD)
        s.update(urdf=os.path.relpath(os.path.join(PKG, 'urdf', 'kidsize.urdf'), tmp),
                 robot=os.path.relpath(os.path.join(PKG, 'urdf', 'kidsize.yaml'), tmp),
                 servo_config=os.path.relpath(os.path.join(PKG, 'config', 'kidsize_servo.yaml'), tmp))
        path = write(os.path.join(tmp, 'spec.yaml'), s)
        none = tune.no_overrides()
        spec = tune.load_spec(path, none)
        r = spec['base_robot']
        self.assertEqual(r.urdf, os.path.join(PKG, 'urdf', 'kidsize.urdf'))
        self.assertEqual(r.leg_joints()[3], 'r_knee_joint')
        self.assertEqual(r.leg_joints()[9], 'LKnee')
        self.assertEqual(r.max_velocity(), {'x': 0.15, 'y': 0.08, 'phi': 0.6})   # kidsize.yaml's
        args = tune.robot_arguments(r)
        self.assertEqual(args[args.index('--robot') + 1], os.path.join(PKG, 'urdf', 'kidsize.yaml'))
        self.assertEqual(args[args.index('--servo-config') + 1], os.path.join(PKG, 'config', 'kidsize_servo.yaml'))
        # The command line wins: back to the project robot.
        cli = argparse.Namespace(**dict(vars(none), urdf=os.path.join(PKG, 'urdf', 'omni_gait.urdf'),
                                        robot=os.path.join(PKG, 'urdf', 'omni_gait_none.yaml')))
        with self.assertRaises(tune.SpecError):   # a description that does not exist: one error
            tune.load_spec(path, cli)
        cli.robot = None
        s.pop('robot')
        write(path, s)
        spec = tune.load_spec(path, cli)
        self.assertEqual(spec['base_robot'].leg_joints()[3], 'right_knee')

    def test_early_stop_rules(self):
        """stop_reason(): a trial stops only when it can no longer become best_trial(); score_bound()
        is never below the score the trial ends with (random trials, any order of the runs)."""
        import random
        import optuna
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        tune = load_tune()
        D = optuna.distributions.FloatDistribution(0.0, 1.0)

        def study_of(*trials):
            st = optuna.create_study(direction='maximize')
            for value, feasible, x in trials:
                st.add_trial(optuna.trial.create_trial(
                    params={'C8': 0.5}, distributions={'C8': D}, value=value,
                    user_attrs={'feasible': feasible, 'scenarios': {'_calibration': {'x': x}}}))
            return st
        spec = {'min_max_velocity': {}}
        R = tune.stop_reason
        self.assertIsNone(R(spec, study_of(), -100.0, ['fwd'], {}))            # nothing to lose against
        ok = study_of((0.5, True, 0.3), (0.9, False, 0.3))
        self.assertIn('fell (fwd) while trial #0 has no fall', R(spec, ok, 5.0, ['fwd'], {}))
        self.assertIn('at most 0.4000, below trial #0 (0.5000)', R(spec, ok, 0.4, [], {}))
        self.assertIsNone(R(spec, ok, 0.5, [], {}))                            # a tie is not beaten
        self.assertIsNone(R(spec, ok, 0.6, [], {}))
        fell = study_of((0.5, False, 0.3))                                     # every trial fell so far
        self.assertIsNone(R(spec, fell, -9.0, [], {}))   # it may be the first without a fall: chosen whatever its score
        self.assertIn('below trial #0', R(spec, fell, 0.4, ['left'], {}))    # it fell too: scores compete
        self.assertIsNone(R(spec, fell, 0.6, ['left'], {}))
        mmv = {'min_max_velocity': {'x': 0.25}}
        fast = study_of((0.5, True, 0.3))
        self.assertIn('below min_max_velocity', R(mmv, fast, 9.0, [], {'x': 0.2}))
        self.assertIsNone(R(mmv, fast, 0.6, [], {'x': 0.3}))
        self.assertIn('below trial #0', R(mmv, fast, 0.4, [], {'x': 0.3}))
        slow = study_of((0.5, True, 0.2))                                      # none reaches it yet
        self.assertIsNone(R(mmv, slow, -9.0, [], {'x': 0.3}))   # the first fast enough: chosen whatever its score
        self.assertIn('below trial #0', R(mmv, slow, 0.4, [], {'x': 0.2}))
        self.assertIn('while trial #0 has no fall', R(mmv, slow, 9.0, ['fwd'], {'x': 0.3}))

        rng = random.Random(5)
        for _ in range(400):
            n_sc, n_rob, n_cal = rng.randint(1, 5), rng.randint(1, 4), rng.randint(0, 3)
            obj = dict(tune.OBJECTIVE_DEFAULTS, speed=rng.choice([0.0, 0.5, 1.0, 2.0]))
            rnd = None if n_rob == 1 else {'score': rng.choice(['worst', 'quantile']), 'quantile': rng.random()}
            sp = {'scenarios': [{'weight': rng.choice([0.5, 1.0, 2.0, 3.0])} for _ in range(n_sc)],
                  'objective': obj, 'randomize': rnd}
            robots = [{'name': 'nominal'}] + [{'name': 'robot%d' % i} for i in range(1, n_rob)]
            cal = [-rng.random() * 3.0 for _ in range(n_cal)]
            # A scenario's score: at most obj.speed (a speed ratio term <= 1, minus penalties).
            run_scores = [[obj['speed'] * rng.random() - rng.random() * rng.choice([0.0, 0.1, 4.0]) for _ in range(n_sc)]
                          for _ in robots]
            scores, bounds, partial = [], [], []
            for i, robot in enumerate(robots):
                total, wsum = (sum(cal), float(n_cal)) if i == 0 else (0.0, 0.0)
                partial.append((total, wsum))
                for e, sc in zip(sp['scenarios'], run_scores[i]):
                    total += e['weight'] * sc
                    wsum += e['weight']
                    partial[-1] = (total, wsum)
                    bounds.append(tune.score_bound(sp, robots, list(partial), cal))
                scores.append(total / wsum)
            final = tune.combine(scores, rnd)
            for b in bounds:
                self.assertGreaterEqual(b, final - 1e-12 * max(1.0, abs(final)))
            self.assertAlmostEqual(bounds[-1], final, places=12)               # all run: the score itself

    def test_min_max_velocity_picks_the_best_trial_fast_enough(self):
        """min_max_velocity: the best trial without a fall whose calibrated speeds reach it, a header
        line naming the top score it passed over; the best without a fall when none reaches it;
        a bad value or an axis that is not calibrated is one error."""
        import optuna
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        tune = load_tune()
        study = optuna.create_study(direction='maximize')
        D = optuna.distributions.FloatDistribution(0.0, 1.0)
        for value, feasible, x in ((0.9, False, 0.40), (0.8, True, 0.20), (0.7, True, 0.30), (0.6, True, 0.35)):
            study.add_trial(optuna.trial.create_trial(
                params={'C8': 0.5}, distributions={'C8': D}, value=value,
                user_attrs={'feasible': feasible, 'scenarios': {'_calibration': {'x': x}}}))
        spec = {'min_max_velocity': {}}
        self.assertEqual(tune.best_trial(study, spec)[0].number, 1)       # the best without a fall
        self.assertIsNone(tune.best_note(spec, study, study.trials[1]))
        spec = {'min_max_velocity': {'x': 0.25}}
        best, feasible = tune.best_trial(study, spec)
        self.assertEqual((best.number, feasible), (2, True))             # 0.7 at 0.30 m/s, not 0.8 at 0.20
        note = tune.best_note(spec, study, best)
        self.assertIn('chosen #2', note)
        self.assertIn('the top score #1 (0.8000) reaches only x 0.200', note)
        spec = {'min_max_velocity': {'x': 0.5}}                          # none is that fast
        best, _ = tune.best_trial(study, spec)
        self.assertEqual(best.number, 1)
        self.assertIn('no trial without a fall reaches it', tune.best_note(spec, study, best))

        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_mmv_')
        none = tune.no_overrides()
        for extra, msg in (({'min_max_velocity': {'y': 0.1}}, 'min_max_velocity.y: not a calibrated axis'),
                           ({'min_max_velocity': {'x': -1}}, 'min_max_velocity.x'),
                           ({'min_max_velocity': [0.25]}, 'min_max_velocity: expected a mapping')):
            d = dict(GOOD, calibrate=['x'], **extra)
            with self.assertRaises(tune.SpecError) as e:
                tune.load_spec(write(os.path.join(tmp, 'spec.yaml'), d), none)
            self.assertIn(msg, str(e.exception))
        d = dict(GOOD, calibrate=['x'], min_max_velocity={'x': 0.25})
        spec = tune.load_spec(write(os.path.join(tmp, 'spec.yaml'), d), none)
        self.assertEqual(spec['min_max_velocity'], {'x': 0.25})

        # best.yaml says whom the pick passed over, also when it is written for verify's pick (a run
        # of the command after verify kept the best without a note of its own).
        study = optuna.create_study(direction='maximize')
        D = optuna.distributions.FloatDistribution(0.03, 0.05)
        for k, (value, x) in enumerate(((0.8, 0.20), (0.7, 0.30), (0.6, 0.35))):
            study.add_trial(optuna.trial.create_trial(
                params={'C17': 0.03 + 0.01 * k}, distributions={'C17': D}, value=value,
                user_attrs={'feasible': True, 'scenarios': {'_calibration': {'x': x}}}))
        for chosen in (None, study.trials[1]):
            tune.write_outputs(spec, study, 1.0, chosen=chosen)
            with open(os.path.join(spec['output'], 'best.yaml')) as f:
                text = f.read()
            self.assertIn('best trial #1, score 0.7000', text)
            self.assertIn('# chosen #1: the best without a fall whose calibrated max_velocity reaches '
                          'min_max_velocity (x >= 0.25); the top score #0 (0.8000) reaches only x 0.200', text)


    def test_randomize_servo_scale_draws_factors_that_keep_the_knees_stiffer(self):
        """randomize.servo_scale: a factor per robot drawn from the range, the same for the same
        parameters, drawn after each robot's other draws (a spec without it draws the same robots as
        before it existed);
        the merged servo file scales every servo's value, so the knee role keeps its 4x stiffer
        slope; a factor <= 0 or an unknown servo key is one error naming the field."""
        from omni_gait.scenario import write_merged_configs
        tune = load_tune()
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_tune_scale_')
        none = tune.no_overrides()
        rnd = {'draws': 3, 'seed': 7, 'servo': {'latency': [0.004, 0.012]}, 'sim': {'mu': [0.5, 1.0]},
               'masses': 0.1, 'trunk_com': 0.01}
        plain = tune.load_spec(write(os.path.join(tmp, 'plain.yaml'), dict(GOOD, randomize=rnd)), none)
        scaled = tune.load_spec(write(os.path.join(tmp, 'scaled.yaml'), dict(
            GOOD, randomize=dict(rnd, servo_scale={'compliance_slope': [0.5, 2.0]}))), none)
        params = {'C17': 0.04}
        a, b = tune.draw_robots(plain, params), tune.draw_robots(scaled, params)
        self.assertEqual(b, tune.draw_robots(scaled, params))
        self.assertNotEqual(b, tune.draw_robots(scaled, {'C17': 0.041}))
        factors = [r['servo_scale']['compliance_slope'] for r in b[1:]]
        print('compliance_slope factors %s' % factors)
        self.assertTrue(all(0.5 <= f <= 2.0 for f in factors))
        self.assertEqual(len(set(factors)), 3)
        self.assertEqual(a[:2], [b[0], dict(b[1], servo_scale={})])   # a robot's factors come after its other draws
        # The merged servo file of a robot: the knees (config/servo.yaml's role, slope 8) and every
        # other servo (32) times the factor.
        sc = tune.robot_scenario(scaled['scenarios'][0]['scenario'], b[1])
        servo_path = write_merged_configs(tmp, PKG, sc, START)[0]
        with open(servo_path) as f:
            merged = yaml.safe_load(f)
        self.assertAlmostEqual(merged['default']['compliance_slope'], 32 * factors[0], places=12)
        self.assertAlmostEqual(merged['roles']['knee']['compliance_slope'], 8 * factors[0], places=12)
        for bad, field in (({'compliance_slope': [0.0, 1.0]}, 'randomize.servo_scale.compliance_slope: factors must be > 0'),
                           ({'slope': [0.5, 1.0]}, 'randomize.servo_scale.slope: unknown servo parameter'),
                           ({'compliance_slope': [1.5, 1.0]}, 'randomize.servo_scale.compliance_slope'),
                           ([0.5, 1.0], 'randomize.servo_scale: expected a mapping')):
            with self.assertRaises(tune.SpecError) as e:
                tune.load_spec(write(os.path.join(tmp, 'bad.yaml'), dict(GOOD, randomize=dict(rnd, servo_scale=bad))), none)
            self.assertIn(field, str(e.exception))
            self.assertNotIn('\n', str(e.exception))


if __name__ == '__main__':
    import rostest
    which = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith('-') else 'spec'
    cls = {'search': Search, 'resume': Resume, 'spec': Spec}[which]
    rostest.rosrun('omni_gait', 'tune_gait_' + which, cls, sys.argv)
