#!/usr/bin/python3
"""Largest push survived while walking in place (or walking: --walk), per direction and push phase
(walk_probe, open loop or with --feedback).

The robot steps in place (segment 0,0,0; --walk vx,vy,vphi: walks at that gait velocity) from t = 0; at t_push an impulse I (world frame, N s) hits
base_link's centre of mass over --duration s; the run goes on for --after s. "Survived" = the
simulator's fall flag (tilt > 60 deg or base below half its standing height) stays off.
For each direction and push time the largest survived I is found by bisection on [0, --max] down to
--resolution (assumes survival is monotone in I below the threshold; --check scans below it).

  /usr/bin/python3 lab/experiments/push_bisect.py [--config F] [--preset stiff] [--param C17=0.05]... [--phases 6]
                                                  [--feedback FEEDBACK.yaml] (closed loop, the balance feedback layer)
The push times spread over one cycle of stepping in place (from the config unless --cycle).
"""
import argparse
import json
import sys

import probe

_D = 0.5 ** 0.5  # the diagonals: unit vectors at 45 degrees
DIRS = {"forward": (1, 0, 0), "backward": (-1, 0, 0), "left": (0, 1, 0), "right": (0, -1, 0),
        "forward_left": (_D, _D, 0), "forward_right": (_D, -_D, 0), "backward_left": (-_D, _D, 0),
        "backward_right": (-_D, -_D, 0)}


def survives(impulse, direction, t_push, a, cfg_args):
    ix, iy, iz = (impulse * c for c in DIRS[direction])
    args = ["--segment", "%s,%g" % (a.walk, t_push + a.after),
            "--push", "%g,base_link,%g,%g,%g,%g" % (t_push, ix, iy, iz, a.duration)] + cfg_args
    r = probe.run(args, getattr(a, "config", None) or probe.CONFIG)
    return not r["fell"], r


def gait_cycle(config, cfg_args, walk="0,0,0"):
    """The gait cycle of `config` at gait velocity `walk` [s]: 2 pi / ((C25 + |Vx| C26 + |Vy| C27) x
    time scale / T0) (eq. (24), V~ within its bound)."""
    import yaml
    with open(config) as f:
        c = yaml.safe_load(f)
    vx, vy = (abs(float(x)) for x in walk.split(",")[:2])
    r = probe.run(["--segment", "0,0,0,0.1"] + cfg_args, config)
    step = c.get("C25", 0.09) + vx * c.get("C26", 0.008) + vy * c.get("C27", 0.0)
    return 2 * 3.141592653589793 / (step * r.get("time_scale", 1.0) / c.get("nominal_period", 0.01))


def push_times(t0, cycle, phases):
    """The push times [s]: `phases` of them spread over one gait cycle from t0, to the millisecond."""
    return [round(t0 + k * cycle / phases, 3) for k in range(phases)]


def bisect(direction, t_push, a, cfg_args):
    lo, hi = 0.0, a.max
    ok, _ = survives(hi, direction, t_push, a, cfg_args)
    if ok:
        return hi, None
    while hi - lo > a.resolution + 1e-9:
        mid = round((lo + hi) / 2 / a.resolution) * a.resolution
        if mid <= lo or mid >= hi:
            mid = lo + a.resolution
        ok, _ = survives(mid, direction, t_push, a, cfg_args)
        if ok:
            lo = mid
        else:
            hi = mid
    return lo, hi


def arguments():
    """push_bisect's options (also the defaults compliance.py bisects with)."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", default="")
    ap.add_argument("--param", action="append", default=[])
    ap.add_argument("--dirs", default="forward,backward,left,right",
                    help="comma-separated, of " + ", ".join(DIRS) + " (the diagonals at 45 deg, unit impulse)")
    ap.add_argument("--t0", type=float, default=4.0, help="first push time [s]")
    ap.add_argument("--phases", type=int, default=6, help="push times spread over one gait cycle")
    ap.add_argument("--config", default=probe.CONFIG, help="gait config (default config/nimbro_op_sim.yaml)")
    ap.add_argument("--cycle", type=float, default=0.0, help="gait cycle [s] (default: from the config, eq. (24))")
    ap.add_argument("--duration", type=float, default=0.05)
    ap.add_argument("--after", type=float, default=5.0)
    ap.add_argument("--max", type=float, default=6.0)
    ap.add_argument("--resolution", type=float, default=0.1)
    ap.add_argument("--only-max", action="store_true", help="only test --max in each case: survived or not")
    ap.add_argument("--json", default="")
    ap.add_argument("--feedback", default="", help="closed loop: walk_probe --feedback FILE (config/feedback.yaml format)")
    ap.add_argument("--walk", default="0,0,0", help="gait velocity V~ vx,vy,vphi while pushed (default 0,0,0: in place)")
    return ap


def main():
    a = arguments().parse_args()
    for d in a.dirs.split(","):
        if d not in DIRS:
            raise SystemExit("push_bisect: unknown direction '%s' (known: %s)" % (d, ", ".join(DIRS)))
    cfg_args = (["--preset", a.preset] if a.preset else []) + sum((["--param", p] for p in a.param), []) + \
        (["--feedback", a.feedback] if a.feedback else [])
    if not a.cycle:
        a.cycle = gait_cycle(a.config, cfg_args, a.walk)
    times = push_times(a.t0, a.cycle, a.phases)
    results = {}
    if a.only_max:
        n = ok_n = 0
        fails = []
        for d in a.dirs.split(","):
            for tp in times:
                ok, r = survives(a.max, d, tp, a, cfg_args)
                n += 1
                ok_n += ok
                if not ok:
                    fails.append("%s@%.3f(tau %+.2f)" % (d, tp, r["pushes"][0]["tau"]))
        print("%s: %.2f N s survived in %d of %d cases; falls: %s" % (" ".join(cfg_args) or "(config)", a.max, ok_n, n,
                                                                  " ".join(fails) or "none"), flush=True)
        return 0
    for d in a.dirs.split(","):
        results[d] = []
        for tp in times:
            lo, hi = bisect(d, tp, a, cfg_args)
            _, r = survives(lo, d, tp, a, cfg_args)
            tau = r["pushes"][0]["tau"]
            results[d].append({"t_push": tp, "tau": tau, "survived": lo, "fell_at": hi})
            print("%-14s t_push %.3f s  tau %+.3f  survived %.2f N s  falls at %s" %
                  (d, tp, tau, lo, "%.2f" % hi if hi is not None else ">max"), flush=True)
        s = [x["survived"] for x in results[d]]
        print("%-14s min %.2f  max %.2f N s" % (d, min(s), max(s)), flush=True)
    example = probe.shell(["--segment", "%s,%g" % (a.walk, times[0] + a.after),
                           "--push", "%g,base_link,IX,IY,IZ,%g" % (times[0], a.duration)] + cfg_args)
    print("command per run:", example)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"args": vars(a), "command": example, "results": results}, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
