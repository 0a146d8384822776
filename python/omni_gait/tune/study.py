"""The Optuna study of tune_gait: its workers, resume, early stop, and which trial is best.

Engine: Optuna (Debian's python3-optuna), TPE sampler with the spec's seed. The first trial is the
start config itself (the "before" figures). `workers` worker processes share one study in the
spec's storage: an SQLite file on this machine, or a database server URL (for example
postgresql://user:password@host/db, Debian's PostgreSQL and python3-psycopg2): the same command on
several machines then joins their workers to one study. `trials` is the study's total: a stopped
search resumes where it stopped when the command is run again; trials that were interrupted
(Ctrl-C, a killed worker, detected by Optuna's heartbeat) are run again with the same parameters,
no finished trial is lost. A trial is deterministic: the same parameters always get the same score.

Early stop (`early_stop: true`): after the calibration and after each scenario run, a trial stops
(Optuna state PRUNED, with the reason and its score bound as its intermediate value) when it can no
longer become the best trial chosen by best_trial(): it fell while a complete trial without a fall exists,
or even a perfect rest (every scenario not yet run scoring `speed`, its largest possible score, on
every robot) cannot beat the best candidate's score (and cannot change which trials are candidates:
a trial that has not fallen is never stopped by its bound while every complete trial fell, nor,
with min_max_velocity, before its calibration while no trial reaches it). A trial that runs to its
end is scored exactly as without early stop (the same runs in the same order); which trials stop
depends on the best score at the time, so on the order the workers finish. Stopped trials count
towards `trials`.
"""
import hashlib
import os
import signal
import time

from .spec import MAXV_KEYS
from .trial import TrialFailed, evaluate, fallen_in


def quiet_optuna():
    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def make_storage(url):
    quiet_optuna()
    from optuna.storages import RDBStorage, RetryFailedTrialCallback
    kwargs = {'connect_args': {'timeout': 60}} if url.startswith('sqlite') else {'pool_pre_ping': True}
    return RDBStorage(url, engine_kwargs=kwargs, heartbeat_interval=5, grace_period=30,
                      failed_trial_callback=RetryFailedTrialCallback(max_retry=3))


def open_study(spec, create, wid=0):
    """The study. Worker `wid` (> 0) samples with a seed of the spec's seed, its host, process and
    number, so that parallel workers, here or on other machines, do not propose the same
    parameters (which trial gets which parameters then depends on timing; a trial's score does not)."""
    optuna = quiet_optuna()
    import warnings
    warnings.filterwarnings('ignore', category=optuna.exceptions.ExperimentalWarning)
    storage = make_storage(spec['storage'])
    seed = spec['seed']
    if wid:
        key = '%d/%s/%d/%d' % (spec['seed'], os.uname()[1], os.getpid(), wid)
        seed = int(hashlib.sha256(key.encode()).hexdigest()[:8], 16) % (2 ** 31)
    if spec['sampler'] == 'cmaes':   # local search from the start config, step sigma0 in parameter units
        sampler = optuna.samplers.CmaEsSampler(x0=start_values(spec), sigma0=spec['sigma0'], seed=seed,
                                               warn_independent_sampling=False)
    else:
        sampler = optuna.samplers.TPESampler(seed=seed, n_startup_trials=10, multivariate=True,
                                             constant_liar=True, warn_independent_sampling=False)
    if create:
        return optuna.create_study(study_name=spec['study'], storage=storage, sampler=sampler,
                                   direction='maximize', load_if_exists=True)
    return optuna.load_study(study_name=spec['study'], storage=storage, sampler=sampler)


def counted(t):
    """A trial that counts towards `trials`: scored, stopped early, or failed for a reason of its own
    (not an interruption, which is run again)."""
    import optuna
    S = optuna.trial.TrialState
    if t.state in (S.COMPLETE, S.PRUNED):
        return True
    return t.state == S.FAIL and 'fail_reason' in t.user_attrs and t.user_attrs['fail_reason'] != 'interrupted'


def suggest(trial, spec):
    params = {}
    for name, b in spec['parameters'].items():
        if b['step']:
            params[name] = trial.suggest_float(name, b['low'], b['high'], step=b['step'])
        else:
            params[name] = trial.suggest_float(name, b['low'], b['high'], log=b['log'])
    return params


def feedback_start(spec, name):
    """The start value of feedback parameter `name` (feedback/...): the start's feedback map, else the
    feedback's default."""
    d = spec['start'].get('feedback') or {}
    for p in name.split('/')[1:]:
        d = d.get(p) if isinstance(d, dict) else None
    return d if isinstance(d, (int, float)) and not isinstance(d, bool) else spec['feedback_ranges'][name][4]


