"""The 3-RPS against Pinocchio (docs/engines.md, "3-RPS"): a spanning tree (platform on three
prismatic and three Euler revolute joints, each leg a revolute and a prismatic) with the
three spherical-joint closures; RNEA plus the closure solve must give pardyn's actuator
efforts, for revolute and for prismatic actuation, to 1e-9 relative."""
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
