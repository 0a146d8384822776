#!/usr/bin/env python3
"""Tests of the Python binding (python/omni_gait, python/omni_gait/_omni_gait.cpp).

The binding calls the same C++ as the command-line tools, so its numbers must be theirs exactly:
the engine's pattern against `gait_pattern` (every column, %.17g), a walk of engine and simulator
against `walk_probe --trace` (every row, as walk_probe prints it); bad input raises ValueError with
one line; the notebook example of docs/engine.md runs as printed.
"""
import csv
import io
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
import unittest

import numpy as np
from roslib.packages import find_node

import omni_gait

HERE = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
CONFIG = os.path.join(PKG, 'config', 'nimbro_op_sim.yaml')
FEEDBACK = os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml')
URDF = os.path.join(PKG, 'urdf', 'omni_gait.urdf')
SIM = os.path.join(PKG, 'config', 'sim.yaml')
SERVO = os.path.join(PKG, 'config', 'servo.yaml')


def tool(name):
    """A program of the workspace, as the other tests find the package's programs."""
    found = find_node('omni_gait', name)
    assert found, '%s not found: build the workspace' % name
    return found[0]


class TraceRows:
    """walk_probe --trace rows checked against a run in Python: time, trunk position, tau, right knee."""

    def assertIsRow(self, st, out, row):
        self.assertEqual('%.3f' % st['time'], row['t'])
        p = st['base_position']
        for k, c in enumerate('xyz'):
            self.assertEqual('%.5f' % p[k], row[c], (row['t'], c))
        self.assertEqual('%.5f' % out['tau'], row['tau'], row['t'])
        self.assertEqual('%.5f' % out['legs'][0][3], row['r_knee_cmd'], row['t'])


class Engine(unittest.TestCase):
    def test_pattern_is_gait_patterns_bit_for_bit(self):
        for args, v, pure in ((['--config', CONFIG], (0.5, 0.2, -0.3), False),
                              ([], (1.0, 0.0, 0.4), True),
                              (['--config', CONFIG], (-0.7, 0.4, 0.9), False)):
            cmd = [tool('gait_pattern')] + args + ['--gait-velocity', '%r,%r,%r' % v, '--ticks', '500']
            if pure:
                cmd.append('--pure')
            rows = list(csv.DictReader(io.StringIO(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)))
            eng = omni_gait.GaitEngine(CONFIG if args else '', pure=pure)
            names = ['eta', 'leg_roll', 'leg_pitch', 'leg_yaw', 'foot_roll', 'foot_pitch']
            joints = ['hip_yaw', 'hip_roll', 'hip_pitch', 'knee', 'ankle_pitch', 'ankle_roll']
            for row in rows:
                out = eng.step(0.01, list(v), walk=True)
                self.assertEqual(float(row['tau']), out['tau'], row['tick'])
                for k, c in enumerate(('Vx', 'Vy', 'Vphi')):
                    self.assertEqual(float(row[c]), out['V'][k], (row['tick'], c))
                for s, side in enumerate('rl'):
                    for j, n in enumerate(names):
                        self.assertEqual(float(row[side + '_' + n]), out['leg_params'][s][j], (row['tick'], side, n))
                    for j, n in enumerate(joints):
                        self.assertEqual(float(row[side + '_' + n]), out['legs'][s][j], (row['tick'], side, n))
            self.assertEqual(len(rows), 500)

    def test_outputs_are_numpy_arrays_and_the_robot_layers_targets(self):
        eng = omni_gait.GaitEngine(CONFIG, urdf=URDF)
        out = eng.step(0.01, [0.0, 0.0, 0.0], walk=False)
        self.assertEqual(out['state'], 'halted')
        self.assertIsInstance(out['legs'], np.ndarray)
        self.assertEqual(out['legs'].shape, (2, 6))
        self.assertEqual(out['arms'].shape, (2, 3))
        self.assertEqual(len(eng.joint_names), len(out['targets']))
        self.assertIn('right_knee', eng.joint_names)
        for _ in range(300):
            out = eng.step(0.01, [1.0, 0.0, 0.0], walk=True)
        self.assertEqual(out['state'], 'walking')
        self.assertGreater(out['V'][0], 0.5)
        self.assertEqual(eng.config['C8'], omni_gait.GaitEngine(CONFIG).config['C8'])

    def test_bad_input_is_one_value_error_and_nothing_is_applied(self):
        with self.assertRaisesRegex(ValueError, "unknown gait parameter 'C28'"):
            omni_gait.GaitEngine(params={'C28': 0.1})
        with self.assertRaisesRegex(ValueError, 'C8'):
            omni_gait.GaitEngine(params={'C8': 2.0})
        with self.assertRaisesRegex(ValueError, 'no_such.yaml'):
            omni_gait.GaitEngine('/no_such.yaml')
        eng = omni_gait.GaitEngine(CONFIG)
        before = eng.config
        with self.assertRaisesRegex(ValueError, 'C6'):
            eng.set_params({'C17': 0.05, 'C6': float('nan')})
        self.assertEqual(eng.config, before)
        out = eng.step(0.01, [float('nan'), 0.0, 0.0], walk=True)
        self.assertEqual(out['rejected_inputs'], 1)
        with self.assertRaisesRegex(ValueError, 'velocity must have 3 components'):
            eng.step(0.01, [1.0, 0.0])


