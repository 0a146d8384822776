#!/usr/bin/env python3
"""Rostests of the scenario runner (scripts/run_scenario), on the shorter scenarios of this folder.

    test_scenarios.py walk          forward, sideways both ways, turning both ways: no fall, the
                                    commanded direction at >= 70 % of the commanded speed (backward
                                    too, and at least 80 % of -0.12 m/s); the second robot in every
                                    direction
    test_scenarios.py determinism   one scenario with command changes and a push, twice at the same
                                    time (each run has its own master): identical reports; the
                                    nodelets with gait_node ticking in sim_node's thread and with
                                    its own threads: identical reports
    test_scenarios.py malformed     bad scenarios: exit status 2, one error line naming the field,
                                    nothing started
    test_scenarios.py backends      one scenario (command changes, a push, a stop) through ROS and
                                    with --in-process (walk_probe): the same motion; the same for the
                                    second robot (urdf/kidsize.urdf: --urdf, --robot, --servo-config)

Each run_scenario starts its own ROS master on a free port; rostest's master is not used.
"""
import copy
import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
SCENARIOS = os.path.join(PKG, 'scenarios')   # the scenario library
RUNNER = os.path.join(PKG, 'scripts', 'run_scenario')
SHORT = 6.5          # simulated seconds of each walking scenario in the test: 2 s in place, 4.5 s walking
MIN_RATIO = 0.7      # achieved / calibrated speed of the command, steady part of the segment
# The command's calibrated speed: commanded x (speed at gait velocity +-0.8 on its axis / (0.8 x
# max_velocity)), the speed measured here with the shipped config (run_scenario --in-process: 2 s in
# place, then 6 s, whole strides). max_velocity is calibrated forward, left and counter-clockwise at
# gait velocity 1 (config/nimbro_op_sim.yaml); gait_node has one max_velocity per axis, so backward,
# right and clockwise may differ. 0.8, not 1: an earlier set fell backward at gait velocity -1.
AXIS = {'vx': 'x', 'vy': 'y', 'wz': 'phi'}
CAL_LEVEL = 0.8


def calibrated_ratio(axis, sign):
    import yaml
    with open(os.path.join(PKG, 'config', 'nimbro_op_sim.yaml')) as f:
        mv = yaml.safe_load(f)['max_velocity'][AXIS[axis]]
    tmp = tempfile.mkdtemp(prefix='omni_gait_test_cal_')
    scenario = os.path.join(tmp, 'cal.yaml')
    with open(scenario, 'w') as f:
        yaml.safe_dump({'duration': 8.0, 'commands': [{'at': 0.0, 'walk_in_place': True},
                                                      {'at': 2.0, axis: sign * CAL_LEVEL * mv}]}, f)
    report = os.path.join(tmp, 'cal.json')
    p, _ = run(scenario, report, '--in-process')
    assert p.returncode == 0, 'calibration run failed:\n%s\n%s' % (p.stdout, p.stderr)
    with open(report) as f:
        r = json.load(f)
    assert not r['fell'], 'fell at gait velocity %+g on %s' % (sign * CAL_LEVEL, axis)
    return sign * r['segments'][1]['steady'][axis] / (CAL_LEVEL * mv)


# run_scenario's options for the second robot (its URDF, description and servos); KIDSIZE_WALK adds
# its parameter set and the in-process backend.
KIDSIZE = ['--urdf', os.path.join(PKG, 'urdf', 'kidsize.urdf'), '--robot', os.path.join(PKG, 'urdf', 'kidsize.yaml'),
           '--servo-config', os.path.join(PKG, 'config', 'kidsize_servo.yaml')]
KIDSIZE_WALK = KIDSIZE + ['--config', os.path.join(PKG, 'config', 'kidsize.yaml'), '--in-process']

# Wall-clock figures differ from run to run; everything else in the report must not.
WALL_KEYS = ('wall_time', 'real_time_factor', 'startup_time')


def run(scenario, report, *extra, timeout=150.0):
    env = dict(os.environ)
    env['PATH'] = '/usr/bin:' + env.get('PATH', '')
    t0 = time.time()
    p = subprocess.run([sys.executable, RUNNER, scenario, '--report', report, '--quiet'] + list(extra),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                       env=env, timeout=timeout)
    return p, time.time() - t0


