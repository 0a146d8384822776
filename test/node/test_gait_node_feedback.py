#!/usr/bin/env python3
"""rostest of the gait node's balance feedback (test/node/gait_node_feedback.test): with
config/feedback.yaml (off, with the tuned general set's gains) the node does not subscribe to imu
and ~state says DISABLED; enabled live (the arm pitch gain alone) it subscribes, learns the upright cycle (which ~save_feedback_reference writes to a file), and a forward tilt beyond the learned one gives the
arm pitch correction of its gain; imu silence is a dropout and the correction fades out within a
step; an invalid gain is refused with one error line naming it; disabled again it unsubscribes."""
import math
import os
import sys
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
import yaml
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gait_node_helpers import start_wall_time, wait_for  # noqa: E402

from omni_gait.msg import GaitState  # noqa: E402

NODE = '/gait_node'
PKG = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def imu_subscribers():
    """Nodes that subscribe to /imu (the master's view)."""
    _, subs, _ = rosgraph.Master('/test_gait_node_feedback').getSystemState()
    for topic, nodes in subs:
        if topic == '/imu':
            return nodes
    return []


class ImuPublisher(object):
    """Publishes an IMU at 100 Hz with the trunk pitched by `pitch` [rad] while `running`."""

    def __init__(self):
        self.pub = rospy.Publisher('/imu', Imu, queue_size=10)
        self.pitch = 0.0
        self.running = False
        self.thread = threading.Thread(target=self._run)
        self.thread.daemon = True
        self.thread.start()

    def _run(self):
        while not rospy.is_shutdown():
            if self.running:
                m = Imu()
                m.header.stamp = rospy.Time.now()
                m.orientation.w = math.cos(0.5 * self.pitch)  # a rotation about y: forward tilt
                m.orientation.y = math.sin(0.5 * self.pitch)
                self.pub.publish(m)
            time.sleep(0.01)


class GaitNodeFeedbackTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_gait_node_feedback')
        cls.mon, cls.walk_in_place = start_wall_time(NODE)
        cls.imu = ImuPublisher()

    def state(self):
        return self.mon.last_state()

    def test_feedback_off_on_dropout_refusal_off(self):
        # Off (config/feedback.yaml): no subscription, DISABLED, no correction; the file's values
        # are on the parameter server.
        self.imu.running = True
        time.sleep(1.0)
        self.assertNotIn(NODE, imu_subscribers())
        s = self.state()
        self.assertEqual(s.feedback_status, GaitState.FEEDBACK_DISABLED)
        self.assertEqual(s.correction_arm_pitch, 0.0)
        self.assertIs(rospy.get_param(NODE + '/feedback/enabled'), False)
        with open(os.path.join(PKG, 'config', 'feedback_balance.yaml')) as f:
            balance = yaml.safe_load(f)['feedback']   # the file's gains are the tuned general set's
        self.assertEqual(rospy.get_param(NODE + '/feedback/arm_pitch/kp'), balance['arm_pitch']['kp'])
        self.assertEqual(rospy.get_param(NODE + '/feedback/step_sagittal/limit'), balance['step_sagittal']['limit'])

        # On, live: a fast-learning reference, the arm pitch gain alone (every other action's limit
        # 0: off). Stepping in place, upright.
        self.walk_in_place(True)
        for action, gains in balance.items():
            if isinstance(gains, dict) and action != 'arm_pitch':
                rospy.set_param(NODE + '/feedback/%s/limit' % action, 0.0)
        rospy.set_param(NODE + '/feedback/learn_strides', 1.0)
        rospy.set_param(NODE + '/feedback/arm_pitch', {'kp': 1.0, 'limit': 0.15})
        rospy.set_param(NODE + '/feedback/enabled', True)
        self.assertTrue(wait_for(lambda: NODE in imu_subscribers(), 3.0), 'did not subscribe to imu')
        self.assertTrue(wait_for(lambda: self.state().feedback_status == GaitState.FEEDBACK_OK, 3.0))
        self.assertTrue(wait_for(lambda: self.state().reference_confidence > 0.9, 15.0), 'reference not learned')
        s = self.state()
        self.assertLess(abs(s.deviation_pitch), 0.01)
        self.assertLess(abs(s.correction_arm_pitch), 0.01)

        # ~save_feedback_reference writes the learned reference to ~feedback_reference_save (the
        # .test's /tmp file): a reference file (walk_probe --reference, ~feedback_reference) whose
        # cells are the upright cycle (fused pitch about 0) with the confidence ~state reports.
        from std_srvs.srv import Trigger
        path = rospy.get_param(NODE + '/feedback_reference_save')
        if os.path.exists(path):
            os.remove(path)
        rospy.wait_for_service(NODE + '/save_feedback_reference', 5.0)
        r = rospy.ServiceProxy(NODE + '/save_feedback_reference', Trigger)()
        self.assertTrue(r.success, r.message)
        self.assertIn('reference saved to ' + path, r.message)
        with open(path) as f:
            ref = yaml.safe_load(f)['reference']
        self.assertEqual((ref['phase_bins'], ref['velocity_bins']), (36, 5))
        self.assertEqual(sorted((c[0], c[1]) for c in ref['cells']), [(j, 2) for j in range(36)])  # in place: Vx = 0
        self.assertTrue(all(len(c) == 7 and abs(c[2]) < 0.01 and 0.0 < c[6] <= 1.0 for c in ref['cells']))
        self.assertGreater(max(c[6] for c in ref['cells']), 0.9)

        # A forward tilt of 0.2 rad, beyond learn_max_deviation (0.1): deviation 0.2, the arm
        # pitch correction at its limit 0.15 (hands back), learning paused.
        self.imu.pitch = 0.2
        self.assertTrue(wait_for(lambda: abs(self.state().correction_arm_pitch - 0.15) < 1e-6, 2.0),
                        'correction %g' % self.state().correction_arm_pitch)
        s = self.state()
        self.assertAlmostEqual(s.fused_pitch, 0.2, places=6)
        self.assertAlmostEqual(s.deviation_pitch, 0.2, delta=0.01)
        self.assertFalse(s.feedback_learning)
        self.assertEqual(s.correction_leg_pitch, 0.0)
        dropouts = s.feedback_dropouts  # 0, unless this loaded machine delayed a sample by 50 ms

        # The imu goes silent: a dropout, the correction fades to zero within a step (~0.35 s at
        # Table I's C25, at most max_fade_time 0.5 s) after imu_timeout (0.05 s).
        self.imu.running = False
        t0 = time.time()
        self.assertTrue(wait_for(lambda: self.state().feedback_status == GaitState.FEEDBACK_NO_SIGNAL, 1.0))
        self.assertTrue(wait_for(lambda: self.state().correction_arm_pitch == 0.0, 1.0), 'no fade out')
        self.assertLess(time.time() - t0, 0.8)
        self.assertEqual(self.state().feedback_dropouts, dropouts + 1)
        # Back: in again.
        self.imu.running = True
        self.assertTrue(wait_for(lambda: abs(self.state().correction_arm_pitch - 0.15) < 1e-6, 2.0))

        # An invalid gain: one error line naming it, the last valid set stays.
        t1 = time.time()
        rospy.set_param(NODE + '/feedback/arm_pitch/kp', 50.0)
        self.assertTrue(wait_for(lambda: self.mon.logs_since(t1, Log.ERROR, 'feedback/arm_pitch/kp'), 2.0))
        time.sleep(0.5)
        self.assertEqual(len(self.mon.logs_since(t1, Log.ERROR)), 1)
        self.assertTrue(wait_for(lambda: abs(self.state().correction_arm_pitch - 0.15) < 1e-6, 1.0))
        rospy.set_param(NODE + '/feedback/arm_pitch/kp', 1.0)

        # Off again: unsubscribed, the correction fades out, DISABLED.
        rospy.set_param(NODE + '/feedback/enabled', False)
        self.assertTrue(wait_for(lambda: NODE not in imu_subscribers(), 3.0), 'still subscribed')
        self.assertTrue(wait_for(lambda: self.state().correction_arm_pitch == 0.0, 2.0))
        # DISABLED once the fade has ended: the tick that reaches zero may still report the fade
        # (a race seen once in CI: status 1 right after the zero correction).
        self.assertTrue(wait_for(lambda: self.state().feedback_status == GaitState.FEEDBACK_DISABLED, 1.0),
                        'status %d' % self.state().feedback_status)
        self.assertEqual(self.state().correction_arm_pitch, 0.0)
        self.imu.running = False
        self.walk_in_place(False)


if __name__ == '__main__':
    rostest.rosrun('omni_gait', 'test_gait_node_feedback', GaitNodeFeedbackTest)
