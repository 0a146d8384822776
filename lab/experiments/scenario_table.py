#!/usr/bin/env python3
"""scenario_table: run walking scenarios one after the other and print a Markdown results table
like the one in scenarios/README.md.

    lab/experiments/scenario_table.py [FILE.yaml ...] [--config GAIT.yaml] [--in-process]
                                       [--out DIR] [--duration S]

Default list: every scenarios/*.yaml but determinism.yaml (alphabetical); scenario files from
anywhere else (lab/scenarios/*.yaml) work too. Each file goes through
`rosrun omni_gait run_scenario FILE --quiet --report DIR/NAME.json` (DIR: --out, default
/tmp/omni_gait_scenario_table), one at a time, with --config, --in-process and --duration passed on.
Run it with the environment of `source scripts/env.sh` (Debian's python3, the built workspace).

Columns: scenario; command(s) in short form (a repeated schedule as "20 x (3 s at vx 0.15, 2 s zero)",
any other schedule as the list of its segments; servo / gait / sim overrides and obstacles of the
file first, more than three obstacles as their count, heights and extent); achieved: segment mean / whole strides ("steady") on the commanded axes (m/s, rad/s), for a
repeated schedule the range of the per-walk means and how many stops halted (and how long after the
zero command), for pushes the impulse, time and whether the robot survived it, for a straight
forward or backward run the heading change; fell ("no" or "yes, T s"); sim [s]; wall [s]:
simulation part (the report's wall_time) / the whole command including start and stop.
Below the table: per scenario the leg servo tracking error (RMS, max and the joint of the max).
A failed run (run_scenario's exit status not 0, or no report) gives a row "run failed: <its last
stderr line>" and the next scenario runs. Exit status: 0 when every run ran (fallen or not),
1 when a run failed, 2 bad options. Progress goes to stderr; the table to stdout and DIR/table.md.
"""
import argparse
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import time

PROG = 'scenario_table'
HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
DEFAULT_OUT = '/tmp/omni_gait_scenario_table'
AXES = (('vx', 'm/s'), ('vy', 'm/s'), ('wz', 'rad/s'))
EPS = 1e-9

try:
    import yaml
except ImportError:   # only for the servo / gait / world lines and a failed run's command column
    yaml = None


# ------------------------------------------------------------------------------------------------
# Small formatting helpers

def g(v, nd=3):
    """A number, short: at most nd decimals, no trailing zeros."""
    s = ('%.*f' % (nd, v)).rstrip('0').rstrip('.')
    return '0' if s in ('-0', '') else s


def f3(v):
    return '%.3f' % v


def secs(v):
    return g(v, 2) + ' s'


def md(text):
    """A Markdown table cell: no pipes, no line breaks."""
    return str(text).replace('|', '\\|').replace('\n', ' ').strip()


# ------------------------------------------------------------------------------------------------
# The schedule: from the report's segments, or (failed run) from the scenario file

def seg_kind(c):
    if c.get('walk_in_place'):
        return 'place'
    return 'move' if any(abs(c.get(a, 0.0)) > EPS for a, _ in AXES) else 'stop'


def axes_of(c):
    return [a for a, _ in AXES if abs(c.get(a, 0.0)) > EPS]


def load_yaml(path):
    if yaml is None:
        return None
    try:
        with open(path) as f:
            raw = yaml.safe_load(f)
        return raw if isinstance(raw, dict) else None
    except Exception:  # noqa: BLE001 - run_scenario says what is wrong with the file
        return None


def schedule_from_report(rep):
    segs = []
    for s in rep.get('segments') or []:
        segs.append(dict(s, command={a: float(s['command'].get(a, 0.0)) for a, _ in AXES},
                         walk_in_place=bool(s['command'].get('walk_in_place'))))
    for s in segs:
        s['command']['walk_in_place'] = s['walk_in_place']
    return segs, float(rep.get('duration', 0.0))


def schedule_from_yaml(raw, duration):
    if not raw or not isinstance(raw.get('commands'), list):
        return [], 0.0
    try:
        d = float(raw.get('duration', 0.0))
        if duration is not None:
            d = min(d, duration)
        segs = []
        for c in sorted(raw['commands'], key=lambda c: float(c.get('at', 0.0))):
            at = float(c.get('at', 0.0))
            if at >= d:
                continue
            cmd = {a: float(c.get(a, 0.0) or 0.0) for a, _ in AXES}
            cmd['walk_in_place'] = bool(c.get('walk_in_place', False))
            segs.append({'at': at, 'command': cmd})
        return segs, d
    except (TypeError, ValueError, AttributeError):
        return [], 0.0


