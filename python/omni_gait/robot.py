"""The robot of a run (run_scenario, tune_gait): its files and the robot layer's reading of them.

The robot: --urdf (default urdf/omni_gait.urdf), --robot (its robot description: joint_names,
joint_offsets, max_velocity; default none: the canonical joint names, as gait_node without
~joint_names) and --servo-config (default config/servo.yaml). They reach every program as the same
files: gait_node (robot_description, the description's keys loaded under ~ before the gait config's,
so the gait config's max_velocity wins), sim_node (~robot_config, ~gait_config: it starts in the
gait's halt pose on that robot, through the robot layer) and walk_probe (--urdf, --robot). The leg
joints' URDF names and the default max_velocity come from `check_robot URDF [ROBOT.yaml]
--halt-pose` (src/tools/check_robot.cpp: the robot layer), which also refuses a robot the gait
cannot drive before anything starts.
"""
import os
import subprocess

import yaml

from .files import ScenarioError, read_text, read_yaml
from .tools import find_tool


def package_dir():
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
    if os.path.exists(os.path.join(here, 'config', 'nimbro_op_sim.yaml')):
        return here
    import rospkg
    return rospkg.RosPack().get_path('omni_gait')


class Robot(object):
    """The robot of a run: its URDF, its robot description (robot.yaml; None: the canonical joint
    names, no offsets, the default max_velocity) and its servo file. What the robot layer makes of
    it comes from `check_robot --halt-pose` (run once, on first use): info()."""

    def __init__(self, pkg, urdf=None, description=None, servo=None):
        self.urdf = os.path.abspath(urdf) if urdf else os.path.join(pkg, 'urdf', 'omni_gait.urdf')
        self.description = os.path.abspath(description) if description else None
        self.servo = os.path.abspath(servo) if servo else os.path.join(pkg, 'config', 'servo.yaml')
        self._info = None

    def check_files(self):
        """ScenarioError unless the three files are readable text (and YAML where they must be)."""
        read_text(self.urdf, '--urdf %s' % self.urdf)
        if self.description:
            d = read_yaml(self.description, '--robot %s' % self.description)
            if not isinstance(d, dict):
                raise ScenarioError('--robot: %s is not a mapping of joint_names, joint_offsets, max_velocity'
                                    % self.description)
        sv = read_yaml(self.servo, '--servo-config %s' % self.servo)
        if not isinstance(sv, dict):
            raise ScenarioError('--servo-config: %s is not a mapping of default, presets, roles, joints' % self.servo)

    def info(self):
        """{'start_positions': {URDF joint: rad} (Table I's halt pose), 'leg_joints': [12 URDF
        names, right leg then left], 'max_velocity': {x, y, phi}}, by check_robot; ScenarioError
        with its problem line when the robot layer refuses the robot."""
        if self._info is None:
            try:
                exe = find_tool('check_robot', 'OMNI_GAIT_CHECK_ROBOT')
            except RuntimeError as e:
                raise ScenarioError(str(e))
            cmd = [exe, self.urdf] + ([self.description] if self.description else []) + ['--halt-pose']
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                               start_new_session=True)
            if p.returncode != 0:
                lines = [l for l in p.stderr.strip().splitlines() if l.strip()] or ['exit status %d' % p.returncode]
                msg = next((l for l in lines if l.startswith('problem: ')), lines[-1])
                raise ScenarioError('robot %s%s: %s' % (self.urdf, ' with ' + self.description if self.description else '',
                                                       msg.replace('problem: ', '').replace('check_robot: error: ', '')))
            self._info = yaml.safe_load(p.stdout)
        return self._info

    def leg_joints(self):
        return list(self.info()['leg_joints'])

    def max_velocity(self):
        """The speeds of gait velocity 1 before the gait config's max_velocity: the description's,
        else gait_node's defaults (the robot layer's)."""
        return dict(self.info()['max_velocity'])

    def servo_presets(self):
        with open(self.servo) as f:
            return list(((yaml.safe_load(f) or {}).get('presets') or {}).keys())


def as_robot(robot, pkg):
    """A Robot from a Robot or a URDF path (the callers of the earlier URDF-only interface)."""
    return robot if isinstance(robot, Robot) else Robot(pkg, urdf=robot)
