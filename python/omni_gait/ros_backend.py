"""The ROS backend of run_scenario: its own master and nodes (sim_node in lock-step, gait_node), the
runner that drives them tick by tick and records the run (Runner), --bag.

Determinism. sim_node waits each 10 ms control period for joint_targets stamped >= t, and
gait_node's targets reach it directly. The runner acts only at the ticks where something is due,
through sim_node's holds (~hold, ~hold_at_start): at a hold tick k sim_node, once it has gait_node's
targets of tick k, waits until the runner's next ~hold call, so everything the runner does for tick
k happens while the simulation stands at k: a command due at tick k + 1 is published and then
confirmed with a synchronous ~walk_in_place service call on a fresh connection (gait_node handles
cmd_vel and the service on one FIFO spinner thread, and the fresh connection's handshake needs
gait_node's poll thread to have read the earlier cmd_vel), pushes due at k are synchronous service
calls on sim_node, which applies them from the period it is held at. The run starts held (what is
due at tick 0 and 1 first) and ends held at the last tick. ~cmd_timeout is set to an hour so it
never fires. The same scenario therefore gives the same gait ticks and the same physics: the report
is identical from run to run except the wall-clock figures. (Before, every tick's targets went
through the runner, which relayed them to sim_node: the same reports, about 12 % slower.)

Recording (--nodes nodelets, the default): gait_node ticks inside sim_node's publish of /clock
(~tick_on_clock), and omni_gait/RecorderNodelet in the same process copies each tick's ground truth,
gait state, measured joints and targets out of the messages there and sends them to the runner as
one omni_gait/RunRecord per 50 ticks, per fall reason and per hold (on_record): every record of a
tick before sim_node's hold at it, no per-tick message over TCP. --nodes nodelets-threaded and
separate: the runner subscribes to the four topics and gets one message per topic and tick.

Open loop: the ground truth goes into the report only, never to the gait.
"""
import math
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import warnings

import yaml

from .report import Recorder, write_results
from .robot import as_robot
from .scenario import DT, PROG, tick_of, write_merged_configs


class NodeDied(Exception):
    """roslaunch exited: a required node (sim_node, gait_node) died; node_failure() says which."""


# The process of `--nodes nodelets` (nodelet_host): sim_node and gait_node run in it as nodelets.
MANAGER = 'omni_gait_manager'
ANSI = re.compile(r'\x1b\[[0-9;]*[A-Za-z]|\x1b\][^\x07]*\x07')


def node_failure(log):
    """One line from roslaunch's output `log` saying which node died and why: its FATAL line
    (ROS_FATAL, the nodes' one line on bad start-up input) when it printed one, else its exit code."""
    try:
        with open(log, errors='replace') as f:
            text = ANSI.sub('', f.read())
    except (IOError, OSError):
        text = ''
    died = re.findall(r'REQUIRED process \[([\w/]+?)-\d+\] has died', text)
    codes = re.findall(r'process has died \[pid \d+, exit code (-?\d+)', text)
    fatal = [m.strip() for m in re.findall(r'\[FATAL\] \[[^\]]*\]: (.*)', text)]
    node = died[0] if died else None
    host = None
    if node == MANAGER:   # --nodes nodelets: the nodelet whose FATAL line it is
        host = node
        node = next((n for n in ('sim_node', 'gait_node') for f in fatal if f.startswith(n + ':')), None)
    what = '%s died' % node if node else ('%s died' % host if host else 'roslaunch exited')
    how = ['nodelet of %s' % host] if host and node else []
    if codes:
        c = int(codes[0])
        how.append('killed by signal %d' % -c if c < 0 else 'exit status %d' % c)
    if how:
        what += ' (%s)' % ', '.join(how)
    if fatal:
        mine = [f for f in fatal if node and f.startswith(node + ':')]
        return '%s: %s' % (what, (mine or fatal)[0])
    return what + ' without a FATAL line (see the logs)'


def quiet_rospy_stderr():
    """The runner's stderr carries its own lines only (one line on a failed run): rospy's own
    messages (e.g. "Inbound TCP/IP connection failed" when a node dies during a handshake) go to
    the runner's log file in ROS_LOG_DIR (the run's log folder, kept on a failure), not to stderr."""
    import logging
    from rosgraph.roslogging import RosStreamHandler
    lg = logging.getLogger('rosout')
    for h in list(lg.handlers):
        if isinstance(h, RosStreamHandler):
            lg.removeHandler(h)


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    return port



