"""pardyn.CarpalWrist: the API has the shape of pardyn.Delta's (one state or a trajectory,
float32 in -> float32 out, ValueError naming the problem), and the physics holds from Python."""
import pickle

import numpy as np
import pytest

import pardyn
from search1d import minimize_along


def tool_states(n, seed):
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(-np.pi, np.pi, n), rng.uniform(0.05, 1.6, n), rng.uniform(0.02, 0.05, n)])
    xd = np.column_stack([rng.normal(0, 1, n), rng.normal(0, 1, n), rng.normal(0, 0.01, n)])
    xdd = np.column_stack([rng.normal(0, 10, n), rng.normal(0, 10, n), rng.normal(0, 0.1, n)])
    return x, xd, xdd


@pytest.fixture(scope="module")
def wrist():
    return pardyn.CarpalWrist()


@pytest.fixture(scope="module")
def loaded():
    return pardyn.CarpalWrist(g=[1.0, -2.0, -9.5], tool_com=[0.003, 0.0, 0.02], base_leg_mass=0.06,
                              distal_leg_mass=0.05, node_mass=0.015, rotor_inertia=2e-6)


def test_defaults_are_the_sources_prototype(wrist):
    assert wrist.l == 0.07 and wrist.b == 0.03 and wrist.mP == 1.24
    np.testing.assert_allclose(np.diag(wrist.tool_inertia), [1.546e-3, 0.814e-3, 0.814e-3])
    np.testing.assert_allclose(wrist.tool_com, [0, 0, 0.02])
    np.testing.assert_allclose(wrist.gravity, [0, 0, -9.81])
    assert repr(pardyn.CarpalWrist.canfield1997()) == repr(wrist)


def test_single_state_and_trajectory_shapes(wrist):
    x, xd, xdd = tool_states(7, 1)
    th = wrist.inverse_kinematics(x)
    assert th.shape == (7, 3) and wrist.inverse_kinematics(x[0]).shape == (3,)
    assert wrist.jacobian(th).shape == (7, 3, 3) and wrist.jacobian(th[0]).shape == (3, 3)
    assert wrist.mass_matrix(th).shape == (7, 3, 3)
    assert wrist.singularity_measures(th).shape == (7, 3)
    assert wrist.energies_joint(th, th * 0)[0].shape == (7,)
    f = wrist.distal_frame(th)
    assert f["R"].shape == (7, 3, 3) and f["plunge"].shape == (7,) and f["centre"].shape == (7, 3)
    s, sd, sdd = wrist.normal_motion(th, th * 0, th * 0)
    assert s.shape == sd.shape == sdd.shape == (7, 3)
    np.testing.assert_allclose(wrist.forward_kinematics(th), x, atol=1e-13)


def test_float32_in_float32_out(wrist):
    x, xd, xdd = tool_states(5, 2)
    tau64 = wrist.inverse_dynamics(x, xd, xdd)
    tau32 = wrist.inverse_dynamics(x.astype(np.float32), xd.astype(np.float32), xdd.astype(np.float32))
    assert tau32.dtype == np.float32
    np.testing.assert_allclose(tau32, tau64, rtol=2e-3, atol=1e-4)


def test_errors_name_the_problem(wrist):
    with pytest.raises(ValueError, match="unreachable"):
        wrist.inverse_kinematics([0.0, 0.0, 0.09])
    with pytest.raises(ValueError, match="wrong shape"):
        wrist.inverse_kinematics([0.0, 0.0])
    with pytest.raises(ValueError, match="method"):
        wrist.inverse_dynamics_joint([2.5, 2.5, 2.5], [0, 0, 0], [0, 0, 0], method="newton")
    with pytest.raises(ValueError, match="l must be > 0"):
        pardyn.CarpalWrist(l=-1)
    with pytest.raises(ValueError, match="invalid parameters"):
        pardyn.CarpalWrist(tool_inertia=[1.0, 0.1, 0.1])
    with pytest.raises(ValueError, match=r"b = 1e-17 is below the robot's precision"):
        pardyn.CarpalWrist(b=1e-17)
    with pytest.raises(ValueError, match="singular"):
        wrist.platform_motion(wrist.inverse_kinematics([0.0, 0.0, 0.04]), [0.1, 0, 0], [0, 0, 0])