class Command(unittest.TestCase):
    """The command mapping is the controller's (gait_node's): cmd_vel / max_velocity per axis, then
    eq. (20)'s p-norm bound in the engine; run_scenario's in-process segments use it."""
    MV = (0.3, 0.1, 0.8)

    def test_normalize_command_divides_by_max_velocity_exactly(self):
        for cmd in ((0.15, -0.05, 0.4), (0.0, 0.0, 0.0), (1.2, 0.3, -2.0), (-0.07, 0.011, 0.0)):
            v = omni_gait.normalize_command(cmd, self.MV)
            self.assertEqual(list(v), [c / m for c, m in zip(cmd, self.MV)])
        for bad, mv, msg in (((1.0, 0.0), self.MV, '3 components'), ((float('nan'), 0, 0), self.MV, 'finite'),
                             ((0.1, 0, 0), (0.3, 0.0, 0.8), 'max_velocity must be positive')):
            with self.assertRaisesRegex(ValueError, msg):
                omni_gait.normalize_command(bad, mv)

    def test_bounded_command_is_equation_20_and_what_the_engine_walks(self):
        p = omni_gait.GaitEngine(CONFIG).config['C21']
        for cmd in ((0.6, 0.1, 0.5), (0.1, 0.02, 0.1), (-0.45, -0.12, -1.1)):
            v = omni_gait.normalize_command(cmd, self.MV)
            norm = sum(abs(x) ** p for x in v) ** (1.0 / p)
            b = omni_gait.bounded_command(cmd, self.MV, p)
            if norm > 1.0:
                for x, y in zip(b, v):
                    self.assertAlmostEqual(x, y / norm, places=12)
            else:
                self.assertEqual(list(b), list(v))
            eng = omni_gait.GaitEngine(CONFIG)
            for _ in range(1500):
                out = eng.step(0.01, v, walk=True)
            for x, y in zip(out['V'], b):
                self.assertAlmostEqual(x, y, places=12)

    def test_run_scenarios_segments_are_the_mapping(self):
        import yaml
        from omni_gait import scenario
        from omni_gait.robot import as_robot
        pkg = omni_gait.share()
        robot = as_robot(None, pkg)
        s = scenario.load_scenario(os.path.join(pkg, 'scenarios', 'curve.yaml'), pkg, robot)
        args = scenario.probe_arguments(s, CONFIG, SERVO, SIM, robot)
        segs = [args[i + 1] for i, a in enumerate(args) if a == '--segment' and not args[i + 1].startswith('stop')]
        mv = robot.max_velocity()   # the robot's, the gait config's on top (as gait_node)
        with open(CONFIG) as f:
            mv.update(yaml.safe_load(f).get('max_velocity') or {})
        expect = []
        for c in s['commands']:
            v = (c['vx'] / mv['x'], c['vy'] / mv['y'], c['wz'] / mv['phi'])   # gait_node: cmd_vel / max_velocity
            if any(x != 0.0 for x in v) or c['walk_in_place']:
                expect.append(','.join('%.17g' % x for x in v))
        self.assertTrue(segs)
        self.assertEqual([sg.rsplit(',', 1)[0] for sg in segs], expect)


