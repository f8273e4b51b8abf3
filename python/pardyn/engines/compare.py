"""pardyn against Pinocchio and MuJoCo: the figures of docs/engines.md.

Each function returns a dict of measured figures; tests/python/test_engines.py asserts bounds
on them and ``python -m pardyn.engines`` prints them.
"""
from __future__ import annotations

import math

import numpy as np

from ._spec import delta_spec
from .mjcf import DEFAULT_SOLIMP, DEFAULT_SOLREF, DEFAULT_TIMESTEP, to_mjcf
from .tree import ACTUATED, NQ, tree_configuration


def random_platform_states(delta, n: int, seed: int = 0, radius: float = 0.25, z=(-1.05, -0.70),
                           vmax: float = 1.5, amax: float = 20.0):
    """n reachable platform states (p, pd, pdd), each (n, 3), inside a conservative workspace."""
    rng = np.random.default_rng(seed)
    s = delta_spec(delta)
    ps = []
    while len(ps) < n:
        rr, ph = radius * math.sqrt(rng.uniform()), rng.uniform(0, 2 * math.pi)
        p = np.array([rr * math.cos(ph), rr * math.sin(ph), rng.uniform(*z)])
        try:
            tree_configuration(s, p)
        except ValueError:
            continue
        ps.append(p)
    p = np.array(ps)
    return p, rng.uniform(-vmax, vmax, (n, 3)), rng.uniform(-amax, amax, (n, 3))


def relative_error(a, b) -> float:
    """max |a - b| / max |b| over a whole set of states."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


# -- Pinocchio ------------------------------------------------------------------------------
def pinocchio_agreement(delta, n: int = 2000, seed: int = 0) -> dict:
    """pardyn's complete-model torques (every method) against the Pinocchio route on n states."""
    from .pinocchio_delta import PinocchioDelta

    pin_delta = PinocchioDelta(delta)
    p, pd, pdd = random_platform_states(delta, n, seed)
    tau_pin = pin_delta.inverse_dynamics(p, pd, pdd)
    out = {"states": n}
    for method in ("lagrange", "virtual_work", "newton_euler"):
        tau = np.asarray(delta.inverse_dynamics(p, pd, pdd, model="complete", method=method))
        out[f"tau_rel_{method}"] = relative_error(tau, tau_pin)
    return out


def pinocchio_forward_agreement(delta, n: int = 300, seed: int = 1) -> dict:
    """pardyn's forward dynamics against Pinocchio's rigid-constraint (KKT) forward dynamics."""
    from .pinocchio_delta import PinocchioDelta

    pin_delta = PinocchioDelta(delta)
    p, pd, _ = random_platform_states(delta, n, seed)
    rng = np.random.default_rng(seed + 1)
    theta = np.asarray(delta.inverse_kinematics(p))
    thetad = np.asarray(delta.joint_velocity(p, pd))
    tau = np.asarray(delta.gravity_torques(theta)) + rng.uniform(-20, 20, (n, 3))
    acc_pardyn = np.asarray(delta.forward_dynamics(theta, thetad, tau))
    acc_pin = np.empty_like(acc_pardyn)
    for k in range(n):
        q, v = pin_delta.tree_state_from_joints(theta[k], thetad[k], p[k])
        acc_pin[k] = pin_delta.forward_dynamics_tree(q, v, tau[k])[list(ACTUATED)]
    return {"states": n, "thetadd_rel": relative_error(acc_pardyn, acc_pin)}


# -- MuJoCo ---------------------------------------------------------------------------------
def mujoco_model(delta, **mjcf_options):
    import mujoco

    model = mujoco.MjModel.from_xml_string(to_mjcf(delta, **mjcf_options))
    return model, mujoco.MjData(model)


def closure_gap(model, data) -> float:
    """Largest |tip_i - platform_i| [m] in MuJoCo's current state."""
    gaps = [np.linalg.norm(data.site(f"tip_{i}").xpos - data.site(f"platform_{i}").xpos) for i in range(3)]
    return float(max(gaps))