def check_cpu(choice):
    """--cpu's value checked: 'auto', 'off', or a CPU number this process may run on, with `taskset`
    installed. Returns the error (one line) or None."""
    if choice in ('auto', 'off'):
        return None
    try:
        cpu = int(choice)
    except ValueError:
        return '--cpu: expected auto, off or a CPU number, got %r' % choice
    cpus = sorted(os.sched_getaffinity(0))
    if cpu not in cpus:
        return '--cpu: %d is not one of the CPUs this process may use (%s)' % (cpu, ','.join(str(c) for c in cpus))
    if shutil.which('taskset') is None:
        return '--cpu %d: taskset (util-linux) is not installed' % cpu
    return None


def claim_cpu(choice, rsp=False, nodes='nodelets', lock_dir=None):
    """The CPU that sim_node and gait_node share for the run (--cpu, checked by check_cpu()), as
    (cpu, lock): `lock` is an open file holding an exclusive flock on /tmp/omni_gait_cpu<N>.lock,
    which claims the CPU until it is closed (the run's end), so that concurrent runs pick different
    CPUs. (None, None): no pinning.

    Why (measured on this project's 2-core VM, docs/benchmarks.md): in lock-step with
    gait_node's own threads each control period is a chain of wake-ups (sim_node -> gait_node's
    network thread -> its control thread -> its publisher thread -> sim_node's network thread ->
    sim_node); a wake-up across the two vCPUs costs about 25 us there, on one CPU 2-5 us
    (bench_wakeup), and forward.yaml's periods took 0.14 ms less with both nodes on one CPU
    (14.6-15.3x real time against 11.2-12.5x; as nodelets in one process 17.9-18.4x against
    14.2-15.4x). With gait_node ticking in sim_node's thread (--nodes nodelets) there is no such
    chain, and pinning gains less: 29.7-30.1x against 28.6-29.3x unpinned.
    The physics, the ticks and the messages are the same, and so is the report.

    'off': none. 'auto': the first CPU of this process's affinity set that no other run claims, when
    the set has at least 2 CPUs (on one CPU there is nothing to gain) and `taskset` exists; none when
    every CPU is claimed, and none with `rsp` when `nodes` is 'separate' (--nodes: robot_state_publisher
    beside the two nodes as separate processes wakes with every joint_states message, on sim_node's
    CPU, and lock-step got slower pinned: demo_tour 8.9x against 10.7x; with the nodes as nodelets in
    one process pinning stays faster with it, 13.1-13.4x against 11.6-12.7x). A number: that CPU, claimed or not (asked for). `lock_dir`: where the lock
    files are (default: the temporary directory; a test uses its own)."""
    if choice == 'off':
        return None, None
    if choice != 'auto':
        return int(choice), None
    if rsp and nodes == 'separate':
        return None, None
    cpus = sorted(os.sched_getaffinity(0))
    if len(cpus) < 2 or shutil.which('taskset') is None:
        return None, None
    import fcntl
    for cpu in cpus:
        try:
            f = open(os.path.join(lock_dir or tempfile.gettempdir(), 'omni_gait_cpu%d.lock' % cpu), 'a')
        except OSError:   # another user's lock file: taken as claimed
            continue
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        return cpu, f
    return None, None


