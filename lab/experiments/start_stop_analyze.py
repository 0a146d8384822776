#!/usr/bin/python3
"""Per segment of a start/stop walk_probe --trace: when V reached 0, when stopping began, when the engine
halted and for how long before the restart, and the trunk sway (roll, pitch, lateral speed vy) at the restart.
  /usr/bin/python3 lab/experiments/start_stop_analyze.py TRACE.csv   (odd segments are the stops)
"""
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
segs = {}
for r in rows: segs.setdefault(int(r['segment']), []).append(r)
for k in sorted(segs):
    rs = segs[k]
    t0 = float(rs[0]['t']) - 0.01
    st = [int(r['state']) for r in rs]
    if k % 2 == 1:  # stop
        # time V reached 0, time stopping began, time halted
        tv0 = next((float(r['t']) for r in rs if abs(float(r['Vx'])) < 1e-12), None)
        tstop = next((float(r['t']) for r in rs if int(r['state']) == 3), None)
        thalt = next((float(r['t']) for r in rs if int(r['state']) == 0), None)
        last = rs[-1]
        # sway at end of stop segment: max |roll| and |pitch| over last 0.5 s, and roll rate
        tail = [r for r in rs if float(r['t']) > float(last['t']) - 0.5]
        print("stop %2d t0 %.2f  V=0 at +%s  stopping +%s  halted +%s (halted for %s s)  end state %d blend %.2f tau %.2f  last0.5s max|roll| %.3f max|pitch| %.3f  end roll %.3f pitch %.3f vy %.3f" % (
            k, t0, "%.2f" % (tv0 - t0) if tv0 else "-", "%.2f" % (tstop - t0) if tstop else "-",
            "%.2f" % (thalt - t0) if thalt else "-", "%.2f" % (float(last['t']) - thalt) if thalt else "-",
            int(last['state']), float(last['blend']), float(last['tau']),
            max(abs(float(r['roll'])) for r in tail), max(abs(float(r['pitch'])) for r in tail),
            float(last['roll']), float(last['pitch']), float(last['vy'])))
    else:
        mt = max(float(r['tilt']) for r in rs)
        print("walk %2d t0 %.2f  start state %d blend %.2f tau %.2f  max tilt %.3f  end t %.2f" % (k, t0, int(rs[0]['state']), float(rs[0]['blend']), float(rs[0]['tau']), mt, float(rs[-1]['t'])))