class Controller(TraceRows, unittest.TestCase):
    """GaitController: gait_node's tick (the C++ class gait_node and walk_probe call)."""
    MV = (0.3, 0.1, 0.8)
    CAPTURE = os.path.join(PKG, 'config', 'feedback_capture.yaml')

    def test_si_commands_are_the_engine_at_the_mapped_velocity_and_odometry(self):
        ctl = omni_gait.GaitController(CONFIG, urdf=URDF, max_velocity=self.MV)
        eng = omni_gait.GaitEngine(CONFIG, urdf=URDF)
        self.assertEqual(ctl.joint_names, eng.joint_names)
        self.assertEqual(list(ctl.max_velocity), list(self.MV))
        x = y = yaw = 0.0
        commands = [(0.0, 0.0, 0.0)] * 50 + [(0.2, 0.0, 0.3)] * 300 + [(-0.1, 0.05, -0.5)] * 300 + [(0.0, 0.0, 0.0)] * 200
        for k, cmd in enumerate(commands):
            out = ctl.step(0.01, cmd)
            v = omni_gait.normalize_command(cmd, self.MV)
            ref = eng.step(0.01, v, walk=any(c != 0.0 for c in v))
            self.assertEqual(list(out['command']), list(v), k)
            self.assertEqual(out['walk'], any(c != 0.0 for c in v), k)
            self.assertEqual(out['tau'], ref['tau'], k)
            self.assertEqual(list(out['V']), list(ref['V']), k)
            self.assertEqual(list(out['targets']), list(ref['targets']), k)
            self.assertEqual(out['legs'].tolist(), ref['legs'].tolist(), k)
            self.assertEqual(out['feedback']['status'], 'disabled')
            self.assertFalse(out['correction']['active'])
            vel = [a * b for a, b in zip(ref['V'], self.MV)]   # the odometry's twist: V times max_velocity
            self.assertEqual(list(out['odometry']['velocity']), vel, k)
            mid = yaw + 0.5 * vel[2] * 0.01                     # the midpoint rule (controller/odometry.h)
            x += (math.cos(mid) * vel[0] - math.sin(mid) * vel[1]) * 0.01
            y += (math.sin(mid) * vel[0] + math.cos(mid) * vel[1]) * 0.01
            yaw = math.atan2(math.sin(yaw + vel[2] * 0.01), math.cos(yaw + vel[2] * 0.01))
            self.assertAlmostEqual(out['odometry']['x'], x, places=12)
            self.assertAlmostEqual(out['odometry']['y'], y, places=12)
            self.assertAlmostEqual(out['odometry']['yaw'], yaw, places=12)
        self.assertGreater(out['odometry']['x'], 0.1)
        ctl.reset_odometry()
        self.assertEqual(ctl.step(0.01, (0.0, 0.0, 0.0))['odometry']['x'], 0.0)   # halted: V = 0

    def test_closed_loop_walk_is_walk_probe_feedback_bit_for_bit(self):
        """walk_probe --feedback (the capture set) forward at V~ 1 for 3 s: every trace row, from the
        binding's loop in walk_probe's order (one halted tick for the start pose, then per tick: the
        simulator's IMU sample, the controller's tick, the targets, the physics)."""
        trace = '/tmp/omni_gait_test_python_binding_feedback.csv'
        subprocess.run([tool('walk_probe'), '--config', CONFIG, '--feedback', self.CAPTURE, '--segment', '1,0,0,3',
                        '--trace', trace], check=True, capture_output=True)
        with open(trace) as f:
            rows = list(csv.DictReader(f))
        ctl = omni_gait.GaitController(CONFIG, urdf=URDF, feedback=self.CAPTURE)
        out = ctl.step(0.01, [0.0, 0.0, 0.0], si=False, walk_on_command=False, feedback=False)
        sim = omni_gait.Simulator(URDF, SIM, SERVO, start=dict(zip(ctl.joint_names, out['targets'])))
        st = sim.state()
        gates = 0
        for row in rows:
            imu = {'orientation': st['imu_orientation'], 'angular_velocity': st['imu_angular_velocity']}
            out = ctl.step(0.01, [1.0, 0.0, 0.0], walk=True, imu=imu, si=False, walk_on_command=False)
            st = sim.step(dict(zip(ctl.joint_names, out['targets'])), duration=0.01)
            self.assertIsRow(st, out, row)
            fb = out['feedback']
            self.assertEqual('%.4f' % fb['gate'], row['fb_gate'], row['t'])
            self.assertEqual('%.5f' % fb['reference'][0], row['ref_pitch'], row['t'])
            for name in ('leg_pitch', 'foot_pitch', 'step_sagittal', 'leg_roll', 'arm_pitch', 'place_pitch_right'):
                self.assertEqual('%.5f' % fb['correction'][name], row['fb_' + name], (row['t'], name))
            gates += fb['gate'] > 0.0
        self.assertEqual(len(rows), 300)
        self.assertFalse(st['fallen'])
        self.assertGreater(gates, 20)   # the feedback acted

    def test_feedback_switch_and_bad_input(self):
        ctl = omni_gait.GaitController(CONFIG, feedback=self.CAPTURE)
        tilt = {'orientation': (0.0, math.sin(0.025), 0.0, math.cos(0.025))}   # 0.05 rad pitch, no rate
        out = ctl.step(0.01, (0.0, 0.0, 0.0), imu=tilt, feedback=False)
        self.assertEqual(out['feedback']['status'], 'disabled')                # not stepped
        out = ctl.step(0.01, (0.0, 0.0, 0.0), imu=tilt)
        self.assertEqual(out['feedback']['status'], 'ok')
        self.assertAlmostEqual(out['feedback']['fused_pitch'], 0.05, places=9)
        for _ in range(100):
            out = ctl.step(0.01, (0.0, 0.0, 0.0))
        self.assertEqual(out['feedback']['status'], 'no signal')
        with self.assertRaisesRegex(ValueError, 'orientation'):
            ctl.step(0.01, (0.0, 0.0, 0.0), imu={'angular_velocity': (0.0, 0.0, 0.0)})
        with self.assertRaisesRegex(ValueError, "unknown key 'rate'"):
            ctl.step(0.01, (0.0, 0.0, 0.0), imu={'orientation': (0, 0, 0, 1), 'rate': (0, 0, 0)})
        with self.assertRaisesRegex(ValueError, 'reference= needs feedback='):
            omni_gait.GaitController(CONFIG, reference=self.CAPTURE)
        with self.assertRaisesRegex(ValueError, 'max_velocity must be positive'):
            omni_gait.GaitController(CONFIG, max_velocity=(0.3, -0.1, 0.8))