def write_launch(tmp, pkg, robot, scenario, gait_config, rsp, cpu=None, nodelets=False, tick_on_clock=False):
    robot = as_robot(robot, pkg)
    servo_path, gait_path, sim_config = write_merged_configs(tmp, pkg, scenario, gait_config, robot)

    # sim_node starts the robot in this config's halt pose on this robot (the robot layer), as
    # walk_probe starts it.
    sim = {'lockstep': True, 'real_time_factor': 0.0, 'lockstep_timeout': 30.0,
           'lockstep_start_timeout': 120.0, 'control_period': DT, 'hold_at_start': True,
           'servo_config': servo_path, 'sim_config': sim_config, 'gait_config': gait_path}
    if robot.description:
        sim['robot_config'] = robot.description
    if scenario['obstacles']:
        sim['obstacles'] = scenario['obstacles']
    sim_path = os.path.join(tmp, 'sim_params.yaml')
    with open(sim_path, 'w') as f:
        yaml.safe_dump(sim, f)

    # sim_node and gait_node on one CPU (claim_cpu()); the runner and the rest stay unpinned.
    # With gait_node ticking in sim_node's thread (tick_on_clock) the nodes' process also runs as
    # SCHED_BATCH (chrt -b): sim_node's thread then never waits for anything within a period, and
    # the process's other threads, which wake for its messages (roscpp's internal thread for every
    # /clock, its network thread for the recorder's batches), must not preempt it for that: a
    # batch thread's wake-up does not preempt; they run when it waits (holds) or its time slice
    # ends. Measured (forward.yaml, pinned): 29.3-29.6x real time, 0.010-0.011 ms of ROS work per
    # period, against 25.5-29.5x (0.021-0.072 ms: bimodal, by whether roscpp's /clock thread
    # preempts) without it.
    launch_prefix = []
    if cpu is not None:
        launch_prefix.append('taskset -c %d' % cpu)
    if tick_on_clock and shutil.which('chrt') is not None:
        launch_prefix.append('chrt -b 0')
    prefix = ' launch-prefix="%s"' % ' '.join(launch_prefix) if launch_prefix else ''
    rsp_xml = ('  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">\n'
               '    <param name="publish_frequency" value="100"/>\n  </node>\n') if rsp else ''
    desc = '<rosparam command="load" file="%s"/>' % robot.description if robot.description else ''
    if nodelets:
        # Both as nodelets in one process, nodelet_host, which loads them itself (no loader
        # processes: each would be one more /clock subscriber); their parameters under /sim_node/
        # and /gait_node/ as the executables read them.
        nodes = """  <rosparam ns="sim_node" command="load" file="%(sim)s"/>
  <group ns="gait_node">
    %(desc)s<rosparam command="load" file="%(gait)s"/>%(tick)s
  </group>
  <node pkg="omni_gait" type="nodelet_host" name="%(manager)s" required="true" output="log"%(prefix)s
        args="sim_node=omni_gait/SimNodelet gait_node=omni_gait/GaitNodelet%(recorder)s"/>
"""
    else:
        nodes = """  <node pkg="omni_gait" type="sim_node" name="sim_node" required="true" output="log"%(prefix)s>
    <rosparam command="load" file="%(sim)s"/>
  </node>
  <node pkg="omni_gait" type="gait_node" name="gait_node" required="true" output="log"%(prefix)s>
    %(desc)s<rosparam command="load" file="%(gait)s"/>
  </node>
"""
    nodes = nodes % {'sim': sim_path, 'gait': gait_path, 'desc': desc + '\n    ' if desc else '',
                     'prefix': prefix, 'manager': MANAGER,
                     # gait_node ticks inside sim_node's publish of /clock (GaitNode::clockTick)
                     'tick': '\n    <param name="tick_on_clock" value="1"/>' if tick_on_clock else '',
                     'recorder': ' recorder=omni_gait/RecorderNodelet' if tick_on_clock else ''}
    xml = """<launch>
  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="%(urdf)s"/>
%(nodes)s%(rsp)s</launch>
""" % {'urdf': robot.urdf, 'nodes': nodes, 'rsp': rsp_xml}
    path = os.path.join(tmp, 'scenario.launch')
    with open(path, 'w') as f:
        f.write(xml)
    return path


# ------------------------------------------------------------------------------------------------
# The run

# What --bag records: the gait node's joint targets, the measured joints, the IMU, the ground truth
# and fall flags, the gait node's state and odometry, the commands, tf and the simulated clock.
BAG_TOPICS = ('/joint_targets', '/joint_states', '/imu', '/sim_node/ground_truth',
              '/sim_node/fallen', '/sim_node/fall_reason', '/gait_node/state', '/gait_node/odom', '/cmd_vel',
              '/tf', '/tf_static', '/clock')


