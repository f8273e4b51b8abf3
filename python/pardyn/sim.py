"""Closed-loop simulation of a Delta robot (docs/simulation.md).

The loop runs in C++ (pardyn::sim::run, the same kernels a controller's firmware would
use): joint-space forward dynamics of the Delta integrated at a fixed step, DC motors (or
ideal torque sources) per joint, a PID, feed-forward PID or computed-torque controller,
and a reference given in joint space or as a platform path (turned into joint angles by
the closed-form inverse kinematics). Example::

    import pardyn, pardyn.sim as sim
    robot = sim.ruu_delta()
    res = sim.simulate(robot, 7.0, platform=sim.circle(0.1), payload=3.0,
                       motors=sim.DCMotor(gear=30), controller=sim.PID.paper(gear=30),
                       joint_damping=0.01)
    res.platform_error  # |p - p_ref| per sample [m]
"""
import math
from dataclasses import asdict, dataclass
from typing import Callable, Optional

import numpy as np

from . import _core
from ._core import Delta

__all__ = ["DCMotor", "PID", "ComputedTorque", "Result", "simulate", "circle", "hold", "ruu_delta"]


@dataclass
class DCMotor:
    """A permanent-magnet DC motor behind an ideal H-bridge, the same at every joint.

    R [ohm], L [H] (0: no electrical lag), Kt [N m/A] (= back-EMF constant), J rotor inertia
    [kg m^2], b rotor viscous damping [N m s/rad], gear ratio (motor angle / joint angle),
    v_supply [V]: the voltage command saturates at +-v_supply. The defaults are the RUU
    paper's Table 3 (no gearbox)."""
    R: float = 1.0
    L: float = 0.005
    Kt: float = 0.05
    J: float = 1e-4
    b: float = 0.0
    gear: float = 1.0
    v_supply: float = 24.0


@dataclass
class PID:
    """Per-joint PID on the joint angle error with a filtered derivative kd n s / (s + n),
    output saturation |u| <= u_max and anti-windup ("clamping" or "back_calculation" with
    gain kaw). Output: volts for DC motors, N m for torque sources. With feedforward=True
    the command adds the motor voltage of pardyn's inverse-dynamics torque along the
    reference (controller_payload: the payload that model assumes; None = the true one)."""
    kp: float = 0.0
    ki: float = 0.0
    kd: float = 0.0
    n: float = 100.0
    u_max: float = math.inf
    anti_windup: str = "clamping"
    kaw: float = 0.0
    feedforward: bool = False
    controller_payload: Optional[float] = None

    @classmethod
    def paper(cls, gear=1.0, **kw):
        """The RUU paper's gains (Kp 5, Ki 30, Kd 0.1, N 300) acting on the motor angle,
        i.e. multiplied by the gear ratio at the joint, output limited to 24 V."""
        return cls(kp=5.0 * gear, ki=30.0 * gear, kd=0.1 * gear, n=300.0, u_max=24.0, **kw)


@dataclass
class ComputedTorque:
    """Computed torque: tau = M(q) (qdd_r + kd e' + kp e + ki int e) + h(q, qd) from pardyn's
    inverse dynamics (plus rotor inertia and joint damping), turned into motor voltages.
    kp = wn^2, kd = 2 zeta wn. controller_payload: the payload the model assumes (None =
    the true one)."""
    wn: float = 30.0
    zeta: float = 1.0
    ki: float = 0.0
    controller_payload: Optional[float] = None


@dataclass
class Result:
    """Time series of one run, one row per recorded sample. q, qd, q_ref, qd_ref [rad,
    rad/s]; command (controller output), applied (after saturation: V for motors, N m for
    torque sources), tau (actuator torque at the joints, N m), current [A], p and p_ref
    (platform position and its reference, m; p_ref is NaN-free zeros for joint references).
    status: "ok" or why the run stopped early; steps: integration steps completed."""
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    command: np.ndarray
    applied: np.ndarray
    tau: np.ndarray
    current: np.ndarray
    p: np.ndarray
    p_ref: np.ndarray
    status: str
    steps: int

    @property
    def joint_error(self):
        """q_ref - q per sample [rad], shape (N, 3)."""
        return self.q_ref - self.q

    @property
    def platform_error(self):
        """|p - p_ref| per sample [m], shape (N,)."""
        return np.linalg.norm(self.p - self.p_ref, axis=1)


