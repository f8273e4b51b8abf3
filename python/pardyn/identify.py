"""Identification of the dynamic parameters of every pardyn family (issue 14; docs/identification.md).

The torques are linear in the standard parameters, ``tau = Y(theta, thetad, thetadd) pi``
(``robot.regressor_joint``, ``robot.parameters()``). This module builds the workflow on top:

- :func:`base_parameters`: the identifiable combinations (Gautier's numerical method: QR with
  column pivoting of regressors stacked over random reachable states), with names;
- :func:`fit`: (weighted) least squares of the base parameters from joint-side data, their
  standard deviations, the condition number, physical-consistency flags, a bounded physical
  fit (``bounds="physical"``), the robot carrying the result, and the drive gains (Gautier &
  Briot 2011) from data with a known added payload;
- :func:`derivatives`: zero-phase filtered velocities and accelerations of sampled positions;
- :func:`excitation`: an optimized periodic finite-Fourier-series trajectory (Swevers et al.
  1997) inside the workspace and the joint velocity limits;
- :class:`PayloadEstimator` (also ``pardyn.PayloadEstimator``): online recursive least squares
  of the payload (the C++ ``pardyn::PayloadEstimator``), one update per control cycle.

``**options`` are the family's regressor options (Delta ``model``, RPS3 ``actuation`` and, on
the joint side, ``seed``); the base parameters depend on them (a simplified Delta forearm has
fewer).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

__all__ = ["BaseParameters", "Fit", "Excitation", "PayloadEstimator", "base_parameters", "fit", "derivatives",
           "excitation", "random_states"]

_FRICTION = ("fv_", "fc_", "f0_")


def _is_friction(name: str) -> bool:
    return name.startswith(_FRICTION)


def _leg_of(name: str) -> Optional[str]:
    """The leg (actuator) suffix of a per-leg parameter ("J1_0" -> "0"), None for the platform's."""
    head, _, tail = name.rpartition("_")
    return tail if head and tail.isdigit() else None


def _static(options: Dict[str, Any]) -> Dict[str, Any]:
    """The options parameter_names() / with_parameters() take (the joint-side seed dropped)."""
    return {k: v for k, v in options.items() if k != "seed"}


def _kin(robot: Any, options: Dict[str, Any]) -> Dict[str, Any]:
    """The options of the kinematics (only the 3-RPS's actuation scheme)."""
    return {k: v for k, v in options.items() if k == "actuation"}


# ----------------------------------------------------------------------------------------------
# Workspace: a box of task poses around a central one, per family
def _task_box(robot: Any) -> Tuple[np.ndarray, np.ndarray]:
    """(centre, half-widths) of a box of reachable, well-conditioned task poses."""
    import pardyn

    if isinstance(robot, pardyn.Delta):
        centre = np.asarray(robot.forward_kinematics(np.zeros(3)), dtype=float)
        return centre, np.full(3, 0.08 * (robot.L + robot.l))
    if isinstance(robot, pardyn.RPS3):
        return np.array([robot.h, 0.0, 0.0]), np.array([0.04 * robot.h, 0.05, 0.05])
    if isinstance(robot, pardyn.CarpalWrist):
        s = robot.l / 0.07
        return np.array([0.0, 0.55, 0.04 * s]), np.array([0.5, 0.2, 0.008 * s])
    raise TypeError(f"identify: not a pardyn robot: {type(robot).__name__}")


