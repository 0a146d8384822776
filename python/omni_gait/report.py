"""The report of a run, either backend: the ground truth, gait states, targets and measured joints
per tick (Recorder), and what the report makes of them (segments, steady velocities, tracking), the
trajectory CSV, the summary table and the report file."""
import json
import math
import os
import threading

from .scenario import DT, PROG, SETTLE, tick_of


class Recorder(object):
    """What a run records per control tick and the report computed from it (no ROS: the ROS
    backend's Runner records it from the nodes' topics, the in-process backend from walk_probe's
    trace)."""

    def __init__(self, scenario, fall_tilt, fall_height_ratio, quiet, leg_joints=()):
        self.s = scenario
        self.quiet = quiet
        self.leg_joints = frozenset(leg_joints)   # URDF names of the 12 leg joints (Robot.leg_joints())
        self.fall_tilt = fall_tilt
        self.fall_height_ratio = fall_height_ratio
        self.K = tick_of(scenario['duration'])
        self.lock = threading.Lock()
        self.gt = {}                 # tick -> (x, y, z, yaw, tilt)
        self.states = {}             # tick -> (tau, motion_state) of gait_node/state
        self.targets = {}            # tick -> {leg joint: target} sent by gait_node
        self.measured = {}           # tick -> {leg joint: position} of sim_node's joint_states
        self.fall_k = None
        self.fall_reason = None      # 'tilt', 'height' or 'physics blow-up'
        self.fallen_msgs = []
        self.done = threading.Event()
        self.error = None
        self.relayed = []            # ticks whose gait targets the run saw (the report's ticks_relayed), in order
        self.push_results = []
        self.command_log = []
        # Commands: effective from gait tick max(1, tick_of(at)); they are sent while the runner
        # holds the targets of the tick before.
        self.cmd_at = {}
        for i, c in enumerate(scenario['commands']):
            self.cmd_at[max(1, tick_of(c['at']))] = i
        self.push_at = {}
        for i, p in enumerate(scenario['pushes']):
            self.push_at.setdefault(tick_of(p['at']), []).append(i)
        self.current_cmd = None
        self.wall0 = None
        self.last_print = 0.0

    def tracking(self, last):
        """Leg servo tracking error: measured position at tick k against the target gait_node sent at
        tick k - 1 (in force over the period before k, less the servo latency), all leg joints."""
        sq, n, worst, worst_joint = 0.0, 0, 0.0, None
        for k in range(2, last + 1):
            t, q = self.targets.get(k - 1), self.measured.get(k)
            if t is None or q is None:
                continue
            for name, target in t.items():
                if name in q:
                    e = q[name] - target
                    sq += e * e
                    n += 1
                    if abs(e) > worst:
                        worst, worst_joint = abs(e), name
        if n == 0:
            return None
        return {'rms': round(math.sqrt(sq / n), 6), 'max': round(worst, 6), 'max_joint': worst_joint,
                'samples': n}

    def unwrapped_yaw(self, last):
        gt = self.gt
        yaw_u = {}
        prev = None
        for k in range(1, last + 1):
            y = gt[k][3]
            if prev is None:
                yaw_u[k] = y
            else:
                d = y - gt[prev][3]
                d = (d + math.pi) % (2.0 * math.pi) - math.pi
                yaw_u[k] = yaw_u[prev] + d
            prev = k
        return yaw_u

    def write_trajectory(self, path, last):
        yaw_u = self.unwrapped_yaw(last)
        with open(path, 'w') as f:
            f.write('t,x,y,z,yaw,tilt\n')
            for k in range(1, last + 1):
                x, y, z, _, tilt = self.gt[k]
                f.write('%.2f,%.6f,%.6f,%.6f,%.6f,%.6f\n' % (k * DT, x, y, z, yaw_u[k], tilt))

    def report(self, last, wall_time):
        gt = self.gt
        ks = list(range(1, last + 1))
        yaw_u = self.unwrapped_yaw(last)
        max_tilt = max(gt[k][4] for k in ks)
        fell = self.fall_k is not None

        def motion(a, b):
            """Mean velocity over ticks a..b in the heading frame: per-step displacement rotated by
            the mid-step yaw, summed; and the unwrapped yaw change."""
            lx = ly = 0.0
            for k in range(a + 1, b + 1):
                dx, dy = gt[k][0] - gt[k - 1][0], gt[k][1] - gt[k - 1][1]
                ym = 0.5 * (yaw_u[k] + yaw_u[k - 1])
                lx += math.cos(ym) * dx + math.sin(ym) * dy
                ly += -math.sin(ym) * dx + math.cos(ym) * dy
            T = (b - a) * DT
            return {'vx': lx / T, 'vy': ly / T, 'wz': (yaw_u[b] - yaw_u[a]) / T,
                    'distance_x': lx, 'distance_y': ly, 'yaw_change': yaw_u[b] - yaw_u[a]}

        segs = []
        starts = sorted(self.cmd_at)
        for n, k0 in enumerate(starts):
            i = self.cmd_at[k0]
            c = self.s['commands'][i]
            k1 = starts[n + 1] if n + 1 < len(starts) else self.K
            seg = {'index': i, 'at': c['at'],
                   'command': {'vx': c['vx'], 'vy': c['vy'], 'wz': c['wz'], 'walk_in_place': c['walk_in_place']},
                   'start': round(k0 * DT, 6), 'end': round(min(k1, last) * DT, 6),
                   'fell': fell and self.fall_k <= k1 and self.fall_k > k0,
                   'complete': last >= k1}
            if last > k0:
                b = min(k1, last)
                r = _round(motion(k0, b))
                seg['achieved'] = {k: r[k] for k in ('vx', 'vy', 'wz')}
                seg['distance'] = {'x': r['distance_x'], 'y': r['distance_y'], 'yaw': r['yaw_change']}
                ks0 = k0 + int(round(SETTLE / DT))
                wraps = [k for k in range(max(ks0, 2), b + 1) if self.states[k][0] < self.states[k - 1][0]]
                seg['steady'] = None
                if len(wraps) >= 2:   # whole strides (tau wraps from pi to -pi) after SETTLE s
                    r2 = _round(motion(wraps[0], wraps[-1]))
                    seg['steady'] = {k: r2[k] for k in ('vx', 'vy', 'wz')}
                    seg['steady'].update({'strides': len(wraps) - 1, 'from': round(wraps[0] * DT, 6),
                                          'to': round(wraps[-1] * DT, 6)})
                halted = [k for k in range(k0, b + 1) if self.states[k][1] == 0]
                seg['halted_at'] = round(halted[0] * DT, 6) if halted else None
            else:
                seg['achieved'] = seg['steady'] = seg['distance'] = None
            segs.append(seg)
        if starts and starts[0] > 1:   # standing before the first command
            pass
        x, y, _, yw, _ = gt[last]
        return {
            'scenario': self.s.get('path'),
            'duration': self.s['duration'],
            'fell': fell,
            'fall_time': round(self.fall_k * DT, 6) if fell else None,
            'fall_reason': self.fall_reason if fell else None,
            'sim_time': round(last * DT, 6),
            'wall_time': round(wall_time, 3),
            'real_time_factor': round(last * DT / wall_time, 2) if wall_time > 0 else None,
            'final_pose': _round({'x': x, 'y': y, 'yaw': yw, 'yaw_unwrapped': yaw_u[last]}),
            'max_tilt': round(max_tilt, 6),
            'segments': segs,
            'pushes': self.push_results,
            'ticks_relayed': len(self.relayed),
            'ticks_consecutive': self.relayed == list(range(self.relayed[0], self.relayed[-1] + 1))
            if self.relayed else False,
            'settle': SETTLE,
            'halted_at_end': self.states[last][1] == 0,
            'tracking': self.tracking(last),
        }