def durations(segs, total):
    return [(segs[i + 1]['at'] if i + 1 < len(segs) else total) - s['at'] for i, s in enumerate(segs)]


def cmd_text(c, units=True):
    """'vx 0.2 m/s + wz 0.3 rad/s', 'walk in place', 'zero'."""
    k = seg_kind(c)
    if k == 'place':
        return 'in place'
    if k == 'stop':
        return 'zero'
    return ' + '.join('%s %s%s' % (a, g(c[a]), ' ' + u if units else '') for a, u in AXES if abs(c[a]) > EPS)


def ckey(c):
    return (seg_kind(c),) + tuple(round(c.get(a, 0.0), 9) for a, _ in AXES)


def find_cycle(body, durs):
    """Smallest period p of the schedule body (commands and durations, the last segment's duration
    not compared: it runs to the end) repeated at least twice; returns (p, full cycles) or None."""
    n = len(body)
    for p in range(1, n // 2 + 1):
        ok = True
        for i in range(p, n):
            if ckey(body[i]['command']) != ckey(body[i % p]['command']):
                ok = False
                break
            if i < n - 1 and abs(durs[i] - durs[i % p]) > 1e-6:
                ok = False
                break
        if ok and any(seg_kind(s['command']) == 'move' for s in body[:p]):
            return p, n // p
    return None


def split_schedule(segs, total):
    """(lead text, body segments, body durations): a lead-in of stepping in place is set apart."""
    durs = durations(segs, total)
    i = 0
    while i < len(segs) - 1 and seg_kind(segs[i]['command']) == 'place':
        i += 1
    lead = []
    if segs and segs[0]['at'] > 1e-6:
        lead.append('standing %s first' % secs(segs[0]['at']))
    if i:
        lead.append('after %s in place' % secs(sum(durs[:i])))
    return '; '.join(lead), segs[i:], durs[i:]


def extras_text(raw):
    """Servo and gait overrides and obstacles of the scenario file, short."""
    if not raw:
        return '', ''
    pre, post = [], []
    servo = raw.get('servo')
    if isinstance(servo, dict) and servo:
        pre.append('servo ' + ', '.join('%s %s' % (k.replace('compliance_', ''), v) for k, v in servo.items()))
    gp = raw.get('gait_params')
    if isinstance(gp, dict) and gp:
        pre.append('gait ' + ', '.join('%s %s' % (k, v) for k, v in gp.items()))
    sim = raw.get('sim')
    if isinstance(sim, dict) and sim:
        def sim_item(k, v):
            if k.startswith('floor_tilt_') and isinstance(v, (int, float)):
                return 'floor tilt %s %s deg' % (k[-1], g(math.degrees(v), 1))
            return '%s %s' % (k, v)
        pre.append('sim ' + ', '.join(sim_item(k, v) for k, v in sim.items()))
    world = raw.get('world')
    obst = world.get('obstacles') if isinstance(world, dict) else None
    if isinstance(obst, list) and len(obst) > 3:   # a field of them: count, heights, extent
        try:
            h = [float(o['size'][2]) for o in obst]
            x0 = min(float(o['position'][0]) - float(o['size'][0]) / 2 for o in obst)
            x1 = max(float(o['position'][0]) + float(o['size'][0]) / 2 for o in obst)
            post.append('over %d boxes (%s-%s cm high, x %s-%s m)' % (
                len(obst), g(min(h) * 100, 2), g(max(h) * 100, 2), g(x0, 2), g(x1, 2)))
        except (KeyError, TypeError, ValueError, AttributeError, IndexError):
            post.append('with %d obstacles' % len(obst))
    elif isinstance(obst, list):
        for o in obst:
            try:
                sx, sy, sz = (float(v) for v in o['size'])
                px, py, pz = (float(v) for v in o['position'])
                post.append('over %s (%s cm high, x %s-%s m)' % (
                    o.get('name', 'a box'), g(sz * 100, 1), g(px - sx / 2, 2), g(px + sx / 2, 2)))
            except (KeyError, TypeError, ValueError, AttributeError):
                post.append('with an obstacle')
    return ('; '.join(pre) + ': ') if pre else '', ('; ' + ', '.join(post)) if post else ''


def command_column(segs, total, raw):
    pre, post = extras_text(raw)
    if not segs:
        return pre + '(no commands)' + post
    lead, body, durs = split_schedule(segs, total)
    lead = ' (%s)' % lead if lead else ''
    kinds = [seg_kind(s['command']) for s in body]
    if len(body) == 1:
        c = body[0]['command']
        text = ('walk in place' if kinds[0] == 'place' else 'stand (zero command)' if kinds[0] == 'stop'
                else cmd_text(c)) + ', ' + secs(durs[0])
        return pre + text + post + lead
    cyc = find_cycle(body, durs)
    if cyc:
        p, n = cyc
        one = ', '.join('%s %s' % (secs(durs[i]), ('at ' + cmd_text(body[i]['command'], False))
                                    if kinds[i] == 'move' else cmd_text(body[i]['command']))
                        for i in range(p))
        text = '%d x (%s)' % (n, one)
        rest = len(body) - n * p
        if rest:
            text += ', then ' + ', '.join(cmd_text(body[n * p + j]['command'], False) for j in range(rest))
        return pre + text + post + lead
    items = ['%s (%s)' % (cmd_text(s['command'], False) if k != 'stop' else 'stop', secs(d))
             for s, k, d in zip(body, kinds, durs)]
    return pre + ', '.join(items) + post + lead


# ------------------------------------------------------------------------------------------------
# The achieved figures

def vel_pair(seg, axes):
    """'0.222 / 0.223 m/s' or '0.174 m/s, 0.325 rad/s / 0.176, 0.328' (mean / steady)."""
    a, st = seg.get('achieved'), seg.get('steady')
    if not a:
        return '-'
    units = dict(AXES)
    if len(axes) == 1:
        ax = axes[0]
        return '%s / %s %s' % (f3(a[ax]), f3(st[ax]) if st else '-', units[ax])
    mean = ', '.join('%s %s' % (f3(a[ax]), units[ax]) for ax in axes)
    steady = ', '.join(f3(st[ax]) for ax in axes) if st else '-'
    return '%s / %s' % (mean, steady)


def vel_mean(seg, axes):
    a = seg.get('achieved')
    if not a:
        return '-'
    if len(axes) == 1:
        return f3(a[axes[0]])
    return '(%s)' % ', '.join(f3(a[ax]) for ax in axes)


def heading_text(seg):
    d = seg.get('distance')
    if not d:
        return ''
    T = seg['end'] - seg['start']
    return 'heading change %+.1f deg in %s (%s m)' % (math.degrees(d['yaw']), secs(round(T)),
                                                       g(math.hypot(d['x'], d['y']), 1))


def push_text(rep, raw):
    pushes = rep.get('pushes')
    planned = []
    if raw and isinstance(raw.get('pushes'), list):
        planned = raw['pushes']
    if not pushes and planned:   # (not applied: the run ended or fell before)
        pushes = [dict(p, success=None) for p in planned]
    out = []
    fell, tf = rep.get('fell'), rep.get('fall_time')
    for p in pushes or []:
        imp = [float(v) for v in p.get('impulse', [0, 0, 0])]
        nz = [i for i, v in enumerate(imp) if abs(v) > EPS]
        if len(nz) == 1:
            what = '%s%s %s N s' % ('+' if imp[nz[0]] > 0 else '-', 'xyz'[nz[0]], g(abs(imp[nz[0]]), 3))
        else:
            what = '[%s] N s' % ', '.join(g(v, 3) for v in imp)
        if p.get('link', 'base_link') != 'base_link':
            what += ' on ' + p['link']
        at = float(p.get('applied_at', p.get('at', 0.0)))
        what = 'push %s at %s' % (what, secs(at))
        if p.get('success') is None:
            res = 'not applied' + (' (fell at %s before)' % secs(tf) if fell and tf is not None else '')
        elif not p['success']:
            res = 'refused (%s)' % p.get('message', '')
        elif fell and tf is not None and tf >= at:
            res = 'falls at %s (%s after)' % (secs(tf), secs(tf - at))
        elif fell:
            res = 'fell before (%s)' % secs(tf)
        else:
            res = 'survived (no fall in the %s after)' % secs(rep['sim_time'] - at)
        out.append('%s: %s' % (what, res))
    return '; '.join(out)


def achieved_column(rep, raw):
    segs, total = schedule_from_report(rep)
    parts = []
    lead, body, durs = split_schedule(segs, total) if segs else ('', [], [])
    kinds = [seg_kind(s['command']) for s in body]
    moving = [s for s, k in zip(body, kinds) if k == 'move']
    if len(body) == 1 and moving:
        s = moving[0]
        axes = axes_of(s['command'])
        parts.append(vel_pair(s, axes))
        if axes == ['vx'] and not rep.get('fell'):
            parts.append(heading_text(s))
        elif rep.get('fell') and s.get('fell'):
            parts.append('until the fall')
    elif len(body) == 1 and kinds[0] == 'place' and not rep.get('pushes') and body[0].get('achieved'):
        a = body[0]['achieved']
        parts.append('in place: drift vx %s, vy %s m/s, wz %s rad/s' % (f3(a['vx']), f3(a['vy']), f3(a['wz'])))
    elif len(body) > 1:
        cyc = find_cycle(body, durs)
        if cyc:
            p = cyc[0]
            for i in range(p):    # per moving command of the cycle: the range of its walks' means
                if kinds[i] != 'move':
                    continue
                walks = [s for j, s in enumerate(body) if j % p == i and s.get('achieved')]
                done = [s for s in walks if s.get('complete') and not s.get('fell')]
                axes = axes_of(body[i]['command'])
                if not walks:
                    parts.append('%s: -' % cmd_text(body[i]['command'], False))
                    continue
                rng = []
                for ax in axes:
                    vs = [s['achieved'][ax] for s in (done or walks)]
                    rng.append('%s-%s %s' % (f3(min(vs)), f3(max(vs)), dict(AXES)[ax]))
                label = '' if sum(k == 'move' for k in kinds[:p]) == 1 else cmd_text(body[i]['command'], False) + ': '
                total_walks = sum(1 for j in range(len(body)) if j % p == i)
                parts.append('%s%s per walk (%d of %d walks complete)' % (label, ', '.join(rng), len(done),
                                                                          total_walks))
            stops = [s for s, k in zip(body, kinds) if k == 'stop']
            if stops:
                halted = [s for s in stops if s.get('halted_at') is not None]
                lag = [s['halted_at'] - s['at'] for s in halted]
                t = '%d of %d stops halted' % (len(halted), len(stops))
                if lag:
                    t += ', %s after the zero command' % (
                        secs(lag[0]) if max(lag) - min(lag) < 0.005 else '%s-%s s' % (g(min(lag), 2), g(max(lag), 2)))
                parts.append(t)
        else:
            items = []
            for s, k in zip(body, kinds):
                if k == 'move':
                    items.append(vel_mean(s, axes_of(s['command'])))
                elif k == 'stop':
                    h = s.get('halted_at')
                    items.append('halted %s later' % secs(h - s['at']) if h is not None else
                                 ('-' if not s.get('achieved') else 'not halted'))
                else:
                    items.append('in place')
            parts.append(', '.join(items))
    pt = push_text(rep, raw)
    if pt:
        parts.append(pt)
    return '; '.join(p for p in parts if p) or '-'


# ------------------------------------------------------------------------------------------------
# Running

def run_one(path, report, args):
    if shutil.which('rosrun'):
        cmd = ['rosrun', 'omni_gait', 'run_scenario']
    else:
        cmd = [os.path.join(PKG, 'scripts', 'run_scenario')]
    cmd += [path, '--quiet', '--report', report]
    if args.config:
        cmd += ['--config', args.config]
    if args.in_process:
        cmd += ['--in-process']
    if args.duration is not None:
        cmd += ['--duration', repr(args.duration)]
    if os.path.exists(report):
        os.remove(report)   # no stale report for a failed run
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                           errors='replace')
        rc, err = p.returncode, p.stderr
    except OSError as e:
        rc, err = 127, str(e)
    whole = time.monotonic() - t0
    rep, why = None, None
    if rc == 0:
        try:
            with open(report) as f:
                rep = json.load(f)
        except (IOError, OSError, ValueError) as e:
            why = 'no report %s (%s)' % (report, e)
    else:
        lines = [ln.strip() for ln in err.splitlines() if ln.strip()]
        why = lines[-1] if lines else 'exit status %d, no message' % rc
        for pre in ('run_scenario: ', 'run failed: '):
            if why.startswith(pre):
                why = why[len(pre):]
        if len(why) > 200:
            why = why[:197] + '...'
        why += ' (exit status %d)' % rc if rc != 1 else ''
    return rep, why, whole


