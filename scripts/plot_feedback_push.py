#!/usr/bin/python3
"""A push, open loop against the balance feedback, like the paper's Fig. 5 for the trunk: the fused
pitch of the trunk around a forward push, with the feedback's learned limit-cycle reference, and the
sagittal corrections the feedback made (hip, ankle, support foot, arms, step length, and the step
timing when it acts).

  scripts/plot_feedback_push.py OPEN.csv FEEDBACK.csv OUT.png [--push T] [--t0 S] [--t1 S] [--title TEXT]

OPEN.csv and FEEDBACK.csv are walk_probe --trace files of the same run without and with --feedback
(columns t, fused_pitch, ref_pitch, fb_leg_pitch, fb_foot_pitch, fb_support_foot_pitch, fb_arm_pitch,
fb_step_sagittal, fb_phase_rate), e.g.
  walk_probe --config config/nimbro_op_sim.yaml --segment 0,0,0,17 --push 12,base_link,2.6,0,0,0.05 --trace OPEN.csv
  walk_probe --config config/nimbro_op_sim.yaml --segment 0,0,0,17 --push 12,base_link,2.6,0,0,0.05 \
      --feedback test/fixtures/feedback_sagittal.yaml --trace FEEDBACK.csv
(docs/figures/feedback_push.png: these two, then this script with OPEN.csv FEEDBACK.csv docs/figures/feedback_push.png).
Needs Debian's python3-matplotlib (/usr/bin/python3).
"""
import argparse
import csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    rows = list(csv.DictReader(open(path)))
    if not rows:
        raise SystemExit("plot_feedback_push: empty trace " + path)
    keys = ("t", "fused_pitch", "ref_pitch", "fb_leg_pitch", "fb_foot_pitch", "fb_support_foot_pitch",
            "fb_arm_pitch", "fb_step_sagittal", "fb_phase_rate")
    missing = [k for k in keys if k not in rows[0]]
    if missing:
        raise SystemExit("plot_feedback_push: %s has no column %s (a walk_probe --trace of an older build?)"
                         % (path, ", ".join(missing)))
    return {k: [float(r[k]) for r in rows] for k in keys}


def window(d, t0, t1):
    idx = [i for i, t in enumerate(d["t"]) if t0 <= t <= t1]
    return {k: [v[i] for i in idx] for k, v in d.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("open")
    ap.add_argument("feedback")
    ap.add_argument("out")
    ap.add_argument("--push", type=float, default=12.0, help="push time [s] (a line)")
    ap.add_argument("--t0", type=float, default=11.0)
    ap.add_argument("--t1", type=float, default=15.0)
    ap.add_argument("--title", default="Forward push of 2.6 N s while stepping in place at 12 s (simulation)")
    a = ap.parse_args()
    o = window(read(a.open), a.t0, a.t1)
    f = window(read(a.feedback), a.t0, a.t1)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 2.2]})
    ax1.plot(o["t"], o["fused_pitch"], color="tab:red", label="fused pitch, open loop (falls)")
    ax1.plot(f["t"], f["fused_pitch"], color="tab:blue", label="fused pitch, with feedback_sagittal.yaml")
    ax1.plot(f["t"], f["ref_pitch"], color="tab:blue", linestyle="--", linewidth=1,
             label="learned limit-cycle reference")
    ax1.set_ylabel("fused pitch [rad] (+ forward)")
    ax1.set_ylim(-0.4, 0.6)
    ax2.plot(f["t"], f["fb_leg_pitch"], label="hip: leg pitch offset")
    ax2.plot(f["t"], f["fb_foot_pitch"], label="ankle: foot pitch offset")
    ax2.plot(f["t"], f["fb_support_foot_pitch"], label="support foot: pitch offset (times s(t))")
    ax2.plot(f["t"], f["fb_arm_pitch"], label="arms: pitch offset")
    ax2.plot(f["t"], f["fb_step_sagittal"], label="step: sagittal swing offset")
    if any(v != 0.0 for v in f["fb_phase_rate"]):   # a set without step timing: no line of zeros
        ax2.plot(f["t"], f["fb_phase_rate"], color="black", linewidth=1,
                 label="step timing: relative phase rate change [1]")
    ax2.set_ylabel("correction [rad]")
    ax2.set_xlabel("t [s]")
    for ax in (ax1, ax2):
        ax.axvline(a.push, color="gray", linewidth=0.8)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    ax1.set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
