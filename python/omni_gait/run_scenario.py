"""run_scenario: one walking experiment through ROS, deterministic and faster than real time.

    rosrun omni_gait run_scenario FILE.yaml [--report PATH] [--config GAIT.yaml] [--urdf ROBOT.urdf]
                                            [--robot ROBOT.yaml] [--servo-config SERVO.yaml] [--quiet]
                                            [--keep-logs] [--attach] [--rsp] [--in-process] [--no-check] [--bag FILE]
                                            [--feedback FEEDBACK.yaml] [--reference REFERENCE.yaml] [--nodes nodelets|nodelets-threaded|separate]
                                            [--cpu auto|off|N]

Starts its own ROS master on a free port (parallel runs do not collide), sim_node (lock-step, as
fast as possible, the scenario's obstacles and servo overrides), gait_node (config/nimbro_op_sim.yaml
or --config, plus the scenario's gait_params), both as nodelets in one process (nodelet_host, gait_node
ticking in sim_node's thread, the per-tick records from omni_gait/RecorderNodelet in batches; with
--nodes nodelets-threaded gait_node's own threads, with --nodes separate the two executables, both
recorded per tick over TCP), drives cmd_vel / walk_in_place
on the scenario's schedule in simulated time, applies its pushes through sim_node's ~push, records
sim_node's ~ground_truth and ~fallen, and writes a JSON report. --attach: use the running master and
the nodes already started (launch/demo.launch); the scenario may then not set gait_params, servo or
world. Exit status: 0 ran (fallen or not), 1 the run failed (a node died: its FATAL line or exit
status in the one error line; time-out), 2 bad scenario or options (one line naming the field or the
file and the problem; nothing is started).

Before anything starts: every file it reads (the scenario, --config) must be a readable, non-empty
UTF-8 text file; the report (report: or --report) and --trajectory must be writable; the gait
config with the scenario's gait_params must pass the engine's validation (gait_pattern), and what
sim_node would be started with (servo overrides and preset, obstacles, pushes) the simulator's own
(walk_probe --check); the servo keys are the simulator's (walk_probe --servo-keys). --no-check
skips the last two (the nodes then refuse a bad value themselves, and their FATAL line is shown).

The parts: omni_gait.robot (the robot: --urdf, --robot, --servo-config), omni_gait.scenario (the
scenario file and its checks), omni_gait.ros_backend (the ROS run and its determinism),
omni_gait.in_process (--in-process), omni_gait.report (the report).
"""
import argparse
import math
import os
import shutil
import sys
import tempfile