class Walk(unittest.TestCase):
    CASES = [  # scenario, axis, commanded value in the scenario
        ('forward', 'vx', 0.25), ('backward', 'vx', -0.12), ('left', 'vy', 0.08),
        ('right', 'vy', -0.08), ('turn_left', 'wz', 0.5), ('turn_right', 'wz', -0.5)]

    def check(self, name, axis, commanded):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_walk_')
        report = os.path.join(tmp, name + '.json')
        p, wall = run(os.path.join(SCENARIOS, name + '.yaml'), report, '--duration', str(SHORT))
        self.assertEqual(p.returncode, 0, 'run_scenario %s failed:\n%s\n%s' % (name, p.stdout, p.stderr))
        with open(report) as f:
            r = json.load(f)
        self.assertEqual(len(r['segments']), 2)
        self.assertTrue(r['segments'][0]['command']['walk_in_place'])
        seg = r['segments'][1]
        ratio = calibrated_ratio(axis, 1 if commanded > 0 else -1)
        # A robot that moves the other way at gait velocity 0.8 must not pass (a negative ratio
        # would turn the expected speed around).
        self.assertGreater(ratio, 0.05, '%s: at gait velocity 0.8 the robot does not move the commanded way '
                                        '(%.3f of max_velocity)' % (name, ratio))
        expected = commanded * min(1.0, ratio)
        print('%s: %s commanded %.3f, speed at gait velocity 0.8 / (0.8 max_velocity) %.3f, calibrated %.3f, steady %.3f, '
              'mean %.3f, fell %s, %.1f s sim in %.1f s wall (%.1f s total)' % (
                  name, axis, commanded, ratio, expected, seg['steady'][axis], seg['achieved'][axis], r['fell'],
                  r['sim_time'], r['wall_time'], wall))
        self.assertFalse(r['fell'], '%s: fell at %s s' % (name, r['fall_time']))
        self.assertAlmostEqual(r['sim_time'], SHORT, places=6)
        self.assertEqual(seg['command'][axis], commanded)
        self.assertGreaterEqual(seg['steady'][axis] / expected, MIN_RATIO,
                                '%s: steady %s %.3f is below %.0f %% of the calibrated %.3f' % (
                                    name, axis, seg['steady'][axis], 100 * MIN_RATIO, expected))
        self.assertGreaterEqual(seg['achieved'][axis] / expected, 0.5)  # the whole segment, start included
        self.assertTrue(r['ticks_consecutive'])
        self.assertLess(r['wall_time'], r['sim_time'], 'not faster than real time')
        return seg

    def test_forward(self):
        self.check(*self.CASES[0])

    def test_backward(self):
        """Backward, as every other direction: at >= 70 % of the command's calibrated speed (the
        speed at gait velocity -0.8; gait_node has one max_velocity/x for both ways), no fall; and at
        least 80 % of -0.12 m/s itself (measured in these 6.5 s: -0.116 steady; over 30 s -0.120,
        docs/results.md)."""
        seg = self.check(*self.CASES[1])
        self.assertLessEqual(seg['steady']['vx'], -0.8 * 0.12, 'backward: steady %.3f m/s' % seg['steady']['vx'])

    def test_backward_the_knees_are_the_cause_in_process(self):
        """One factor, the knees' compliance: the set tuned with every servo at slope 32
        (config/nimbro_op_sim_compliant.yaml, the shipped set before the knees were made stiffer),
        -0.12 m/s for 30 s. With the robot's default servos (knees at slope 8, backward.yaml) it walks
        backward at >= 60 % of the command without a fall (measured -0.087 m/s steady); with the
        knees at 32 too (preset compliant, backward_compliant_knees.yaml) it steps in place."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_knees_')
        steady = {}
        for name in ('backward', 'backward_compliant_knees'):
            report = os.path.join(tmp, name + '.json')
            p, _ = run(os.path.join(SCENARIOS, name + '.yaml'), report, '--in-process',
                       '--config', os.path.join(PKG, 'config', 'nimbro_op_sim_compliant.yaml'))
            self.assertEqual(p.returncode, 0, '%s failed:\n%s\n%s' % (name, p.stdout, p.stderr))
            with open(report) as f:
                r = json.load(f)
            seg = r['segments'][1]
            steady[name] = seg['steady']['vx']
            print('%s, nimbro_op_sim_compliant.yaml: vx commanded -0.12, steady %.3f, mean %.3f, fell %s' % (
                name, seg['steady']['vx'], seg['achieved']['vx'], r['fell']))
            self.assertFalse(r['fell'], '%s: fell at %s s' % (name, r['fall_time']))
            self.assertAlmostEqual(r['sim_time'], 32.0, places=6)
        self.assertLessEqual(steady['backward'], -0.6 * 0.12)
        self.assertGreater(steady['backward_compliant_knees'], -0.03)

    def test_left(self):
        self.check(*self.CASES[2])

    def test_right(self):
        self.check(*self.CASES[3])

    def test_turn_left(self):
        self.check(*self.CASES[4])

    def test_turn_right(self):
        self.check(*self.CASES[5])

    def test_three_degree_slopes_up_and_down_in_process(self):
        """The feedback issue's slope: 0.2 m/s for 30 s up and down a 3 degree slope (the gravity
        turned, floor_tilt_y), open loop and with test/fixtures/feedback_sagittal.yaml (whose IMU sees the
        slope): no fall, and at least 80 % of the commanded speed along the slope."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_slope_')
        for name in ('slope_up', 'slope_down'):
            for fb in ([], ['--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml')]):
                with self.subTest(scenario=name, feedback=bool(fb)):
                    report = os.path.join(tmp, name + '.json')
                    p, _ = run(os.path.join(SCENARIOS, name + '.yaml'), report, '--in-process', *fb)
                    self.assertEqual(p.returncode, 0, '%s failed:\n%s\n%s' % (name, p.stdout, p.stderr))
                    with open(report) as f:
                        r = json.load(f)
                    seg = r['segments'][1]
                    print('%s%s: steady vx %.3f, mean %.3f, fell %s, max tilt %.3f rad' % (
                        name, ' (feedback)' if fb else '', seg['steady']['vx'], seg['achieved']['vx'], r['fell'],
                        r['max_tilt']))
                    self.assertFalse(r['fell'], '%s: fell at %s s' % (name, r['fall_time']))
                    self.assertAlmostEqual(r['sim_time'], 32.0, places=6)
                    self.assertGreaterEqual(seg['steady']['vx'], 0.8 * 0.2)

    def test_second_robot_walks_every_direction(self):
        """The KidSize robot (urdf/kidsize.urdf with its description and servos) with
        config/kidsize.yaml (tune_gait's set for it, tune/kidsize.yaml): forward,
        backward, left, right and turning both ways at gait velocity 0.8 for 6 s after 2 s in place,
        in-process: no fall, the commanded way at >= 70 % of 0.8 x its max_velocity."""
        import yaml
        with open(os.path.join(PKG, 'config', 'kidsize.yaml')) as f:
            mv = yaml.safe_load(f)['max_velocity']
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_kidsize_')
        for axis, sign in (('vx', 1), ('vx', -1), ('vy', 1), ('vy', -1), ('wz', 1), ('wz', -1)):
            commanded = sign * CAL_LEVEL * mv[AXIS[axis]]
            scenario = os.path.join(tmp, 'walk.yaml')
            with open(scenario, 'w') as f:
                yaml.safe_dump({'duration': 8.0, 'commands': [{'at': 0.0, 'walk_in_place': True},
                                                              {'at': 2.0, axis: commanded}]}, f)
            report = os.path.join(tmp, 'walk.json')
            p, _ = run(scenario, report, *KIDSIZE_WALK)
            self.assertEqual(p.returncode, 0, 'run_scenario failed:\n%s\n%s' % (p.stdout, p.stderr))
            with open(report) as f:
                r = json.load(f)
            steady = r['segments'][1]['steady'][axis]
            print('kidsize %s %+.3f: steady %.3f, fell %s' % (axis, commanded, steady, r['fell']))
            self.assertFalse(r['fell'], 'kidsize %s %+g: fell at %s s' % (axis, commanded, r['fall_time']))
            self.assertGreaterEqual(steady / commanded, MIN_RATIO, 'kidsize %s: steady %.3f for %.3f' % (
                axis, steady, commanded))

    def test_second_robot_survives_pushes_scaled_by_mass(self):
        """The KidSize robot stepping in place survives the 1.5 N s goal scaled by its mass (0.7 N s
        for 3.0 kg, scenarios/kidsize/push_*.yaml) in all four directions, in-process."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_kidsize_push_')
        for d in ('forward', 'backward', 'left', 'right'):
            report = os.path.join(tmp, d + '.json')
            p, _ = run(os.path.join(SCENARIOS, 'kidsize', 'push_%s.yaml' % d), report, *KIDSIZE_WALK)
            self.assertEqual(p.returncode, 0, 'run_scenario failed:\n%s\n%s' % (p.stdout, p.stderr))
            with open(report) as f:
                r = json.load(f)
            self.assertEqual(len(r['pushes']), 1)
            self.assertTrue(r['pushes'][0]['success'], r['pushes'][0])
            self.assertAlmostEqual(sum(abs(v) for v in r['pushes'][0]['impulse']), 0.7)
            print('kidsize push %s 0.7 N s: fell %s' % (d, r['fell']))
            self.assertFalse(r['fell'], 'kidsize: fell at %s s after the %s push' % (r['fall_time'], d))


class Determinism(unittest.TestCase):
    def test_same_report_twice_in_parallel(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_det_')
        scenario = os.path.join(SCENARIOS, 'determinism.yaml')
        env = dict(os.environ)
        env['PATH'] = '/usr/bin:' + env.get('PATH', '')
        procs, reports = [], []
        bag = os.path.join(tmp, 'run0.bag')
        for i in range(2):  # at the same time: different masters, the same result
            reports.append(os.path.join(tmp, 'run%d.json' % i))
            # Recording the run changes nothing in it, nor do the nodes as nodelets in one process
            # on one CPU (the first run: the defaults, --nodes nodelets --cpu auto, which with --bag
            # keeps gait_node's own threads) against the two executables where the scheduler puts
            # them (--nodes separate --cpu off).
            extra = ['--bag', bag] if i == 0 else ['--nodes', 'separate', '--cpu', 'off']
            procs.append(subprocess.Popen([sys.executable, RUNNER, scenario, '--report', reports[-1], '--quiet'] + extra,
                                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                          universal_newlines=True, env=env))
        for p in procs:
            out, err = p.communicate(timeout=200)
            self.assertEqual(p.returncode, 0, 'run_scenario failed:\n%s\n%s' % (out, err))
        rs = []
        for path in reports:
            with open(path) as f:
                r = json.load(f)
            for k in WALL_KEYS:
                r.pop(k)
            rs.append(r)
        self.assertEqual(len(rs[0]['pushes']), 1)
        self.assertTrue(rs[0]['pushes'][0]['success'])
        self.assertEqual(len(rs[0]['segments']), 4)
        self.assertTrue(rs[0]['ticks_consecutive'])
        print('final poses: %s | %s' % (rs[0]['final_pose'], rs[1]['final_pose']))
        self.assertEqual(rs[0], rs[1], 'two runs of the same scenario differ')
        self.check_bag(bag, rs[0])

    def test_nodelet_modes_give_the_same_report(self):
        """--nodes nodelets (the default: gait_node ticking inside sim_node's publish of /clock, the
        records in batches from omni_gait/RecorderNodelet) against nodelets-threaded (gait_node's
        control and publisher threads, the runner subscribed per tick over TCP): the same report,
        for a run with command changes, holds and a push, and for one that falls (board.yaml: the
        fall found in the batches). In a run that falls, ticks_relayed is left out: per tick over
        TCP, whether the fall tick's targets count depends on which of two connections the runner
        reads first (the batches hold the ground truth before the targets: never)."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_modes_')
        for name in ('determinism.yaml', 'board.yaml'):
            rs = []
            for mode in ('nodelets', 'nodelets-threaded'):
                report = os.path.join(tmp, '%s.%s.json' % (name, mode))
                p, _ = run(os.path.join(SCENARIOS, name), report, '--nodes', mode)
                self.assertEqual(p.returncode, 0, '%s --nodes %s failed:\n%s\n%s' % (name, mode, p.stdout, p.stderr))
                with open(report) as f:
                    r = json.load(f)
                for k in WALL_KEYS:
                    r.pop(k)
                rs.append(r)
            self.assertEqual(rs[0]['fell'], name == 'board.yaml', name)
            if rs[0]['fell']:
                self.assertEqual(rs[0]['fall_reason'], 'tilt')
                self.assertEqual(rs[0]['ticks_relayed'], int(round(rs[0]['fall_time'] / 0.01)) - 1)
                for r in rs:
                    r.pop('ticks_relayed')
            else:
                self.assertTrue(rs[0]['ticks_consecutive'])
                self.assertEqual(len(rs[0]['pushes']), 1)
            self.assertEqual(rs[0], rs[1], '%s: the two modes differ' % name)

    def check_bag(self, path, report):
        """run_scenario --bag: every tick's targets, the measured joints, IMU, ground truth, gait state,
        odometry, commands and tf, stamped in simulated time; its last ground truth is the report's."""
        import rosbag
        with rosbag.Bag(path) as b:
            info = b.get_type_and_topic_info().topics
            counts = {t: info[t].message_count for t in info}
            ticks = int(round(report['sim_time'] / 0.01))
            for t in ('/joint_targets', '/joint_states', '/imu', '/sim_node/ground_truth',
                      '/gait_node/state', '/gait_node/odom', '/cmd_vel', '/tf', '/clock'):
                self.assertIn(t, counts, 'bag %s: no %s (has %s)' % (path, t, sorted(counts)))
            self.assertGreaterEqual(counts['/joint_targets'], ticks - 1, counts)
            self.assertLessEqual(counts['/joint_targets'], ticks + 1, counts)

            self.assertGreaterEqual(counts['/sim_node/ground_truth'], ticks - 1, counts)
            self.assertEqual(info['/joint_targets'].msg_type, 'sensor_msgs/JointState')
            self.assertEqual(info['/gait_node/state'].msg_type, 'omni_gait/GaitState')
            # From the first tick to the last, by the messages' own stamps (the recorder's receipt
            # times follow its /clock subscription, which may start a few ticks late).
            stamps = [m.header.stamp.to_sec() for _, m, _ in b.read_messages(topics=['/sim_node/ground_truth'])]
            last = None
            for _, m, t in b.read_messages(topics=['/sim_node/ground_truth']):
                last = (m, t)
            self.assertLessEqual(stamps[0], 0.02 + 1e-9, 'the bag misses the first ticks: %s' % stamps[:3])
            self.assertGreaterEqual(stamps[-1], report['sim_time'] - 0.01 - 1e-9, 'the bag misses the last ticks')
            self.assertLess(b.get_end_time(), report['sim_time'] + 1.0)   # receipt times in simulated time
        p = last[0].pose.pose.position
        self.assertAlmostEqual(p.x, report['final_pose']['x'], places=5)
        self.assertAlmostEqual(p.y, report['final_pose']['y'], places=5)


