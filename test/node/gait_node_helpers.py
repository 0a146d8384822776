"""Shared helpers of the gait node's rostests: a monitor of the node's outputs, condition waits,
the start of a node under use_sim_time, and the halt pose computed from the gait parameters
(docs/equations.md, "Leg Interface")."""
import collections
import math
import threading
import time

import rospy
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState
from std_srvs.srv import SetBool

from omni_gait.msg import GaitState

LEG = ['hip_yaw', 'hip_roll', 'hip_pitch', 'knee', 'ankle_pitch', 'ankle_roll']
ARM = ['shoulder_pitch', 'shoulder_roll', 'elbow']
NAMES = (['right_' + j for j in LEG] + ['left_' + j for j in LEG] +
         ['right_' + j for j in ARM] + ['left_' + j for j in ARM])


def halt_pose(C1=0.02, C2=0.1, C3=0.02, C4=0.03, C5=0.0):
    """Leg joint targets of the halt pose for thigh = shank, as a dict name -> rad."""
    lam = math.acos(1.0 - C1)
    out = {}
    for side, sigma in (('right_', -1.0), ('left_', 1.0)):
        roll, pitch = sigma * C2, C3
        out[side + 'hip_yaw'] = 0.0
        out[side + 'hip_roll'] = roll
        out[side + 'hip_pitch'] = pitch - lam
        out[side + 'knee'] = 2.0 * lam
        out[side + 'ankle_pitch'] = C5 - pitch - lam
        out[side + 'ankle_roll'] = sigma * C4 - roll
    return out


def wait_for(predicate, timeout, step=0.005):
    """Polls `predicate` until it is true or `timeout` [s] of wall time passed; its last value."""
    end = time.time() + timeout
    while True:
        v = predicate()
        if v or time.time() > end or rospy.is_shutdown():
            return v
        time.sleep(step)


def walk_in_place_service(node):
    """The node's ~walk_in_place service (std_srvs/SetBool), once it is offered."""
    rospy.wait_for_service(node + '/walk_in_place', 10.0)
    return rospy.ServiceProxy(node + '/walk_in_place', SetBool)


def start_wall_time(node):
    """For a gait node on wall time: a Monitor, once the node publishes, and its ~walk_in_place
    service. Returns (monitor, walk_in_place)."""
    mon = Monitor(node)
    assert mon.wait_connected(20.0), 'gait_node published nothing'
    return mon, walk_in_place_service(node)


def start_sim_time(node, t):
    """For a gait node under use_sim_time driven by the test: a /clock publisher and a Monitor,
    once the node listens to /clock, published the joint_targets of the first clock time `t` and
    subscribed to cmd_vel. Returns (clock_pub, monitor)."""
    clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
    mon = Monitor(node)
    # Before the first /clock the node waits; after it, it ticks once per clock step.
    assert wait_for(lambda: clock_pub.get_num_connections() >= 2, 20.0), 'node not on /clock'
    clock_pub.publish(Clock(clock=t))
    assert wait_for(lambda: mon.last_joints() is not None, 20.0), 'no joint_targets'
    assert wait_for(lambda: mon.cmd_pub.get_num_connections() > 0, 10.0)
    return clock_pub, mon


class Monitor(object):
    """Records joint_targets, ~state, ~odom and the node's /rosout lines."""

    def __init__(self, node='/gait_node', history=2000):
        self.node = node
        self.lock = threading.Lock()
        self.joints = collections.deque(maxlen=history)   # (receive wall time, JointState)
        self.states = collections.deque(maxlen=history)
        self.odom = None
        self.logs = []                                     # (wall time, Log)
        self.subs = [
            rospy.Subscriber('/joint_targets', JointState, self._on_joints, tcp_nodelay=True),
            rospy.Subscriber(node + '/state', GaitState, self._on_state, tcp_nodelay=True),
            rospy.Subscriber(node + '/odom', Odometry, self._on_odom),
            rospy.Subscriber('/rosout', Log, self._on_log),
        ]
        self.cmd_pub = rospy.Publisher('/cmd_vel', Twist, queue_size=10)

    def _on_joints(self, m):
        with self.lock:
            self.joints.append((time.time(), m))

    def _on_state(self, m):
        with self.lock:
            self.states.append((time.time(), m))

    def _on_odom(self, m):
        self.odom = m

    def _on_log(self, m):
        if m.name == self.node:
            with self.lock:
                self.logs.append((time.time(), m))

    def last_joints(self):
        with self.lock:
            return self.joints[-1][1] if self.joints else None

    def last_state(self):
        with self.lock:
            return self.states[-1][1] if self.states else None

    def joint_map(self):
        m = self.last_joints()
        return dict(zip(m.name, m.position)) if m else None

    def joints_since(self, t):
        with self.lock:
            return [m for (r, m) in self.joints if r >= t]

    def states_since(self, t):
        with self.lock:
            return [m for (r, m) in self.states if r >= t]

    def logs_since(self, t, level=None, text=''):
        with self.lock:
            return [m for (r, m) in self.logs
                    if r >= t and (level is None or m.level == level) and text in m.msg]

    def wait_connected(self, timeout=10.0):
        ok = wait_for(lambda: self.last_joints() is not None and self.last_state() is not None and
                      self.cmd_pub.get_num_connections() > 0, timeout)
        return bool(ok)

    def publish(self, vx=0.0, vy=0.0, wz=0.0, **extra):
        t = Twist()
        t.linear.x, t.linear.y, t.angular.z = vx, vy, wz
        for k, v in extra.items():
            a, b = k.split('_')
            setattr(getattr(t, a), b, v)
        self.cmd_pub.publish(t)


class Repeater(object):
    """Publishes one cmd_vel at 20 Hz in the background until stopped."""

    def __init__(self, monitor, **cmd):
        self.monitor, self.cmd = monitor, cmd
        self.running = True
        self.last_sent = None
        self.thread = threading.Thread(target=self._run)
        self.thread.daemon = True
        self.thread.start()

    def _run(self):
        while self.running and not rospy.is_shutdown():
            self.monitor.publish(**self.cmd)
            self.last_sent = time.time()
            time.sleep(0.05)

    def stop(self):
        self.running = False
        self.thread.join()
        return self.last_sent