def circle(radius, centre=(0.0, 0.0, -0.2944106), period=5.0, phase=-1.3 * math.pi):
    """The platform path of the RUU paper's Eq. 25: a horizontal circle, one turn per
    `period` seconds, angle 2 pi t / period + phase. Returns path(t) -> (p, pd, pdd), each
    of shape (len(t), 3)."""
    c = np.asarray(centre, dtype=float)
    w = 2.0 * math.pi / period

    def path(t):
        t = np.asarray(t, dtype=float)
        a = w * t + phase
        ca, sa, z = np.cos(a), np.sin(a), np.zeros_like(t)
        p = c + radius * np.stack([ca, sa, z], axis=1)
        pd = radius * w * np.stack([-sa, ca, z], axis=1)
        pdd = -radius * w * w * np.stack([ca, sa, z], axis=1)
        return p, pd, pdd

    return path


def hold(value):
    """A constant reference (platform point or joint vector) as path(t) -> (x, 0, 0)."""
    v = np.asarray(value, dtype=float)

    def path(t):
        n = len(np.atleast_1d(t))
        x = np.tile(v, (n, 1))
        return x, np.zeros_like(x), np.zeros_like(x)

    return path


def ruu_delta(payload=0.0):
    """The RUU Delta of the SimMechanics paper: its Table 5 geometry converted to pardyn's R
    (base centre to the actuator axes = the base triangle's inradius s_B sqrt(3)/6) and r
    (platform centre to the forearm joints = the platform triangle's circumradius s_P/sqrt(3)),
    its Table 2 masses (upper leg 0.38278 kg, two lower legs of 0.33927 kg per forearm,
    platform 0.75751 kg) and leg azimuths -90, 30, 150 degrees."""
    return Delta(R=0.46072 * math.sqrt(3.0) / 6.0, r=0.1645 / math.sqrt(3.0), L=0.292, l=0.372,
                 m1=0.38278, m2=2 * 0.33927, mP=0.75751 + payload,
                 gamma=np.radians([-90.0, 30.0, 150.0]))


def _gains(controller):
    if isinstance(controller, PID):
        d = asdict(controller)
        kind = "feedforward_pid" if d.pop("feedforward") else "pid"
        payload = d.pop("controller_payload")
        return kind, d, payload
    if isinstance(controller, ComputedTorque):
        return "computed_torque", dict(kp=controller.wn ** 2, kd=2.0 * controller.zeta * controller.wn,
                                       ki=controller.ki), controller.controller_payload
    raise TypeError("controller must be a pardyn.sim.PID or pardyn.sim.ComputedTorque")


def simulate(robot, duration, *, platform: Optional[Callable] = None, joint: Optional[Callable] = None,
             payload=0.0, model="complete", motors: Optional[DCMotor] = DCMotor(), tau_max=math.inf,
             joint_damping=0.0, controller=None, dt=1e-3, control_every=1, record_every=1, integrator="rk4",
             q0=None, start=None, preload=True):
    """One closed-loop run of `robot` (a pardyn.Delta) for `duration` seconds.

    Reference: platform=path or joint=path, path(t) -> (x, xd, xdd) arrays of shape
    (len(t), 3), sampled at every control tick (period dt * control_every). payload [kg] is
    added to the platform of the simulated robot. motors: a DCMotor, or None for ideal
    torque sources limited to tau_max. joint_damping [N m s/rad] at the actuated joints.
    controller: a PID or ComputedTorque (default: the paper's PID at the motors' gear).
    integrator: "rk4" or "semi_implicit_euler". Start: at rest at joint angles q0, or at the
    platform point `start`, or (default) at the reference's first sample; with preload the
    motors carry the holding current and the PID integral the holding command."""
    if (platform is None) == (joint is None):
        raise ValueError("simulate: give exactly one of platform= or joint=")
    if controller is None:
        controller = PID.paper(gear=motors.gear if motors is not None else 1.0)
    kind, gains, controller_payload = _gains(controller)
    steps = int(round(duration / dt))
    ref_dt = dt * control_every
    t_ref = np.arange(steps // control_every + 1) * ref_dt
    x, xd, xdd = (platform or joint)(t_ref)
    if start is not None:
        q0 = robot.inverse_kinematics(np.asarray(start, dtype=float))
    out = _core.simulate_delta(
        robot=robot.to_dict(), payload=float(payload), model=model,
        motors=None if motors is None else asdict(motors), tau_max=tau_max, joint_damping=joint_damping,
        controller=kind, gains=gains, controller_payload=controller_payload,
        reference="platform" if platform is not None else "joint",
        r0=np.ascontiguousarray(x, dtype=float), r1=np.ascontiguousarray(xd, dtype=float),
        r2=np.ascontiguousarray(xdd, dtype=float), ref_dt=ref_dt,
        q0=None if q0 is None else np.asarray(q0, dtype=float), preload=bool(preload), dt=float(dt), steps=steps,
        control_every=int(control_every), record_every=int(record_every), integrator=integrator)
    out.pop("tau_gravity_start", None)
    return Result(**out)