def start_values(spec):
    v = {}
    for name, b in spec['parameters'].items():
        if name in MAXV_KEYS:
            axis = name.split('/')[1]   # the start config's, else the robot's (its description, else gait_node's)
            x = (spec['start'].get('max_velocity') or {}).get(axis)
            if x is None:
                x = spec['base_robot'].max_velocity()[axis]
        else:
            x = spec['start'].get(name, spec['ranges'][name][4]) if name in spec['ranges'] else feedback_start(spec, name)
        v[name] = min(max(float(x), b['low']), b['high'])
    return v


def warm_start_params(spec):
    """The parameters of the `best` scored trials of the warm_start study, on this spec's search
    space: parameters it did not search come from the start config, values are clipped to the bounds.
    They are queued after the start config and scored with this spec's scenarios and objective."""
    ws = spec['warm_start']
    if not ws:
        return []
    optuna = quiet_optuna()
    try:
        old = optuna.load_study(study_name=ws['study'], storage=ws['storage'])
    except Exception as e:  # noqa: BLE001
        raise RuntimeError('warm_start: cannot load study %r from %s: %s' % (ws['study'], ws['storage'], e))
    done = sorted((t for t in old.get_trials(deepcopy=False) if t.state == optuna.trial.TrialState.COMPLETE),
                  key=lambda t: -t.value)[:ws['best']]
    start = start_values(spec)
    out = []
    for t in done:
        p = {n: min(max(float(t.params.get(n, start[n])), b['low']), b['high']) for n, b in spec['parameters'].items()}
        if p not in out:
            out.append(p)
    return out


def prepare(spec, study):
    """Enqueues the start config as the first trial, and trials interrupted by Ctrl-C again."""
    import optuna
    trials = study.get_trials(deepcopy=False)
    if not trials:
        study.enqueue_trial(start_values(spec), user_attrs={'start_config': True})
        for params in warm_start_params(spec):
            study.enqueue_trial(params, user_attrs={'warm_start': True})
        return
    retried = {t.user_attrs.get('retry_of') for t in trials}
    for t in trials:
        if (t.state == optuna.trial.TrialState.FAIL and t.user_attrs.get('fail_reason') == 'interrupted'
                and t.number not in retried and t.params):
            attrs = {'retry_of': t.number}
            if t.user_attrs.get('start_config'):
                attrs['start_config'] = True
            study.enqueue_trial(t.params, user_attrs=attrs)


class EarlyStop(Exception):
    """A trial that can no longer become the chosen best (early_stop)."""


def stop_reason(spec, study, bound, fallen, calibrated):
    """Why a running trial, with score bound `bound` (score_bound()), what it fell in so far
    (`fallen`) and its calibrated speeds, can no longer become best_trial(): a line, or None."""
    pool, feasible = candidates(study, spec)
    if not pool:
        return None
    top = max(pool, key=lambda t: (t.value, -t.number))
    if feasible and fallen:
        return 'fell (%s) while trial #%d has no fall' % (', '.join(fallen), top.number)
    if not feasible and not fallen:
        return None   # it would be the first trial without a fall: the best whatever its score
    mmv = spec.get('min_max_velocity')
    if feasible and mmv:
        pool_fast = all(fast_enough(spec, t) for t in pool)
        me_fast = all(calibrated.get(a) is not None and abs(calibrated[a]) >= v for a, v in mmv.items())
        if not pool_fast and me_fast:
            return None   # the first fast enough without a fall: the best whatever its score
        if pool_fast and not me_fast:
            return 'calibrated max_velocity below min_max_velocity while trial #%d reaches it' % top.number
    if bound < top.value - 1e-12 * max(1.0, abs(top.value)):
        return 'its score can reach at most %.4f, below trial #%d (%.4f)' % (bound, top.number, top.value)
    return None