class Walk(TraceRows, unittest.TestCase):
    def test_engine_and_simulator_are_walk_probe_bit_for_bit(self):
        """Forward at V~ 1 for 3 s, from the halt pose: every trace row of walk_probe, as it prints
        them, from the binding's loop in walk_probe's order (one halted tick for the start pose,
        then per 10 ms tick: engine, targets, five 2 ms physics steps)."""
        trace = '/tmp/omni_gait_test_python_binding.csv'
        subprocess.run([tool('walk_probe'), '--config', CONFIG, '--segment', '1,0,0,3', '--trace', trace],
                       check=True, capture_output=True)
        with open(trace) as f:
            rows = list(csv.DictReader(f))
        eng = omni_gait.GaitEngine(CONFIG, urdf=URDF)
        out = eng.step(0.01, [0.0, 0.0, 0.0], walk=False)
        sim = omni_gait.Simulator(URDF, SIM, SERVO, start=dict(zip(eng.joint_names, out['targets'])))
        self.assertEqual(sim.dt, 0.002)
        for row in rows:
            out = eng.step(0.01, [1.0, 0.0, 0.0], walk=True)
            st = sim.step(dict(zip(eng.joint_names, out['targets'])), duration=0.01)
            self.assertIsRow(st, out, row)
        self.assertEqual(len(rows), 300)
        self.assertFalse(st['fallen'])
        self.assertGreater(st['base_position'][0], 0.3)

    def test_simulator_bad_input(self):
        sim = omni_gait.Simulator(URDF, SIM, SERVO)
        t0 = sim.state()['time']
        with self.assertRaisesRegex(ValueError, "unknown joint 'no_joint'"):
            sim.step({'right_knee': 0.3, 'no_joint': 0.1}, duration=0.01)
        with self.assertRaisesRegex(ValueError, "target of joint 'right_knee' is not finite"):
            sim.step({'right_knee': float('nan')})
        with self.assertRaisesRegex(ValueError, 'one value per joint'):
            sim.step([0.0, 1.0])
        self.assertEqual(sim.state()['time'], t0)  # nothing ran
        with self.assertRaisesRegex(ValueError, 'no_link'):
            sim.push('no_link', [1.0, 0.0, 0.0], 0.01)
        with self.assertRaisesRegex(ValueError, 'URDF'):
            omni_gait.Simulator('/no_such.urdf')