def _round(d, n=6):
    return {k: round(v, n) for k, v in d.items()}


def summary(rep):
    lines = ['', 'segment  from-to [s]     command (vx vy wz)        achieved mean (vx vy wz)   steady (vx vy wz)          fell']
    for s in rep['segments']:
        c = s['command']
        cmd = 'walk in place' if c['walk_in_place'] else '%6.3f %6.3f %6.3f' % (c['vx'], c['vy'], c['wz'])
        fmt = lambda a: ('%6.3f %6.3f %6.3f' % (a['vx'], a['vy'], a['wz'])) if a else '      -'
        lines.append('%5d    %6.2f-%-6.2f   %-24s  %-26s %-26s %s' % (
            s['index'], s['start'], s['end'], cmd, fmt(s['achieved']), fmt(s['steady']),
            'FELL' if s['fell'] else 'no'))
    fp = rep['final_pose']
    lines.append('fell: %s%s   sim %.2f s in %.2f s wall (%sx)   final pose x %.3f y %.3f yaw %.1f deg   max tilt %.1f deg' % (
        'YES' if rep['fell'] else 'no', ' at %.2f s (%s)' % (rep['fall_time'], rep.get('fall_reason')) if rep['fell'] else '',
        rep['sim_time'], rep['wall_time'], rep['real_time_factor'], fp['x'], fp['y'], math.degrees(fp['yaw']),
        math.degrees(rep['max_tilt'])))
    return '\n'.join(lines)


def write_results(rep, runner, gait_config, trajectory, report_path, quiet):
    """The end of a run, either backend: the summary table, the trajectory CSV and the report."""
    rep['config'] = os.path.abspath(gait_config)
    if trajectory:
        runner.write_trajectory(trajectory, int(round(rep['sim_time'] / DT)))
    if report_path:
        os.makedirs(os.path.dirname(os.path.abspath(report_path)), exist_ok=True)
        with open(report_path, 'w') as f:
            json.dump(rep, f, indent=2, sort_keys=True)
            f.write('\n')
        if not quiet:
            print('%s: report written to %s' % (PROG, report_path), flush=True)
    print(summary(rep), flush=True)   # the last lines of a run
