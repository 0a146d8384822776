#!/usr/bin/python3
"""Commanded against measured hip pitch and knee of the right leg, like Fig. 5 of the paper.

  scripts/plot_tracking.py TRACE.csv OUT.png [--t0 S] [--t1 S] [--title TEXT]

TRACE.csv is a walk_probe --trace file (columns t, r_hip_pitch_cmd, r_hip_pitch, r_knee_cmd,
r_knee); "tx" is the target the gait engine sent for each control tick, "rx" the angle the servo
measured at the end of that tick. Needs Debian's python3-matplotlib (/usr/bin/python3).
"""
import argparse
import csv
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--t0", type=float, default=None, help="first time shown [s] (default: 3 s before the end)")
    ap.add_argument("--t1", type=float, default=None, help="last time shown [s] (default: the end)")
    ap.add_argument("--title", default="Right leg during forward walking at full gait velocity (simulation, compliance slope 32)")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.trace)))
    if not rows:
        raise SystemExit("plot_tracking: empty trace " + a.trace)
    t_end = float(rows[-1]["t"])
    t1 = a.t1 if a.t1 is not None else t_end
    t0 = a.t0 if a.t0 is not None else t1 - 3.0
    rows = [r for r in rows if t0 <= float(r["t"]) <= t1]
    t = [float(r["t"]) for r in rows]
    deg = 180.0 / math.pi
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax, joint, name in ((axes[0], "r_hip_pitch", "right hip pitch"), (axes[1], "r_knee", "right knee")):
        cmd = [float(r[joint + "_cmd"]) * deg for r in rows]
        meas = [float(r[joint]) * deg for r in rows]
        err = [c - m for c, m in zip(cmd, meas)]
        rms = math.sqrt(sum(e * e for e in err) / len(err))
        ax.plot(t, cmd, color="tab:blue", lw=1.6, label="tx (commanded)")
        ax.plot(t, meas, color="tab:red", lw=1.6, ls="--", label="rx (measured)")
        ax.set_ylabel(name + " [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8, ncol=2)
        ax.text(0.01, 0.04, "RMS tx - rx = %.1f deg, max %.1f deg" % (rms, max(abs(e) for e in err)),
                transform=ax.transAxes, fontsize=8, bbox=dict(facecolor="white", alpha=0.8, lw=0))
    axes[1].set_xlabel("time [s]")
    axes[0].set_title(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
