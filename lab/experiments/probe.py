"""Helpers for the walk_probe experiments (lab/experiments/*.py): run walk_probe, read its JSON report.

walk_probe is found through $WALK_PROBE, else $omni_gait_ws/devel/lib/omni_gait/walk_probe (source
scripts/env.sh), else /tmp/ws_exp/devel/lib/omni_gait/walk_probe.
Run with /usr/bin/python3 (Debian's). Everything is deterministic: the same arguments give the same report.
"""
import json
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
CONFIG = os.path.join(PKG, "config", "nimbro_op_sim.yaml")


def walk_probe_path():
    if os.environ.get("WALK_PROBE"):
        return os.environ["WALK_PROBE"]
    candidates = []
    if os.environ.get("omni_gait_ws"):
        candidates.append(os.path.join(os.environ["omni_gait_ws"], "devel/lib/omni_gait/walk_probe"))
    candidates.append("/tmp/ws_exp/devel/lib/omni_gait/walk_probe")
    for c in candidates:
        if os.path.exists(c):
            return c
    try:  # the sourced workspace (scripts/env.sh)
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(["libexec"], project="omni_gait", path="walk_probe", first_matching_workspace_only=True)
        if found:
            return found[0]
    except ImportError:
        pass
    raise SystemExit("walk_probe not found: source scripts/env.sh or set WALK_PROBE")


def command(args, config=CONFIG):
    return [walk_probe_path(), "--config", config] + list(args)


def run(args, config=CONFIG):
    """Runs walk_probe with `args` (list of strings) and returns its JSON report as a dict."""
    fd, path = tempfile.mkstemp(suffix=".json")
    os.close(fd)
    try:
        cmd = command(args, config) + ["--json", path]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        if p.returncode not in (0, 1):
            raise RuntimeError("walk_probe failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr))
        with open(path) as f:
            report = json.load(f)
        report["stdout"] = p.stdout
        return report
    finally:
        os.unlink(path)


def shell(args, config=CONFIG):
    """The command line, for reports (config relative to the package)."""
    rel = os.path.relpath(config, PKG)
    return "walk_probe --config %s %s" % (rel, " ".join(args))