class Backends(unittest.TestCase):
    """run_scenario --in-process (walk_probe, what tune_gait searches with) against the ROS nodes: the
    same schedule, URDF, limits, start pose (the config's halt pose) and servo model give the same
    motion (measured: the ground truth agrees to 5e-6 m per tick, push included)."""

    def test_in_process_matches_ros(self):
        self.compare(os.path.join(SCENARIOS, 'determinism.yaml'), [])

    def test_kidsize_in_process_matches_ros(self):
        """The second robot (non-canonical names, reversed axes, zero offsets) by the same arguments in
        both backends: gait_node gets its description, sim_node its description and the gait's halt pose,
        walk_probe --robot; a config that steps with it (the shipped one with C6, C8, C9 halved, untuned)."""
        import yaml
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_kidsize_')
        with open(os.path.join(PKG, 'config', 'nimbro_op_sim.yaml')) as f:
            cfg = yaml.safe_load(f)
        for k in ('C6', 'C8', 'C9'):
            cfg[k] *= 0.5
        config = os.path.join(tmp, 'kidsize_gait.yaml')
        with open(config, 'w') as f:
            yaml.safe_dump(cfg, f)
        scenario = os.path.join(tmp, 'kidsize.yaml')
        with open(scenario, 'w') as f:
            yaml.safe_dump({'duration': 5.0, 'commands': [{'at': 0.0, 'walk_in_place': True}, {'at': 2.0, 'vx': 0.2},
                                                          {'at': 4.0, 'vx': 0.0}],
                            'pushes': [{'at': 3.0, 'link': 'base_link', 'impulse': [0.0, 0.2, 0.0]}]}, f)
        reps = self.compare(scenario, KIDSIZE + ['--config', config])
        for r in reps.values():
            self.assertIn(r['tracking']['max_joint'], ('LHipYaw', 'LHipRoll', 'LHipPitch', 'LKnee', 'LAnklePitch',
                                                       'LAnkleRoll', 'r_hip_yaw_joint', 'r_hip_roll_joint',
                                                       'r_hip_pitch_joint', 'r_knee_joint', 'r_ankle_pitch_joint',
                                                       'r_ankle_roll_joint'))
            self.assertGreater(r['tracking']['samples'], 0)

    def test_feedback_closes_the_loop_in_both_backends(self):
        """--feedback FILE (a feedback: map with enabled: true): gait_node gets it with the gait config
        and walk_probe --feedback in-process, so both backends walk closed loop: each moves away from
        its own open-loop run (the ground truth differs by 3 cm), and they agree as open loop does
        (5e-6 m per tick): in simulated time gait_node's tick at t waits for sim_node's imu sample
        stamped t, the sample walk_probe feeds. Through ROS twice: the same trajectory to the last
        digit. Bad --feedback files: one line."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_feedback_')
        scenario = os.path.join(SCENARIOS, 'push_forward.yaml')
        fb = ['--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml')]
        paths, gap = self.trajectories(scenario, tmp, (('ros_ol', []), ('ros_fb', fb), ('ros_fb2', fb),
                                                       ('ip_ol', ['--in-process']), ('ip_fb', fb + ['--in-process'])))
        d = {k: gap(*k) for k in (('ros_ol', 'ip_ol'), ('ros_fb', 'ip_fb'), ('ros_ol', 'ros_fb'), ('ip_ol', 'ip_fb'))}
        print('largest xy difference per tick [m]: %s' % ', '.join('%s-%s %.3g' % (k[0], k[1], v) for k, v in d.items()))
        self.assertLess(d[('ros_ol', 'ip_ol')], 1e-4)
        self.assertGreater(d[('ros_ol', 'ros_fb')], 0.01)   # closed loop through ROS
        self.assertGreater(d[('ip_ol', 'ip_fb')], 0.01)     # closed loop in-process
        self.assertLess(d[('ros_fb', 'ip_fb')], 1e-4)
        with open(paths['ros_fb']) as f1, open(paths['ros_fb2']) as f2:
            self.assertEqual(f1.read(), f2.read(), 'closed loop through ROS is not deterministic')
        for content, words in (({'C8': 0.1}, 'has no feedback: map'), ('[1, 2]', 'has no feedback: map')):
            bad = os.path.join(tmp, 'bad.yaml')
            with open(bad, 'w') as f:
                f.write(content if isinstance(content, str) else json.dumps(content))
            p, _ = run(scenario, os.path.join(tmp, 'bad.json'), '--feedback', bad, '--in-process')
            lines = [l for l in p.stderr.splitlines() if l.strip()]
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(words, lines[0])
        p, _ = run(scenario, os.path.join(tmp, 'bad.json'), '--feedback', os.path.join(tmp, 'missing.yaml'))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn('--feedback: no such file', p.stderr)

    def test_recorded_reference_in_both_backends(self):
        """--reference FILE (test/fixtures/feedback_board_reference.yaml, recorded by walk_probe
        --save-reference): gait_node loads it (~feedback_reference) and walk_probe --reference, so
        the corrections act from the first steps instead of after the reference is learned (about
        12 s): the walk moves away from the run without it (by more than 1 cm), and the backends
        agree as without it (walk_probe's feedback from tick 1, as gait_node's first tick). Bad
        references: one line (run_scenario: a missing file, the feedback off; walk_probe and
        gait_node: a malformed file)."""
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_reference_')
        scenario = os.path.join(PKG, 'test', 'fixtures', 'feedback_board_2cm.yaml')   # the board not reached in 8 s
        fb = ['--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_board_recorded.yaml'), '--duration', '8']
        ref = ['--reference', os.path.join(PKG, 'test', 'fixtures', 'feedback_board_reference.yaml')]
        _, gap = self.trajectories(scenario, tmp, (('ros_ref', fb + ref), ('ip_ref', fb + ref + ['--in-process']),
                                                   ('ip', fb + ['--in-process'])))
        print('largest xy difference per tick [m]: ros_ref-ip_ref %.3g, ip-ip_ref %.3g' % (
            gap('ros_ref', 'ip_ref'), gap('ip', 'ip_ref')))
        self.assertLess(gap('ros_ref', 'ip_ref'), 1e-4)
        self.assertGreater(gap('ip', 'ip_ref'), 0.01)

        def one_line(p, words, code=2):
            lines = [l for l in p.stderr.splitlines() if l.strip()]
            self.assertEqual(p.returncode, code, p.stderr)
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(words, lines[0])
        report = os.path.join(tmp, 'bad.json')
        p, _ = run(scenario, report, '--reference', os.path.join(tmp, 'missing.yaml'), *fb)
        one_line(p, '--reference: no such file')
        p, _ = run(scenario, report, *ref)   # the shipped gait config: feedback off
        one_line(p, '--reference: the balance feedback is off')
        bad = os.path.join(tmp, 'bad_reference.yaml')
        with open(bad, 'w') as f:
            f.write('reference: {phase_bins: 36, velocity_bins: 5, cells: [[3, 2, 0.01, 0.02, 0.1, 0.2, 1.5]]}\n')
        p, _ = run(scenario, report, '--reference', bad, '--in-process', *fb)
        self.assertNotEqual(p.returncode, 0, p.stderr)
        self.assertIn("reference file '%s': reference/cells row 1: confidence 1.5 is not in (0, 1]" % bad, p.stderr)
        p, _ = run(scenario, report, '--reference', bad, *fb, timeout=200.0)   # refused before the start
        one_line(p, "--reference: reference file '%s': reference/cells row 1: confidence 1.5" % bad)
        p, _ = run(scenario, report, '--reference', bad, '--no-check', *fb, timeout=200.0)   # gait_node's own check
        self.assertNotEqual(p.returncode, 0, p.stderr)
        self.assertIn("invalid parameter ~feedback_reference: reference file '%s'" % bad, p.stderr)

    def trajectories(self, scenario, tmp, runs):
        """Runs `scenario` once per (name, extra arguments) of `runs` with --trajectory; returns the
        trajectory files by name and gap(a, b): the largest x or y difference per tick [m]."""
        import csv
        paths = {}
        for name, extra in runs:
            paths[name] = os.path.join(tmp, name + '.csv')
            p, _ = run(scenario, os.path.join(tmp, name + '.json'), '--trajectory', paths[name], *extra, timeout=200.0)
            self.assertEqual(p.returncode, 0, 'run_scenario %s failed:\n%s\n%s' % (name, p.stdout, p.stderr))

        def xy(name):
            with open(paths[name]) as f:
                return [(float(r[1]), float(r[2])) for r in list(csv.reader(f))[1:]]

        def gap(a, b):
            return max(max(abs(u[0] - v[0]), abs(u[1] - v[1])) for u, v in zip(xy(a), xy(b)))
        return paths, gap

    def compare(self, scenario, args):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_backends_')
        reps = {}
        for name, extra in (('ros', args), ('in-process', args + ['--in-process'])):
            path = os.path.join(tmp, name + '.json')
            p, _ = run(scenario, path, *extra, timeout=200.0)
            self.assertEqual(p.returncode, 0, 'run_scenario %s failed:\n%s\n%s' % (name, p.stdout, p.stderr))
            with open(path) as f:
                reps[name] = json.load(f)
        a, b = reps['ros'], reps['in-process']
        self.assertEqual((a['backend'], b['backend']), ('ros', 'in-process'))
        print('final pose ros %s | in-process %s' % (a['final_pose'], b['final_pose']))
        self.assertEqual(a['fell'], b['fell'])
        self.assertEqual(a['sim_time'], b['sim_time'])
        for k in ('x', 'y', 'yaw'):
            self.assertAlmostEqual(a['final_pose'][k], b['final_pose'][k], delta=1e-4, msg=k)
        self.assertAlmostEqual(a['max_tilt'], b['max_tilt'], delta=1e-4)
        self.assertEqual(len(a['segments']), len(b['segments']))
        for sa, sb in zip(a['segments'], b['segments']):
            self.assertEqual(sa['command'], sb['command'])
            self.assertEqual(sa['start'], sb['start'])
            self.assertEqual(sa['halted_at'], sb['halted_at'])
            for k in ('vx', 'vy', 'wz'):
                self.assertAlmostEqual(sa['achieved'][k], sb['achieved'][k], delta=1e-4,
                                       msg='segment %d %s' % (sa['index'], k))
        self.assertAlmostEqual(a['tracking']['rms'], b['tracking']['rms'], delta=0.002)
        self.assertEqual([p['applied_at'] for p in a['pushes']], [p['applied_at'] for p in b['pushes']])
        return reps


GOOD = {'duration': 2.0, 'commands': [{'at': 0.0, 'vx': 0.1}],
        'pushes': [{'at': 1.0, 'link': 'base_link', 'impulse': [0.0, 1.0, 0.0]}]}


class Malformed(unittest.TestCase):
    def bad(self, mutate, field):
        import yaml
        s = copy.deepcopy(GOOD)
        mutate(s)
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_')
        path = os.path.join(tmp, 'bad.yaml')
        with open(path, 'w') as f:
            if isinstance(s, str):
                f.write(s)
            else:
                yaml.safe_dump(s, f)
        p, wall = run(path, os.path.join(tmp, 'r.json'), timeout=30.0)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(p.returncode, 2, 'exit status %d for %s:\n%s' % (p.returncode, field, p.stderr))
        self.assertEqual(len(lines), 1, 'not one error line: %r' % lines)
        self.assertIn(field, lines[0])
        self.assertEqual(p.stdout, '', 'something was started: %r' % p.stdout)
        self.assertFalse(os.path.exists(os.path.join(tmp, 'r.json')))
        self.assertLess(wall, 10.0)
        print('%s -> %s' % (field, lines[0]))

    def test_unknown_top_field(self):
        self.bad(lambda s: s.update(speed=1.0), 'speed')

    def test_missing_duration(self):
        self.bad(lambda s: s.pop('duration'), 'duration')

    def test_wrong_type(self):
        self.bad(lambda s: s['commands'][0].update(vx='fast'), 'commands[0].vx')

    def test_bool_is_not_a_number(self):
        self.bad(lambda s: s.update(duration=True), 'duration')

    def test_negative_time(self):
        self.bad(lambda s: s['commands'][0].update(at=-1.0), 'commands[0].at')

    def test_negative_duration(self):
        self.bad(lambda s: s.update(duration=-3.0), 'duration')

    def test_time_after_end(self):
        self.bad(lambda s: s['pushes'][0].update(at=5.0), 'pushes[0].at')

    def test_times_not_increasing(self):
        self.bad(lambda s: s['commands'].append({'at': 0.0, 'vy': 0.1}), 'commands[1].at')

    def test_unknown_command_field(self):
        self.bad(lambda s: s['commands'][0].update(vz=0.1), 'vz')

    def test_unknown_link(self):
        self.bad(lambda s: s['pushes'][0].update(link='tail'), 'pushes[0].link')

    def test_impulse_not_a_vector(self):
        self.bad(lambda s: s['pushes'][0].update(impulse=[1.0, 2.0]), 'pushes[0].impulse')

    def test_unknown_gait_param(self):
        self.bad(lambda s: s.update(gait_params={'C99': 1.0}), 'C99')

    def test_gait_params_the_engine_refuses(self):   # C1 + C8 + C9 <= 1: checked before anything starts
        self.bad(lambda s: s.update(gait_params={'C8': 0.5, 'C9': 0.6}), 'C8')

    def test_unknown_servo_key(self):
        self.bad(lambda s: s.update(servo={'slope': 4}), 'slope')

    def test_obstacle_without_size(self):
        self.bad(lambda s: s.update(world={'obstacles': [{'position': [0, 0, 0]}]}), 'world.obstacles[0].size')

    def test_walk_in_place_not_bool(self):
        self.bad(lambda s: s['commands'][0].update(walk_in_place='yes', vx=0.0), 'commands[0].walk_in_place')

    def bad_robot(self, args, what):
        """A good scenario on a robot the robot layer refuses: exit 2, one line saying what to write."""
        import yaml
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_robot_')
        path = os.path.join(tmp, 'good.yaml')
        with open(path, 'w') as f:
            yaml.safe_dump(GOOD, f)
        p, wall = run(path, os.path.join(tmp, 'r.json'), *args, timeout=30.0)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(p.returncode, 2, 'exit status %d:\n%s' % (p.returncode, p.stderr))
        self.assertEqual(len(lines), 1, 'not one error line: %r' % lines)
        self.assertIn(what, lines[0])
        self.assertEqual(p.stdout, '')
        self.assertLess(wall, 10.0)
        print('%s -> %s' % (what, lines[0]))

    def test_robot_without_its_description(self):
        self.bad_robot(KIDSIZE[:2], "joint_names: {right_hip_yaw: r_hip_yaw_joint")

    def test_robot_description_missing_a_name(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_robot_')
        desc = os.path.join(tmp, 'kidsize.yaml')
        with open(os.path.join(PKG, 'urdf', 'kidsize.yaml')) as f, open(desc, 'w') as g:
            g.write(f.read().replace('  right_knee: r_knee_joint\n', ''))
        self.bad_robot(KIDSIZE[:2] + ['--robot', desc], 'joint_names: {right_knee: r_knee_joint}')

    def test_robot_description_not_a_mapping(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_robot_')
        desc = os.path.join(tmp, 'kidsize.yaml')
        with open(desc, 'w') as f:
            f.write('- just\n- a list\n')
        self.bad_robot(KIDSIZE[:2] + ['--robot', desc], '--robot')

    def test_not_yaml(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_')
        path = os.path.join(tmp, 'bad.yaml')
        with open(path, 'w') as f:
            f.write('duration: [1, 2\n')
        p, _ = run(path, os.path.join(tmp, 'r.json'), timeout=30.0)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(len([l for l in p.stderr.splitlines() if l.strip()]), 1, p.stderr)

    def test_cpu_must_be_one_of_this_process(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_')
        for value, text in (('x', 'expected auto, off or a CPU number'), ('100000', 'not one of the CPUs')):
            p, wall = run(os.path.join(SCENARIOS, 'forward.yaml'), os.path.join(tmp, 'r.json'), '--cpu', value, timeout=30.0)
            lines = [l for l in p.stderr.splitlines() if l.strip()]
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(text, lines[0])
            self.assertEqual(p.stdout, '')
            self.assertLess(wall, 10.0)
        self.assertEqual(os.listdir(tmp), [])

    def test_cpu_auto_claims_a_free_cpu_per_run(self):
        """--cpu auto: concurrent runs get different CPUs (each holds a lock on its CPU for the run),
        none when all are claimed or with --rsp beside separate nodes (as nodelets it pins with --rsp), and a CPU is
        free again when its run ends."""
        from omni_gait import ros_backend
        import shutil
        cpus = sorted(os.sched_getaffinity(0))
        locks = tempfile.mkdtemp(prefix='omni_gait_test_cpu_')   # not the runs' own: tests run concurrently
        if len(cpus) < 2 or shutil.which('taskset') is None:
            self.assertEqual(ros_backend.claim_cpu('auto', lock_dir=locks), (None, None))
            self.skipTest('one CPU or no taskset: auto never pins')
        self.assertEqual(ros_backend.claim_cpu('auto', rsp=True, nodes='separate', lock_dir=locks), (None, None))
        with_rsp, lock = ros_backend.claim_cpu('auto', rsp=True, nodes='nodelets', lock_dir=locks)   # pins
        self.assertEqual(with_rsp, cpus[0])
        lock.close()
        claims = [ros_backend.claim_cpu('auto', lock_dir=locks) for _ in cpus]
        try:
            self.assertEqual(sorted(c for c, _ in claims), cpus)
            self.assertEqual(ros_backend.claim_cpu('auto', lock_dir=locks), (None, None))   # every CPU claimed
            self.assertEqual(ros_backend.claim_cpu(str(cpus[0]), lock_dir=locks), (cpus[0], None))   # asked for: given
            self.assertEqual(ros_backend.claim_cpu('off', lock_dir=locks), (None, None))
        finally:
            for _, lock in claims:
                if lock is not None:
                    lock.close()
        again, lock = ros_backend.claim_cpu('auto', lock_dir=locks)
        self.assertIsNotNone(lock)
        lock.close()
        self.assertEqual(again, cpus[0])

    def test_bag_needs_the_ros_backend_and_a_writable_path(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_test_bad_')
        for extra, text in ((['--in-process', '--bag', os.path.join(tmp, 'b.bag')], '--bag records the ROS topics'),
                            (['--bag', tmp], 'is a directory')):
            p, wall = run(os.path.join(SCENARIOS, 'forward.yaml'), os.path.join(tmp, 'r.json'), *extra, timeout=30.0)
            lines = [l for l in p.stderr.splitlines() if l.strip()]
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertEqual(len(lines), 1, lines)
            self.assertIn(text, lines[0])
            self.assertLess(wall, 10.0)
        self.assertEqual(os.listdir(tmp), [])


if __name__ == '__main__':
    import rostest
    which = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith('-') else 'walk'
    cls = {'walk': Walk, 'determinism': Determinism, 'malformed': Malformed, 'backends': Backends}[which]
    rostest.rosrun('omni_gait', 'scenario_' + which, cls, sys.argv)