def test_constraint_measure_on_the_prototype_move(wrist):
    """The third singularity measure (docs/carpal.md, "Singularities") along the source's move as
    examples/carpal_prototype.py runs it (alpha = 0, p_d = 0.04 m, beta from -90 to +90 deg): it dips
    to zero once, near beta = -77.3 deg, where pardyn's serial and parallel measures stay large;
    the kernels refuse that state and accept its neighbours a thousandth of a degree away."""
    beta = np.linspace(-np.pi / 2, np.pi / 2, 3601)
    x = np.column_stack([0 * beta, beta, 0 * beta + 0.04])
    m = wrist.singularity_measures(wrist.inverse_kinematics(x))
    assert np.all((m >= 0) & (m <= 1 + 1e-12))
    assert m[:, :2].min() > 0.5
    dips = [k for k in range(1, len(beta) - 1) if m[k, 2] < m[k - 1, 2] and m[k, 2] < m[k + 1, 2]]
    assert len(dips) == 1 and abs(np.degrees(beta[dips[0]]) + 77.3) < 0.1
    f = lambda b: float(wrist.singularity_measures(wrist.inverse_kinematics([0.0, b, 0.04]))[2])  # noqa: E731
    root = minimize_along(f, beta[dips[0] - 1], beta[dips[0] + 1])
    assert f(root) < 1e-12
    th = wrist.inverse_kinematics([0.0, root, 0.04])
    with pytest.raises(ValueError, match="singular"):
        wrist.inverse_dynamics_joint(th, [0.1, 0, 0], [0, 0, 0])
    for d in (-2e-5, 2e-5):
        assert np.all(np.isfinite(wrist.inverse_dynamics([0.0, root + d, 0.04], [0, 0.5, 0], [0, 0, 0])))
    # float32: the same measure to float precision.
    m32 = wrist.singularity_measures(wrist.inverse_kinematics(x[::10]).astype(np.float32))
    assert m32.dtype == np.float32 and np.abs(m32[:, 2] - m[::10, 2]).max() < 2e-5


def test_pickle_and_to_dict_round_trip(loaded):
    again = pickle.loads(pickle.dumps(loaded))
    assert repr(again) == repr(loaded)
    again2 = pardyn.CarpalWrist(**loaded.to_dict())
    th = loaded.inverse_kinematics([0.4, 0.8, 0.04])
    np.testing.assert_array_equal(again2.mass_matrix(th), loaded.mass_matrix(th))


@pytest.mark.parametrize("method", ["virtual_work", "lagrange"])
def test_joint_space_terms_and_methods(loaded, method):
    x, xd, xdd = tool_states(50, 3)
    th = loaded.inverse_kinematics(x)
    thd = loaded.joint_velocity(x, xd)
    thdd = loaded.joint_acceleration(x, xd, xdd)
    tau = loaded.inverse_dynamics_joint(th, thd, thdd, method=method)
    np.testing.assert_allclose(tau, loaded.inverse_dynamics(x, xd, xdd, method="lagrange"), rtol=1e-9, atol=1e-12)
    M = loaded.mass_matrix(th, method=method)
    h = loaded.bias(th, thd, method=method)
    np.testing.assert_allclose(tau, np.einsum("nij,nj->ni", M, thdd) + h, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(loaded.forward_dynamics(th, thd, tau, method=method), thdd, rtol=1e-8, atol=1e-8)
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_power_balance_along_a_trajectory(loaded):
    """sum(tau * thetad) = dE/dt, dE/dt by central differences of the energy along the motion."""
    x, xd, xdd = tool_states(20, 4)
    th, thd, thdd = loaded.inverse_kinematics(x), loaded.joint_velocity(x, xd), loaded.joint_acceleration(x, xd, xdd)
    h = 1e-5

    def E(t):
        return sum(loaded.energies_joint(th + thd * t + thdd * t * t / 2, thd + thdd * t))

    dEdt = (E(-2 * h) - 8 * E(-h) + 8 * E(h) - E(2 * h)) / (12 * h)
    power = np.einsum("ni,ni->n", loaded.inverse_dynamics_joint(th, thd, thdd), thd)
    np.testing.assert_allclose(power, dEdt, rtol=1e-6, atol=1e-8)


def test_tool_motion_inverts_joint_motion(wrist):
    x, xd, xdd = tool_states(30, 5)
    th, thd, thdd = wrist.inverse_kinematics(x), wrist.joint_velocity(x, xd), wrist.joint_acceleration(x, xd, xdd)
    x2, xd2, xdd2 = wrist.platform_motion(th, thd, thdd)
    np.testing.assert_allclose(x2, x, atol=1e-12)
    np.testing.assert_allclose(xd2, xd, rtol=1e-9, atol=1e-10)
    np.testing.assert_allclose(xdd2, xdd, rtol=1e-8, atol=1e-8)


def test_prototype_example_runs_and_matches_the_source(tmp_path):
    """examples/carpal_prototype.py writes its plots, and its tool-mass peak moment is of the
    order of the ~1 N m the source reports for its geared steppers (Sec. 5.4)."""
    import os
    import re
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    out = subprocess.run([sys.executable, os.path.join(root, "examples", "carpal_prototype.py"), "--out-dir",
                          str(tmp_path), "--points", "601"], capture_output=True, text=True, check=True).stdout
    for name in ("carpal_path.png", "carpal_moments.png", "carpal_full_model.png"):
        assert (tmp_path / name).stat().st_size > 10000
    peak = float(re.search(r"tool-mass model: peak \|M\| = ([0-9.]+)", out).group(1))
    full = float(re.search(r"full model: peak \|M\| = ([0-9.]+)", out).group(1))
    assert 0.7 < peak < 1.3 and full > peak
