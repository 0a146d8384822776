#!/usr/bin/env python3
"""lab's smoke test (lab/lab.test, run by scripts/test.sh with the package's tests; nothing of the
product reads lab/): the studies' scenario families are generated from their templates, every study's
search spec loads as tune_gait loads it, and a study's record still matches what tune_gait draws."""
import glob
import json
import math
import os
import subprocess
import sys
import unittest

import yaml

LAB = os.path.dirname(os.path.realpath(__file__))
PKG = os.path.dirname(LAB)


def load_tune():
    """tune_gait's modules (the package omni_gait.tune) as one namespace."""
    import types
    from omni_gait.tune import randomize, spec
    ns = {}
    for mod in (spec, randomize):
        ns.update((k, v) for k, v in vars(mod).items() if not k.startswith('__'))
    return types.SimpleNamespace(**ns)


class Lab(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The families first: the specs name their files.
        cls.templates = sorted(glob.glob(os.path.join(LAB, 'studies', '*', 'scenario_families.yaml')))
        subprocess.check_call([sys.executable, os.path.join(LAB, 'generate_scenarios.py')] + cls.templates)

    def test_families_are_what_their_templates_say(self):
        """Each generated push is the template's: its impulse's size and direction, the phase's time."""
        self.assertEqual(len(self.templates), 4)
        n = 0
        for tpl in self.templates:
            with open(tpl) as f:
                fams = yaml.safe_load(f)['families']
            for fam in fams:
                for path in glob.glob(os.path.join(os.path.dirname(tpl), fam['dir'], '*.yaml')):
                    with open(path) as f:
                        sc = yaml.safe_load(f)
                    pushes = sc['pushes']
                    self.assertEqual(len(pushes), 6 if 'spacing' in fam else 1, path)
                    for j, p in enumerate(pushes):
                        size = float(os.path.basename(path).split('_')[-1 if 'spacing' in fam else -2]
                                     .replace('.yaml', '')) if '{impulse}' in fam['name'] else None
                        if size is not None:
                            self.assertAlmostEqual(math.hypot(*p['impulse'][:2]), size, delta=2e-4, msg=path)
                        if 'spacing' in fam:
                            self.assertAlmostEqual(p['at'], fam['t0'] + j * fam['spacing'], delta=5e-5)
                    n += 1
        self.assertEqual(n, 128)

    def test_every_study_spec_loads(self):
        """The searches kept in lab/studies (each a YAML map with scenarios) stay valid specs: their
        scenarios, start configs, feedback files and ranges load as tune_gait loads them."""
        tune = load_tune()
        specs = []
        for p in sorted(glob.glob(os.path.join(LAB, 'studies', '*', '*.yaml'))):
            with open(p) as f:
                raw = yaml.safe_load(f)
            if isinstance(raw, dict) and 'scenarios' in raw:
                specs.append(os.path.relpath(p, LAB))
                s = tune.load_spec(p, tune.no_overrides())
                self.assertTrue(s['scenarios'], p)
        print('%d specs load' % len(specs))
        self.assertIn('studies/gait_robust/nimbro_op_sim_robust_d.yaml', specs)
        self.assertIn('studies/feedback_capture/nimbro_op_sim_feedback_capture_all.yaml', specs)
        self.assertEqual(len(specs), 26)

    def test_robust_b_record_draws_the_same_robots(self):
        """Without servo_scale tune_gait draws the robots it drew before servo_scale existed: stage b's
        pick (studies/gait_robust/records/nimbro_op_sim_robust_b_summary.json) drew these robots."""
        tune = load_tune()
        with open(os.path.join(LAB, 'studies', 'gait_robust', 'records', 'nimbro_op_sim_robust_b_summary.json')) as f:
            best = json.load(f)['best']
        spec_b = {'randomize': {'draws': 3, 'include_nominal': True, 'seed': 7, 'servo_scale': {},
                                'servo': {'compliance_slope': [22, 48], 'latency': [0.004, 0.014], 'backlash': [0.003, 0.009]},
                                'voltage': [12.0, 14.8], 'sim': {'mu': [0.45, 1.1]}, 'floor_tilt': 0.01745,
                                'masses': 0.12, 'trunk_com': 0.01}}
        keys = ('name', 'servo', 'servo_scale', 'sim', 'urdf_edit')
        self.assertEqual([{k: r.get(k) for k in keys} for r in tune.draw_robots(spec_b, best['params'])],
                         [{k: r.get(k) for k in keys} for r in best['scenarios']['_robots']])


if __name__ == '__main__':
    import rostest
    rostest.rosrun('omni_gait', 'lab_smoke', Lab, sys.argv)