from . import ros_backend
from .files import check_output_file, read_yaml
from .in_process import run_in_process
from .report import write_results
from .robot import Robot, package_dir
from .ros_backend import BAG_TOPICS
from .scenario import (PROG, ScenarioError, check_gait_config, check_simulation, fall_criteria, feedback_on,
                       load_feedback_map, load_scenario, merged_feedback, write_merged_configs)


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description='Run a walking scenario (see the file header).')
    ap.add_argument('scenario')
    ap.add_argument('--report', help='report path (overrides the scenario\'s report)')
    ap.add_argument('--config', help='gait config (default config/nimbro_op_sim.yaml)')
    ap.add_argument('--urdf', help='the robot (default urdf/omni_gait.urdf)')
    ap.add_argument('--robot', help='its robot description, robot.yaml: joint_names, joint_offsets, max_velocity '
                    '(default none: the canonical joint names)')
    ap.add_argument('--servo-config', help='its servo file (default config/servo.yaml)')
    ap.add_argument('--quiet', action='store_true', help='no progress lines')
    ap.add_argument('--keep-logs', action='store_true', help='keep the temporary directory with the node logs')
    ap.add_argument('--attach', action='store_true', help='use the running master and nodes (launch/demo.launch)')
    ap.add_argument('--rsp', action='store_true', help='also start robot_state_publisher')
    ap.add_argument('--cpu', default=os.environ.get('OMNI_GAIT_CPU', 'auto'),
                    help='ROS backend: run sim_node and gait_node on this one CPU (a number), or auto (the first '
                    'CPU no other run claims, when there are at least two, and not with --rsp --nodes separate) '
                    'or off; default $OMNI_GAIT_CPU, else auto. Lock-step is faster with both on one CPU (thread '
                    'wake-ups stay local; not for two processes with robot_state_publisher, which then wakes on '
                    'that CPU too); the report is the same')
    ap.add_argument('--nodes', choices=('nodelets', 'nodelets-threaded', 'separate'), default='nodelets',
                    help='ROS backend: sim_node and gait_node as nodelets in one process (nodelets, the default: '
                    'omni_gait/SimNodelet and omni_gait/GaitNodelet in nodelet_host, their messages to each '
                    'other skip the network, and gait_node ticks in sim_node\'s thread, ~tick_on_clock; '
                    'nodelets-threaded: the same with gait_node\'s control and publisher threads) or as the two '
                    'executables (separate); the report is the same')
    ap.add_argument('--in-process', action='store_true',
                    help='run the scenario in walk_probe (engine and simulator core in one process, no ROS '
                    'nodes): same schedule, same report, for fast searches')
    ap.add_argument('--trajectory', help='also write the ground truth per tick as CSV: t,x,y,z,yaw,tilt '
                    '(yaw unwrapped) [s, m, rad]')
    ap.add_argument('--duration', type=float, default=None,
                    help='run only the first S simulated seconds (commands and pushes after it dropped)')
    ap.add_argument('--timeout', type=float, default=None, help='wall-clock limit [s] (default 120 + 4 x duration)')
    ap.add_argument('--bag', help='also record the run into this rosbag (ROS backend): ' + ', '.join(BAG_TOPICS) +
                    ', stamped in simulated time, for RViz (rosbag play --clock) or rqt_bag-style plotting; with '
                    '--nodes nodelets, gait_node then keeps its own threads (as nodelets-threaded), at whose pace '
                    'rosbag record keeps up')
    ap.add_argument('--feedback', help='balance feedback parameters: a file with a feedback: map '
                    '(config/feedback_balance.yaml), closed loop in both backends as gait_node with them '
                    '(default: the gait config\'s own feedback map, if any; none: open loop)')
    ap.add_argument('--reference', help='a limit-cycle reference recorded by walk_probe --save-reference: the '
                    'balance feedback starts with it instead of learning it first (both backends; needs the '
                    'feedback on: --feedback or the gait config\'s feedback map; gait_node: ~feedback_reference)')
    ap.add_argument('--no-check', action='store_true',
                    help='skip the checks of the gait config and the simulator configuration before the start '
                    '(gait_pattern, walk_probe --check); the nodes check them again at start-up')
    args, _ = ap.parse_known_args(argv)   # roslaunch adds __name:= and __log:=

    pkg = package_dir()
    robot = Robot(pkg, args.urdf, args.robot, args.servo_config)
    gait_config = args.config or os.path.join(pkg, 'config', 'nimbro_op_sim.yaml')
    try:
        robot.check_files()
        if not os.path.lexists(gait_config):
            raise ScenarioError('--config: no such file %s' % gait_config)
        cfg = read_yaml(gait_config, '--config %s' % gait_config)
        if cfg is not None and not isinstance(cfg, dict):
            raise ScenarioError('--config: %s is not a mapping of gait parameters' % gait_config)
        s = load_scenario(args.scenario, pkg, robot)
        if args.duration is not None:
            if not (args.duration > 0.0) or not math.isfinite(args.duration):
                raise ScenarioError('--duration: must be > 0, got %g' % args.duration)
            if args.duration < s['duration']:
                s['duration'] = args.duration
                s['commands'] = [c for c in s['commands'] if c['at'] < args.duration]
                s['pushes'] = [p for p in s['pushes'] if p['at'] < args.duration]
                if not s['commands']:
                    raise ScenarioError('--duration: %g s ends before the first command' % args.duration)
        if args.attach and args.in_process:
            raise ScenarioError('--attach and --in-process exclude each other')
        if args.feedback:
            if args.attach:
                raise ScenarioError('--feedback: not possible with --attach (the nodes are already running)')
            s['feedback'] = load_feedback_map(args.feedback, '--feedback')   # over the gait config's own, in both backends
        if args.reference:
            if args.attach:
                raise ScenarioError('--reference: not possible with --attach (the nodes are already running)')
            if not os.path.isfile(args.reference):
                raise ScenarioError('--reference: no such file %s' % args.reference)
            if not feedback_on({'feedback': merged_feedback(s, cfg or {})}):
                raise ScenarioError('--reference: the balance feedback is off (give --feedback FILE, or a gait '
                                    'config whose feedback map has enabled: true)')
            s['feedback_reference'] = os.path.abspath(args.reference)   # gait_node runs in ~/.ros
        err = ros_backend.check_cpu(args.cpu)
        if err:
            raise ScenarioError(err)
        if args.bag and args.in_process:
            raise ScenarioError('--bag records the ROS topics: not with --in-process')
        robot.info()   # the robot layer's reading of the robot (check_robot): refused now, not in a node
        if args.attach:
            for k, name in (('gait_params', 'gait_params'), ('servo', 'servo'), ('servo_scale', 'servo_scale'),
                            ('sim', 'sim'),
                            ('obstacles', 'world.obstacles')):
                if s[k]:
                    raise ScenarioError('%s: not possible with --attach (the nodes are already running)' % name)
        # Where the results go, before anything runs: a report that cannot be written is refused now.
        report_path = args.report or s['report']
        if report_path:
            check_output_file(report_path, '--report' if args.report else 'report:')
        if args.trajectory:
            check_output_file(args.trajectory, '--trajectory')
        if args.bag:
            check_output_file(args.bag, '--bag')
    except ScenarioError as e:
        print('%s: %s: %s' % (PROG, args.scenario, e), file=sys.stderr)
        return 2
    s['path'] = os.path.abspath(args.scenario)
    if not args.attach and not args.no_check:   # the config with the scenario's gait_params, as the gait would get it
        tmpc = tempfile.mkdtemp(prefix='omni_gait_check_')
        try:
            err = check_gait_config(write_merged_configs(tmpc, pkg, s, gait_config, robot)[1])
        except RuntimeError as e:
            err = None   # gait_pattern not built: gait_node will check it
            print('%s: %s; the gait config is checked by gait_node only' % (PROG, e), file=sys.stderr)
        finally:
            shutil.rmtree(tmpc, ignore_errors=True)
        if err:
            print('%s: %s: gait config %s%s: %s' % (PROG, args.scenario, gait_config,
                                                  ' with the scenario\'s gait_params' if s['gait_params'] else '',
                                                  err.split(': ', 1)[-1] if err.startswith('config file') else err),
                  file=sys.stderr)
            return 2
        # The simulator's own validation of what sim_node would be started with (one source of
        # the ranges): a servo or world value sim_node would refuse is refused here, before it starts.
        try:
            err = check_simulation(s, pkg, robot, gait_config)
        except RuntimeError as e:   # walk_probe not built
            err = None
            print('%s: %s; the simulator configuration is checked by sim_node only' % (PROG, e), file=sys.stderr)
        if err:
            # walk_probe --check also loads the feedback's recorded reference: say so, not "simulator".
            what = '--reference' if err.startswith('reference file ') else 'simulator configuration'
            print('%s: %s: %s: %s' % (PROG, args.scenario, what, err), file=sys.stderr)
            return 2
    fall = fall_criteria(pkg)
    timeout = args.timeout or 120.0 + 4.0 * s['duration']

    if args.in_process:
        try:
            rep, r = run_in_process(s, pkg, robot, gait_config, args.quiet, timeout, fall, args.keep_logs)
        except Exception as e:  # noqa: BLE001 - one line, exit status 1
            print('%s: run failed: %s' % (PROG, e), file=sys.stderr)
            return 1
        write_results(rep, r, gait_config, args.trajectory, report_path, args.quiet)
        return 0

    return ros_backend.run(args, s, pkg, robot, gait_config, fall, timeout, report_path)
