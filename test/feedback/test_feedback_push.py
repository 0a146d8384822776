#!/usr/bin/env python3
"""The feedback layer buys something (issue 15): stepping in place with config/nimbro_op_sim.yaml, a
forward trunk push of 2.6 N s at t = 12 s (the reference has been learned by then) fells the
open-loop gait and is survived with test/fixtures/feedback_sagittal.yaml (measured with push_bisect.py:
open loop falls from 2.5 N s at this phase, the feedback survives 3.1). With config/feedback.yaml
(off) the closed-loop run is the open loop's, bit for bit. The 2 cm board 2 m ahead (the reference
learned on the way): test/fixtures/feedback_board.yaml crosses it, open loop falls and
test/fixtures/feedback_sagittal.yaml stops in front of it. A 3.2 N s push to the left at the phase where open
loop is weakest sideways (t = 12.2044 s) fells open loop and feedback_sagittal.yaml (no lateral action)
and is survived with config/feedback_balance.yaml (its lateral gains; push_bisect.py: it survives 4.6
N s there, open loop 2.6). A 3.8 N s push to the left at t = 12.3065 s fells feedback_balance.yaml and is
survived with config/feedback_capture.yaml, and not without its capture steps.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

from roslib.packages import find_node

HERE = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))


def walk_probe():
    """The workspace's walk_probe, as the other tests find the package's programs."""
    found = find_node('omni_gait', 'walk_probe')
    assert found, 'walk_probe not found: build the workspace'
    return found[0]


PUSH = ['--segment', '0,0,0,17', '--push', '12,base_link,2.6,0,0,0.05']
# 2 s in place, then 43 s at 0.12 m/s (V~x 0.4018) towards a 2 cm board 0.3 m deep from x = 2.0 m.
BOARD = ['--segment', '0,0,0,2', '--segment', '0.4018,0,0,43', '--obstacle', '0.3,1.0,0.02,2.15,0,0.01']


def run(*extra, scene=PUSH):
    fd, path = tempfile.mkstemp(suffix='.json')
    os.close(fd)
    try:
        args = [walk_probe(), '--config', os.path.join(PKG, 'config', 'nimbro_op_sim.yaml'),
                '--json', path] + list(scene) + list(extra)
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode not in (0, 1):
            raise RuntimeError('walk_probe failed: %s\n%s' % (' '.join(args), p.stderr))
        with open(path) as f:
            r = json.load(f)
        r.pop('wall_time', None)
        return r
    finally:
        os.unlink(path)


class FeedbackPush(unittest.TestCase):
    def test_a_push_that_fells_open_loop_is_survived_with_feedback(self):
        open_loop = run()
        closed = run('--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml'))
        print('open loop: fell %s at %.2f s; feedback: fell %s, confidence %.2f' % (
            open_loop['fell'], open_loop['fall_time'], closed['fell'], closed['feedback']['confidence']))
        self.assertTrue(open_loop['fell'], 'the open-loop gait survived the push: the test no longer tests anything')
        self.assertFalse(closed['fell'], 'with feedback the robot fell at %s s' % closed['fall_time'])
        self.assertEqual(closed['feedback']['status'], 1)
        self.assertGreater(closed['feedback']['confidence'], 0.5)

    def test_feedback_off_is_open_loop(self):
        off = run('--feedback', os.path.join(PKG, 'config', 'feedback.yaml'))
        open_loop = run()
        for k in ('fell', 'fall_time', 'final_pose', 'max_tilt', 'segments', 'pushes', 'tracking_error'):
            self.assertEqual(off[k], open_loop[k], k)

    def test_the_board_set_crosses_the_2cm_board(self):
        board_set = run('--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_board.yaml'), scene=BOARD)
        general = run('--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml'), scene=BOARD)
        open_loop = run(scene=BOARD)
        x = {k: r['final_pose']['x'] for k, r in (('board', board_set), ('sagittal', general), ('open', open_loop))}
        print('final x: %s; open loop fell %s at %s s' % (x, open_loop['fell'], open_loop['fall_time']))
        self.assertFalse(board_set['fell'], 'feedback_board.yaml fell at %s s' % board_set['fall_time'])
        self.assertGreater(x['board'], 2.3 + 0.3, 'feedback_board.yaml did not get past the board (it ends at 2.3 m)')
        self.assertTrue(open_loop['fell'], 'open loop did not fall: the board no longer tests anything')
        self.assertFalse(general['fell'])
        self.assertLess(x['sagittal'], 2.0, 'feedback_sagittal.yaml crossed the board: docs/results.md says it does not')

    def test_a_side_push_is_survived_with_the_lateral_gains(self):
        side = ['--segment', '0,0,0,17', '--push', '12.2044,base_link,0,3.2,0,0.05']
        open_loop = run(scene=side)
        sagittal = run('--feedback', os.path.join(PKG, 'test', 'fixtures', 'feedback_sagittal.yaml'), scene=side)
        balance = run('--feedback', os.path.join(PKG, 'config', 'feedback_balance.yaml'), scene=side)
        print('side push: open loop fell %s, sagittal fell %s, balance fell %s' % (
            open_loop['fell'], sagittal['fell'], balance['fell']))
        self.assertTrue(open_loop['fell'], 'open loop survived: the push no longer tests anything')
        self.assertTrue(sagittal['fell'], 'feedback_sagittal.yaml survived: the lateral gains are not what saves it')
        self.assertFalse(balance['fell'], 'feedback_balance.yaml fell at %s s' % balance['fall_time'])

    def test_the_capture_step_survives_a_push_that_fells_the_general_set(self):
        # A 3.8 N s push to the left at the fourth sixth of the step (t = 12.3065 s; push_bisect.py:
        # feedback_capture.yaml survives 4.4 N s there, without its capture steps 3.2; walk_probe from 3.6 to 4.2
        # N s: feedback_balance.yaml and the set without capture steps fall at every one, feedback_capture.yaml
        # at none).
        push = ['--segment', '0,0,0,17', '--push', '12.3065,base_link,0,3.8,0,0.05']
        balance = run('--feedback', os.path.join(PKG, 'config', 'feedback_balance.yaml'), scene=push)
        capture_file = os.path.join(PKG, 'config', 'feedback_capture.yaml')
        capture = run('--feedback', capture_file, scene=push)
        print('left 3.8 N s: balance fell %s at %s s, capture fell %s' % (
            balance['fell'], balance['fall_time'], capture['fell']))
        self.assertTrue(balance['fell'], 'feedback_balance.yaml survived: the push no longer tests the capture step')
        self.assertFalse(capture['fell'], 'feedback_capture.yaml fell at %s s' % capture['fall_time'])
        # Its capture steps are what saves it: the same set without them falls.
        fd, no_capture = tempfile.mkstemp(suffix='.yaml')
        os.close(fd)
        try:
            with open(capture_file) as f, open(no_capture, 'w') as g:
                for line in f:
                    if line.lstrip().startswith(('capture_sagittal:', 'capture_lateral:')):
                        line = line.split(':')[0] + ': {kp: 0.0, kd: 0.0, dead_band: 0.0, limit: 0.0, smoothing: 0.0}\n'
                    g.write(line)
            without = run('--feedback', no_capture, scene=push)
        finally:
            os.unlink(no_capture)
        self.assertTrue(without['fell'], 'feedback_capture.yaml without its capture steps survived too')


if __name__ == '__main__':
    import rostest
    rostest.rosrun('omni_gait', 'feedback_push', FeedbackPush, sys.argv)
