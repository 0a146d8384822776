# The Python package omni_gait (python/omni_gait), for catkin_python_setup(); its binding
# omni_gait._omni_gait is built by CMake (cmake/python.cmake). Not for pip.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['omni_gait', 'omni_gait.tune'], package_dir={'': 'python'}))
