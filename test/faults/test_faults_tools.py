#!/usr/bin/env python3
"""Fault injection against the tools (rostest test/faults/faults_tools.test): every tool answers a
bad file with one line on stderr naming the file and the problem, exit status 2, and nothing
half-done; values the simulator refuses are refused before anything starts; a node that dies shows
its own FATAL line.

    gait_pattern --config, walk_probe --config/--urdf/--sim/--servo, run_scenario (the scenario,
    --config, report: / --report), tune_gait (the spec, its scenarios, start_config, output)
    x a directory, /proc/self/mem (cannot be read, even as root), a binary file, a non-UTF-8
    file, an empty file.
"""
import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

from omni_gait import scenario as rs
from omni_gait.tools import find_walk_probe

HERE = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
RUNNER = os.path.join(PKG, 'scripts', 'run_scenario')
TUNE = os.path.join(PKG, 'scripts', 'tune_gait')
CONFIG = os.path.join(PKG, 'config', 'nimbro_op_sim.yaml')


def env():
    e = dict(os.environ)
    e['PATH'] = '/usr/bin:' + e.get('PATH', '')
    return e


def write(path, data, mode='w'):
    with open(path, mode) as f:
        if isinstance(data, (str, bytes)):
            f.write(data)
        else:
            yaml.safe_dump(data, f)
    return path


def bad_files(tmp):
    """{kind: (path, words one of which the error must contain)}: the bad files of the issue."""
    d = os.path.join(tmp, 'a_directory.yaml')
    os.mkdir(d)
    return {
        'directory': (d, ['directory']),
        'unreadable': ('/proc/self/mem', ['Input/output error', 'cannot read']),
        'binary': (write(os.path.join(tmp, 'binary.yaml'), b'\x7fELF\x02\x01\x01\x00\x00\x00', 'wb'), ['binary']),
        'non-UTF-8': (write(os.path.join(tmp, 'latin1.yaml'), 'duration: 2.0  # caf\xe9\n'.encode('latin-1'), 'wb'),
                      ['UTF-8']),
        'empty': (write(os.path.join(tmp, 'empty.yaml'), ''), ['empty']),
    }


SCENARIO = {'duration': 2.0, 'commands': [{'at': 0.0, 'vx': 0.1}]}


class Case(unittest.TestCase):
    label = ''

    @contextlib.contextmanager
    def case(self, **kw):
        """Names the case in the failure messages (rosunit's XML runner has no subTest)."""
        self.label = ', '.join('%s=%s' % kv for kv in sorted(kw.items()))
        yield
        self.label = ''

    def one_line(self, cmd, path, words, status=2, timeout=60.0, cwd=None):
        t0 = time.time()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                           env=env(), timeout=timeout, cwd=cwd)
        wall = time.time() - t0
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        what = ' '.join(os.path.basename(c) for c in cmd[:3]) + (' [%s]' % self.label if self.label else '')
        self.assertEqual(p.returncode, status, '%s: exit status %d, stderr:\n%s' % (what, p.returncode, p.stderr))
        self.assertEqual(len(lines), 1, '%s: not one error line: %r' % (what, lines))
        if path is not None:
            self.assertIn(path, lines[0], '%s: the line does not name the file' % what)
        self.assertTrue(any(w in lines[0] for w in words), '%s: the line does not say %s: %s' % (what, words, lines[0]))
        print('%s -> %s (%.1f s)' % (what, lines[0], wall))
        return p, lines[0], wall


