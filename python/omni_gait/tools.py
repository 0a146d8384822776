"""The package's programs (gait_pattern, walk_probe, check_robot) and command lines (run_scenario,
tune_gait), found in the workspace."""
import os


def find_tool(name, env):
    """A program of this package's workspace: $env, else catkin's find_in_workspaces."""
    exe = os.environ.get(env)
    if exe:
        return exe
    try:
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(['libexec'], project='omni_gait', path=name, first_matching_workspace_only=True)
        if found:
            return found[0]
    except ImportError:
        pass
    raise RuntimeError('%s not found (build the workspace and source devel/setup.bash, or set %s)' % (name, env))


def find_walk_probe():
    return find_tool('walk_probe', 'OMNI_GAIT_WALK_PROBE')


def find_script(name):
    """A command line of this package (run_scenario, tune_gait): scripts/NAME of the source tree this
    module lives in, else the workspace's (catkin_install_python: lib/omni_gait/NAME)."""
    here = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))),
                        'scripts', name)
    if os.path.exists(here):
        return here
    return find_tool(name, 'OMNI_GAIT_' + name.upper())
