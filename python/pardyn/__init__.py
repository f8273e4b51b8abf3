"""pardyn: kinematics and inverse dynamics of parallel robots (C++ kernels, NumPy in and out).

Every robot family is a class (``pardyn.Delta``, ...) whose methods take one state
(shape (3,)) or a trajectory (shape (N, 3)). See docs/python.md.
"""
from ._core import __version__  # the C++ version (include/pardyn/version.hpp)
from ._core import Delta

from . import trajectories

__all__ = ["__version__", "Delta", "trajectories"]