def names_for(paths):
    base = [os.path.splitext(os.path.basename(p))[0] for p in paths]
    out = []
    for p, b in zip(paths, base):
        if base.count(b) > 1:
            b = os.path.basename(os.path.dirname(os.path.abspath(p))) + '/' + b
        out.append(b)
    seen = {}
    for i, b in enumerate(out):   # the same file twice
        seen[b] = seen.get(b, 0) + 1
        if seen[b] > 1:
            out[i] = '%s#%d' % (b, seen[b])
    return out


def main(argv):
    ap = argparse.ArgumentParser(prog=PROG, description='Run walking scenarios one after the other and print '
                                 'a Markdown results table (see the file header).')
    ap.add_argument('scenarios', nargs='*', metavar='FILE.yaml',
                    help='scenario files (default: scenarios/*.yaml but determinism.yaml)')
    ap.add_argument('--config', help='gait config for every run (run_scenario --config)')
    ap.add_argument('--in-process', action='store_true', help='run in walk_probe, no ROS (run_scenario --in-process)')
    ap.add_argument('--out', default=DEFAULT_OUT, help='directory for the JSON reports (default %(default)s)')
    ap.add_argument('--duration', type=float, help='only the first S simulated seconds of each (run_scenario --duration)')
    args = ap.parse_args(argv)

    paths = args.scenarios or sorted(p for p in glob.glob(os.path.join(PKG, 'scenarios', '*.yaml'))
                                     if os.path.basename(p) != 'determinism.yaml')
    if not paths:
        print('%s: no scenario files' % PROG, file=sys.stderr)
        return 2
    if args.config:
        if not os.path.isfile(args.config):
            print('%s: --config: no such file %s' % (PROG, args.config), file=sys.stderr)
            return 2
        args.config = os.path.abspath(args.config)
    os.makedirs(args.out, exist_ok=True)
    names = names_for(paths)

    rows, track, failed, backend = [], [], 0, set()
    for i, (path, name) in enumerate(zip(paths, names)):
        report = os.path.join(args.out, name.replace('/', '_').replace('#', '_') + '.json')
        print('%s: [%d/%d] %s ...' % (PROG, i + 1, len(paths), path), file=sys.stderr, flush=True)
        rep, why, whole = run_one(path, report, args)
        raw = load_yaml(path)
        if rep is None:
            failed += 1
            segs, total = schedule_from_yaml(raw, args.duration)
            rows.append([name, command_column(segs, total, raw), 'run failed: ' + why, '-', '-',
                         '- / %.1f s' % whole])
            track.append('- %s: run failed' % name)
            print('%s:   run failed: %s' % (PROG, why), file=sys.stderr, flush=True)
            continue
        backend.add(rep.get('backend', 'ros'))
        segs, total = schedule_from_report(rep)
        fell = 'yes, %s' % secs(rep['fall_time']) if rep.get('fell') else 'no'
        rows.append([name, command_column(segs, total, raw), achieved_column(rep, raw), fell,
                     secs(rep['sim_time']), '%.1f / %.1f s' % (rep['wall_time'], whole)])
        t = rep.get('tracking')
        if t:
            track.append('- %s: leg tracking error RMS %.3f rad, max %.3f rad (%s)' % (
                name, t['rms'], t['max'], t.get('max_joint') or '?'))
        else:
            track.append('- %s: leg tracking error: none in the report' % name)
        print('%s:   %s; sim %s in %.1f s wall (whole command %.1f s)' % (
            PROG, 'fell' if rep.get('fell') else 'no fall', secs(rep['sim_time']), rep['wall_time'], whole),
            file=sys.stderr, flush=True)

    lines = []
    lines.append('Backend: %s; gait config: %s; reports in %s' % (
        ', '.join(sorted(backend)) or ('in-process' if args.in_process else 'ros'),
        args.config or 'config/nimbro_op_sim.yaml (default)', args.out))
    lines.append('')
    lines.append('| scenario | command | achieved: segment mean / whole strides | fell | sim | wall |')
    lines.append('|---|---|---|---|---|---|')
    for r in rows:
        lines.append('| ' + ' | '.join(md(c) for c in r) + ' |')
    lines.append('')
    lines.append('Leg servo tracking error (measured position against the target of the tick before, '
                 '12 leg joints):')
    lines.append('')
    lines.extend(track)
    text = '\n'.join(lines) + '\n'
    sys.stdout.write(text)
    sys.stdout.flush()
    try:
        with open(os.path.join(args.out, 'table.md'), 'w') as f:
            f.write(text)
    except (IOError, OSError) as e:
        print('%s: could not write %s: %s' % (PROG, os.path.join(args.out, 'table.md'), e), file=sys.stderr)
    if failed:
        print('%s: %d of %d runs failed' % (PROG, failed, len(paths)), file=sys.stderr)
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
