"""pardyn.RPS3: API shape (as pardyn.Delta), bad input, and physics through the bindings:
the paper's equal powers on a vertical motion, power balance, statics, round trips."""
import pickle

import numpy as np
import pytest

import pardyn

SCHEMES = ["revolute", "prismatic"]


@pytest.fixture(scope="module")
def robot():
    return pardyn.RPS3.staicu_example()


def states(n, seed=0, tilt=0.15):
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(1.0, 1.4, n), rng.uniform(-tilt, tilt, n), rng.uniform(-tilt, tilt, n)])
    return x, rng.normal(size=(n, 3)), 3 * rng.normal(size=(n, 3))


def test_constructor_defaults_are_the_paper_robot(robot):
    r = pardyn.RPS3()
    assert r.to_dict()["l2"] == pytest.approx(1.3 - 0.35)
    assert robot.beta == pytest.approx(np.arctan2(0.5, 1.2))
    assert np.allclose(r.Jp, np.diag([5 * 0.25 / 8, 5 * 0.25 / 8, 5 * 0.25 / 4]))
    back = pickle.loads(pickle.dumps(robot))
    x, xd, xdd = states(5)
    assert np.array_equal(back.inverse_dynamics(x, xd, xdd), robot.inverse_dynamics(x, xd, xdd))
    assert "RPS3(" in repr(robot)


@pytest.mark.parametrize("kw, msg", [(dict(m1=-1), "m1 must be >= 0"), (dict(r=0), "r must be > 0"),
                                     (dict(l0=float("nan")), "l0 must be finite"), (dict(h="x"), "h must be a number"),
                                     (dict(Jp=[1, 1, 5]), "triangle"), (dict(J1=[1, 2]), "J1 must be 3 numbers"),
                                     (dict(r=1e-16), "r = 1e-16 is below the robot's precision"),
                                     (dict(l0=1e-15, r=1e-16), "l0 = 1e-15 is below the robot's precision")])
def test_bad_parameters_raise_value_error(kw, msg):
    with pytest.raises(ValueError, match=msg):
        pardyn.RPS3(**kw)


