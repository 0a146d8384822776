#!/usr/bin/env python3
"""Writes scenarios/bumps.yaml: walking forward at 0.2 m/s for 30 s over a floor of random
bumps up to 5 mm high (the feedback issue's "floor of random 5 mm bumps").

    scenarios/make_bumps.py [--seed 1] [--count 120] [--max-height 0.005] > scenarios/bumps.yaml

The bumps are static boxes (world.obstacles): heights uniform in [max/2, max] (2.5-5 mm), square footprints of
3-8 cm with a random yaw, centres uniform over x in [0.25, 7.0] m and y in [-0.4, 0.4] m (the path of
30 s at 0.2 m/s and its drift), drawn with Python's random.Random(seed): the same seed, the same file.
"""
import argparse
import random


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--count', type=int, default=120)
    ap.add_argument('--max-height', type=float, default=0.005, help='[m]; the least is half of it')
    a = ap.parse_args()
    rnd = random.Random(a.seed)
    print('# Walking forward at 0.2 m/s for 30 s (after 2 s stepping in place) over a floor of %d random'
          % a.count)
    print('# bumps %.1f-%.1f mm high, 3-8 cm square, randomly turned, over x 0.25-7 m, y -0.4-0.4 m.'
          % (a.max_height * 500, a.max_height * 1000))
    print('# Generated: scenarios/make_bumps.py --seed %d --count %d --max-height %g (do not edit by hand).'
          % (a.seed, a.count, a.max_height))
    print('duration: 32.0')
    print('world:')
    print('  obstacles:')
    for i in range(a.count):
        h = round(rnd.uniform(a.max_height / 2, a.max_height), 4)  # the centre at h / 2 exactly: on the floor
        w = rnd.uniform(0.03, 0.08)
        x, y = rnd.uniform(0.25, 7.0), rnd.uniform(-0.4, 0.4)
        yaw = rnd.uniform(-3.14159, 3.14159)
        print('    - {name: bump%d, size: [%.4f, %.4f, %.4f], position: [%.4f, %.4f, %.5f], rpy: [0, 0, %.4f]}'
              % (i, w, w, h, x, y, h / 2, yaw))
    print('commands:')
    print('  - {at: 0.0, walk_in_place: true}')
    print('  - {at: 2.0, vx: 0.2}')
    print('report: /tmp/omni_gait_scenarios/bumps.json')


if __name__ == '__main__':
    main()
