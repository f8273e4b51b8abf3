"""The spanning tree's coordinates, shared by the Pinocchio model and the MJCF export.

q = (x, y, z, theta_0, alpha_0, beta_0, theta_1, alpha_1, beta_1, theta_2, alpha_2, beta_2):
platform translation, then per leg the actuated revolute about u_i and the elbow's universal
joint (revolute about the arm's u_i, then about the new z), forearm along the local x.
"""
from __future__ import annotations

import math

import numpy as np

from ._spec import delta_spec

NQ = 12


def leg_index(i: int) -> int:
    """Index in q (and v) of leg i's actuated joint; alpha_i, beta_i follow it."""
    return 3 + 3 * i


ACTUATED = tuple(leg_index(i) for i in range(3))


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def tree_configuration(delta, p) -> np.ndarray:
    """Tree coordinates q (12,) of the assembled Delta with platform at p (elbow-out branch).

    theta_i in closed form (docs/conventions.md); the universal joint's angles from the
    forearm direction d = (R_i Ry(theta_i))^T (P_i - E_i) / l = Ry(alpha) Rz(beta) x.
    """
    s = delta_spec(delta)
    p = np.asarray(p, dtype=float)
    q = np.zeros(NQ)
    q[0:3] = p
    for i in range(3):
        e, u = s.e(i), s.u(i)
        w = p - (s.R - s.r) * e
        a, b, c = w @ e, w @ u, w[2]
        K = (a * a + b * b + c * c + s.L * s.L - s.l * s.l) / (2.0 * s.L)
        rho = math.hypot(a, c)
        if not rho > abs(K):
            raise ValueError(f"platform position {p} is out of reach of leg {i}")
        th = -math.atan2(c, a) - math.acos(K / rho)
        E = s.R * e + s.L * (math.cos(th) * e - math.sin(th) * np.array([0.0, 0.0, 1.0]))
        d = (s.leg_rotation(i) @ _ry(th)).T @ (p + s.r * e - E) / s.l
        k = leg_index(i)
        q[k] = th
        q[k + 1] = math.atan2(-d[2], d[0])
        q[k + 2] = math.asin(max(-1.0, min(1.0, d[1])))
    return q
