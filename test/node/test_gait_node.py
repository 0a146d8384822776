#!/usr/bin/env python3
"""rostest of the gait node (test/node/gait_node.test): commands in, joint targets out with the
right names, rate and values; stop on a zero command and on the timeout; NaN rejection; stepping
in place; a live rosparam set taking effect without a jump; invalid values refused once."""
import math
import os
import sys
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gait_node_helpers import NAMES, Repeater, halt_pose, start_wall_time, wait_for  # noqa: E402

from omni_gait.msg import GaitState  # noqa: E402

NODE = '/gait_node'
PERIOD = 0.01        # ~rate 100 Hz
TIMEOUT = 0.5        # ~cmd_timeout of gait.launch
MAX_VX = 0.3         # ~max_velocity/x


class GaitNodeTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_gait_node')
        cls.mon, cls.walk_in_place = start_wall_time(NODE)

    def setUp(self):
        # Every test starts halted, stepping in place off, Table I parameters.
        self.walk_in_place(False)
        for k, v in (('C2', 0.1), ('C8', 0.3), ('C9', 0.12)):
            rospy.set_param(NODE + '/' + k, v)
        self.mon.publish()
        self.assertTrue(self.wait_state(GaitState.HALTED, 8.0), 'not halted before the test')
        self.assertTrue(wait_for(lambda: self.pose_error(halt_pose()) < 1e-9, 3.0))

    def wait_state(self, state, timeout):
        return wait_for(lambda: self.mon.last_state().motion_state == state, timeout)

    def pose_error(self, expected):
        q = self.mon.joint_map()
        return max(abs(q[k] - v) for k, v in expected.items())

    def test_1_names_rate_and_halt_values(self):
        t0 = time.time()
        self.assertTrue(wait_for(lambda: len(self.mon.joints_since(t0)) >= 101, 3.0))
        msgs = self.mon.joints_since(t0)
        for m in msgs:
            self.assertEqual(list(m.name), NAMES)
            self.assertEqual(len(m.position), len(NAMES))
            self.assertTrue(all(math.isfinite(q) for q in m.position))
        stamps = [m.header.stamp.to_sec() for m in msgs]
        intervals = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertTrue(all(i > 0 for i in intervals), 'stamps not increasing')
        mean = sum(intervals) / len(intervals)
        self.assertAlmostEqual(mean, PERIOD, delta=0.02 * PERIOD)
        # Stamped with the tick's time: a fresh stamp, not a stale or zero one.
        self.assertLess(abs(msgs[-1].header.stamp.to_sec() - rospy.Time.now().to_sec()), 0.5)
        # Halted without a command: the halt pose of Table I, arms straight.
        self.assertLess(self.pose_error(halt_pose()), 1e-9)
        q = self.mon.joint_map()
        for j in NAMES[12:]:
            self.assertAlmostEqual(q[j], 0.0, delta=1e-12)
        s = self.mon.last_state()
        self.assertEqual(s.support_leg, GaitState.SUPPORT_DOUBLE)
        self.assertEqual((s.vx, s.vy, s.vphi, s.blend), (0.0, 0.0, 0.0, 0.0))

    def test_2_walk_then_stop_on_zero(self):
        t0 = time.time()
        rep = Repeater(self.mon, vx=0.5 * MAX_VX)   # gait velocity 0.5 forward
        try:
            self.assertTrue(self.wait_state(GaitState.WALKING, 3.0), 'did not start walking')
            self.assertTrue(wait_for(lambda: abs(self.mon.last_state().vx - 0.5) < 1e-9, 3.0),
                            'V did not reach the commanded 0.5: %r' % self.mon.last_state().vx)
            s = self.mon.last_state()
            self.assertEqual((s.vy, s.vphi), (0.0, 0.0))
            t1 = time.time()
            time.sleep(1.0)   # one gait cycle at 1.4 strides/s: look at the pattern
            ms = self.mon.joints_since(t1)
        finally:
            rep.stop()
        states = self.mon.states_since(t0)
        self.assertIn(GaitState.STARTING, [m.motion_state for m in states])
        supports = set(m.support_leg for m in self.mon.states_since(t1))
        self.assertEqual(supports, {GaitState.SUPPORT_LEFT, GaitState.SUPPORT_RIGHT})
        # The legs swing in anti-phase: hip pitch goes both ways of the other leg's.
        i_r, i_l = NAMES.index('right_hip_pitch'), NAMES.index('left_hip_pitch')
        diff = [m.position[i_r] - m.position[i_l] for m in ms]
        self.assertGreater(max(diff), 0.02)
        self.assertLess(min(diff), -0.02)
        # Odometry: open loop, V times max_velocity/x, forward.
        odom = self.mon.odom
        self.assertAlmostEqual(odom.twist.twist.linear.x, 0.5 * MAX_VX, delta=1e-9)
        self.assertGreater(odom.pose.pose.position.x, 0.1)
        self.assertAlmostEqual(odom.pose.pose.position.y, 0.0, delta=1e-9)

        # Zero command: slow down, stop at a support exchange, blend into the halt pose.
        t2 = time.time()
        rep = Repeater(self.mon)
        try:
            self.assertTrue(self.wait_state(GaitState.HALTED, 6.0), 'did not stop on a zero command')
        finally:
            rep.stop()
        seq = [m.motion_state for m in self.mon.states_since(t2)]
        self.assertIn(GaitState.STOPPING, seq)
        self.assertLess(seq.index(GaitState.STOPPING), seq.index(GaitState.HALTED))
        self.assertLess(self.pose_error(halt_pose()), 1e-9)
        # The joint speed bound (the URDF's 50 rad/s in test_robot.urdf, ~max_joint_speed 50 in
        # gait_node.test) holds on every tick.
        ms = self.mon.joints_since(t0)
        for a, b in zip(ms, ms[1:]):
            dt = (b.header.stamp - a.header.stamp).to_sec()
            self.assertLessEqual(max(abs(x - y) for x, y in zip(a.position, b.position)),
                                 50.0 * dt + 1e-9)

    def test_3_timeout_stops(self):
        rep = Repeater(self.mon, vx=0.5 * MAX_VX)
        try:
            self.assertTrue(wait_for(lambda: abs(self.mon.last_state().vx - 0.5) < 1e-9, 4.0))
        finally:
            t_last = rep.stop()
        # No further command: V holds until cmd_timeout, then slows to zero and the gait stops.
        self.assertTrue(wait_for(lambda: self.mon.last_state().vx < 0.499, TIMEOUT + 1.0),
                        'V did not slow after the timeout')
        t_drop = time.time()
        self.assertGreater(t_drop - t_last, TIMEOUT - 0.05)
        self.assertLess(t_drop - t_last, TIMEOUT + 0.25)
        self.assertTrue(self.wait_state(GaitState.HALTED, 6.0), 'did not stop after the timeout')

    def test_4_nan_and_absurd_rejected(self):
        rep = Repeater(self.mon, vx=0.5 * MAX_VX)
        try:
            self.assertTrue(wait_for(lambda: abs(self.mon.last_state().vx - 0.5) < 1e-9, 4.0))
        finally:
            t_last = rep.stop()
        t0 = time.time()
        before = self.mon.last_state().rejected_inputs
        bad = [dict(vx=float('nan')), dict(wz=float('inf')), dict(vy=-float('inf')),
               dict(vx=1e6), dict(angular_x=float('nan'))]
        for b in bad:
            self.mon.publish(**b)
            time.sleep(0.02)
        self.assertTrue(wait_for(lambda: self.mon.last_state().rejected_inputs == before + len(bad), 1.0),
                        'rejected_inputs %d, expected %d' % (self.mon.last_state().rejected_inputs,
                                                           before + len(bad)))
        # The last valid command stays in force: V kept 0.5 while the bad ones arrived...
        states = self.mon.states_since(t0)
        self.assertTrue(all(abs(s.vx - 0.5) < 1e-9 for s in states if s.header.stamp.to_sec() <
                            t_last + TIMEOUT - 0.05))
        # ... until the timeout counted from the last valid one (the bad ones do not refresh it).
        self.assertTrue(wait_for(lambda: self.mon.last_state().vx < 0.499, TIMEOUT + 1.0))
        self.assertLess(time.time() - t_last, TIMEOUT + 0.25)
        for m in self.mon.joints_since(t0):
            self.assertTrue(all(math.isfinite(q) for q in m.position))
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t0, Log.WARN, 'rejected'), 2.0),
                        'no warning about the rejected commands')
        # Throttled: five bad commands within 0.1 s give one warning of each kind.
        self.assertTrue(wait_for(lambda: len(self.mon.logs_since(t0, Log.WARN, 'rejected')) == 2, 1.0))
        self.assertEqual(len(self.mon.logs_since(t0, Log.WARN, 'non-finite')), 1)
        self.assertEqual(len(self.mon.logs_since(t0, Log.WARN, 'absurd')), 1)
        self.assertTrue(self.wait_state(GaitState.HALTED, 6.0))

    def test_5_walk_in_place(self):
        self.assertTrue(self.walk_in_place(True).success)
        self.assertTrue(self.wait_state(GaitState.WALKING, 3.0), 'did not start stepping')
        t0 = time.time()
        time.sleep(TIMEOUT + 0.5)   # longer than the command timeout: it keeps stepping
        states = self.mon.states_since(t0)
        self.assertTrue(all(s.motion_state == GaitState.WALKING and s.walk_in_place for s in states))
        self.assertTrue(all((s.vx, s.vy, s.vphi) == (0.0, 0.0, 0.0) for s in states))
        self.assertEqual(set(s.support_leg for s in states),
                         {GaitState.SUPPORT_LEFT, GaitState.SUPPORT_RIGHT})
        i = NAMES.index('right_knee')
        knees = [m.position[i] for m in self.mon.joints_since(t0)]
        self.assertGreater(max(knees) - min(knees), 0.2)   # the legs lift (C8)
        self.assertTrue(self.walk_in_place(False).success)
        self.assertTrue(self.wait_state(GaitState.HALTED, 6.0), 'did not stop stepping')

    def test_5b_save_reference_needs_a_file(self):
        # ~save_feedback_reference without ~feedback_reference_save (not set here): refused, said why.
        from std_srvs.srv import Trigger
        rospy.wait_for_service(NODE + '/save_feedback_reference', 5.0)
        r = rospy.ServiceProxy(NODE + '/save_feedback_reference', Trigger)()
        self.assertFalse(r.success)
        self.assertIn('~feedback_reference_save is not set', r.message)

    def test_6_live_rosparam_set(self):
        t0 = time.time()
        rospy.set_param(NODE + '/C2', 0.15)   # halt leg roll 0.1 -> 0.15 rad
        target = halt_pose(C2=0.15)
        self.assertTrue(wait_for(lambda: self.pose_error(target) < 1e-9, 1.0),
                        'C2 did not take effect within 1 s')
        self.assertLess(time.time() - t0, 1.0)
        # Slewed, no jump: hip roll moved at most 0.2 rad/s (the library's rate for angles).
        i = NAMES.index('right_hip_roll')
        ms = self.mon.joints_since(t0)
        steps = [abs(b.position[i] - a.position[i]) /
                 max(1e-6, (b.header.stamp - a.header.stamp).to_sec()) for a, b in zip(ms, ms[1:])]
        self.assertGreater(len([s for s in steps if s > 0]), 5, 'changed in a jump')
        self.assertLess(max(steps), 0.2 * 1.05)
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t0, Log.INFO, 'C2 0.1 -> 0.15'), 1.0))
        # The example: C8 0.3 -> 0.32 is accepted within a second.
        t1 = time.time()
        rospy.set_param(NODE + '/C8', 0.32)
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t1, Log.INFO, 'C8 0.3 -> 0.32'), 1.0))
        self.assertFalse(self.mon.logs_since(t0, Log.ERROR))

    def test_7_invalid_values_refused(self):
        t0 = time.time()
        rospy.set_param(NODE + '/C8', 5.0)
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t0, Log.ERROR), 1.5), 'no error line')
        time.sleep(1.0)   # five more polls of the same invalid value: no more lines
        errors = self.mon.logs_since(t0, Log.ERROR)
        self.assertEqual(len(errors), 1, [e.msg for e in errors])
        self.assertIn('C8', errors[0].msg)
        self.assertIn('allowed', errors[0].msg)
        # A valid change while C8 is still invalid: the set is refused as a whole, and the new
        # error line says that C2 waits for C8.
        rospy.set_param(NODE + '/C2', 0.12)
        time.sleep(0.6)
        self.assertLess(self.pose_error(halt_pose()), 1e-9)
        self.assertTrue(self.mon.logs_since(t0, Log.ERROR, 'C2 0.1 -> 0.12 waits until C8 is valid'))
        # C8 valid again: the whole set, with C2, takes effect.
        rospy.set_param(NODE + '/C8', 0.3)
        self.assertTrue(wait_for(lambda: self.pose_error(halt_pose(C2=0.12)) < 1e-9, 1.5))
        # A value of the wrong type.
        t1 = time.time()
        rospy.set_param(NODE + '/C9', 'high')
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t1, Log.ERROR, '~C9'), 1.5))
        rospy.set_param(NODE + '/C9', 0.12)
        # A node parameter out of range.
        t2 = time.time()
        rospy.set_param(NODE + '/max_velocity/x', -1.0)
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t2, Log.ERROR, '~max_velocity/x'), 1.5))
        rospy.set_param(NODE + '/max_velocity/x', MAX_VX)
        time.sleep(0.5)
        self.assertEqual(len(self.mon.logs_since(t0, Log.ERROR)), 4)


if __name__ == '__main__':
    rostest.rosrun('omni_gait', 'test_gait_node', GaitNodeTest)
