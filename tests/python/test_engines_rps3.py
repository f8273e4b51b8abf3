"""The 3-RPS against Pinocchio and MuJoCo (docs/engines.md, "3-RPS"): a spanning tree (platform
on three prismatic and three Euler revolute joints, each leg a revolute and a prismatic) with
the three spherical-joint closures; RNEA plus the closure solve must give pardyn's actuator
efforts, for revolute and for prismatic actuation, to 1e-9 relative; the exported MJCF must
carry the same inertia and follow a trajectory under pardyn's efforts."""
import numpy as np
import pytest

import pardyn

if not hasattr(pardyn, "RPS3"):
    pytest.skip("pardyn.RPS3 bindings not available", allow_module_level=True)

from pardyn.engines.pinocchio_rps3 import NQ, PinocchioRPS3, leg_index  # noqa: E402


def efforts(result):
    """The binding returns (tau, power); the efforts alone."""
    return np.asarray(result[0] if isinstance(result, tuple) else result)


def random_task_states(robot, n, seed):
    """n task states (x, xd, xdd), x = (z, alpha1, alpha2), on which pardyn's both schemes are regular."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        x = np.array([robot.h + rng.uniform(-0.15, 0.15), rng.uniform(-0.25, 0.25), rng.uniform(-0.25, 0.25)])
        xd = rng.uniform(-1, 1, 3) * [0.5, 1.0, 1.0]
        xdd = rng.uniform(-1, 1, 3) * [5.0, 10.0, 10.0]
        try:
            for act in ("revolute", "prismatic"):
                robot.inverse_dynamics(x, xd, xdd, actuation=act)
        except ValueError:
            continue
        out.append((x, xd, xdd))
    return [np.array(z) for z in zip(*out)]


@pytest.fixture(scope="module")
def robot():
    return pardyn.RPS3.staicu_example()


def test_tree_is_assembled_at_pardyn_joint_values(robot):
    pin_rps = PinocchioRPS3(robot)
    x, xd, xdd = random_task_states(robot, 30, seed=1)
    for row in zip(x, xd, xdd):
        p, alpha = (np.asarray(a) for a in robot.platform_pose(*row)[:2])
        q = pin_rps.tree_configuration(p, alpha)
        assert q.shape == (NQ,)
        assert np.max(np.abs(pin_rps.closure_error(q))) < 1e-12
        np.testing.assert_allclose(q[[leg_index(i) for i in range(3)]], robot.inverse_kinematics(row[0], actuation="revolute"),
                                   atol=1e-12)
        np.testing.assert_allclose(q[[leg_index(i) + 1 for i in range(3)]],
                                   robot.inverse_kinematics(row[0], actuation="prismatic"), atol=1e-12)


@pytest.mark.parametrize("actuation", ["revolute", "prismatic"])
@pytest.mark.parametrize("method", ["virtual_work", "lagrange"])
def test_pinocchio_matches_pardyn(robot, actuation, method):
    x, xd, xdd = random_task_states(robot, 1000, seed=7)
    tau_pin = PinocchioRPS3(robot).inverse_dynamics(x, xd, xdd, actuation=actuation)
    tau = efforts(robot.inverse_dynamics(x, xd, xdd, actuation=actuation, method=method))
    err = float(np.max(np.abs(tau - tau_pin)) / np.max(np.abs(tau_pin)))
    print(f"\n[engines] 3-RPS pinocchio vs pardyn ({actuation}, {method}), 1000 states: rel {err:.3g}")
    assert err < 1e-9


# -- MuJoCo ---------------------------------------------------------------------------------
def test_mjcf_carries_pardyn_inertia(robot):
    import mujoco
    import pinocchio as pin

    from pardyn.engines.mjcf_rps3 import to_mjcf_rps3

    pin_rps = PinocchioRPS3(robot)
    model = mujoco.MjModel.from_xml_string(to_mjcf_rps3(robot))
    data = mujoco.MjData(model)
    M = np.zeros((NQ, NQ))
    x, xd, xdd = random_task_states(robot, 20, seed=4)
    for row in zip(x, xd, xdd):
        p, alpha = (np.asarray(a) for a in robot.platform_pose(*row)[:2])
        q = pin_rps.tree_configuration(p, alpha)
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        gap = max(np.linalg.norm(data.site(f"tip_{i}").xpos - data.site(f"platform_{i}").xpos) for i in range(3))
        assert gap < 1e-12
        mujoco.mj_fullM(model, data, M)
        Mp = pin.crba(pin_rps.model, pin_rps.data, q)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        assert np.max(np.abs(M - Mp)) < 1e-9 * np.max(np.abs(Mp))


def wobble(robot, period=1.0):
    """Task trajectory x(t) = (h + 0.05 sin wt, 0.15 sin wt, 0.1 (1 - cos wt)) with its rates."""
    w = 2 * np.pi / period

    def f(t):
        t = np.asarray(t, float)
        s, c = np.sin(w * t), np.cos(w * t)
        x = np.stack([robot.h + 0.05 * s, 0.15 * s, 0.1 * (1 - c)], axis=-1)
        xd = np.stack([0.05 * w * c, 0.15 * w * c, 0.1 * w * s], axis=-1)
        xdd = np.stack([-0.05 * w * w * s, -0.15 * w * w * s, 0.1 * w * w * c], axis=-1)
        return x, xd, xdd

    return f


@pytest.mark.parametrize("actuation", ["revolute", "prismatic"])
def test_mujoco_follows_pardyn_efforts(robot, actuation):
    """MuJoCo driven open-loop by pardyn's efforts (taken at mid-step) follows the task trajectory."""
    import mujoco

    model = mujoco.MjModel.from_xml_string(robot.to_mjcf(actuation=actuation))
    data = mujoco.MjData(model)
    h, steps = model.opt.timestep, 5000
    traj = wobble(robot)
    tau = efforts(robot.inverse_dynamics(*traj((np.arange(steps) + 0.5) * h), actuation=actuation))
    x0 = [z[0] for z in traj(np.array([0.0]))]
    q, v, _ = PinocchioRPS3(robot).tree_state(*x0)
    data.qpos[:] = q
    data.qvel[:] = v
    x_ref = traj((np.arange(steps) + 1) * h)[0]
    err = gap = 0.0
    for k in range(steps):
        data.ctrl[:] = tau[k]
        mujoco.mj_step(model, data)
        err = max(err, float(np.max(np.abs(data.qpos[[2, 3, 4]] - x_ref[k]))))
        gap = max(gap, max(np.linalg.norm(data.site(f"tip_{i}").xpos - data.site(f"platform_{i}").xpos)
                           for i in range(3)))
    print(f"\n[engines] 3-RPS mujoco tracking ({actuation}), {steps} steps: max task error {err:.3g}, "
          f"max closure gap {gap:.3g} m, peak effort {np.max(np.abs(tau)):.3g}")
    assert err < 1e-5
    assert gap < 1e-6