def random_states(robot: Any, n: int, *, seed: int = 0, scale: float = 1.0,
                  **options: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n random reachable joint states (theta, thetad, thetadd), each (n, 3): task poses drawn in a
    box around the family's central pose, task rates in [-0.3, 0.3] and accelerations in
    [-1, 1] (times `scale`), mapped to the joints; states the regressor refuses are redrawn."""
    rng = np.random.default_rng(seed)
    centre, half = _task_box(robot)
    kin = _kin(robot, options)
    out: List[Tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    for _ in range(50):
        m = max(2 * (n - len(out)), 8)
        p = centre + half * rng.uniform(-1, 1, (m, 3))
        pd = scale * rng.uniform(-0.3, 0.3, (m, 3))
        pdd = scale * rng.uniform(-1.0, 1.0, (m, 3))
        for k in range(m):
            try:
                th = robot.inverse_kinematics(p[k], **kin)
                thd = robot.joint_velocity(p[k], pd[k], **kin)
                thdd = robot.joint_acceleration(p[k], pd[k], pdd[k], **kin)
                robot.regressor_joint(th, thd, thdd, **options)
            except ValueError:
                continue
            out.append((th, thd, thdd))
            if len(out) == n:
                return tuple(np.array(a) for a in zip(*out))  # type: ignore[return-value]
    raise ValueError(f"identify: could not draw {n} reachable states around {centre}")


# ----------------------------------------------------------------------------------------------
# Base parameters
def _fmt(c: float) -> str:
    return f"{c:.6g}"


def _combination_name(lead: str, terms: Sequence[Tuple[float, str]]) -> str:
    s = lead
    for c, n in terms:
        sign = "-" if c < 0 else "+"
        a = abs(c)
        s += f" {sign} {n}" if abs(a - 1) < 1e-9 else f" {sign} {_fmt(a)} {n}"
    return s


@dataclass
class BaseParameters:
    """The identifiable combinations of the standard parameters.

    ``values = matrix @ pi`` are the base parameters of a standard vector pi;
    ``Y[..., independent] @ values == Y @ pi`` for every state (regressor Y).
    """

    names: List[str]              # e.g. "J1_0 + Im_0 + 0.1225 mE_0"
    matrix: np.ndarray            # (B, P) combination matrix
    independent: np.ndarray       # (B,) the standard columns kept (the lead of each name)
    dependent: np.ndarray         # standard columns regrouped into the kept ones
    unidentifiable: List[str]     # standard parameters with a zero column (none reach the torques)
    standard_names: List[str]
    friction: bool
    options: Dict[str, Any] = field(default_factory=dict)

    @property
    def count(self) -> int:
        return len(self.names)

    def values(self, pi: Any) -> np.ndarray:
        """The base parameters of a standard vector pi (P,)."""
        return self.matrix @ np.asarray(pi, dtype=float)

    def regressor(self, Y: Any) -> np.ndarray:
        """The base regressor: the independent columns of a standard regressor (..., 3, P)."""
        return np.asarray(Y)[..., self.independent]


def base_parameters(robot: Any, *, friction: bool = True, samples: int = 300, seed: int = 0,
                    tolerance: float = 1e-8, **options: Any) -> BaseParameters:
    """The base (identifiable) parameters of `robot`'s family, found numerically (Gautier 1990):
    the regressors of `samples` random reachable states stacked, each column scaled to unit
    norm, QR with column pivoting gives the rank B (diagonal of R above `tolerance` of the
    largest); the kept columns are then chosen in the standard order (a column is kept when
    it is not a combination of the earlier ones), so each base parameter is led by the first
    standard parameter of its group, and the others are regrouped into it with the
    coefficients of the least-squares fit of their columns. Counts (docs/identification.md):
    Delta complete forearm 10 / 19 with friction, simplified forearm 7 / 16; 3-RPS revolute
    19 / 28, prismatic 22 / 31; Carpal Wrist 22 / 31. `options`: the family's regressor options.
    """
    from scipy.linalg import qr

    names = list(robot.parameter_names(**_static(options)))
    P = len(names)
    theta, thetad, thetadd = random_states(robot, samples, seed=seed, **options)
    Y = robot.regressor_joint(theta, thetad, thetadd, **options).reshape(-1, P)
    cols = np.array([k for k in range(P) if friction or not _is_friction(names[k])])
    W = Y[:, cols]
    norms = np.linalg.norm(W, axis=0)
    scale_ref = norms.max()
    nonzero = norms > 1e-13 * scale_ref
    zero = [names[cols[k]] for k in np.flatnonzero(~nonzero)]
    cols = cols[nonzero]
    Ws = W[:, nonzero] / norms[nonzero]
    _, R, piv = qr(Ws, mode="economic", pivoting=True)
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > tolerance * d[0]))
    # The kept set, in an order of preference: the platform's parameters first (they are all
    # identifiable where the platform rotates), then the standard order; a column is kept when
    # its Gram-Schmidt residual against the earlier ones is not negligible.
    leg = np.array([_leg_of(names[c]) is not None for c in cols])
    order = np.concatenate([np.flatnonzero(~leg), np.flatnonzero(leg)])
    _, R0 = np.linalg.qr(Ws[:, order])
    d0 = np.abs(np.diag(R0))
    keep = np.sort(order[d0 > np.sqrt(tolerance)])
    if len(keep) != rank:  # ordered choice ambiguous: fall back on the pivoted set
        keep = np.sort(piv[:rank])
    drop = np.setdiff1d(np.arange(len(cols)), keep)
    beta = np.linalg.lstsq(W[:, nonzero][:, keep], W[:, nonzero][:, drop], rcond=None)[0]  # (B, D)
    beta[np.abs(beta) < 1e-9 * max(1.0, np.abs(beta).max(initial=0.0))] = 0.0
    ind, dep = cols[keep], cols[drop]
    K = np.zeros((rank, P))
    K[np.arange(rank), ind] = 1.0
    K[:, dep] = beta
    bnames = [_combination_name(names[i], [(beta[r, k], names[dep[k]]) for k in range(len(dep)) if beta[r, k] != 0])
              for r, i in enumerate(ind)]
    return BaseParameters(bnames, K, ind, dep, zero, names, friction, dict(options))


# ----------------------------------------------------------------------------------------------
# Input checks
def _states_in(fn: str, **arrays: Any) -> Dict[str, np.ndarray]:
    """(N, 3) float arrays; a wrong shape or length names the argument, a NaN the row."""
    out: Dict[str, np.ndarray] = {}
    first: Optional[str] = None
    for name, a in arrays.items():
        try:
            x = np.array(a, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{fn}: {name} must be an array of numbers") from None
        if x.ndim == 1 and x.shape == (3,):
            x = x[None]
        if x.ndim != 2 or x.shape[1] != 3:
            raise ValueError(f"{fn}: {name} must have shape (N, 3), got {x.shape}")
        if first is not None and len(x) != len(out[first]):
            raise ValueError(f"{fn}: {name} has {len(x)} rows but {first} has {len(out[first])}")
        bad = np.flatnonzero(~np.isfinite(x).all(axis=1))
        if len(bad):
            raise ValueError(f"{fn}: non-finite value in {name} at row {bad[0]} ({name}[{bad[0]}] = {x[bad[0]]})")
        first = first or name
        out[name] = x
    return out


def _weights(fn: str, weights: Any, n: int) -> Optional[np.ndarray]:
    """Row weights (N, 3) of the squared residuals, from None, (3,), (N,) or (N, 3)."""
    if weights is None:
        return None
    w = np.array(weights, dtype=float)
    if w.shape == (3,):
        w = np.broadcast_to(w, (n, 3))
    elif w.shape == (n,):
        w = np.repeat(w[:, None], 3, axis=1)
    elif w.shape != (n, 3):
        raise ValueError(f"{fn}: weights must have shape (3,), ({n},) or ({n}, 3), got {w.shape}")
    if not np.isfinite(w).all() or (w < 0).any():
        raise ValueError(f"{fn}: weights must be finite and >= 0")
    return np.array(w)


def _check_rank(fn: str, W: np.ndarray, names: Sequence[str], n: int, tolerance: float = 1e-9) -> None:
    """ValueError naming the parameters the data cannot identify (a rank-deficient regressor)."""
    from scipy.linalg import qr

    m = W.shape[1]
    norms = np.linalg.norm(W, axis=0)
    if W.shape[0] < m:
        raise ValueError(f"{fn}: data too short: {n} samples give {W.shape[0]} equations for {m} parameters; "
                         f"cannot identify all of: {', '.join(names)}")
    dead = norms <= 1e-12 * max(norms.max(), 1e-300)
    Ws = W / np.where(dead, 1.0, norms)
    Ws[:, dead] = 0.0
    _, R, piv = qr(Ws, mode="economic", pivoting=True)
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > tolerance * max(d[0], 1e-300)))
    if rank < m:
        bad = [names[k] for k in piv[rank:]]
        raise ValueError(f"{fn}: the data do not excite every base parameter (rank {rank} of {m} from {n} "
                         f"samples): cannot identify {', '.join(bad)}; use a longer or more exciting "
                         f"trajectory (pardyn.identify.excitation)")


# ----------------------------------------------------------------------------------------------
# Fit
_MASS_UNITS = ("kg",)
_INERTIA_UNITS = ("kg m^2",)


@dataclass
class Fit:
    """The result of :func:`fit`. ``values`` are the base parameters (``base.names``)."""

    names: List[str]
    values: np.ndarray
    std: np.ndarray
    condition: float
    residual_rms: np.ndarray          # (3,) per actuator, in the torques' units
    base: BaseParameters
    standard: np.ndarray              # (P,) base.values(standard) == values; regrouped parameters nominal
    inconsistent: List[str]           # physical-consistency flags, by name
    robot: Any
    robot_reason: Optional[str]
    gains: Optional[np.ndarray] = None        # drive gains (tau = gains * measured), drive_gains=True
    gains_std: Optional[np.ndarray] = None
    samples: int = 0
    options: Dict[str, Any] = field(default_factory=dict)
    _robot0: Any = None

    @property
    def consistent(self) -> bool:
        return not self.inconsistent

    def predict(self, theta: Any, thetad: Any, thetadd: Any) -> np.ndarray:
        """Joint torques (N, 3) of the identified model (friction included when fitted)."""
        s = _states_in("predict", theta=theta, thetad=thetad, thetadd=thetadd)
        Y = self._robot0.regressor_joint(s["theta"], s["thetad"], s["thetadd"], **self.options)
        return self.base.regressor(Y) @ self.values

    def table(self) -> str:
        """name, value, std, relative std: one line each."""
        rows = [f"{n:<48s} {v: .6g} +- {s:.2g}" for n, v, s in zip(self.names, self.values, self.std)]
        return "\n".join(rows)


def _physical_bounds(names: Sequence[str], units: Sequence[str]) -> Tuple[np.ndarray, np.ndarray]:
    """Lower / upper bounds keeping a standard vector physical: masses, inertias about an axis
    (diagonal entries), viscous and Coulomb friction >= 0; first moments, products of inertia
    and friction offsets free."""
    lb = np.full(len(names), -np.inf)
    for k, (n, u) in enumerate(zip(names, units)):
        products = n in ("Ixy", "Ixz", "Iyz")
        if (u in _MASS_UNITS or u in _INERTIA_UNITS) and not products:
            lb[k] = 0.0
        if n.startswith(("fv_", "fc_")):
            lb[k] = 0.0
    return lb, np.full(len(names), np.inf)


def _flags(names: Sequence[str], units: Sequence[str], pi: np.ndarray, base: BaseParameters,
           values: np.ndarray, std: np.ndarray) -> List[str]:
    """Negative masses, negative inertias, a platform inertia tensor that is not positive
    semidefinite (on the standard estimate), and base parameters that sum masses / inertias
    with positive coefficients and come out negative: each beyond 3 standard deviations (and
    rounding) below zero."""
    out: List[str] = []
    sd = np.zeros(len(names))
    sd[base.independent] = std
    tol = np.array([3 * sd[k] + 1e-10 * np.abs(pi[[j for j in range(len(names)) if units[j] == units[k]]]).max()
                    for k in range(len(names))])
    for k, (n, u) in enumerate(zip(names, units)):
        if n in ("Ixy", "Ixz", "Iyz"):
            continue
        if u in _MASS_UNITS and pi[k] < -tol[k]:
            out.append(f"{n} = {pi[k]:.6g} kg: negative mass")
        elif u in _INERTIA_UNITS and pi[k] < -tol[k]:
            out.append(f"{n} = {pi[k]:.6g} kg m^2: negative inertia")
    if "Ixx" in names:
        i = {n: pi[names.index(n)] for n in ("Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz")}
        I = np.array([[i["Ixx"], i["Ixy"], i["Ixz"]], [i["Ixy"], i["Iyy"], i["Iyz"]], [i["Ixz"], i["Iyz"], i["Izz"]]])
        e = np.linalg.eigvalsh(I)
        if e[0] < -max(tol[names.index(n)] for n in ("Ixx", "Iyy", "Izz")):
            out.append(f"Ixx..Izz: platform inertia not positive (eigenvalues {', '.join(_fmt(x) for x in e)})")
    for r, n in enumerate(base.names):
        row = base.matrix[r]
        used = [int(k) for k in np.flatnonzero(row)]
        if all(row[k] > 0 and units[k] in _MASS_UNITS + _INERTIA_UNITS and names[k] not in ("Ixy", "Ixz", "Iyz")
               for k in used) and len(used) > 1 and values[r] < -(3 * std[r] + 1e-10 * np.abs(values).max()):
            out.append(f"{n} = {values[r]:.6g}: a sum of masses / inertias, negative")
    return out


def _standard(robot: Any, base: BaseParameters, values: np.ndarray, options: Dict[str, Any]) -> np.ndarray:
    """A standard vector with these base parameters: the regrouped (dependent) parameters keep
    the robot's nominal values and each base parameter's lead absorbs the rest."""
    pi = np.array(robot.parameters(**_static(options)), dtype=float)
    if not base.friction:
        pi[[k for k, n in enumerate(base.standard_names) if _is_friction(n)]] = 0.0
    pi[base.independent] = values - base.matrix[:, base.dependent] @ pi[base.dependent]
    return pi


def _symmetric_robot(robot: Any, base: BaseParameters, standard: np.ndarray, std: np.ndarray,
                     options: Dict[str, Any]) -> Tuple[Any, Optional[str]]:
    """A robot carrying the identified parameters: the standard vector of _standard with every
    leg's entries averaged where they agree within 3 standard deviations and friction dropped;
    None and the reason when the legs differ or with_parameters refuses the vector."""
    names = base.standard_names
    sd = np.zeros(len(names))
    sd[base.independent] = std
    groups: Dict[str, List[int]] = {}
    for k, n in enumerate(names):
        if not _is_friction(n):
            groups.setdefault(n.rpartition("_")[0] if _leg_of(n) is not None else n, []).append(k)
    pi = standard.copy()
    # entries within their uncertainty (or rounding) of the nominal keep the nominal value
    units = list(robot.parameter_units(**_static(options)))
    pi0 = np.array(robot.parameters(**_static(options)), dtype=float)
    for k in range(len(names)):
        same = [j for j in range(len(names)) if units[j] == units[k]]
        if abs(pi[k] - pi0[k]) <= 3 * sd[k] + 1e-10 * np.abs(standard[same]).max():
            pi[k] = pi0[k]
    standard = pi.copy()
    bad: List[str] = []
    for idx in groups.values():
        v = standard[idx]
        tol = 3 * np.sqrt(np.sum(sd[idx] ** 2)) + 1e-9 * np.abs(v).max()
        if v.max() - v.min() > tol:
            bad += [names[k] for k in idx]
        pi[idx] = v.mean()
    if bad:
        return None, ("the legs differ: no symmetric model carries " + ", ".join(bad)
                      + " (they differ by more than 3 standard deviations)")
    fr = [names[k] for k in range(len(names)) if _is_friction(names[k]) and abs(standard[k]) > 3 * sd[k]]
    pi[[k for k in range(len(names)) if _is_friction(names[k])]] = 0.0
    try:
        new = robot.with_parameters(pi, **_static(options))
    except ValueError as error:
        return None, str(error)
    if fr:
        return new, ("friction (" + ", ".join(fr) + ") is not part of the model: robot carries the inertial "
                     "parameters only; predict() includes the friction")
    return new, None


def fit(robot: Any, theta: Any, thetad: Any, thetadd: Any, tau: Any, *, friction: bool = True,
        weights: Any = None, bounds: Any = None, drive_gains: bool = False,
        known_payload: Optional[Tuple[Any, Sequence[Any]]] = None, base: Optional[BaseParameters] = None,
        **options: Any) -> Fit:
    """Least squares of the base parameters of `robot`'s family from joint-side data.

    theta, thetad, thetadd, tau: (N, 3) measured joint states and efforts (filter the
    derivatives, :func:`derivatives`). weights: None, (3,) per actuator, (N,) per sample or
    (N, 3), multiplying the squared residuals (1 / sigma_j^2 for Gautier's weighted LS), or
    "auto" (two passes: each actuator's rows weighted by 1 / its residual variance).
    bounds: None (ordinary LS of the base parameters), "physical" (scipy.optimize.lsq_linear of
    the standard parameters with masses, axial inertias, viscous and Coulomb friction >= 0,
    regularized towards the robot's nominal parameters for what the data cannot tell apart; the
    base parameters reported are those of the bounded standard vector) or (lb, ub) arrays (P,).

    drive_gains=True with known_payload=(mass, (theta2, thetad2, thetadd2, tau2)) identifies the
    actuators' gains g (true effort = g_j * measured effort, e.g. the measured current times the
    nominal torque constant) together with the base parameters (Gautier & Briot 2011): it needs
    a second data set recorded with a known payload added at the platform's (tool's) reference
    point (`mass` in kg, or a (P,) change of the standard vector for a payload with an offset or
    inertia) whose effect excites the platform-mass column; without it the scale of gains and
    parameters is not observable (the equations are homogeneous).

    Raises ValueError naming: the argument of a wrong shape or length, the row of a NaN, the
    parameters that cannot be identified when the data are too short or not exciting.
    Returns a :class:`Fit`.
    """
    fn = "fit"
    s = _states_in(fn, theta=theta, thetad=thetad, thetadd=thetadd, tau=tau)
    n = len(s["theta"])
    if base is None:
        base = base_parameters(robot, friction=friction, **options)
    names = base.standard_names
    units = list(robot.parameter_units(**_static(options)))
    P = len(names)
    Y = robot.regressor_joint(s["theta"], s["thetad"], s["thetadd"], **options).reshape(n, 3, P)
    y = s["tau"]
    if drive_gains and known_payload is None:
        raise ValueError("fit: drive_gains=True needs known_payload=(mass, (theta, thetad, thetadd, tau)) "
                         "recorded with a known payload added (Gautier & Briot 2011)")
    auto = isinstance(weights, str)
    if auto and weights != "auto":
        raise ValueError(f"fit: weights must be None, an array or 'auto', got {weights!r}")
    w = None if auto else _weights(fn, weights, n)
    Yb = base.regressor(Y)                      # (n, 3, B)
    B = base.count
    blocks = [Yb]
    rhs = [np.zeros_like(y) if drive_gains else y]
    U = [y]
    if drive_gains:
        mass, data2 = known_payload  # type: ignore[misc]
        if len(data2) != 4:
            raise ValueError("fit: known_payload must be (mass, (theta, thetad, thetadd, tau))")
        s2 = _states_in(fn + ": known_payload", theta=data2[0], thetad=data2[1], thetadd=data2[2], tau=data2[3])
        dpi = np.zeros(P)
        m = np.asarray(mass, dtype=float)
        if m.ndim == 0:
            plat = next(k for k, u in enumerate(units) if u == "kg" and "_" not in names[k])
            dpi[plat] = float(m)
        elif m.shape == (P,):
            dpi = m.copy()
        else:
            raise ValueError(f"fit: known_payload's mass must be a number (kg) or a ({P},) parameter change")
        n2 = len(s2["theta"])
        Y2 = robot.regressor_joint(s2["theta"], s2["thetad"], s2["thetadd"], **options).reshape(n2, 3, P)
        blocks.append(base.regressor(Y2))
        U.append(s2["tau"])
        rhs.append(-(Y2 @ dpi))
        if w is not None:
            w = np.vstack([w, np.ones((n2, 3))])
    Yall = np.concatenate(blocks).reshape(-1, B)
    Uall = np.concatenate(U)                    # (M, 3)
    M = len(Uall)
    if drive_gains:
        G = np.zeros((M, 3, 3))
        G[:, [0, 1, 2], [0, 1, 2]] = -Uall
        A = np.hstack([Yall, G.reshape(-1, 3)])
        bvec = np.concatenate(rhs).reshape(-1)
        pnames = base.names + [f"g_{j}" for j in range(3)]
    else:
        A = Yall
        bvec = Uall.reshape(-1)
        pnames = list(base.names)
    _check_rank(fn, A, pnames, M)

    def solve(wrow: Optional[np.ndarray]) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        sw = np.ones(len(bvec)) if wrow is None else np.sqrt(wrow.reshape(-1))
        Aw, bw = A * sw[:, None], bvec * sw
        norms = np.linalg.norm(Aw, axis=0)
        x = np.linalg.lstsq(Aw / norms, bw, rcond=None)[0] / norms
        return x, Aw, bw, norms

    x, Aw, bw, norms = solve(w)
    if auto:
        e = (bvec - A @ x).reshape(-1, 3)
        var = np.maximum(np.mean(e ** 2, axis=0), 1e-300)
        w = np.broadcast_to(1.0 / var, (M, 3)).copy()
        x, Aw, bw, norms = solve(w)
    if bounds is not None:
        if drive_gains:
            raise ValueError("fit: bounds and drive_gains together are not supported")
        x, pi_bounded = _bounded(robot, base, Y, y, w, bounds, names, units, options)
    res = bw - Aw @ x
    dof = max(len(bw) - len(x), 1)
    sigma2 = float(res @ res) / dof
    An = Aw / norms
    cov = sigma2 * np.linalg.pinv(An.T @ An) / np.outer(norms, norms)
    std = np.sqrt(np.maximum(np.diag(cov), 0.0))
    cond = float(np.linalg.cond(Aw))
    values = x[:B]
    gains = x[B:] if drive_gains else None
    e = (bvec - A @ x).reshape(-1, 3)
    rms = np.sqrt(np.mean(e ** 2, axis=0))
    standard = _standard(robot, base, values, options) if bounds is None else pi_bounded
    flags = _flags(names, units, standard, base, values, std[:B])
    new, reason = _symmetric_robot(robot, base, standard, std[:B], options)
    if new is None and bounds is None and not (reason or "").startswith("the legs differ"):
        # another standard vector with the same base parameters: each parameter moved in
        # proportion to its nominal value (zeros stay zero), which keeps a scaled robot physical
        pi0 = np.array(robot.parameters(**_static(options)), dtype=float)
        D = np.diag(pi0 ** 2 + 1e-30)
        K = base.matrix
        alt = pi0 + D @ K.T @ np.linalg.lstsq(K @ D @ K.T, values - K @ pi0, rcond=None)[0]
        new2, reason2 = _symmetric_robot(robot, base, alt, std[:B], options)
        if new2 is not None:
            new, reason, standard = new2, reason2, alt
            flags = _flags(names, units, standard, base, values, std[:B])
    return Fit(list(base.names), values, std[:B], cond, rms, base, standard, flags, new, reason,
               gains, std[B:] if drive_gains else None, n, dict(options), robot)


def _bounded(robot: Any, base: BaseParameters, Y: np.ndarray, y: np.ndarray, w: Optional[np.ndarray],
             bounds: Any, names: Sequence[str], units: Sequence[str],
             options: Dict[str, Any]) -> Tuple[np.ndarray, np.ndarray]:
    """Bounded LS of the standard parameters (scipy.optimize.lsq_linear); returns their base
    parameters and the bounded standard vector. A small ridge towards the nominal vector fixes what the data cannot separate."""
    from scipy.optimize import lsq_linear

    P = len(names)
    if isinstance(bounds, str):
        if bounds != "physical":
            raise ValueError(f"fit: bounds must be None, 'physical' or (lb, ub), got {bounds!r}")
        lb, ub = _physical_bounds(names, units)
    else:
        try:
            lb, ub = (np.broadcast_to(np.asarray(b, dtype=float), (P,)).copy() for b in bounds)
        except (TypeError, ValueError):
            raise ValueError(f"fit: bounds must be 'physical' or (lb, ub) arrays of shape ({P},)") from None
    cols = np.array([k for k in range(P) if base.friction or not _is_friction(names[k])])
    A = Y.reshape(-1, P)[:, cols]
    b = y.reshape(-1)
    if w is not None:
        sw = np.sqrt(w[: len(y)].reshape(-1))
        A, b = A * sw[:, None], b * sw
    norms = np.linalg.norm(A, axis=0)
    norms[norms == 0] = 1.0
    pi0 = robot.parameters(**_static(options))[cols]
    lam = 1e-6 * np.linalg.norm(A / norms, 2)
    Aa = np.vstack([A / norms, lam * np.eye(len(cols))])
    ba = np.concatenate([b, lam * pi0 * norms])
    lo, hi = lb[cols] * norms, ub[cols] * norms
    r = lsq_linear(Aa, ba, bounds=(lo, hi), method="bvls", tol=1e-12, max_iter=2000)
    pi = np.zeros(P)
    pi[cols] = r.x / norms
    return base.values(pi), pi


# ----------------------------------------------------------------------------------------------
# Derivatives
def derivatives(t: Any, theta: Any, cutoff_hz: float, *, order: int = 4,
                filtered: bool = False) -> Tuple[np.ndarray, ...]:
    """Zero-phase filtered velocities and accelerations of sampled positions.

    t (N,) uniform sample times [s], theta (N, n) positions; a Butterworth low-pass of `order`
    at `cutoff_hz` run forwards and backwards (scipy.signal.butter + filtfilt: no phase lag,
    the squared magnitude response) on the positions, then central differences
    (numpy.gradient, second order inside). Returns (thetad, thetadd), or (theta_filtered,
    thetad, thetadd) with filtered=True. Filter the measured efforts with the same filter when
    they are noisy (Gautier's parallel filtering) so that both sides see the same delay-free
    band.
    """
    from scipy.signal import butter, filtfilt

    t = np.asarray(t, dtype=float)
    q = np.array(theta, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"derivatives: t must have shape (N,), got {t.shape}")
    one = q.ndim == 1
    if one:
        q = q[:, None]
    if q.ndim != 2 or len(q) != len(t):
        raise ValueError(f"derivatives: theta must have shape ({len(t)}, n) to match t, got {np.shape(theta)}")
    for name, a in (("t", t), ("theta", q)):
        bad = np.flatnonzero(~np.isfinite(a.reshape(len(a), -1)).all(axis=1))
        if len(bad):
            raise ValueError(f"derivatives: non-finite value in {name} at row {bad[0]}")
    padlen = 3 * (order + 1)
    if len(t) <= padlen:
        raise ValueError(f"derivatives: need more than {padlen} samples for an order-{order} filter, got {len(t)}")
    dt = np.diff(t)
    h = float(np.mean(dt))
    if h <= 0 or np.abs(dt - h).max() > 1e-6 * h:
        raise ValueError("derivatives: t must be increasing and uniformly sampled")
    nyq = 0.5 / h
    if not 0 < cutoff_hz < nyq:
        raise ValueError(f"derivatives: cutoff_hz must be in (0, {nyq:g}) (the Nyquist frequency), got {cutoff_hz}")
    b, a = butter(order, cutoff_hz / nyq)
    qf = filtfilt(b, a, q, axis=0)
    qd = np.gradient(qf, h, axis=0, edge_order=2)
    qdd = np.gradient(qd, h, axis=0, edge_order=2)
    if one:
        qf, qd, qdd = qf[:, 0], qd[:, 0], qdd[:, 0]
    return (qf, qd, qdd) if filtered else (qd, qdd)


# ----------------------------------------------------------------------------------------------
# Excitation
@dataclass
class Excitation:
    """An optimized finite-Fourier-series trajectory (Swevers et al. 1997):
    theta_j(t) = theta0_j + sum_l a_lj / (l w) sin(l w t) - b_lj / (l w) cos(l w t) + c_j."""

    t: np.ndarray
    theta: np.ndarray
    thetad: np.ndarray
    thetadd: np.ndarray
    condition: float                  # of the stacked base regressor at t (the optimized trajectory)
    condition_start: float            # the same of the random Fourier trajectory the optimizer started from
    base_frequency: float
    coefficients: np.ndarray          # (2, harmonics, 3): a, b
    theta0: np.ndarray
    start: Callable[[Any], Tuple[np.ndarray, np.ndarray, np.ndarray]]
    evaluations: int = 0

    def sample(self, t: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(theta, thetad, thetadd) at times t (e.g. at 1 kHz for a controller)."""
        return _fourier(self.coefficients, self.base_frequency, self.theta0, np.asarray(t, dtype=float))


def _fourier(c: np.ndarray, wf_hz: float, q0: np.ndarray, t: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    a, b = c[0], c[1]                               # (H, 3)
    H = a.shape[0]
    w = 2 * np.pi * wf_hz * np.arange(1, H + 1)     # (H,)
    wt = np.outer(t, w)                             # (N, H)
    s, co = np.sin(wt), np.cos(wt)
    theta = q0 + s @ (a / w[:, None]) - co @ (b / w[:, None]) + np.sum(b / w[:, None], axis=0)
    thetad = co @ a + s @ b
    thetadd = -s @ (a * w[:, None]) + co @ (b * w[:, None])
    return theta, thetad, thetadd


def excitation(robot: Any, duration: float, *, harmonics: int = 5, base_frequency: Optional[float] = None,
               thetad_max: Any = None, samples: int = 200, seed: int = 0, iterations: int = 2000,
               friction: bool = True, **options: Any) -> Excitation:
    """A periodic excitation trajectory minimizing the condition number of the stacked base
    regressor (Swevers, Ganseman, Tukel, De Schutter, Van Brussel 1997).

    Each joint follows a finite Fourier series of `harmonics` harmonics of `base_frequency`
    (default 1 / duration: one period) with theta(0) = theta0, the family's central pose. The
    2 x harmonics coefficients (a, b) of each joint start random (`seed`); the trajectory is scaled so that it keeps within the joint excursion of the
    family's workspace box and |thetad_j| <= thetad_max (a number or (3,), default None: no
    velocity limit); every one of the `samples` states must be accepted by the regressor
    (reachable: a state forward kinematics or the regressor refuses gets a penalty), and
    scipy.optimize.minimize (Nelder-Mead, `iterations` evaluations at most) minimizes the log
    of the condition number. Returns an :class:`Excitation` with the samples t (`samples`
    points over `duration`), theta, thetad, thetadd, the condition reached and that of the
    random start.
    """
    from scipy.optimize import minimize

    if not np.isfinite(duration) or duration <= 0:
        raise ValueError(f"excitation: duration must be > 0, got {duration}")
    if harmonics < 1:
        raise ValueError(f"excitation: harmonics must be >= 1, got {harmonics}")
    wf = 1.0 / duration if base_frequency is None else float(base_frequency)
    if not wf > 0:
        raise ValueError(f"excitation: base_frequency must be > 0, got {base_frequency}")
    vmax = None if thetad_max is None else np.broadcast_to(np.asarray(thetad_max, dtype=float), (3,))
    if vmax is not None and not (vmax > 0).all():
        raise ValueError(f"excitation: thetad_max must be > 0, got {thetad_max}")
    base = base_parameters(robot, friction=friction, **options)
    kin = _kin(robot, options)
    centre, half = _task_box(robot)
    theta0 = np.asarray(robot.inverse_kinematics(centre, **kin), dtype=float)
    # The joint excursion of the workspace box: the smallest over its corners, per joint.
    corners = centre + half * np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)]) * 0.7
    th = np.array([robot.inverse_kinematics(c, **kin) for c in corners])
    span = np.abs(th - theta0).max(axis=0)
    t = np.linspace(0.0, duration, samples, endpoint=False)
    rng = np.random.default_rng(seed)
    H = harmonics

    def traj(x: np.ndarray, tt: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        c = x.reshape(2, H, 3)
        q, qd, qdd = _fourier(c, wf, theta0, t)
        scale = np.min(span / np.maximum(np.abs(q - theta0).max(axis=0), 1e-300))
        if vmax is not None:
            scale = min(scale, np.min(vmax / np.maximum(np.abs(qd).max(axis=0), 1e-300)))
        cs = c * scale
        return (cs,) + _fourier(cs, wf, theta0, tt)

    evals = [0]

    def cost(x: np.ndarray) -> float:
        evals[0] += 1
        _, q, qd, qdd = traj(x, t)
        try:
            Y = robot.regressor_joint(q, qd, qdd, **options)
        except ValueError:
            return 1e3
        W = base.regressor(Y).reshape(-1, base.count)
        sv = np.linalg.svd(W, compute_uv=False)
        if sv[-1] <= 0:
            return 1e3
        return float(np.log(sv[0] / sv[-1]))

    x0 = None
    for _ in range(100):
        cand = rng.normal(size=2 * H * 3)
        if cost(cand) < 1e3:
            x0 = cand
            break
    if x0 is None:
        raise ValueError("excitation: no random Fourier trajectory of this size stays in the workspace")
    c_start = float(np.exp(cost(x0)))
    x = x0
    if iterations > 0:
        r = minimize(cost, x0, method="Nelder-Mead",
                     options={"maxfev": iterations, "xatol": 1e-6, "fatol": 1e-9, "adaptive": True})
        if r.fun <= cost(x0):
            x = r.x
    c, q, qd, qdd = traj(x, t)
    c_end = float(np.exp(cost(x)))
    cs0 = traj(x0, t)[0]

    def start(tt: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        return _fourier(cs0, wf, theta0, np.asarray(tt, dtype=float))

    return Excitation(t, q, qd, qdd, c_end, c_start, wf, c, theta0, start, evals[0])


# ----------------------------------------------------------------------------------------------
# Online payload estimation (C++: include/pardyn/core/payload_estimator.hpp)
_UNKNOWNS = {"mass": 1, "com": 4, "inertia": 10}


class PayloadEstimator:
    """Online estimate of the payload a robot carries, from measured joint states and efforts
    (recursive least squares with forgetting, docs/identification.md "Payload estimation").

    ``robot`` is the known robot *without* the payload. Each sample gives
    ``tau - Y(theta, thetad, thetadd) pi_0 = Y_P delta``: the efforts the known robot does not
    explain, linear in the payload's parameters ``delta`` (the platform's columns of the
    regressor). ``unknowns`` picks ``delta``: ``"mass"`` (every family; the Delta's only choice:
    its platform translates, so a payload's centre of mass does not show in the efforts),
    ``"com"`` (mass and first moments m c; the payload's own inertia neglected) or
    ``"inertia"`` (mass, first moments and the 6 inertia entries about the platform's reference
    point; the default of the 3-RPS and the Carpal Wrist). ``forgetting`` is lambda in (0, 1]:
    old samples fade with a time constant of 1 / (1 - lambda) updates (0.999 at 1 kHz: 1 s).
    ``initial_variance`` and ``max_variance`` set the covariance P0 = initial_variance I and its
    windup guard. ``known`` replaces the known robot's standard parameters (e.g. robot.parameters()
    with identified friction). ``**options`` are the family's regressor options (Delta ``model``,
    RPS3 ``actuation``).
    """

    def __init__(self, robot: Any, forgetting: float = 0.999, *, unknowns: Optional[str] = None,
                 initial_variance: float = 100.0, max_variance: float = 1e8, known: Any = None,
                 **options: Any) -> None:
        from ._robot import Robot, _suggest

        if not isinstance(robot, Robot):
            raise TypeError(f"PayloadEstimator: robot must be a pardyn robot (pardyn.Delta, pardyn.RPS3, "
                            f"pardyn.CarpalWrist), got {type(robot).__name__}")
        valid = tuple(robot._roles.get("ident", ()))
        for key in options:
            if key not in valid:
                names = ("forgetting", "unknowns", "initial_variance", "max_variance", "known") + valid
                raise TypeError(f"PayloadEstimator: unexpected keyword argument {key!r}{_suggest(key, names)}")
        self._robot = robot
        self._options = {o: options.get(o, robot._defaults[o]) for o in valid}
        names = robot.parameter_names(**self._options)
        ident = robot._c.identification(self._options)
        begin, count = int(ident[3]), int(ident[4])
        if unknowns is None:
            unknowns = "inertia" if count >= 10 else "mass"
        if unknowns not in _UNKNOWNS:
            raise ValueError(f"PayloadEstimator: unknowns must be one of {', '.join(map(repr, _UNKNOWNS))}, "
                             f"got {unknowns!r}")
        k = _UNKNOWNS[unknowns]
        if k > count:
            raise ValueError(f"PayloadEstimator: unknowns={unknowns!r}: the {type(robot).__name__}'s platform "
                             "translates, so only the payload's mass shows in the efforts (unknowns='mass')")
        rls = {}
        for key, value in (("forgetting", forgetting), ("initial_variance", initial_variance),
                           ("max_variance", max_variance)):
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
                raise TypeError(f"PayloadEstimator: {key} must be a number, got {value!r}")
            if not np.isfinite(value):
                raise ValueError(f"PayloadEstimator: {key} must be finite, got {value}")
            rls[key] = float(value)
        if not 0.0 < rls["forgetting"] <= 1.0:
            raise ValueError(f"PayloadEstimator: forgetting must be in (0, 1], got {rls['forgetting']}")
        if not rls["initial_variance"] > 0.0:
            raise ValueError(f"PayloadEstimator: initial_variance must be > 0, got {rls['initial_variance']}")
        if not rls["max_variance"] > rls["initial_variance"]:
            raise ValueError(f"PayloadEstimator: max_variance must exceed initial_variance "
                             f"({rls['initial_variance']}), got {rls['max_variance']}")
        self._unknowns = unknowns
        self._names = list(names[begin:begin + k])
        robot.parameters(**self._options)  # the known robot's parameters: ValueError where they overflow
        self._c = robot._c.payload_estimator(self._options, k, rls["forgetting"], rls["initial_variance"],
                                             rls["max_variance"])
        if known is not None:
            self._c.set_known_parameters(known)

    def update(self, theta: Any, thetad: Any, thetadd: Any, tau: Any) -> Any:
        """One sample (each (3,)) or N samples in order (each (N, 3)): measured joint positions,
        rates, accelerations and the actuator efforts. Returns the mass estimate after each
        sample: a float, or (N,). A NaN names its argument and row, mismatched lengths the
        argument, and no sample is used then; a state the kinematics refuses (unreachable,
        singular) raises ValueError naming its row, the samples before it kept."""
        x = _states_in("PayloadEstimator.update", theta=theta, thetad=thetad, thetadd=thetadd, tau=tau)
        one = np.ndim(theta) == 1
        est = self._c.update(x["theta"], x["thetad"], x["thetadd"], x["tau"])
        return float(est[0, 0]) if one else np.array(est[:, 0])

    @property
    def mass(self) -> float:
        """Estimated payload mass [kg]."""
        return float(self._c.estimate[0])

    @property
    def std(self) -> float:
        """Standard deviation of the mass estimate [kg] (from the residual and the covariance)."""
        return float(self._c.estimate_std[0])

    @property
    def offset(self) -> Optional[np.ndarray]:
        """The payload's centre of mass (m c) / m in the platform frame [m] (the Carpal Wrist:
        the distal frame {D}), (3,); None with unknowns="mass" (always on the Delta, whose
        translating platform does not reveal it); zeros while the mass estimate is <= 0."""
        o = self._c.offset
        return None if o is None else np.array(o)

    @property
    def estimate(self) -> np.ndarray:
        """All estimated payload parameters, (K,), named by estimate_names."""
        return np.array(self._c.estimate)

    @property
    def estimate_names(self) -> List[str]:
        """Names of the estimated parameters (the platform's standard parameters they add to)."""
        return list(self._names)

    @property
    def estimate_std(self) -> np.ndarray:
        """Standard deviations of estimate, (K,)."""
        return np.array(self._c.estimate_std)

    @property
    def covariance(self) -> np.ndarray:
        """The RLS covariance P (K, K) (times noise_variance: the estimate's covariance)."""
        return np.array(self._c.covariance)

    @property
    def noise_variance(self) -> float:
        """Residual variance per effort row [effort^2], forgotten like the data."""
        return float(self._c.noise_variance)

    @property
    def updates(self) -> int:
        """Samples used since construction or reset()."""
        return int(self._c.updates)

    @property
    def covariance_resets(self) -> int:
        """Covariance resets since construction or reset() (payload_changed() and windup)."""
        return int(self._c.covariance_resets)

    @property
    def unknowns(self) -> str:
        return self._unknowns

    @property
    def forgetting(self) -> float:
        return float(self._c.rls_options[0])

    @property
    def known_parameters(self) -> np.ndarray:
        """The known robot's standard parameters pi_0 (P,)."""
        return np.array(self._c.known_parameters)

    def payload_changed(self) -> None:
        """A pick or a place happened: keep the estimate, re-open the covariance (fast re-convergence)."""
        self._c.payload_changed()

    def reset(self) -> None:
        """Back to zero payload, initial covariance, no data."""
        self._c.reset()

    def __repr__(self) -> str:
        return (f"PayloadEstimator({type(self._robot).__name__}, unknowns={self._unknowns!r}, "
                f"forgetting={self.forgetting}, mass={self.mass:.6g} kg, updates={self.updates})")


def _check_update_keywords() -> None:
    from ._robot import checked

    PayloadEstimator.update = checked("PayloadEstimator", {})(PayloadEstimator.update)  # type: ignore[method-assign]


_check_update_keywords()
