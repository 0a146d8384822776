#!/usr/bin/python3
"""The trunk's path on the floor (x, y of base_link) from a walk_probe --trace file, one colour per segment.

  scripts/plot_path.py TRACE.csv OUT.png [--labels "forward;sideways;..."] [--title TEXT] [--arrows S]

Segments come from the trace's `segment` column; --labels names them in order (separated by ";"). Arrows show the
heading every --arrows seconds (default 2). A fall (trace ending early) is not detected here: pass
the walk_probe summary in --title if needed. Needs Debian's python3-matplotlib (/usr/bin/python3).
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
    ap.add_argument("--labels", default="")
    ap.add_argument("--title", default="Trunk path on the floor (base_link, simulation, open loop)")
    ap.add_argument("--arrows", type=float, default=2.0)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.trace)))
    if not rows:
        raise SystemExit("plot_path: empty trace " + a.trace)
    labels = [s.strip() for s in a.labels.split(";")] if a.labels else []
    segs = {}
    for r in rows:
        segs.setdefault(int(r.get("segment", 0)), []).append(r)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(figsize=(8, 7))
    for k in sorted(segs):
        rs = segs[k]
        x = [float(r["x"]) for r in rs]
        y = [float(r["y"]) for r in rs]
        t0, t1 = float(rs[0]["t"]), float(rs[-1]["t"])
        name = labels[k] if k < len(labels) else "segment %d" % k
        ax.plot(x, y, color=colors[k % len(colors)], lw=1.5, label="%s (%.0f-%.0f s)" % (name, t0 - 0.01, t1))
    # Heading arrows.
    next_t = 0.0
    L = 0.08
    for r in rows:
        t = float(r["t"])
        if t + 1e-9 >= next_t:
            x, y, yaw = float(r["x"]), float(r["y"]), float(r["yaw"])
            ax.annotate("", xy=(x + L * math.cos(yaw), y + L * math.sin(yaw)), xytext=(x, y),
                        arrowprops=dict(arrowstyle="->", color="0.3", lw=0.8))
            next_t += a.arrows
    ax.plot(float(rows[0]["x"]), float(rows[0]["y"]), "ko", ms=6, label="start")
    ax.plot(float(rows[-1]["x"]), float(rows[-1]["y"]), "ks", ms=6, label="end (t = %.1f s)" % float(rows[-1]["t"]))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