def worker(spec, wid):
    """One worker process: runs trials until the study holds `trials` counted ones."""
    import optuna

    def on_interrupt(signum, frame):
        # Once: Ctrl-C reaches the worker (the process group) and the main process then sends
        # SIGTERM; a second KeyboardInterrupt inside optuna's bookkeeping of the first would leave
        # the running trial RUNNING in the study instead of recorded as interrupted.
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_interrupt)
    signal.signal(signal.SIGINT, on_interrupt)
    study = open_study(spec, create=False, wid=wid + 1)
    me = '%s/%d' % (os.uname()[1], wid)

    def objective(trial):
        params = suggest(trial, spec)
        trial.set_user_attr('worker', me)
        t0 = time.time()
        stop = None
        if spec['early_stop'] and not trial.user_attrs.get('start_config'):   # the start's figures are kept whole
            def stop(bound, fallen, calibrated, runs):
                why = stop_reason(spec, study, bound, fallen, calibrated)
                if why:
                    trial.report(bound, runs)
                    raise EarlyStop('after %d run%s: %s' % (runs, '' if runs == 1 else 's', why))
        try:
            score, per = evaluate(spec, params, stop=stop)
        except EarlyStop as e:
            trial.set_user_attr('fail_reason', 'stopped early %s' % e)
            trial.set_user_attr('seconds', round(time.time() - t0, 3))
            raise optuna.TrialPruned(str(e))
        except TrialFailed as e:
            trial.set_user_attr('fail_reason', str(e))
            trial.set_user_attr('seconds', round(time.time() - t0, 3))
            raise
        except KeyboardInterrupt:
            trial.set_user_attr('fail_reason', 'interrupted')
            raise
        except Exception as e:  # noqa: BLE001 - a broken trial is a failed trial, not a failed search
            trial.set_user_attr('fail_reason', '%s: %s' % (type(e).__name__, e))
            trial.set_user_attr('seconds', round(time.time() - t0, 3))
            raise TrialFailed(str(e))
        trial.set_user_attr('seconds', round(time.time() - t0, 3))
        trial.set_user_attr('feasible', not fallen_in(per))
        trial.set_user_attr('scenarios', per)
        return score

    try:
        while True:
            trials = study.get_trials(deepcopy=False)
            running = sum(1 for t in trials if t.state == optuna.trial.TrialState.RUNNING)
            if sum(1 for t in trials if counted(t)) + running >= spec['trials']:
                return 0
            study.optimize(objective, n_trials=1, catch=(TrialFailed,))
    except KeyboardInterrupt:
        # A trial of this worker still RUNNING (interrupted outside the objective): interrupted.
        for t in study.get_trials(deepcopy=False):
            if t.state == optuna.trial.TrialState.RUNNING and t.user_attrs.get('worker') == me:
                study._storage.set_trial_user_attr(t._trial_id, 'fail_reason', 'interrupted')
                study._storage.set_trial_state_values(t._trial_id, optuna.trial.TrialState.FAIL)
        return 130

def fast_enough(spec, t):
    """Whether trial t's calibrated max_velocity reaches the spec's min_max_velocity on every axis."""
    cal = (t.user_attrs.get('scenarios') or {}).get('_calibration') or {}
    return all(cal.get(a) is not None and abs(cal[a]) >= v for a, v in spec['min_max_velocity'].items())


def candidates(study, spec=None):
    """The complete trials the best is chosen from: those without a fall (all of them when every
    trial fell) and, with the spec's min_max_velocity, of those the ones as fast as that (all
    without a fall when none is). Returns (trials, whether they are without a fall)."""
    import optuna
    done = [t for t in study.get_trials(deepcopy=False) if t.state == optuna.trial.TrialState.COMPLETE]
    feasible = [t for t in done if t.user_attrs.get('feasible')]
    if spec and spec.get('min_max_velocity'):
        feasible = [t for t in feasible if fast_enough(spec, t)] or feasible
    return feasible or done, bool(feasible)


def best_trial(study, spec=None):
    """The best of candidates(): (trial, feasible), or (None, False) without a complete trial."""
    pool, feasible = candidates(study, spec)
    if not pool:
        return None, False
    return max(pool, key=lambda t: (t.value, -t.number)), feasible


def best_note(spec, study, best):
    """The header line that says why `best` is not the highest score, or None."""
    if best is None or not spec.get('min_max_velocity'):
        return None
    import optuna
    done = [t for t in study.get_trials(deepcopy=False) if t.state == optuna.trial.TrialState.COMPLETE
            and t.user_attrs.get('feasible')]
    top = max(done, key=lambda t: (t.value, -t.number)) if done else None
    want = ', '.join('%s >= %g' % (a, v) for a, v in spec['min_max_velocity'].items())
    if not fast_enough(spec, best):
        return 'min_max_velocity (%s): no trial without a fall reaches it; kept the best' % want
    if top is None or top.number == best.number:
        return None
    cal = (top.user_attrs.get('scenarios') or {}).get('_calibration') or {}
    return ('chosen #%d: the best without a fall whose calibrated max_velocity reaches min_max_velocity (%s); '
            'the top score #%d (%.4f) reaches only %s' % (
                best.number, want, top.number, top.value,
                ', '.join('%s %.3f' % (a, cal.get(a) or 0.0) for a in spec['min_max_velocity'])))


def start_trial(study):
    import optuna
    for t in study.get_trials(deepcopy=False):
        if t.user_attrs.get('start_config') and t.state == optuna.trial.TrialState.COMPLETE:
            return t
    return None