class WalkProbe(unittest.TestCase):
    """omni_gait.walk_probe: walk_probe's run in this process (the in-process backend's)."""
    ARGS = ['--config', CONFIG, '--segment', '0,0,0,1', '--segment', '1,0.2,0.3,2', '--segment', 'stop,1',
            '--push', '1.5,base_link,0.8,0.3,0']

    def test_the_command_lines_run_bit_for_bit(self):
        """The same arguments: the same exit status, report lines, trace and JSON report (all but its
        wall time) as the walk_probe program writes them."""
        tmp = '/tmp/omni_gait_test_python_binding_probe'
        os.makedirs(tmp, exist_ok=True)
        trace, report = os.path.join(tmp, 'trace.csv'), os.path.join(tmp, 'probe.json')
        p = subprocess.run([tool('walk_probe')] + self.ARGS + ['--trace', trace, '--json', report],
                           capture_output=True, text=True)
        got = omni_gait.walk_probe(self.ARGS, trace=True, report=True)
        self.assertEqual(got['status'], p.returncode)
        self.assertEqual(got['stdout'], p.stdout)
        with open(trace) as f:
            self.assertEqual(got['trace'], f.read())
        self.assertEqual(len(got['trace'].splitlines()), 1 + 400)
        wall = re.compile(r'"wall_time": [^,]*,')
        with open(report) as f:
            self.assertEqual(wall.sub('', got['json']), wall.sub('', f.read()))
        self.assertIn('push at 1.50 s on base_link', got['stdout'])
        plain = omni_gait.walk_probe(self.ARGS)
        self.assertIsNone(plain['trace'])
        self.assertIsNone(plain['json'])
        self.assertEqual(plain['stdout'], p.stdout)

    # ARGS as walk_run's run description.
    RUN = {'config': CONFIG, 'segments': [{'velocity': (0, 0, 0), 'duration': 1}, {'velocity': (1, 0.2, 0.3), 'duration': 2},
                                          {'walk': False, 'duration': 1}],
           'pushes': [{'time': 1.5, 'link': 'base_link', 'impulse': (0.8, 0.3, 0)}]}

    def test_a_run_description_is_the_command_line_s_run(self):
        """walk_run of ARGS as data: the same status and report lines; the trace columns are the
        CSV's numbers, the report's values what json.loads makes of --json (all but wall time);
        csv and json give the same texts as walk_probe's."""
        cli = omni_gait.walk_probe(self.ARGS, trace=True, report=True)
        got = omni_gait.walk_run(self.RUN, csv=True, json=True)
        self.assertEqual(got['status'], cli['status'])
        self.assertEqual(got['stdout'], cli['stdout'])
        self.assertEqual(got['csv'], cli['trace'])
        rows = list(csv.reader(io.StringIO(cli['trace'])))
        self.assertEqual(list(got['trace']), rows[0])
        for i, name in enumerate(rows[0]):
            col = got['trace'][name]
            self.assertIsInstance(col, np.ndarray)
            self.assertEqual(col.tolist(), [float(r[i]) for r in rows[1:]], name)
        wall = re.compile(r'"wall_time": [^,]*,')
        self.assertEqual(wall.sub('', got['json']), wall.sub('', cli['json']))
        import json
        want = json.loads(cli['json'])
        for d in (want, got['report']):
            del d['wall_time']
        self.assertEqual(got['report'], want)
        self.assertEqual(type(got['report']['segments'][0]['index']), int)
        self.assertTrue(got['report']['pushes'][0]['applied'])

    def test_configs_as_yaml_text_are_the_files(self):
        """config_text, servo_text, sim_text, feedback_text: the loaders of the files on the same
        text, so the run is the one from the files bit for bit; errors name the text's path key."""
        texts = {}
        for key, path in (('config', CONFIG), ('servo', SERVO), ('sim', SIM), ('feedback', FEEDBACK)):
            with open(path) as f:
                texts[key + '_text'] = f.read()
        files = dict(self.RUN, servo=SERVO, sim=SIM, feedback=FEEDBACK)
        text = dict(self.RUN, config='merged gait', servo='merged servo', sim='merged sim', feedback='fb', **texts)
        a, b = omni_gait.walk_run(files), omni_gait.walk_run(text)
        self.assertEqual(a['stdout'], b['stdout'])
        for name in a['trace']:
            self.assertEqual(a['trace'][name].tolist(), b['trace'][name].tolist(), name)
        self.assertNotEqual(a['trace']['fb_gate'].max(), 0.0)   # closed loop
        with self.assertRaisesRegex(ValueError, "^walk_probe: error: config file 'merged gait': unknown parameter 'C99'$"):
            omni_gait.walk_run({'config': 'merged gait', 'config_text': 'C99: 1\n', 'check': True})
        with self.assertRaisesRegex(ValueError, '^walk_probe: error: bad servo: '):
            omni_gait.walk_run({'config': CONFIG, 'servo': 'bad servo', 'servo_text': 'default: [1\n', 'check': True})

    def test_bad_run_descriptions_are_one_value_error(self):
        for run, words in (({'bogus': 1}, "walk_run: unknown key 'bogus'"),
                           ({'rate': 'fast'}, 'walk_run: rate: wrong type (str)'),
                           ({'segments': [{'duration': -1}]}, 'walk_probe: error: segment duration must be positive'),
                           ({'segments': [{'velocity': (1, 0)}]}, 'walk_run: segments.velocity must have 3 components'),
                           ({'segments': [{'speed': 1}]}, "walk_run: segments: unknown key 'speed'"),
                           ({'pushes': [{'time': -1, 'link': 'base_link', 'impulse': (1, 0, 0)}]},
                            'walk_probe: error: --push time must be >= 0'),
                           ({'obstacles': [{'size': (0, 1, 1), 'pose': (0, 0, 0)}]},
                            'walk_probe: error: --obstacle sizes must be positive'),
                           ({'imu_dropouts': [(2, 1)]}, 'walk_run: imu_dropouts: each takes (t0, t1) with t1 > t0'),
                           ({'imu_dropouts': [(1, 2)]}, 'walk_probe: error: --imu-dropout needs --feedback')):
            with self.subTest(run=run):
                with self.assertRaises(ValueError) as c:
                    omni_gait.walk_run(dict(run, config=CONFIG, check=True))
                self.assertTrue(str(c.exception).startswith(words), str(c.exception))
        ok = omni_gait.walk_run({'config': CONFIG, 'check': True, 'obstacles': [{'size': (1, 1, 0.02), 'pose': (1, 0, 0.01)}]})
        self.assertEqual((ok['status'], ok['trace'], ok['report']), (0, None, None))
        self.assertIn('check passed', ok['stdout'])
        self.assertIn('1 obstacles', ok['stdout'])

    def test_bad_options_and_files_are_one_value_error(self):
        for args, words in ((['--bogus'], "walk_probe: error: unknown option '--bogus'"),
                            (['--config', '/no/such.yaml'], "walk_probe: error: cannot read config file '/no/such.yaml'"),
                            (['--segment', '1,0,0'], 'walk_probe: error: --segment takes'),
                            (['--push', '0.5,no_link,1,0,0', '--check'], "walk_probe: error: --push: "),
                            (['--reference', '/no/ref.yaml', '--check'], 'walk_probe: error: --reference needs --feedback'),
                            (['--save-reference', '/tmp/r.yaml', '--check'],
                             'walk_probe: error: --save-reference needs --feedback'),
                            (['--feedback-from', '-1', '--check'], 'walk_probe: error: --feedback-from must be in'),
                            (['--feedback', FEEDBACK, '--reference', '/no/ref.yaml', '--check'],
                             "walk_probe: error: cannot read reference file '/no/ref.yaml'")):
            with self.subTest(args=args):
                with self.assertRaises(ValueError) as c:
                    omni_gait.walk_probe(args)
                self.assertTrue(str(c.exception).startswith(words), str(c.exception))
                self.assertEqual(len(str(c.exception).splitlines()), 1)
        ok = omni_gait.walk_probe(['--config', CONFIG, '--check'])
        self.assertEqual(ok['status'], 0)
        self.assertIn('check passed', ok['stdout'])

    def test_timeout_stops_the_run(self):
        with self.assertRaisesRegex(ValueError, r'^walk_probe: time-out after 0 s wall$'):
            omni_gait.walk_probe(['--config', CONFIG, '--segment', '1,0,0,600'], timeout=1e-6)

    def test_ctrl_c_stops_the_run(self):
        """A SIGINT while it runs (the GIL released): KeyboardInterrupt within 100 ticks, long
        before the 600 s walk would end."""
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        t0 = time.time()
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                omni_gait.walk_probe(['--config', CONFIG, '--segment', '1,0,0,600'])
        finally:
            timer.cancel()
        self.assertLess(time.time() - t0, 10.0)


class DocsExample(unittest.TestCase):
    def test_the_docs_example_runs(self):
        with open(os.path.join(PKG, 'docs', 'engine.md')) as f:
            text = f.read()
        m = re.search(r'<!-- python-example begin -->\n```python\n(.*?)```\n<!-- python-example end -->', text, re.S)
        self.assertIsNotNone(m, 'docs/engine.md: no python example between its markers')
        code = m.group(1)
        self.assertLessEqual(len(code.strip().splitlines()), 12)
        out = io.StringIO()
        cwd = os.getcwd()
        os.chdir(PKG)  # the example's paths are relative to the repository
        try:
            stdout, sys.stdout = sys.stdout, out
            exec(compile(code, 'docs/engine.md', 'exec'), {})
        finally:
            sys.stdout = stdout
            os.chdir(cwd)
        got = re.search(r'walked ([0-9.]+) m, fallen False', out.getvalue())
        self.assertIsNotNone(got, out.getvalue())
        self.assertGreater(float(got.group(1)), 0.3)


if __name__ == '__main__':
    import rostest
    rostest.rosrun('omni_gait', 'python_binding', '__main__', sys.argv)
