"""omni_gait.tune (scripts/tune_gait): automatic gait tuning in simulation; searches C1-C27, Ct0,
Ct1 and max_velocity.

Each trial writes the start config with the trial's parameters, runs every scenario of the spec
(the walking issue's scenario files, scenarios/) with run_scenario's in-process backend
(walk_probe: engine and simulator core in one process, the same URDF, servo model and command
mapping as the ROS nodes) or through ROS (backend: ros), and scores the reports. Open loop: the
simulator's ground truth only scores the trial, it never reaches the gait.

The modules:
    spec        the spec file: its format (the spec's reference) and its validation
    randomize   the randomized robots of a trial (the spec's randomize)
    trial       a trial: its config, its runs, its score (the score's definition), max_velocity calibration
    study       the Optuna study: engine, workers, resume, early stop
    output      progress lines, best.yaml, trials.csv, plots, summary.json, verify and comparison.md
    main        the command line (scripts/tune_gait)
"""
