"""pardyn: kinematics and inverse dynamics of parallel robots (C++ kernels, NumPy in and out).

Every robot family is a class (``pardyn.Delta``, ...) whose methods take one state
(shape (3,)) or a trajectory (shape (N, 3)). See docs/python.md.
"""
from ._core import __version__  # the C++ version (include/pardyn/version.hpp)
from ._core import Delta
from ._core import CarpalWrist  # Carpal Wrist (docs/carpal.md)
from ._core import RPS3  # 3-RPS parallel robot (docs/rps3.md)

from . import sim  # closed-loop simulation (docs/simulation.md)
from . import trajectories


def _delta_to_mjcf(self, **options):
    """MJCF (MuJoCo XML) of this robot, loops closed by equality constraints; options as
    pardyn.engines.to_mjcf (timestep, integrator, solref, solimp, tiny_inertia, p0)."""
    from .engines import to_mjcf
    return to_mjcf(self, **options)


def _rps3_to_mjcf(self, actuation="revolute", **options):
    """MJCF of this 3-RPS, spherical joints closed by equality constraints, motors on the
    revolutes or the prismatics; options as pardyn.engines.mjcf_rps3.to_mjcf_rps3."""
    from .engines.mjcf_rps3 import to_mjcf_rps3
    return to_mjcf_rps3(self, actuation=actuation, **options)


def _carpal_to_mjcf(self, **options):
    """MJCF of this Carpal Wrist, the distal plate's loops closed by equality constraints;
    options as pardyn.engines.mjcf_carpal.to_mjcf_carpal (timestep, integrator, solref, solimp,
    tiny_inertia, theta0, closure, torquescale)."""
    from .engines.mjcf_carpal import to_mjcf_carpal
    return to_mjcf_carpal(self, **options)


Delta.to_mjcf = _delta_to_mjcf  # docs/engines.md
RPS3.to_mjcf = _rps3_to_mjcf
CarpalWrist.to_mjcf = _carpal_to_mjcf

__all__ = ["__version__", "Delta", "CarpalWrist", "RPS3", "sim", "trajectories"]
