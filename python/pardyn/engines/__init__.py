"""pardyn's robots modelled in outside engines, to check pardyn against them (docs/engines.md).

- ``PinocchioDelta`` / ``build_pinocchio_model``: the Delta as a Pinocchio spanning tree with
  its three loop closures; closed-loop inverse dynamics by RNEA and the closure solve.
- ``to_mjcf``: the Delta as a MuJoCo model, loops closed by equality constraints.
- ``tree_configuration``: the tree's coordinates (shared by both) for a platform position.
- ``PinocchioRPS3``: the 3-RPS as a Pinocchio spanning tree (platform with 3 prismatic + 3
  Euler revolutes, legs revolute + prismatic) with its three spherical-joint closures;
  ``mjcf_rps3.to_mjcf_rps3`` (``pardyn.RPS3.to_mjcf``) its MuJoCo model.
- ``PinocchioCarpal``: the Carpal Wrist as a Pinocchio spanning tree (each branch's five
  revolutes, a third of the tool on each branch's distal plate frame) with the two plate welds;
  ``to_mjcf_carpal`` (``pardyn.CarpalWrist.to_mjcf``) its MuJoCo model.

Pinocchio is imported only when its model is asked for, so the MJCF export works without it.
"""
from ._spec import DeltaSpec, delta_spec
from .mjcf import to_mjcf
from .tree import ACTUATED, NQ, leg_index, tree_configuration

__all__ = ["DeltaSpec", "delta_spec", "to_mjcf", "tree_configuration", "ACTUATED", "NQ", "leg_index",
           "PinocchioDelta", "build_pinocchio_model", "PinocchioRPS3", "PinocchioCarpal", "to_mjcf_carpal"]


def __getattr__(name):
    if name == "PinocchioCarpal":
        from .pinocchio_carpal import PinocchioCarpal
        return PinocchioCarpal
    if name == "to_mjcf_carpal":
        from .mjcf_carpal import to_mjcf_carpal
        return to_mjcf_carpal
    if name == "PinocchioRPS3":
        from .pinocchio_rps3 import PinocchioRPS3
        return PinocchioRPS3
    if name in ("PinocchioDelta", "build_pinocchio_model"):
        from . import pinocchio_delta
        return {"PinocchioDelta": pinocchio_delta.PinocchioDelta,
                "build_pinocchio_model": pinocchio_delta.build_model}[name]
    raise AttributeError(name)