class BadFiles(Case):
    """Each tool x each bad file: exit status 2, one line naming the file and the problem."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='omni_gait_faults_tools_')
        self.bad = bad_files(self.tmp)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_gait_pattern_config(self):
        exe = rs.find_tool('gait_pattern', 'OMNI_GAIT_GAIT_PATTERN')
        for kind, (path, words) in self.bad.items():
            with self.case(kind=kind):
                p, _, _ = self.one_line([exe, '--config', path, '--ticks', '3'], path, words)
                self.assertEqual(p.stdout, '', 'CSV printed although the config was refused')

    def test_walk_probe_files(self):
        exe = find_walk_probe()
        for opt in ('--config', '--urdf', '--sim', '--servo'):
            for kind, (path, words) in self.bad.items():
                with self.case(option=opt, kind=kind):
                    p, _, _ = self.one_line([exe, opt, path, '--segment', '0,0,0,0.1'], path, words)
                    self.assertNotIn('summary', p.stdout, 'walk_probe ran with %s %s' % (opt, kind))

    def test_run_scenario_scenario_and_config(self):
        good = write(os.path.join(self.tmp, 'good.yaml'), SCENARIO)
        report = os.path.join(self.tmp, 'r.json')
        for kind, (path, words) in self.bad.items():
            for args, named in (([path], None), ([good, '--config', path], path)):
                with self.case(kind=kind, args=args[1:] or 'scenario'):
                    p, line, wall = self.one_line([sys.executable, RUNNER] + args + ['--report', report, '--quiet'],
                                                  named or path, words, timeout=30.0)
                    self.assertEqual(p.stdout, '', 'something was started')
                    self.assertFalse(os.path.exists(report))
                    self.assertLess(wall, 10.0)

    def test_run_scenario_report_path_refused_before_the_run(self):
        blocker = write(os.path.join(self.tmp, 'a_file'), 'x')
        cases = [('report: a directory', dict(SCENARIO, report=self.tmp), [], self.tmp, 'directory'),
                 ('--report a directory', SCENARIO, ['--report', self.tmp], self.tmp, 'directory'),
                 ('report: under a file', dict(SCENARIO, report=os.path.join(blocker, 'r.json')), [], blocker,
                  'not a directory'),
                 ('--trajectory a directory', SCENARIO, ['--trajectory', self.tmp], self.tmp, 'directory')]
        for name, scenario, extra, named, word in cases:
            for backend in ([], ['--in-process']):
                with self.case(case=name, backend=backend):
                    path = write(os.path.join(self.tmp, 's.yaml'), scenario)
                    p, _, wall = self.one_line([sys.executable, RUNNER, path, '--quiet'] + extra + backend, named,
                                               [word], timeout=30.0)
                    self.assertEqual(p.stdout, '', 'the run started although its report cannot be written')
                    self.assertLess(wall, 10.0)
        self.assertEqual(sorted(os.listdir(self.tmp)), sorted(['a_file', 's.yaml'] + [
            os.path.basename(p) for p, _ in self.bad.values() if p.startswith(self.tmp)]))

    def spec(self, **over):
        scen = write(os.path.join(self.tmp, 'fwd.yaml'), SCENARIO)
        s = {'start_config': CONFIG, 'parameters': {'C8': {'low': 0.07, 'high': 0.1}}, 'scenarios': [scen],
             'trials': 1, 'workers': 1, 'verify': 'none', 'storage': os.path.join(self.tmp, 'study.db'),
             'output': os.path.join(self.tmp, 'out')}
        s.update(over)
        return write(os.path.join(self.tmp, 'spec.yaml'), s)

    def assert_nothing_created(self):
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'study.db')), 'the study database was created')
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'out')), 'the output folder was created')

    def test_tune_gait_files(self):
        for kind, (path, words) in self.bad.items():
            for field in ('spec', 'scenario', 'start_config'):
                with self.case(kind=kind, field=field):
                    if field == 'spec':
                        spec = path
                    elif field == 'scenario':
                        spec = self.spec(scenarios=[path])
                    else:
                        spec = self.spec(start_config=path)
                    p, _, _ = self.one_line([sys.executable, TUNE, spec], path, words, timeout=60.0)
                    self.assertEqual(p.stdout, '')
                    self.assert_nothing_created()

    def test_tune_gait_unwritable_output(self):
        blocker = write(os.path.join(self.tmp, 'a_file'), 'x')
        for name, out, named, word in (('output is a file', blocker, blocker, 'not a directory'),
                                       ('output under a file', os.path.join(blocker, 'out'), blocker,
                                        'not a directory')):
            with self.case(case=name):
                spec = self.spec(output=out)
                p, _, _ = self.one_line([sys.executable, TUNE, spec], named, [word], timeout=60.0)
                self.assertEqual(p.stdout, '')
                self.assert_nothing_created()
        with self.case(case='storage under a file'):
            spec = self.spec(storage=os.path.join(blocker, 'study.db'))
            self.one_line([sys.executable, TUNE, spec], blocker, ['not a directory'], timeout=60.0)
            self.assert_nothing_created()


class SimulatorRanges(Case):
    """Servo and world values are checked with the simulator's own ranges before anything starts."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='omni_gait_faults_ranges_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_run_scenario_refuses_what_sim_node_would_refuse(self):
        cases = [('stall_torque', {'servo': {'stall_torque': 1e9}}),
                 ('latency', {'servo': {'latency': 10.0}}),
                 ('obstacle', {'world': {'obstacles': [{'size': [0.1, 0.1, 0.0], 'position': [1, 0, 0]}]}})]
        for word, extra in cases:
            for backend in ([], ['--in-process']):
                with self.case(case=word, backend=backend):
                    path = write(os.path.join(self.tmp, 's.yaml'), dict(SCENARIO, **extra))
                    report = os.path.join(self.tmp, 'r.json')
                    p, _, wall = self.one_line([sys.executable, RUNNER, path, '--report', report, '--quiet'] + backend,
                                               None, [word], timeout=30.0)
                    self.assertEqual(p.stdout, '', 'something was started')
                    self.assertFalse(os.path.exists(report))
                    self.assertLess(wall, 10.0, 'refused only after %.0f s' % wall)

    def test_tune_gait_refuses_what_the_simulator_would_refuse(self):
        scen = write(os.path.join(self.tmp, 'servo.yaml'), dict(SCENARIO, servo={'stall_torque': 1e9}))
        spec = write(os.path.join(self.tmp, 'spec.yaml'), {
            'start_config': CONFIG, 'parameters': {'C8': {'low': 0.07, 'high': 0.1}}, 'scenarios': [scen],
            'trials': 1, 'verify': 'none', 'storage': os.path.join(self.tmp, 'study.db'),
            'output': os.path.join(self.tmp, 'out')})
        self.one_line([sys.executable, TUNE, spec], 'scenarios[0]', ['stall_torque'])
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'study.db')))

    def test_servo_keys_come_from_the_simulator(self):
        keys = subprocess.run([find_walk_probe(), '--servo-keys'], stdout=subprocess.PIPE,
                              universal_newlines=True, check=True).stdout.split()
        self.assertIn('stall_torque', keys)
        urdf = os.path.join(PKG, 'urdf', 'omni_gait.urdf')
        # Every key the simulator names is accepted by the scenario loader, with no list of its own.
        s = rs.load_scenario(write(os.path.join(self.tmp, 'k.yaml'), dict(
            SCENARIO, servo={k: 0.001 for k in keys})), PKG, urdf)
        self.assertEqual(sorted(s['servo']), sorted(keys))
        with self.assertRaises(rs.ScenarioError) as e:
            rs.load_scenario(write(os.path.join(self.tmp, 'k.yaml'), dict(SCENARIO, servo={'slope': 4})), PKG, urdf)
        self.assertIn('slope', str(e.exception))