def quintic_line(pa, pb, duration: float):
    """Rest-to-rest minimum-jerk line pa -> pb: a function t -> (p, pd, pdd), constant after."""
    pa, pb = np.asarray(pa, float), np.asarray(pb, float)

    def f(t):
        s = np.clip(np.asarray(t, float) / duration, 0.0, 1.0)[..., None]
        f0 = 10 * s**3 - 15 * s**4 + 6 * s**5
        f1 = (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
        f2 = (60 * s - 180 * s**2 + 120 * s**3) / duration**2
        return pa + (pb - pa) * f0, (pb - pa) * f1, (pb - pa) * f2

    return f


def circle(centre, radius: float, period: float):
    """Horizontal circle at constant angular rate: t -> (p, pd, pdd)."""
    c = np.asarray(centre, float)
    w = 2 * math.pi / period

    def f(t):
        t = np.asarray(t, float)[..., None]
        cs, sn = np.cos(w * t), np.sin(w * t)
        z = np.zeros_like(cs)
        p = c + radius * np.concatenate([cs, sn, z], axis=-1)
        pd = radius * w * np.concatenate([-sn, cs, z], axis=-1)
        pdd = -radius * w * w * np.concatenate([cs, sn, z], axis=-1)
        return p, pd, pdd

    return f


def mujoco_tracking(delta, trajectory, duration: float, timestep: float = DEFAULT_TIMESTEP,
                    integrator: str = "RK4", solref=DEFAULT_SOLREF, solimp=DEFAULT_SOLIMP) -> dict:
    """MuJoCo driven open-loop by pardyn's inverse-dynamics torques along `trajectory`.

    The torque of each step is pardyn's at the step's midpoint (MuJoCo holds a control
    constant over a step). Returns the largest platform position error and closure gap.
    """
    import mujoco

    from .pinocchio_delta import PinocchioDelta

    model, data = mujoco_model(delta, timestep=timestep, integrator=integrator, solref=solref, solimp=solimp)
    steps = int(round(duration / timestep))
    t_mid = (np.arange(steps) + 0.5) * timestep
    tau = np.asarray(delta.inverse_dynamics(*trajectory(t_mid)))
    p0, pd0, pdd0 = (x[0] for x in trajectory(np.array([0.0])))
    q, v, _ = PinocchioDelta(delta).tree_state(p0, pd0, pdd0)
    data.qpos[:] = q
    data.qvel[:] = v
    p_ref = trajectory((np.arange(steps) + 1) * timestep)[0]
    theta_ref = np.asarray(delta.inverse_kinematics(p_ref))
    err_p = err_theta = gap = 0.0
    for k in range(steps):
        data.ctrl[:] = tau[k]
        mujoco.mj_step(model, data)
        err_p = max(err_p, float(np.max(np.abs(data.qpos[:3] - p_ref[k]))))
        err_theta = max(err_theta, float(np.max(np.abs(data.qpos[list(ACTUATED)] - theta_ref[k]))))
        gap = max(gap, closure_gap(model, data))
    return {"steps": steps, "timestep": timestep, "integrator": integrator, "solref": tuple(solref),
            "solimp": tuple(solimp), "max_position_error_m": err_p, "max_theta_error_rad": err_theta,
            "max_closure_gap_m": gap, "peak_tau": float(np.max(np.abs(tau)))}


def mujoco_acceleration_difference(delta, n: int = 300, seed: int = 2, **mjcf_options) -> dict:
    """MuJoCo's mj_forward accelerations against pardyn's forward dynamics at random assembled states."""
    import mujoco

    from .pinocchio_delta import PinocchioDelta

    pin_delta = PinocchioDelta(delta)
    model, data = mujoco_model(delta, **mjcf_options)
    p, pd, _ = random_platform_states(delta, n, seed)
    rng = np.random.default_rng(seed + 1)
    theta = np.asarray(delta.inverse_kinematics(p))
    thetad = np.asarray(delta.joint_velocity(p, pd))
    tau = np.asarray(delta.gravity_torques(theta)) + rng.uniform(-20, 20, (n, 3))
    acc = np.asarray(delta.forward_dynamics(theta, thetad, tau))
    acc_mj = np.empty_like(acc)
    for k in range(n):
        q, v = pin_delta.tree_state_from_joints(theta[k], thetad[k], p[k])
        data.qpos[:] = q
        data.qvel[:] = v
        data.ctrl[:] = tau[k]
        mujoco.mj_forward(model, data)
        acc_mj[k] = data.qacc[list(ACTUATED)]
    per_state = np.max(np.abs(acc_mj - acc), axis=1) / np.max(np.abs(acc), axis=1)
    return {"states": n, "thetadd_rel": relative_error(acc_mj, acc), "thetadd_rel_median": float(np.median(per_state)),
            "thetadd_max_abs": float(np.max(np.abs(acc_mj - acc))), "thetadd_scale": float(np.max(np.abs(acc)))}


def mujoco_mass_matrix_agreement(delta, n: int = 50, seed: int = 3) -> dict:
    """MuJoCo's joint-space mass matrix of the exported tree against Pinocchio's CRBA."""
    import mujoco
    import pinocchio as pin

    from .pinocchio_delta import PinocchioDelta

    pin_delta = PinocchioDelta(delta)
    model, data = mujoco_model(delta)
    p, _, _ = random_platform_states(delta, n, seed)
    worst = 0.0
    M = np.zeros((NQ, NQ))
    for k in range(n):
        q = tree_configuration(delta_spec(delta), p[k])
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        mujoco.mj_fullM(model, data, M)
        Mp = pin.crba(pin_delta.model, pin_delta.data, q)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        worst = max(worst, float(np.max(np.abs(M - Mp)) / np.max(np.abs(Mp))))
    return {"states": n, "mass_matrix_rel": worst, "total_mass": float(np.sum(model.body_mass))}
