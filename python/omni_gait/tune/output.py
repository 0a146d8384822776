"""The outputs of tune_gait: progress lines, best.yaml, trials.csv, the plots, summary.json, verify.

Output (in `output`): best.yaml (the start config with the best parameters, a header saying what
produced it, a comment on every value that differs from Table I; gait_node loads it as it is),
trials.csv, history.png (optimization history), importances.png (fANOVA parameter importances),
summary.json, comparison.md (with verify: the scenarios with the start and the best config; when the
best trial falls in a scenario there, the next best takes its place, up to verify_candidates, and
best.yaml says so).
"""
import csv
import datetime
import json
import math
import os
import sys
import time

import yaml

from .spec import CALIBRATION_IN_PLACE, CALIBRATION_WALK, PROG
from .study import best_note, best_trial, candidates, counted, open_study, start_trial, start_values
from .trial import TrialFailed, evaluate, fallen_in, trial_config


def fmt_time(s):
    if s is None or not math.isfinite(s):
        return '?'
    return '%d min %02d s' % (s // 60, s % 60) if s >= 60 else '%.0f s' % s


def monitor(spec, procs, quiet, t_start):
    """Prints a line per finished trial (in the order they finish) until the workers have exited:
    its score, the best score so far without a fall, its time, trials done and the time left."""
    import optuna
    study = open_study(spec, create=False)
    seen = {t.number for t in study.get_trials(deepcopy=False) if t.state.is_finished()}
    n0 = sum(1 for t in study.get_trials(deepcopy=False) if counted(t))
    best = None
    for t in study.get_trials(deepcopy=False):
        if t.state == optuna.trial.TrialState.COMPLETE and t.user_attrs.get('feasible') and \
                (best is None or t.value > best.value):
            best = t
    while True:
        alive = [p for p in procs if p.poll() is None]
        trials = study.get_trials(deepcopy=False)
        new = sorted((t for t in trials if t.state.is_finished() and t.number not in seen),
                     key=lambda t: (t.datetime_complete, t.number))
        n = sum(1 for t in trials if counted(t))
        elapsed = time.time() - t_start
        rate = elapsed / (n - n0) if n > n0 else None
        left = rate * max(0, spec['trials'] - n) if rate else None
        for t in new:
            seen.add(t.number)
            ok = t.state == optuna.trial.TrialState.COMPLETE
            if ok and t.user_attrs.get('feasible') and (best is None or t.value > best.value):
                best = t
            if quiet:
                continue
            sec = t.user_attrs.get('seconds')
            if ok:
                what = 'score %8.4f%s' % (t.value, '' if t.user_attrs.get('feasible') else ' (fell)')
            elif t.state == optuna.trial.TrialState.PRUNED:
                what = t.user_attrs.get('fail_reason', 'stopped early')
            else:
                what = 'failed: %s' % t.user_attrs.get('fail_reason', t.state.name.lower())
            print('%s: trial %4d  %s  best %s  %s/trial  %d/%d done  about %s left' % (
                PROG, t.number, what, ('%.4f (#%d)' % (best.value, best.number)) if best else '- (all fell)',
                ('%.1f s' % sec) if sec is not None else '?', n, spec['trials'], fmt_time(left)), flush=True)
        if not alive:
            return
        time.sleep(1.0)


def config_lines(spec, cfg, tuned, study_info, calibrated):
    """best.yaml: provenance header, then every value in Table I order with its comment."""
    ranges = spec['ranges']
    with open(os.path.join(spec['pkg'], 'config', 'dynaped.yaml')) as f:
        table1 = yaml.safe_load(f)
    out = ['# Gait parameters produced by tune_gait (scripts/tune_gait); gait_node loads this file as it is.']
    out += ['# ' + line for line in study_info]
    out.append('# Values not listed in the spec\'s parameters come from its start_config; each value that differs')
    out.append('# from Table I (config/dynaped.yaml) says so.')
    for name in ranges:
        v = cfg.get(name, ranges[name][4])   # absent from the start config: the engine's default
        t1 = table1.get(name)
        ref = ('Table I %g' % t1) if t1 is not None else 'not in Table I, engine default %g' % ranges[name][4]
        if name in tuned:
            b = spec['parameters'][name]
            c = 'tuned in [%g, %g], start %g, %s' % (b['low'], b['high'], tuned[name]['start'], ref)
            if b['why']:
                c += ': ' + b['why']
        elif t1 is None:
            c = ref + (': ' + spec['notes'][name] if name in spec['notes'] else '')
        elif float(v) != float(t1):
            c = 'Table I %g' % t1
            if name in spec['notes']:
                c += ': ' + spec['notes'][name]
        else:
            c = 'Table I'
        out.append('%-15s # %s' % ('%s: %r' % (name, float(v)), c))   # repr: the trial's value to the last bit
    for k in sorted(cfg):
        if k in ranges or k == 'max_velocity':
            continue
        out.append('%s: %s' % (k, json.dumps(cfg[k])))
    if 'max_velocity' in cfg:
        out.append('# cmd_vel [SI] of gait velocity 1 (gait_node divides cmd_vel by these)')
        out.append('max_velocity:')
        for a in ('x', 'y', 'phi'):
            if a not in cfg['max_velocity']:
                continue
            k = 'max_velocity/' + a
            if k in tuned:
                b = spec['parameters'][k]
                c = 'tuned in [%g, %g], start %g' % (b['low'], b['high'], tuned[k]['start'])
                if b['why']:
                    c += ': ' + b['why']
            elif a in spec['calibrate'] and calibrated.get(a) is None:
                c = 'NOT calibrated (the calibration run fell or did not move): from the start config'
            elif a in spec['calibrate']:
                c = 'calibrated: the speed at gait velocity 1 (%g s after %g s in place), measured with these values' % (
                    CALIBRATION_WALK, CALIBRATION_IN_PLACE)
            else:
                c = spec['notes'].get(k, 'from the start config')
            out.append('  %-13s # %s' % ('%s: %r' % (a, float(cfg['max_velocity'][a])), c))
    return '\n'.join(out) + '\n'


def write_outputs(spec, study, wall, chosen=None, note=None):
    """Writes the outputs for the best trial, or for `chosen` (verify's pick) with `note` in the
    header of best.yaml."""
    import optuna
    os.makedirs(spec['output'], exist_ok=True)
    trials = study.get_trials(deepcopy=False)
    S = optuna.trial.TrialState
    best, feasible = best_trial(study, spec)
    if chosen is not None:
        best, feasible = chosen, bool(chosen.user_attrs.get('feasible'))
    if note is None:   # verify's note, when it has one, starts with this line already
        note = best_note(spec, study, best)
    st = start_trial(study)
    names = list(spec['parameters'])
    scen = [e['name'] for e in spec['scenarios']]
    with open(os.path.join(spec['output'], 'trials.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        robots = ([] if not spec['randomize'] else
                  (['nominal'] if spec['randomize']['include_nominal'] else []) +
                  ['robot%d' % (i + 1) for i in range(spec['randomize']['draws'])])
        w.writerow(['number', 'state', 'score', 'feasible', 'seconds', 'worker', 'fail_reason'] + names +
                   ['%s_%s' % (s, k) for s in scen for k in ('score', 'fell', 'speed_ratio', 'max_tilt')] +
                   ['calibrated_max_velocity_%s' % a for a in spec['calibrate']] +
                   ['%s_%s' % (r, k) for r in robots for k in ('score', 'fell')])
        for t in trials:
            per = t.user_attrs.get('scenarios') or {}
            row = [t.number, t.state.name, '' if t.value is None else repr(t.value), t.user_attrs.get('feasible', ''),
                   t.user_attrs.get('seconds', ''), t.user_attrs.get('worker', ''), t.user_attrs.get('fail_reason', '')]
            row += [repr(t.params[n]) if n in t.params else '' for n in names]
            for s in scen:
                m = per.get(s)
                row += [repr(m['score']), m['fell'], '' if m['speed_ratio'] is None else repr(m['speed_ratio']),
                        repr(m['max_tilt'])] if m else ['', '', '', '']
            cal = per.get('_calibration') or {}
            row += [repr(cal.get(a)) if a in cal else '' for a in spec['calibrate']]
            by_name = {r['name']: r for r in per.get('_robots') or []}
            for r in robots:
                row += [repr(by_name[r]['score']), by_name[r]['fell']] if r in by_name else ['', '']
            w.writerow(row)
    done = [t for t in trials if t.state == S.COMPLETE]
    summary = {'spec': spec['spec_path'], 'spec_sha256': spec['spec_sha'], 'study': spec['study'],
               'storage': spec['storage'], 'trials_complete': len(done),
               'trials_failed': sum(1 for t in trials if t.state == S.FAIL),
               'trials_stopped_early': sum(1 for t in trials if t.state == S.PRUNED), 'search_wall_time': wall,
               'best': None, 'start': None}
    if st:
        summary['start'] = {'number': st.number, 'score': st.value, 'params': st.params,
                            'scenarios': st.user_attrs.get('scenarios')}
    if best is None:
        with open(os.path.join(spec['output'], 'summary.json'), 'w') as f:
            json.dump(summary, f, indent=2, sort_keys=True)
        return None
    summary['best'] = {'number': best.number, 'score': best.value, 'feasible': feasible, 'params': best.params,
                       'scenarios': best.user_attrs.get('scenarios')}

    cfg = trial_config(spec, best.params)
    calibrated = (best.user_attrs.get('scenarios') or {}).get('_calibration') or {}
    cfg.setdefault('max_velocity', {}).update({a: v for a, v in calibrated.items() if v is not None})
    tuned = {n: {'start': v} for n, v in start_values(spec).items()}
    info = ['spec: %s (sha256 %s), study %r in %s' % (os.path.relpath(spec['spec_path'], spec['pkg'])
                                                      if spec['spec_path'].startswith(spec['pkg']) else spec['spec_path'],
                                                      spec['spec_sha'], spec['study'],
                                                      spec['storage'].split('@')[-1].replace(spec['pkg'] + '/', '')),
            'trials: %d scored,%s %d failed, %d interrupted; best trial #%d, score %.4f%s; start config (trial #%s) %s' % (
                len(done), (' %d stopped early,' % sum(1 for t in trials if t.state == S.PRUNED)) if spec['early_stop'] else '',
                sum(1 for t in trials if t.state == S.FAIL and t.user_attrs.get('fail_reason') != 'interrupted'),
                sum(1 for t in trials if t.state == S.FAIL and t.user_attrs.get('fail_reason') == 'interrupted'),
                best.number, best.value, '' if feasible else ' (FELL: no trial without a fall)',
                st.number if st else '-', ('%.4f' % st.value) if st else '-'),
            'scenarios (%s backend): %s' % (spec['backend'], ', '.join(
                '%s%s' % (e['name'], ' (%g s)' % e['scenario']['duration']) for e in spec['scenarios'])),
            'date: %s' % datetime.datetime.utcnow().strftime('%Y-%m-%d %H:%M UTC')]
    if note:
        info.append(note)
    summary['best']['note'] = note
    with open(os.path.join(spec['output'], 'summary.json'), 'w') as f:
        json.dump(summary, f, indent=2, sort_keys=True)
    with open(os.path.join(spec['output'], 'best.yaml'), 'w') as f:
        f.write(config_lines(spec, cfg, tuned, info, calibrated))

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    xs = [t.number for t in done]
    ok = [t for t in done if t.user_attrs.get('feasible')]
    bad = [t for t in done if not t.user_attrs.get('feasible')]
    ax.scatter([t.number for t in ok], [t.value for t in ok], s=12, label='trial (no fall)')
    ax.scatter([t.number for t in bad], [t.value for t in bad], s=12, marker='x', color='tab:red', label='trial (fell)')
    run, line = -math.inf, []
    for t in sorted(done, key=lambda t: t.number):
        if t.user_attrs.get('feasible'):
            run = max(run, t.value)
        line.append(run if math.isfinite(run) else None)
    ax.plot(sorted(xs), line, color='black', label='best without a fall')
    if st:
        ax.axhline(st.value, color='gray', linestyle=':', label='start config')
    ax.set_xlabel('trial')
    ax.set_ylabel('score')
    ax.set_title('tune_gait: %s, optimization history' % spec['study'])
    lo = min([t.value for t in ok] + ([st.value] if st else [])) if ok else None
    if lo is not None:
        ax.set_ylim(bottom=max(ax.get_ylim()[0], lo - 0.5))
    ax.legend(loc='lower right')
    fig.tight_layout()
    fig.savefig(os.path.join(spec['output'], 'history.png'), dpi=100)
    plt.close(fig)
    try:
        imp = optuna.importance.get_param_importances(study, evaluator=optuna.importance.FanovaImportanceEvaluator(seed=0))
    except Exception as e:  # noqa: BLE001 - too few trials or one parameter
        imp = None
        print('%s: no parameter importances (%s)' % (PROG, e), file=sys.stderr)
    if imp:
        fig, ax = plt.subplots(figsize=(7, 0.4 * len(imp) + 1.2))
        keys = list(imp)[::-1]
        ax.barh(keys, [imp[k] for k in keys])
        ax.set_xlabel('importance (fANOVA)')
        ax.set_title('tune_gait: %s, parameter importances' % spec['study'])
        fig.tight_layout()
        fig.savefig(os.path.join(spec['output'], 'importances.png'), dpi=100)
        plt.close(fig)
    return best

def verify(spec, study, mode, wall):
    """Runs every scenario (mode: ros or in-process; the nominal robot only, the randomized ones were
    scored in the search) with the best trials, best first, until one has
    no fall there either (at most verify_candidates of them; the best is kept when none passes), and
    with the start config; rewrites the outputs for that trial when it is not the best; writes
    comparison.md and prints the table. Returns the trial."""
    pool, _ = candidates(study, spec)
    if not pool:
        return None
    cands = sorted(pool, key=lambda t: (-t.value, t.number))[:spec['verify_candidates']]
    best = cands[0]
    chosen, chosen_per, notes = None, {}, []
    for t in cands:
        try:
            _, per = evaluate(spec, t.params, backend=mode, nominal_only=True)
        except TrialFailed as e:
            print('%s: verify: trial #%d: %s' % (PROG, t.number, e), file=sys.stderr)
            continue
        fell = fallen_in(per)
        print('%s: verify (%s): trial #%d (score %.4f) %s' % (
            PROG, mode, t.number, t.value, ('falls in ' + ', '.join(fell)) if fell else 'walks every scenario'),
            flush=True)
        if chosen is None:
            chosen, chosen_per = t, per
        if not fell:
            chosen, chosen_per = t, per
            break
        notes.append('#%d (score %.4f) fell in %s' % (t.number, t.value, ', '.join(fell)))
    if chosen is None:
        return None
    note = None
    if chosen.number != best.number or notes:
        note = ('verified with the %s backend: %s; %s' % (
            mode, '; '.join(notes), 'chosen: #%d, the best that did not fall there' % chosen.number
            if not fallen_in(chosen_per) else 'none of %d candidates passed, the best is kept' % len(cands)))
        first = best_note(spec, study, best)
        if first:
            note = first + '; ' + note
        print('%s: %s' % (PROG, note), flush=True)
        write_outputs(spec, study, wall, chosen=chosen, note=note)
    # Kept in the study, for --report-only, as long as no trial is added.
    study.set_user_attr('verified', {'number': chosen.number, 'note': note, 'mode': mode,
                                     'trials': len(study.get_trials(deepcopy=False))})
    best = chosen
    try:
        _, start_per = evaluate(spec, start_values(spec), backend=mode, nominal_only=True)
    except TrialFailed as e:
        print('%s: verify (start config): %s' % (PROG, e), file=sys.stderr)
        start_per = {}
    rows = [('start', start_per), ('best', chosen_per)]
    lines = ['Scenarios with the start config and with tune_gait\'s best (trial #%d), %s backend.' % (best.number, mode),
             '', '| scenario | command | start: achieved (steady) | start fell | best: achieved (steady) | best fell |',
             '|---|---|---|---|---|---|']
    fmt = lambda seg: '-' if not seg else '%.3f %.3f %.3f' % (seg['vx'], seg['vy'], seg['wz'])
    for e in spec['scenarios']:
        a, b = rows[0][1].get(e['name']), rows[1][1].get(e['name'])
        segs = max(len(a['segments']) if a else 0, len(b['segments']) if b else 0)
        for i in range(segs):
            sa = a['segments'][i] if a and i < len(a['segments']) else None
            sb = b['segments'][i] if b and i < len(b['segments']) else None
            c = (sa or sb)['command']
            if c['walk_in_place']:
                cmd = 'in place'
            elif c['vx'] == c['vy'] == c['wz'] == 0:
                cmd = 'stop'
            else:
                cmd = '%g %g %g' % (c['vx'], c['vy'], c['wz'])
            if len(a['segments'] if a else []) > 8 and 0 < i < segs - 1:
                continue   # long schedules (start/stop): first and last segment only
            lines.append('| %s | %s | %s | %s | %s | %s |' % (
                e['name'] if i == 0 else '', cmd, fmt(sa and (sa['steady'] or sa['achieved'])),
                ('yes at %.2f s' % a['fall_time'] if a['fell'] else 'no') if a and i == 0 else '',
                fmt(sb and (sb['steady'] or sb['achieved'])),
                ('yes at %.2f s' % b['fall_time'] if b['fell'] else 'no') if b and i == 0 else ''))
    text = '\n'.join(lines) + '\n'
    with open(os.path.join(spec['output'], 'comparison.md'), 'w') as f:
        f.write(text)
    print(text, flush=True)
    return chosen