def start_bag(path, tmp, alive):
    """Starts `rosbag record` of BAG_TOPICS into `path` and waits (at most 30 s) until every
    publisher of those topics has a connection to it, so that the run's first tick is in the bag
    (the lock-step simulation has not started yet)."""
    import xmlrpc.client
    import rosgraph
    before = set()
    master = rosgraph.Master('/scenario_runner')
    for _, nodes in master.getSystemState()[1]:
        before.update(nodes)
    log = os.path.join(tmp, 'rosbag.log')
    with open(log, 'w') as out:   # the recorder keeps its own descriptor
        p = subprocess.Popen(['rosbag', 'record', '--quiet', '-O', os.path.abspath(path)] + list(BAG_TOPICS),
                             stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    end = time.time() + 30.0
    missing = ['its subscriptions']
    while missing:
        if p.poll() is not None:
            raise RuntimeError('rosbag record exited at start-up (log: %s)' % log)
        if time.time() > end or not alive():
            p.kill()
            raise RuntimeError('rosbag record did not connect to %s within 30 s' % ', '.join(missing))
        time.sleep(0.05)
        pubs, subs, _ = master.getSystemState()
        # The recorder: the new node subscribed to the ground truth (rosbag names it /record_<pid>).
        recorder = [n for t, nodes in subs if t == '/sim_node/ground_truth' for n in nodes if n not in before]
        if not recorder:
            continue
        # Connected, not only registered: every publisher of a recorded topic lists the recorder
        # among its connections (its bus info), so the first tick's messages reach the bag.
        missing = []
        for topic, nodes in pubs:
            if topic not in BAG_TOPICS:
                continue
            for node in nodes:
                if node == recorder[0]:
                    continue
                try:
                    info = xmlrpc.client.ServerProxy(master.lookupNode(node)).getBusInfo('/scenario_runner')[2]
                except Exception:  # noqa: BLE001 - not up yet
                    info = []
                if not any(c[1] == recorder[0] and c[4] == topic for c in info):
                    missing.append('%s (%s)' % (topic, node))
    return p


def stop_bag(p, path, run_failed=False):
    """Stops the recorder like Ctrl-C once the last tick's messages have reached it (the simulation
    publishes nothing after the last tick; 1 s wall is far beyond the recorder's lag), then waits
    until it has closed the bag (`path` instead of `path`.active). After a failed run: at once, and
    no error of its own."""
    if not run_failed:
        time.sleep(1.0)
    try:
        os.killpg(p.pid, signal.SIGINT)
        p.wait(30.0)
    except (OSError, subprocess.TimeoutExpired):
        pass
    end = time.time() + 30.0   # the recorder (a child of the rosbag script) renames the bag last
    while os.path.exists(path + '.active') and time.time() < end:
        time.sleep(0.05)
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except OSError:
        pass
    if not run_failed and not os.path.exists(path):
        raise RuntimeError('rosbag record did not close the bag %s' % path)


def raw_class(cls):
    """A message class that keeps a message of type `cls` serialized (rospy.AnyMsg: the bytes in
    `_buff`, no (de)serialization) but names cls's type and md5sum, so that a roscpp node accepts it
    when it is published; decoded later with cls().deserialize(bytes)."""
    import rospy
    return type('Raw' + cls.__name__, (rospy.AnyMsg,),
                {'__slots__': [], '_type': cls._type, '_md5sum': cls._md5sum, '_full_text': cls._full_text})


def raw_tick(buff):
    """The control tick of a serialized message that starts with a std_msgs/Header (seq, then the
    stamp's secs and nsecs): round(stamp / DT), the stamp as genpy's to_sec() computes it."""
    secs, nsecs = struct.unpack_from('<II', buff, 4)
    return int(round((float(secs) + float(nsecs) / 1e9) / DT))


def stamp_tick(stamp):
    """The control tick of a deserialized stamp (rospy.Time): round(stamp / DT)."""
    return int(round(stamp.to_sec() / DT))


def quat_yaw_tilt(q):
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    r22 = 1.0 - 2.0 * (q.x * q.x + q.y * q.y)
    return yaw, math.acos(max(-1.0, min(1.0, r22)))



class Runner(Recorder):
    """The lock-step run through ROS: publishes the commands at sim_node's holds, records gait_node's targets, calls the
    pushes, and records the ground truth, gait states and joints of every tick (the Recorder)."""

    # ---- ROS setup
    def wait_service(self, srv, end, alive):
        """Until the master knows service `srv` (NodeDied as soon as `alive()` is false)."""
        import rosgraph
        master = rosgraph.Master('/scenario_runner')
        while True:
            if not alive():
                raise NodeDied()
            try:
                master.lookupService(srv)
                return
            except Exception:  # noqa: BLE001 - not registered yet, or the master is going down
                pass
            if time.time() > end:
                raise RuntimeError('service %s did not come up within the start-up time' % srv)
            time.sleep(0.05)

    def connect(self, timeout, alive=lambda: True, batch=False):
        """Connects to the nodes. `batch` (--nodes nodelets): the per-tick records come in batches
        from omni_gait/RecorderNodelet in the nodes' process (on_record) instead of one TCP message
        per topic and tick."""
        import rospy
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import JointState
        from std_msgs.msg import Bool
        self.rospy, self.Twist, self.JointState = rospy, Twist, JointState
        # No simulated time for the runner: it goes by the messages' stamps and wall time, and under
        # use_sim_time rospy would subscribe to /clock, one more TCP message per control period for
        # the nodes to send. rospy has no option for it; its simtime module asks _is_use_simtime()
        # (Debian's rospy 1.15), which is answered no for this process.
        import rospy.impl.simtime as simtime
        if hasattr(simtime, '_is_use_simtime'):
            simtime._is_use_simtime = lambda: False
        rospy.init_node('scenario_runner', anonymous=True, disable_signals=True)
        quiet_rospy_stderr()
        with warnings.catch_warnings():
            warnings.simplefilter('ignore')
            # queue_size None: synchronous publishing, the data is in the socket when publish()
            # returns (the command barrier below relies on it).
            self.cmd_pub = rospy.Publisher('/cmd_vel', Twist, queue_size=None, tcp_nodelay=True)
        self.fallen_sub = rospy.Subscriber('/sim_node/fallen', Bool, self.on_fallen, queue_size=None)
        from omni_gait.msg import GaitState
        # The joint states, gait states and targets stay serialized while the run goes (decoded by
        # decode() after it): the runner's threads spend no time on decoding while the nodes run.
        self.GaitState, self.RawJointState = GaitState, raw_class(JointState)
        self.decoded = False
        self.holds = []   # start()
        if batch:
            from omni_gait.msg import RunRecord
            self.rec_sub = rospy.Subscriber('/recorder/record', RunRecord, self.on_record, queue_size=None,
                                            tcp_nodelay=True)
            subs = (self.rec_sub,)
        else:
            from std_msgs.msg import String
            self.reason_sub = rospy.Subscriber('/sim_node/fall_reason', String, self.on_fall_reason, queue_size=None)
            self.gt_sub = rospy.Subscriber('/sim_node/ground_truth', Odometry, self.on_gt, queue_size=None,
                                           tcp_nodelay=True)
            self.js_sub = rospy.Subscriber('/joint_states', self.RawJointState, self.on_joint_states, queue_size=None)
            self.state_sub = rospy.Subscriber('/gait_node/state', raw_class(GaitState), self.on_state,
                                              queue_size=None, tcp_nodelay=True)
            self.tgt_sub = rospy.Subscriber('/joint_targets', self.RawJointState, self.on_targets, queue_size=None,
                                            tcp_nodelay=True)
            subs = (self.gt_sub, self.state_sub, self.tgt_sub)
        end = time.time() + timeout
        for srv in ('/sim_node/push', '/sim_node/hold', '/gait_node/walk_in_place'):
            self.wait_service(srv, end, alive)
        from omni_gait.srv import Hold, Push
        from std_srvs.srv import SetBool
        self.push_srv = rospy.ServiceProxy('/sim_node/push', Push)
        self.hold_srv = rospy.ServiceProxy('/sim_node/hold', Hold, persistent=True)
        self.SetBool = SetBool
        while time.time() < end:
            if not alive():
                raise NodeDied()
            if (self.cmd_pub.get_num_connections() >= 1 and all(x.get_num_connections() >= 1 for x in subs) and
                    self.gait_connected()):
                break
            time.sleep(0.01)
        else:
            raise RuntimeError('the nodes did not connect within %.0f s' % timeout)

    def gait_connected(self):
        """Whether gait_node is ready for the first period, from one query of the master: the
        process that serves /gait_node/walk_in_place (the executable gait_node, or the nodelet
        manager that runs it: the master knows processes, not nodelets; gait_node advertises the
        service after its subscriptions) subscribes to /clock, and, if it subscribes to /imu (the
        balance feedback on), sim_node's process has a connection on /imu to it (its node API's
        getBusInfo). Before that connection is made, sim_node's first samples would be lost to the
        feedback, which a run in-process sees from the first tick (with a recorded reference the
        corrections act from the start, so the two backends would differ)."""
        import rosgraph
        import xmlrpc.client
        master = rosgraph.Master('/scenario_runner')
        _, subs, srvs = master.getSystemState()
        gait = {n for name, nodes in srvs if name == '/gait_node/walk_in_place' for n in nodes}
        by_gait = {topic: gait.intersection(nodes) for topic, nodes in subs}
        if not by_gait.get('/clock'):
            return False
        want = by_gait.get('/imu')
        if not want:
            return True
        sims = {n for name, nodes in srvs if name == '/sim_node/push' for n in nodes}
        have = set()
        for sim in sims:
            try:
                _, _, links = xmlrpc.client.ServerProxy(master.lookupNode(sim)).getBusInfo('/scenario_runner')
            except Exception:  # noqa: BLE001 - not up yet, or going down: not connected
                continue
            have |= {c[1] for c in links if len(c) > 5 and c[2] == 'o' and c[4] == '/imu' and c[5]}
        return want <= have

    def start(self):
        """Applies what is due before the first gait tick, then lets the simulator run (sim_node
        starts held, ~hold_at_start) to the first tick where something is due."""
        # The ticks to hold at: where a push is due (k > 0), before a command is due (k + 1 > 1),
        # and the last one.
        holds = {k for k in self.push_at if k > 0} | {k - 1 for k in self.cmd_at if k > 1} | {self.K}
        self.holds = sorted(k for k in holds if 0 < k <= self.K)
        for k in sorted(self.cmd_at):
            if k <= 1:
                self.send_command(self.cmd_at[k])
        for i in self.push_at.get(0, []):
            self.do_push(i, 0)
        self.wall0 = time.time()
        self.hold_next(0)

    def hold_next(self, k):
        """Releases sim_node's hold (at tick k, or the start) and sets the next one."""
        nxt = next((h for h in self.holds if h > k), 0)
        r = self.hold_srv(nxt)
        if not r.success:
            raise RuntimeError('sim_node ~hold %d refused: %s' % (nxt, r.message))

    def send_command(self, i):
        c = self.s['commands'][i]
        m = self.Twist()
        m.linear.x, m.linear.y, m.angular.z = c['vx'], c['vy'], c['wz']
        self.cmd_pub.publish(m)
        # Barrier: a fresh connection (non-persistent proxy) to the service of gait_node's spinner.
        walk = self.rospy.ServiceProxy('/gait_node/walk_in_place', self.SetBool, persistent=False)
        walk(c['walk_in_place'])
        self.current_cmd = i
        self.command_log.append(i)
        if not self.quiet:
            what = 'walk in place' if c['walk_in_place'] else 'vx %.3f m/s  vy %.3f m/s  wz %.3f rad/s' % (
                c['vx'], c['vy'], c['wz'])
            print('%s: t %6.2f s  segment %d: %s' % (PROG, max(1, tick_of(c['at'])) * DT, i, what), flush=True)

    def do_push(self, i, k):
        p = self.s['pushes'][i]
        from geometry_msgs.msg import Vector3
        r = self.push_srv(p['link'], Vector3(*p['impulse']), p['duration'])
        self.push_results.append({'at': p['at'], 'link': p['link'], 'impulse': p['impulse'],
                                  'duration': p['duration'], 'applied_at': round(k * DT, 6),
                                  'success': bool(r.success), 'message': r.message})
        if not r.success:
            self.fail('push %d refused: %s' % (i, r.message))
        elif not self.quiet:
            print('%s: t %6.2f s  push %d: %s, impulse [%g, %g, %g] N s' % (
                PROG, k * DT, i, p['link'], p['impulse'][0], p['impulse'][1], p['impulse'][2]), flush=True)

    def fail(self, msg):
        if self.error is None:
            self.error = msg
        self.done.set()

    # ---- callbacks
    def on_gt(self, m):
        p = m.pose.pose.position
        self._ground_truth(m.header.stamp, p.x, p.y, p.z, m.pose.pose.orientation)

    def _ground_truth(self, stamp, x, y, z, q):
        k = stamp_tick(stamp)
        yaw, tilt = quat_yaw_tilt(q)
        with self.lock:
            self.gt[k] = (x, y, z, yaw, tilt)
            if k >= 1 and self.fall_k is None and 1 in self.gt:
                if tilt > self.fall_tilt or z < self.fall_height_ratio * self.gt[1][2]:
                    self.fall_k = k
                    self.fall_reason = 'tilt' if tilt > self.fall_tilt else 'height'

    def on_record(self, m):
        """A batch of omni_gait/RunRecord (connect(batch=True)): each series as its per-tick callback
        above would have taken it (on_gt, on_fall_reason, on_state, on_joint_states, on_targets, in
        the order the nodes published them), then sim_node's hold, if the batch ends at one."""
        from geometry_msgs.msg import Quaternion
        pose = m.gt_pose
        for i, stamp in enumerate(m.gt_stamp):
            x, y, z, qx, qy, qz, qw = pose[7 * i:7 * i + 7]
            self._ground_truth(stamp, x, y, z, Quaternion(qx, qy, qz, qw))
        for reason in m.fall_reason:
            self._fall_reason(reason)
        with self.lock:
            if not self.decoded:
                for stamp, tau, motion in zip(m.state_stamp, m.state_tau, m.state_motion):
                    self.states[stamp_tick(stamp)] = (tau, motion)
                n = len(m.measured_names)
                for i, stamp in enumerate(m.measured_stamp):
                    self.measured[stamp_tick(stamp)] = self._legs(
                        m.measured_names, m.measured_position[n * i:n * i + n])
        n = len(m.target_names)
        k = None
        for i, stamp in enumerate(m.target_stamp):
            if self.done.is_set():
                return
            k = stamp_tick(stamp)
            if not self._relayed(k):
                return
            self.targets[k] = self._legs(m.target_names, m.target_position[n * i:n * i + n])
        try:
            if m.holding and not self.done.is_set():
                self.held(m.holding)
            if k is not None:
                self.progress(k)
        except Exception as e:  # a service died: the run is over
            self.fail('tick %d: %s' % (m.holding or k or 0, e))

    def _relayed(self, k):
        """Whether gait_node's targets of tick k belong to the run (before its end and its fall):
        then k is recorded as relayed; at the first that does not, the run is done."""
        with self.lock:
            fall_k = self.fall_k
        if k >= self.K or (fall_k is not None and k >= fall_k):
            self.done.set()
            return False
        self.relayed.append(k)
        return True

    def held(self, k):
        """sim_node stands at tick k (one of self.holds) until hold_next: what is due there."""
        for i in self.push_at.get(k, []):
            self.do_push(i, k)
        if k + 1 in self.cmd_at:
            self.send_command(self.cmd_at[k + 1])
        self.hold_next(k)

    def on_state(self, m):   # serialized: decode()
        b = bytes(m._buff)
        with self.lock:
            if not self.decoded:
                self.states[raw_tick(b)] = b

    def _legs(self, names, positions):
        return {n: q for n, q in zip(names, positions) if n in self.leg_joints}

    def on_joint_states(self, m):   # serialized: decode()
        b = bytes(m._buff)
        with self.lock:
            if not self.decoded:
                self.measured[raw_tick(b)] = b

    def decode(self):
        """After the run: the gait states (tau, motion state), the targets and the measured leg
        joints of every tick from the bytes the callbacks kept. What arrives after it (sim_node
        still publishing while the run is torn down) is not recorded."""
        with self.lock:
            self.decoded = True
            for d in (self.targets, self.measured):
                for k, b in d.items():
                    if isinstance(b, bytes):
                        m = self.JointState().deserialize(b)
                        d[k] = self._legs(m.name, m.position)
            for k, b in self.states.items():
                if isinstance(b, bytes):
                    m = self.GaitState().deserialize(b)
                    self.states[k] = (m.tau, m.motion_state)

    def on_fallen(self, m):
        with self.lock:
            self.fallen_msgs.append(bool(m.data))

    def on_fall_reason(self, m):
        self._fall_reason(m.data)

    def _fall_reason(self, reason):
        # A physics blow-up is a fall that the ground truth does not show (the simulator stands
        # the robot up again): it falls at the last tick seen.
        with self.lock:
            if reason == 'physics blow-up' and self.fall_k is None and self.gt:
                self.fall_k = max(self.gt)
                self.fall_reason = m.data

    def on_targets(self, m):   # serialized: decoded by decode()
        if self.done.is_set():
            return
        k = raw_tick(m._buff)
        try:
            if not self._relayed(k):
                return
            self.targets[k] = bytes(m._buff)
            if k in self.holds:   # sim_node stands at tick k until hold_next
                self.held(k)
            self.progress(k)
        except Exception as e:  # a service died: the run is over
            self.fail('tick %d: %s' % (k, e))

    def progress(self, k):
        if self.quiet:
            return
        now = time.time()
        if now - self.last_print < 0.5 and k + 1 < self.K:
            return
        self.last_print = now
        with self.lock:
            g = self.gt.get(k)
        if g is None:
            return
        c = self.s['commands'][self.current_cmd] if self.current_cmd is not None else None
        what = ('in place' if c['walk_in_place'] else 'cmd %.2f %.2f %.2f' % (c['vx'], c['vy'], c['wz'])) \
            if c else 'standing'
        wall = now - self.wall0
        print('%s: t %6.2f / %.2f s  x %6.3f  y %6.3f  yaw %7.1f deg  tilt %4.1f deg  %s  (%.1fx real time)' % (
            PROG, k * DT, self.s['duration'], g[0], g[1], math.degrees(g[3]), math.degrees(g[4]), what,
            k * DT / wall if wall > 0 else 0.0), flush=True)

    # ---- after the run
    def _have(self, k):
        return k in self.gt and k in self.states and k in self.measured

    def wait_data(self, timeout):
        """Waits until every tick's ground truth, gait state and joint states up to the end (or the
        fall) have arrived. They arrive in order per topic, so once the ground truth up to a tick is
        complete, whether the robot fell by then is final. Returns the last tick of the report."""
        end = time.time() + timeout
        while True:
            with self.lock:
                last = min(self.K, self.fall_k) if self.fall_k is not None else self.K
                missing = [k for k in range(1, last + 1) if not self._have(k)]
                if not missing and (self.fall_k is None or any(self.fallen_msgs)):
                    return last
            if time.time() > end:
                break
            time.sleep(0.01)
        if missing:
            raise RuntimeError('ground truth, gait state or joint states missing for %d ticks (first %.2f s)' % (
                len(missing), missing[0] * DT))
        return last   # fell, but sim_node's ~fallen did not say so: the report's criterion stands



def run(args, s, pkg, robot, gait_config, fall, timeout, report_path):
    """The run of scenario s through ROS (run_scenario's main without --in-process): the exit status."""
    tmp = tempfile.mkdtemp(prefix='omni_gait_scenario_')
    launch = None
    r = None
    bag = None
    cpu_lock = None
    ok = False
    log = os.path.join(tmp, 'roslaunch.log')
    # --nodes nodelets: gait_node ticks in sim_node's thread (~tick_on_clock) and the records come
    # from omni_gait/RecorderNodelet beside them (not with --attach: nodes started elsewhere; not
    # with --bag: rosbag record, another process fed over TCP, does not keep up with that pace on a
    # loaded machine and loses messages: up to 95 of 600 joint_states in scenario_determinism beside
    # another test; with gait_node's own threads, about 18x, it keeps up).
    recorder = args.nodes == 'nodelets' and not args.attach and not args.bag
    try:
        if not args.attach:
            port = free_port()
            env = dict(os.environ)
            env['ROS_MASTER_URI'] = 'http://localhost:%d' % port
            env['ROS_LOG_DIR'] = os.path.join(tmp, 'log')
            env.setdefault('ROS_HOSTNAME', 'localhost')
            env.pop('ROS_NAMESPACE', None)
            os.environ.update({k: env[k] for k in ('ROS_MASTER_URI', 'ROS_LOG_DIR', 'ROS_HOSTNAME')})
            cpu, cpu_lock = claim_cpu(args.cpu, rsp=args.rsp, nodes=args.nodes)
            lf = write_launch(tmp, pkg, robot, s, gait_config, args.rsp, cpu, nodelets=args.nodes != 'separate',
                              tick_on_clock=recorder)
            with open(log, 'w') as out:
                launch = subprocess.Popen(['roslaunch', '-p', str(port), '--screen', lf],
                                          stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)
            if not args.quiet:
                print('%s: %s: master on port %d, logs in %s%s' % (
                    PROG, os.path.basename(args.scenario), port, tmp,
                    ', sim_node and gait_node on CPU %d' % cpu if cpu is not None else ''), flush=True)
            import rosgraph
            end = time.time() + 30.0
            while not rosgraph.Master('/scenario_runner').is_online():
                if launch.poll() is not None:
                    raise NodeDied()
                if time.time() > end:
                    raise RuntimeError('roslaunch did not start a master within 30 s')
                time.sleep(0.05)
        t0 = time.time()
        r = Runner(s, fall[0], fall[1], args.quiet, robot.leg_joints())
        alive = (lambda: launch.poll() is None) if launch is not None else (lambda: True)
        r.connect(timeout=60.0, alive=alive, batch=recorder)
        if args.bag:
            bag = start_bag(args.bag, tmp, alive)
        r.start()
        deadline = time.time() + timeout
        while not r.done.wait(0.1):
            if not alive():
                raise NodeDied()
            if time.time() > deadline:
                raise RuntimeError('time-out after %.0f s wall at t = %.2f s' % (
                    timeout, (r.relayed[-1] * DT) if r.relayed else 0.0))
        if r.error:
            if launch is not None:   # a service call failed: because a node died?
                try:
                    launch.wait(3.0)
                except subprocess.TimeoutExpired:
                    pass
                if not alive():
                    raise NodeDied()
            raise RuntimeError(r.error)
        wall = time.time() - r.wall0
        last = r.wait_data(10.0)
        r.decode()
        if bag is not None:
            stop_bag(bag, args.bag)
            bag = None
        rep = r.report(last, wall)
        rep['startup_time'] = round(r.wall0 - t0, 3)
        rep['backend'] = 'ros'
        write_results(rep, r, gait_config, args.trajectory, report_path, args.quiet)
        ok = True
        return 0
    except NodeDied:   # the node's own FATAL line, not a time-out
        t = (' at t = %.2f s' % (r.relayed[-1] * DT)) if r is not None and r.relayed else ' at start-up'
        print('%s: run failed%s: %s (logs kept in %s)' % (PROG, t, node_failure(log), tmp), file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001 - one line and exit status 1
        print('%s: run failed: %s (logs kept in %s)' % (PROG, str(e).replace('\n', ' '), tmp), file=sys.stderr)
        return 1
    finally:
        if bag is not None:   # a failed run: the recorder is stopped and its bag closed all the same
            stop_bag(bag, args.bag, run_failed=True)
        try:
            import rospy
            if rospy.core.is_initialized():
                rospy.signal_shutdown('scenario done')
        except Exception:  # noqa: BLE001
            pass
        if launch is not None and launch.poll() is None:
            # Like Ctrl-C in a terminal: SIGINT to roslaunch and every node at once (they are in the
            # session started for roslaunch), then SIGKILL whatever is left after 15 s.
            try:
                os.killpg(launch.pid, signal.SIGINT)
                launch.wait(15.0)
            except subprocess.TimeoutExpired:
                pass
            except OSError:
                pass
            try:
                os.killpg(launch.pid, signal.SIGKILL)
            except OSError:
                pass
            launch.wait()
        if cpu_lock is not None:
            cpu_lock.close()   # the CPU is free for another run
        if ok and not args.keep_logs:
            shutil.rmtree(tmp, ignore_errors=True)
