"""The C++ kernels against the outside reference data tests/data/delta_brinker2015_reference.json
(two independent computations that agree to 1e-13): joint motion and torques of the complete
model and of Brinker's simplified models A and B, along six trajectories."""
import numpy as np
import pytest

from conftest import METHODS, TOL


@pytest.fixture(scope="module")
def trajectories(brinker_data):
    return {t["name"]: t for t in brinker_data["trajectories"]}


def test_parameters_are_brinker2015(brinker, brinker_data):
    prm = brinker_data["params"]
    for k in ("R", "r", "L", "l", "m1", "m2", "mP", "c1", "I1", "Im", "mE"):
        assert getattr(brinker, k) == pytest.approx(prm[k], rel=1e-15, abs=0), k
    assert brinker.g == prm["g0"]
    assert np.allclose(brinker.gamma, prm["gamma"], rtol=0, atol=1e-15)


NAMES = ["line_quintic", "circle", "helix", "random_smooth", "near_edge", "static_poses"]


@pytest.mark.parametrize("name", NAMES)
def test_joint_motion(brinker, trajectories, name):
    t = trajectories[name]
    p, pd, pdd = (np.array(t[k]) for k in ("p", "pdot", "pddot"))
    assert np.max(np.abs(brinker.inverse_kinematics(p) - np.array(t["theta"]))) < 1e-10
    thd = np.array(t["thetadot"])
    assert np.max(np.abs(brinker.joint_velocity(p, pd) - thd)) < 1e-9 * max(1.0, np.abs(thd).max())
    thdd = np.array(t["thetaddot"])
    assert np.max(np.abs(brinker.joint_acceleration(p, pd, pdd) - thdd)) < 1e-9 * max(1.0, np.abs(thdd).max())


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("model", ["complete", "A", "B"])
@pytest.mark.parametrize("name", NAMES)
def test_torques(brinker, trajectories, name, model, method):
    t = trajectories[name]
    p, pd, pdd = (np.array(t[k]) for k in ("p", "pdot", "pddot"))
    tau = brinker.inverse_dynamics(p, pd, pdd, model=model, method=method)
    err = np.max(np.abs(tau - np.array(t["tau"][model]))) / t["tau_scale"]
    assert err < TOL, err
    # The same torques from the joint state.
    th, thd, thdd = (np.array(t[k]) for k in ("theta", "thetadot", "thetaddot"))
    tau_j = brinker.inverse_dynamics_joint(th, thd, thdd, model=model, method=method)
    assert np.max(np.abs(tau_j - np.array(t["tau"][model]))) / t["tau_scale"] < TOL


def test_static_poses_are_gravity_torques(brinker, trajectories):
    t = trajectories["static_poses"]
    th = np.array(t["theta"])
    for model in ("complete", "A", "B"):
        assert np.max(np.abs(brinker.gravity_torques(th, model=model) - np.array(t["tau"][model]))) < 1e-9 * t["tau_scale"]
    # CONVENTIONS: motors holding the resting robot on the base axis give tau < 0.
    p = np.array(t["p"])
    on_axis = np.hypot(p[:, 0], p[:, 1]) < 1e-12
    assert on_axis.any() and np.all(np.array(t["tau"]["complete"])[on_axis] < 0)
