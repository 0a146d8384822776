#!/usr/bin/env python3
"""rostest of the gait node's bad start-up input (test/node/bad_startup.test): no or an invalid
robot_description, a URDF without the leg joints, an invalid config file or parameter. Each case
runs the gait_node binary in a subprocess under its own name and asserts a non-zero exit and one
error line naming the problem; a good case checks that the same setup otherwise runs."""
import os
import re
import signal
import subprocess
import time
import unittest

import rospkg
import rospy
import rostest
import rosparam
from roslib.packages import find_node

HERE = os.path.dirname(os.path.abspath(__file__))
GOOD_URDF = open(os.path.join(HERE, 'test_robot.urdf')).read()
ERROR_LINE = re.compile(r'^\s*(\x1b\[[0-9;]*m)?\[\s*(ERROR|FATAL)\s*\]')


class BadStartupTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_bad_startup')
        nodes = find_node('omni_gait', 'gait_node')
        assert nodes, 'gait_node binary not found'
        cls.binary = nodes[0]

    def run_node(self, name, urdf=None, params=None, yaml_file=None, timeout=15.0):
        """Runs gait_node as /<name> with robot_description from /<name>/robot_description."""
        ns = '/' + name
        if urdf is not None:
            rospy.set_param(ns + '/robot_description', urdf)
        if yaml_file:
            for p, n in rosparam.load_file(yaml_file, default_namespace=ns + '/' + name):
                rosparam.upload_params(n, p)
        for k, v in (params or {}).items():
            rospy.set_param(ns + '/' + name + '/' + k, v)
        cmd = [self.binary, '__name:=' + name, '__ns:=' + ns]
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True)
        try:
            out, _ = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=10.0)
            return None, out
        return p.returncode, out

    def assert_fails(self, name, expect, **kw):
        rc, out = self.run_node(name, **kw)
        self.assertIsNotNone(rc, 'gait_node did not exit:\n' + out)
        self.assertNotEqual(rc, 0, out)
        errors = [l for l in out.splitlines() if ERROR_LINE.match(l)]
        self.assertEqual(len(errors), 1, 'expected one error line, got:\n' + out)
        for e in expect:
            self.assertIn(e, errors[0])
        self.assertIn('FATAL', errors[0])
        return errors[0]

    def test_good_input_runs(self):
        ns = '/good'
        rospy.set_param(ns + '/robot_description', GOOD_URDF)
        p = subprocess.Popen([self.binary, '__name:=good', '__ns:=' + ns], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            # It is up once it wrote back the defaults of its parameters.
            end = time.time() + 15.0
            while time.time() < end and not rospy.has_param(ns + '/good/C8'):
                self.assertIsNone(p.poll(), 'gait_node exited on good input')
                time.sleep(0.05)
            self.assertTrue(rospy.has_param(ns + '/good/C8'))
            time.sleep(0.5)
            self.assertIsNone(p.poll(), 'gait_node exited on good input')
        finally:
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=10.0)
        self.assertFalse([l for l in out.splitlines() if ERROR_LINE.match(l)], out)

    def test_urdf_without_arms_publishes_legs_only(self):
        from sensor_msgs.msg import JointState
        ns = '/no_arms'
        rospy.set_param(ns + '/robot_description', open(os.path.join(HERE, 'test_robot_no_arms.urdf')).read())
        got = []
        sub = rospy.Subscriber(ns + '/joint_targets', JointState, got.append)
        p = subprocess.Popen([self.binary, '__name:=gait_node', '__ns:=' + ns], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            end = time.time() + 15.0
            while time.time() < end and not got and p.poll() is None:
                time.sleep(0.02)
            self.assertTrue(got, 'no joint_targets')
        finally:
            sub.unregister()
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=10.0)
        legs = ['hip_yaw', 'hip_roll', 'hip_pitch', 'knee', 'ankle_pitch', 'ankle_roll']
        self.assertEqual(list(got[0].name), ['right_' + j for j in legs] + ['left_' + j for j in legs])
        self.assertFalse([l for l in out.splitlines() if ERROR_LINE.match(l)], out)

    def test_no_robot_description(self):
        self.assert_fails('no_description', ['no robot_description', '/no_description/robot_description'])

    def test_empty_robot_description(self):
        self.assert_fails('empty_description', ['robot_description is empty'], urdf='')

    def test_malformed_xml(self):
        self.assert_fails('malformed', ['not a valid URDF'], urdf='<robot name="x"><link name="a">')

    def test_not_a_urdf(self):
        self.assert_fails('not_urdf', ['not a valid URDF', 'robot'],
                          urdf=open(os.path.join(HERE, 'bad_not_urdf.urdf')).read())

    def test_urdf_without_leg_joint(self):
        self.assert_fails('missing_knee', ['lacks leg joint', 'right_knee', 'joint_names'],
                          urdf=open(os.path.join(HERE, 'bad_missing_leg_joint.urdf')).read())

    def test_urdf_without_any_leg(self):
        urdf = '<robot name="box"><link name="base_link"/></robot>'
        self.assert_fails('no_legs', ['lacks leg joints', 'left_ankle_roll'], urdf=urdf)

    def test_invalid_config_file(self):
        self.assert_fails('bad_config', ['C8', 'allowed'], urdf=GOOD_URDF,
                          yaml_file=os.path.join(HERE, 'bad_config.yaml'))

    def test_invalid_config_relation(self):
        self.assert_fails('bad_relation', ['C6', 'C1'], urdf=GOOD_URDF, params={'C6': 0.05})

    def test_non_numeric_parameter(self):
        self.assert_fails('bad_type', ['~C3', 'must be a number'], urdf=GOOD_URDF,
                          params={'C3': 'forward'})

    def test_invalid_node_parameter(self):
        self.assert_fails('bad_rate', ['~rate', 'allowed'], urdf=GOOD_URDF, params={'rate': 0})

    def test_tick_on_clock_needs_simulated_time(self):
        # ~tick_on_clock 1 on wall time (this test's master has no use_sim_time): refused, said why;
        # 2 is outside its range.
        self.assert_fails('bad_tick_on_clock', ['~tick_on_clock', 'use_sim_time'], urdf=GOOD_URDF,
                          params={'tick_on_clock': 1})
        self.assert_fails('bad_tick_on_clock_range', ['~tick_on_clock', '2'], urdf=GOOD_URDF,
                          params={'tick_on_clock': 2})

    def test_bad_joint_mapping(self):
        self.assert_fails('bad_map', ['joint_names/right_kne'], urdf=GOOD_URDF,
                          params={'joint_names': {'right_kne': 'r_knee'}})

    def test_invalid_config_file_through_launch(self):
        # launch/gait.launch config:=<bad file>: the node refuses it and roslaunch ends.
        launch = os.path.join(rospkg.RosPack().get_path('omni_gait'), 'launch', 'gait.launch')
        cmd = ['roslaunch', '--wait', launch, 'config:=' + os.path.join(HERE, 'bad_config.yaml'),
               'urdf:=' + os.path.join(HERE, 'test_robot.urdf')]
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True)
        out, _ = p.communicate(timeout=60.0)
        errors = [l for l in out.splitlines() if ERROR_LINE.match(l)]
        self.assertEqual(len(errors), 1, out)
        self.assertIn('C8', errors[0])
        self.assertIn('exit code 1', out)


if __name__ == '__main__':
    rostest.rosrun('omni_gait', 'test_bad_startup', BadStartupTest)
