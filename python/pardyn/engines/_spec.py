"""The Delta's parameters as the outside-engine models need them.

Accepts a ``pardyn.Delta`` (read-only properties named as in docs/conventions.md), a
mapping with the same names (e.g. the ``params`` block of
tests/data/delta_brinker2015_reference.json), or any object with those attributes.
"""
from __future__ import annotations

from dataclasses import dataclass, field
import math

import numpy as np

_DEFAULT_GAMMA = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)


@dataclass(frozen=True)
class DeltaSpec:
    R: float
    r: float
    L: float
    l: float
    m1: float
    m2: float
    mP: float
    c1: float
    I1: float
    Im: float = 0.0
    mE: float = 0.0
    g0: float = 9.81
    gamma: tuple = _DEFAULT_GAMMA
    rP: tuple = (0.0, 0.0, 0.0)  # platform centre of mass offset from p
    extra: dict = field(default_factory=dict, compare=False)

    def e(self, i: int) -> np.ndarray:
        """Radial unit vector of leg i."""
        return np.array([math.cos(self.gamma[i]), math.sin(self.gamma[i]), 0.0])

    def u(self, i: int) -> np.ndarray:
        """Actuator axis of leg i (z x e_i)."""
        return np.array([-math.sin(self.gamma[i]), math.cos(self.gamma[i]), 0.0])

    def leg_rotation(self, i: int) -> np.ndarray:
        """Rotation whose columns are (e_i, u_i, z): the frame of leg i at theta = 0."""
        return np.column_stack([self.e(i), self.u(i), np.array([0.0, 0.0, 1.0])])


def _get(src, names, default=None):
    for n in names:
        if isinstance(src, dict):
            if n in src and src[n] is not None:
                return src[n]
        elif hasattr(src, n):
            v = getattr(src, n)
            if v is not None:
                return v
    return default


def delta_spec(src) -> DeltaSpec:
    """DeltaSpec from a pardyn.Delta, a dict of CONVENTIONS names, or a DeltaSpec."""
    if isinstance(src, DeltaSpec):
        return src
    R, r, L, l = (float(_get(src, [k])) for k in ("R", "r", "L", "l"))
    m1, m2, mP = (float(_get(src, [k])) for k in ("m1", "m2", "mP"))
    c1 = float(_get(src, ["c1"], L / 2.0))
    I1 = float(_get(src, ["I1"], m1 * L * L / 12.0))
    gamma = tuple(float(x) for x in np.asarray(_get(src, ["gamma"], _DEFAULT_GAMMA), dtype=float).ravel())
    rP = tuple(float(x) for x in np.asarray(_get(src, ["rP"], (0.0, 0.0, 0.0)), dtype=float).ravel())
    return DeltaSpec(R=R, r=r, L=L, l=l, m1=m1, m2=m2, mP=mP, c1=c1, I1=I1,
                     Im=float(_get(src, ["Im"], 0.0)), mE=float(_get(src, ["mE"], 0.0)),
                     g0=float(_get(src, ["g0", "g"], 9.81)), gamma=gamma, rP=rP)