def test_shapes_dtypes_and_bad_input(robot):
    x, xd, xdd = states(7)
    tau, p = robot.inverse_dynamics(x, xd, xdd), robot.power(x, xd, xdd)
    assert tau.shape == (7, 3) and p.shape == (7, 3) and tau.dtype == np.float64
    t1 = robot.inverse_dynamics(x[0], xd[0], xdd[0])
    assert t1.shape == (3,) and np.allclose(t1, tau[0])
    tf = robot.inverse_dynamics(x.astype(np.float32), xd.astype(np.float32), xdd.astype(np.float32))
    assert tf.dtype == np.float32 and np.allclose(tf, tau, rtol=1e-4, atol=1e-3)
    assert robot.jacobian(x).shape == (7, 3, 3) and robot.mass_matrix(robot.inverse_kinematics(x)).shape == (7, 3, 3)
    with pytest.raises(ValueError, match="wrong shape"):
        robot.inverse_dynamics(x[:3], xd, xdd)
    with pytest.raises(ValueError, match="actuation must be"):
        robot.inverse_kinematics(x, actuation="hydraulic")
    with pytest.raises(ValueError, match="method must be"):
        robot.inverse_dynamics(x, xd, xdd, method="newton")
    bad = x.copy()
    bad[4, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite input at row 4"):
        robot.inverse_dynamics(bad, xd, xdd)
    with pytest.raises(ValueError, match="unreachable"):
        robot.inverse_kinematics([-1.0, 0.0, 0.0])
    # The revolute scheme's parallel singularity near alpha1 = alpha2 = 0.25 rad.
    t = np.linspace(0.2, 0.3, 2001)
    m = robot.singularity_measures(np.column_stack([np.full_like(t, 1.3), t, t]))
    assert m[:, 1].min() < 1e-3 and m[:, 2].min() > 0.8


@pytest.mark.parametrize("actuation", SCHEMES)
def test_round_trips_and_warm_started_forward_kinematics(robot, actuation):
    tt = np.linspace(0, 3, 301)
    w = np.pi / 3
    x = np.column_stack([1.2 + 0.1 * (1 - np.cos(w * tt)), 0.07 * (1 - np.cos(w * tt)), -0.05 * (1 - np.cos(w * tt))])
    q = robot.inverse_kinematics(x, actuation=actuation)
    assert np.abs(robot.forward_kinematics(q, actuation=actuation) - x).max() < 1e-12  # seeded row by row
    assert np.abs(robot.forward_kinematics(q, actuation=actuation, seed=x + 0.01) - x).max() < 1e-12
    xd, xdd = states(301, 3)[1:]
    qd = robot.joint_velocity(x, xd, actuation=actuation)
    qdd = robot.joint_acceleration(x, xd, xdd, actuation=actuation)
    xb, xdb, xddb = robot.platform_motion(q, qd, qdd, actuation=actuation)
    assert np.abs(xdb - xd).max() < 1e-9 and np.abs(xddb - xdd).max() < 1e-8
    tau = robot.inverse_dynamics(x, xd, xdd, actuation=actuation)
    tj = robot.inverse_dynamics_joint(q, qd, qdd, actuation=actuation)
    assert np.abs(tj - tau).max() < 1e-8 * np.abs(tau).max()
    M, h = robot.mass_matrix(q, actuation=actuation), robot.bias(q, qd, actuation=actuation)
    assert np.abs(np.einsum("nij,nj->ni", M, qdd) + h - tau).max() < 1e-8 * np.abs(tau).max()
    assert np.allclose(robot.forward_dynamics(q, qd, tau, actuation=actuation), qdd, rtol=1e-7, atol=1e-7)


@pytest.mark.parametrize("actuation", SCHEMES)
def test_vertical_motion_gives_equal_powers(robot, actuation):
    tt = np.linspace(0, 3, 301)
    w = np.pi / 3
    x = np.column_stack([1.2 + 0.1 * (1 - np.cos(w * tt)), 0 * tt, 0 * tt])
    xd = np.column_stack([0.1 * w * np.sin(w * tt), 0 * tt, 0 * tt])
    xdd = np.column_stack([0.1 * w * w * np.cos(w * tt), 0 * tt, 0 * tt])
    p = robot.power(x, xd, xdd, actuation=actuation)
    assert np.abs(p - p[:, :1]).max() < 1e-12 * np.abs(p).max()
    assert np.abs(p).max() > 0.1


@pytest.mark.parametrize("actuation", SCHEMES)
def test_power_balance_and_statics(robot, actuation):
    x, xd, xdd = states(50, 5)
    h = 1e-5
    E = lambda t: sum(robot.energies(x + xd * t + xdd * t * t / 2, xd + xdd * t))  # noqa: E731
    dEdt = (E(-2 * h) - 8 * E(-h) + 8 * E(h) - E(2 * h)) / (12 * h)
    for method in ("virtual_work", "lagrange"):
        p = robot.power(x, xd, xdd, actuation=actuation, method=method)
        assert np.abs(p.sum(axis=1) - dEdt).max() < 1e-6 * max(1.0, np.abs(dEdt).max())
    q = robot.inverse_kinematics(x, actuation=actuation)
    with pytest.warns(DeprecationWarning, match="use RPS3.gravity_torques"):  # the old name, for one release
        tg = robot.gravity_efforts(q, actuation=actuation, seed=x)
    assert np.array_equal(tg, robot.gravity_torques(q, actuation=actuation, seed=x))
    grad = np.empty_like(q)
    for k in range(3):
        dq = np.zeros(3)
        dq[k] = 1e-6
        Vp = robot.energies(robot.forward_kinematics(q + dq, actuation=actuation, seed=x), 0 * x)[1]
        Vm = robot.energies(robot.forward_kinematics(q - dq, actuation=actuation, seed=x), 0 * x)[1]
        grad[:, k] = (Vp - Vm) / 2e-6
    assert np.abs(tg - grad).max() < 1e-6 * np.abs(tg).max()


def test_paper_example_writes_its_figures_and_shows_equal_vertical_powers(tmp_path):
    """examples/rps3_paper_example.py writes the four PNGs of Figs. 3-6; on the vertical motion the
    three actuators' powers coincide in both schemes, and the prismatic scheme stays regular on the
    tilted one while the revolute scheme passes near its singularity (docs/rps3.md)."""
    import os
    import re
    import subprocess
    import sys

    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    out = subprocess.run([sys.executable, os.path.join(root, "examples", "rps3_paper_example.py"), "--out-dir",
                          str(tmp_path), "--n", "121"], capture_output=True, text=True, check=True).stdout
    for name in ("rps3_fig3_vertical_power.png", "rps3_fig4_power_A.png", "rps3_fig5_power_B.png",
                 "rps3_fig6_power_C.png"):
        assert (tmp_path / name).stat().st_size > 10000
    vertical = re.findall(r"vertical, (\w+): max \|p_A - p_B\|, \|p_A - p_C\| = (\S+), (\S+) W; peak power (\S+) W", out)
    assert sorted(v[0] for v in vertical) == sorted(SCHEMES)
    for _, ab, ac, peak in vertical:
        assert float(peak) > 0.1 and max(float(ab), float(ac)) < 1e-12 * float(peak)
    prismatic_min = float(re.search(r"prismatic measure min ([0-9.]+)", out).group(1))
    revolute_min = float(re.search(r"revolute measure min (\S+) at", out).group(1))
    assert prismatic_min > 0.8 and revolute_min < 2e-2
