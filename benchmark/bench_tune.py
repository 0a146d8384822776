#!/usr/bin/env python3
"""bench_tune: tune_gait's throughput with and without early stop, on the same trials.

    source scripts/env.sh
    benchmark/bench_tune.py [--spec lab/studies/gait_robust/nimbro_op_sim_robust_a.yaml]
                            [--trials-csv lab/studies/gait_robust/records/nimbro_op_sim_robust_a_trials.csv]
                            [--trials 30] [--workers 2] [--rounds 1] [--modes plain,early]

Wall time depends on the machine's load (printed); the CPU seconds per trial (tune_gait, its
workers and their walk_probe runs) much less.

Each round runs `tune_gait SPEC --workers W --verify none` once per mode (plain: as the spec says,
early: with --early-stop) on a new study that holds the same queue: the spec's start config and
then the parameters of the first --trials rows of --trials-csv (a search's trials.csv, in trial
order), so both modes score the same parameter sets. Printed per run: wall time, trials per hour,
trials scored and stopped early (after how many runs), the best trial and its score; at the end, per
parameter set scored in both modes, whether the scores are identical to the last bit (they must
be: early stop only leaves runs out) and whether both modes chose the same best (they must: a
stopped trial could not have become it).
"""
import argparse
import csv
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

PKG = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
TUNE = os.path.join(PKG, 'scripts', 'tune_gait')


def load_tune():
    """tune_gait's functions used here, from the package omni_gait.tune."""
    import types
    from omni_gait.tune import spec, study
    return types.SimpleNamespace(load_spec=spec.load_spec, no_overrides=spec.no_overrides, open_study=study.open_study,
                                 start_values=study.start_values)


def queue(tg, spec_path, storage, rows):
    """A new study in `storage` holding the start config and `rows` (parameter dicts), in order."""
    spec = tg.load_spec(spec_path, tg.no_overrides(storage=storage, verify='none'))
    study = tg.open_study(spec, create=True)
    study.enqueue_trial(tg.start_values(spec), user_attrs={'start_config': True})
    for p in rows:
        study.enqueue_trial(p)
    return spec


def main(argv):
    ap = argparse.ArgumentParser(prog='bench_tune', description=__doc__.split('\n')[0])
    ap.add_argument('--spec', default=os.path.join(PKG, 'tune', 'nimbro_op_sim_robust_a.yaml'))
    ap.add_argument('--trials-csv', default=os.path.join(PKG, 'tune', 'results', 'nimbro_op_sim_robust_a_trials.csv'))
    ap.add_argument('--trials', type=int, default=30, help='parameter sets after the start config')
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--rounds', type=int, default=1)
    ap.add_argument('--modes', default='plain,early')
    args = ap.parse_args(argv)
    tg = load_tune()
    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    with open(args.trials_csv) as f:
        table = list(csv.DictReader(f))
    names = list(tg.load_spec(args.spec, tg.no_overrides(verify='none'))['parameters'])
    rows = []
    for r in table:
        if r.get('start_config') == 'True' or r['number'] == '0':
            continue
        if all(r.get(n) not in (None, '') for n in names):
            rows.append({n: float(r[n]) for n in names})
        if len(rows) == args.trials:
            break
    if len(rows) < args.trials:
        print('bench_tune: %s has %d parameter sets, not %d' % (args.trials_csv, len(rows), args.trials), file=sys.stderr)
        return 2
    modes = args.modes.split(',')
    print('bench_tune: %s, %d trials (the start config and the first %d of %s), %d workers, %d round(s), load %s' % (
        os.path.relpath(args.spec, PKG), args.trials + 1, args.trials, os.path.relpath(args.trials_csv, PKG),
        args.workers, args.rounds, ' '.join('%.2f' % x for x in os.getloadavg())), flush=True)
    scores = {m: {} for m in modes}   # mode -> params key -> list of scores
    best = {m: [] for m in modes}
    rates = {m: [] for m in modes}
    cpus = {m: [] for m in modes}   # CPU seconds per trial (all processes): less sensitive to load
    for rnd in range(args.rounds):
        for mode in modes:
            tmp = tempfile.mkdtemp(prefix='omni_gait_bench_tune_')
            try:
                db = 'sqlite:///' + os.path.join(tmp, 'bench.db')
                spec = queue(tg, args.spec, db, rows)
                cmd = [sys.executable, TUNE, args.spec, '--storage', db, '--output', os.path.join(tmp, 'out'),
                       '--trials', str(args.trials + 1), '--workers', str(args.workers), '--verify', 'none',
                       '--quiet'] + (['--early-stop'] if mode == 'early' else [])
                t0 = time.time()
                r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
                wall = time.time() - t0
                r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)   # tune_gait, workers, walk_probe
                if p.returncode != 0:
                    print('bench_tune: tune_gait failed (%d): %s' % (p.returncode, p.stderr.strip()), file=sys.stderr)
                    return 1
                study = tg.open_study(spec, create=False)
                trials = study.get_trials(deepcopy=False)
                S = optuna.trial.TrialState
                done = [t for t in trials if t.state == S.COMPLETE]
                pruned = [t for t in trials if t.state == S.PRUNED]
                with open(os.path.join(tmp, 'out', 'summary.json')) as f:
                    summ = json.load(f)
                b = summ['best']
                for t in done:
                    scores[mode].setdefault(json.dumps(t.params, sort_keys=True), []).append(t.value)
                best[mode].append((json.dumps(b['params'], sort_keys=True), b['score'], b['feasible']))
                rate = 3600.0 * len(trials) / wall
                rates[mode].append(rate)
                cpus[mode].append(cpu / len(trials))
                stopped_after = [int(t.user_attrs.get('fail_reason', 'after 0 ').split('after ')[1].split(' ')[0])
                                 for t in pruned]
                print('round %d %-5s: %6.1f s wall, %6.1f trials/hour (%.1f s per trial and worker), CPU %.1f s per '
                      'trial, %d scored, %d stopped early (after %s runs), best %s %.6f%s; load %s' % (
                          rnd + 1, mode, wall, rate, wall * args.workers / len(trials), cpu / len(trials), len(done),
                          len(pruned),
                          ','.join(map(str, stopped_after)) or '-', 'trial #%d' % b['number'], b['score'],
                          '' if b['feasible'] else ' (fell)', ' '.join('%.2f' % x for x in os.getloadavg())),
                      flush=True)
            finally:
                shutil.rmtree(tmp, ignore_errors=True)
    if len(modes) > 1:
        a, c = modes[0], modes[1]
        common = set(scores[a]) & set(scores[c])
        same = sum(1 for k in common if len(set(scores[a][k] + scores[c][k])) == 1)
        print('parameter sets scored in both modes: %d, identical scores: %d, different: %d' % (
            len(common), same, len(common) - same))
        print('best: %s' % ('the same parameters and score in every run' if len(set(best[a] + best[c])) == 1
                            else 'DIFFERENT: %r' % (best,)))
        ra, rc = sum(rates[a]) / len(rates[a]), sum(rates[c]) / len(rates[c])
        print('throughput: %s %.1f, %s %.1f trials/hour: x%.2f' % (a, ra, c, rc, rc / ra))
        ca, cc = sum(cpus[a]) / len(cpus[a]), sum(cpus[c]) / len(cpus[c])
        print('CPU per trial: %s %.2f s, %s %.2f s: x%.2f fewer' % (a, ca, c, cc, ca / cc))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
