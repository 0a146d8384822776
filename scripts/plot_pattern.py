#!/usr/bin/env python3
"""Plots the motion pattern of the right leg over one gait cycle, like Fig. 4 of the paper:
leg lifting (top), leg swing (centre) and lateral hip swing (bottom), with the support exchanges
(solid) and the swing start and stop timings Ct0, Ct1 (dashed).

usage: plot_pattern.py GAIT_PATTERN_BINARY OUT.png [--config FILE] [--gait-velocity 1,0,0]
"""
import argparse
import csv
import io
import math
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

TABLE1 = {"C1": 0.02, "C2": 0.1, "C3": 0.02, "Ct0": 0.0, "Ct1": 2.3876, "C18": 0.0, "C19": 0.0}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("out")
    ap.add_argument("--config")
    ap.add_argument("--gait-velocity", default="1,0,0")
    a = ap.parse_args()
    cfg = dict(TABLE1)
    cmd = [a.binary, "--pure", "--gait-velocity", a.gait_velocity, "--ticks", "400"]
    if a.config:
        cmd += ["--config", a.config]
        with open(a.config) as f:
            cfg.update(yaml.safe_load(f) or {})
    rows = list(csv.DictReader(io.StringIO(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)))
    # The last full cycle: from the last wrap of tau backwards to the previous one.
    wraps = [i for i in range(1, len(rows)) if float(rows[i]["tau"]) < float(rows[i - 1]["tau"])]
    if len(wraps) < 2:
        sys.exit("plot_pattern: fewer than two gait cycles in the output")
    cycle = rows[wraps[-2]:wraps[-1]]
    tau = [float(r["tau"]) for r in cycle]
    vx = float(cycle[0]["Vx"])
    lean = vx * (cfg["C18"] if vx >= 0 else cfg["C19"])
    lift = [float(r["r_eta"]) - cfg["C1"] for r in cycle]
    swing = [float(r["r_leg_pitch"]) - cfg["C3"] - lean for r in cycle]
    # Right leg: leg roll = -C2 + hip swing (+ swing roll and lean roll, zero for Vy = Vphi = 0).
    hip = [float(r["r_leg_roll"]) + cfg["C2"] for r in cycle]
    fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, y, title in zip(axes, [lift, swing, hip],
                            ["leg lifting: eta - C1 [1]", "leg swing: leg pitch - C3 [rad]",
                             "lateral hip swing [rad]"]):
        ax.plot(tau, y, "k-")
        for x in (-math.pi, 0.0, math.pi):
            ax.axvline(x, color="tab:blue", lw=1.2)
        for x in (cfg["Ct0"], cfg["Ct1"]):
            ax.axvline(x, color="tab:red", ls="--", lw=1)
        ax.axhline(0, color="0.7", lw=0.6)
        ax.set_title(title, fontsize=10)
    axes[-1].set_xlabel("motion phase tau [rad] (right leg; solid: support exchange, dashed: Ct0, Ct1)")
    fig.suptitle(f"Motion pattern of the right leg, gait velocity ({a.gait_velocity})")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