class NodeDeath(Case):
    """run_scenario shows the dying node's own line, not a time-out."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='omni_gait_faults_death_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def fatal_at_start_up(self, *nodes):
        """run_scenario [--nodes ...] with a value sim_node refuses: its one error line and the wall time.
        --no-check lets the value through to sim_node, which refuses it with one FATAL line."""
        path = write(os.path.join(self.tmp, 's.yaml'), dict(SCENARIO, servo={'stall_torque': 1e9}))
        _, line, wall = self.one_line([sys.executable, RUNNER, path, '--quiet', '--no-check'] + list(nodes) +
                                      ['--report', os.path.join(self.tmp, 'r.json')],
                                      None, ['stall_torque'], status=1, timeout=90.0)
        return line, wall

    def test_fatal_at_start_up(self):
        line, wall = self.fatal_at_start_up()
        self.assertIn('sim_node died (nodelet of omni_gait_manager, exit status 1)', line)
        self.assertNotIn('time', line.replace('at start-up', ''))   # no "time-out", no "timeout exceeded"
        self.assertLess(wall, 30.0)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'r.json')))

    def test_fatal_at_start_up_separate(self):
        # The same with the two executables: the sim_node process dies with that line.
        line, _ = self.fatal_at_start_up('--nodes', 'separate')
        self.assertIn('sim_node died (exit status 1): sim_node: ', line)

    def test_gait_node_killed_mid_run(self):
        path = write(os.path.join(self.tmp, 'long.yaml'), {'duration': 300.0,
                                                           'commands': [{'at': 0.0, 'walk_in_place': True}]})
        # The two executables (--nodes separate): gait_node is a process of its own to kill.
        p = subprocess.Popen([sys.executable, RUNNER, path, '--nodes', 'separate', '--report',
                              os.path.join(self.tmp, 'r.json')],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, env=env(),
                             start_new_session=True)
        try:
            port = None
            for line in p.stdout:
                m = re.search(r'master on port (\d+)', line)
                if m:
                    port = int(m.group(1))
                m = re.search(r' t +([\d.]+) / 300.00 s', line)
                if port and m and float(m.group(1)) >= 3.0:   # stepping in place, in lock-step
                    break
            self.assertIsNotNone(port, 'run_scenario did not start')
            import rosgraph
            import rosnode
            import xmlrpc.client
            master = rosgraph.Master('/faults_test', master_uri='http://localhost:%d' % port)
            api = rosnode.get_api_uri(master, '/gait_node', skip_cache=True)
            pid = xmlrpc.client.ServerProxy(api).getPid('/faults_test')[2]
            t0 = time.time()
            os.kill(pid, signal.SIGKILL)
            _, err = p.communicate(timeout=60.0)
            wall = time.time() - t0
        finally:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
                p.wait(30)
        lines = [l for l in err.splitlines() if l.strip()]
        print('gait_node killed -> %s (%.1f s)' % (lines, wall))
        self.assertEqual(p.returncode, 1)
        self.assertEqual(len(lines), 1, lines)
        self.assertIn('gait_node died (killed by signal 9)', lines[0])
        self.assertLess(wall, 20.0)


class Demo(Case):
    """The demo's end is a normal end: exit status 0, the tour's summary as the last lines, no
    roslaunch banner of a dead required process, nothing left running."""

    def test_demo_ends_with_its_summary(self):
        tmp = tempfile.mkdtemp(prefix='omni_gait_faults_demo_')
        tour = write(os.path.join(tmp, 'tour.yaml'), {'duration': 3.0, 'commands': [
            {'at': 0.0, 'vx': 0.1}, {'at': 2.0, 'vx': 0.0}]})
        report = os.path.join(tmp, 'tour.json')
        p = subprocess.run(['bash', os.path.join(PKG, 'scripts', 'demo.sh'), 'tour:=' + tour, 'report:=' + report,
                            'trajectory:=' + os.path.join(tmp, 'tour.csv')],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, env=env(),
                           timeout=180.0)
        lines = [l for l in p.stdout.splitlines() if l.strip()]
        print('demo: exit status %d, last lines:\n%s' % (p.returncode, '\n'.join(lines[-4:])))
        self.assertEqual(p.returncode, 0, p.stdout)
        self.assertNotIn('REQUIRED process', p.stdout)
        self.assertNotIn('has died', p.stdout)
        self.assertTrue(lines[-1].startswith('fell: no'), 'the last line is not the summary: %r' % lines[-1])
        self.assertTrue(lines[-4].startswith('segment  from-to'), 'no summary table at the end: %r' % lines[-4:])
        self.assertTrue(os.path.exists(report))
        m = re.search(r'master on port (\d+)', p.stdout)
        self.assertIsNotNone(m)
        import rosgraph
        self.assertFalse(rosgraph.Master('/faults_demo', master_uri='http://127.0.0.1:%s' % m.group(1)).is_online(),
                         'the demo left its master running')
        # The demo's nodes are run_scenario's (the robot starts in the gait config's halt pose):
        # the same tour through run_scenario's own launch gives the same report.
        own = os.path.join(tmp, 'own.json')
        q = subprocess.run([sys.executable, RUNNER, tour, '--report', own, '--quiet'], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True, env=env(), timeout=180.0)
        self.assertEqual(q.returncode, 0, q.stdout)
        wall = ('wall_time', 'real_time_factor', 'startup_time')
        with open(report) as f, open(own) as g:
            a, b = json.load(f), json.load(g)
        for k in wall:
            a.pop(k, None)
            b.pop(k, None)
        self.assertEqual(a['final_pose'], b['final_pose'])
        self.assertEqual(a, b)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == '__main__':
    import rostest
    rostest.rosrun('omni_gait', 'faults_tools', '__main__', sys.argv)
