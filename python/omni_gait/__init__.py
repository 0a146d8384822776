"""omni_gait from Python, without ROS: the gait engine, the robot layer and the simulator core.

    import omni_gait
    eng = omni_gait.GaitEngine("config/nimbro_op_sim.yaml", urdf="urdf/omni_gait.urdf")
    out = eng.step(0.01, [1.0, 0.0, 0.0], walk=True)   # numpy arrays: out["legs"], out["targets"], ...

GaitEngine and Simulator are the C++ classes of gait_pattern, walk_probe and sim_node (a pybind11
binding, the extension module omni_gait._omni_gait), so their numbers are the tools' bit for bit;
GaitController is gait_node's whole tick (command mapping, balance feedback on an IMU sample, engine,
targets, odometry), the C++ class gait_node and walk_probe call;
walk_probe(args) is the walk_probe command line's run in this process (trace and report returned);
walk_run(run) the same run described by a dict (configs as files or YAML text, segments, pushes,
...), its trace returned as numpy arrays by column name and its report as values;
normalize_command(cmd_vel, max_velocity) is gait_node's command mapping (the controller's, V~ of
eq. (20)), bounded_command(cmd_vel, max_velocity, p) that with the p-norm bound (V^).
`share(path)` finds a file of the package (config/, urdf/) in the source tree or the install space.
"""
import os

from ._omni_gait import (GaitController, GaitEngine, Simulator, bounded_command, normalize_command,  # noqa: F401
                         walk_probe, walk_run)

__all__ = ['GaitEngine', 'GaitController', 'Simulator', 'walk_probe', 'walk_run', 'normalize_command', 'bounded_command', 'share']


def share(*parts):
    """Path of a file of the package (e.g. share('config', 'sim.yaml')): the package's own folder
    as rospack knows it (the share folder when installed), else the source tree of this module."""
    root = None
    try:
        import rospkg
        root = rospkg.RosPack().get_path('omni_gait')
    except Exception:  # no ROS environment: the source tree this package lives in
        here = os.path.dirname(os.path.realpath(__file__))
        root = os.path.dirname(os.path.dirname(here))
    return os.path.join(root, *parts)
