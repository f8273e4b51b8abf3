"""Property tests (hypothesis): IK and FK invert each other, power balance, static
equilibrium, shapes and dtypes preserved, bad input raises ValueError and never gives NaN."""
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pardyn
from conftest import reference

ROBOT = pardyn.Delta.brinker2015()
REACH = st.tuples(st.floats(-0.45, 0.45), st.floats(-0.45, 0.45), st.floats(-1.15, -0.6))
VEL = st.tuples(*[st.floats(-2.0, 2.0)] * 3)
ACC = st.tuples(*[st.floats(-30.0, 30.0)] * 3)
MODEL = st.sampled_from(["complete", "A", "B", 0.25])
METHOD = st.sampled_from(["lagrange", "virtual_work", "newton_euler"])


def well_conditioned(p):
    try:
        J = ROBOT.jacobian(np.asarray(p))
    except ValueError:
        return False
    return np.linalg.cond(J) < 20


@given(p=REACH)
def test_fk_inverts_ik(p):
    assume(well_conditioned(p))
    theta = ROBOT.inverse_kinematics(p)
    assert np.allclose(ROBOT.forward_kinematics(theta), p, rtol=0, atol=1e-11)


@given(theta=st.tuples(*[st.floats(-0.6, 1.4)] * 3))
def test_ik_inverts_fk(theta):
    try:
        p = ROBOT.forward_kinematics(theta)
    except ValueError:
        assume(False)
    assume(well_conditioned(p))
    assert np.allclose(ROBOT.inverse_kinematics(p), theta, rtol=0, atol=1e-10)


def _energy(model, p, pd):
    T, U = reference(ROBOT, model).energy(np.asarray(p), np.asarray(pd))
    return T + U


@given(p=REACH, pd=VEL, pdd=ACC, model=MODEL, method=METHOD)
def test_power_balance(p, pd, pdd, model, method):
    """sum(tau * thetad) = dE/dt with E = T + U from the reference's energies, along the
    motion p(t) = p + t pd + t^2/2 pdd (central differences at h and h/2 combined by
    Richardson extrapolation, error O(h^4): near the workspace edge the third derivative of
    E is large enough to spoil a plain central difference)."""
    assume(well_conditioned(p))
    p, pd, pdd = (np.array(x) for x in (p, pd, pdd))
    tau = ROBOT.inverse_dynamics(p, pd, pdd, model=model, method=method)
    power = tau @ ROBOT.joint_velocity(p, pd)
    def central(h):
        return (_energy(model, p + h * pd + h * h / 2 * pdd, pd + h * pdd) -
                _energy(model, p - h * pd + h * h / 2 * pdd, pd - h * pdd)) / (2 * h)

    h = 2e-5
    dE = (4 * central(h / 2) - central(h)) / 3
    scale = np.abs(tau).max() * (np.abs(ROBOT.joint_velocity(p, pd)).sum() + 1e-3)
    assert abs(power - dE) < 1e-6 * scale


@given(p=REACH, model=MODEL)
def test_static_equilibrium(p, model):
    """Holding torques are the gradient of the potential energy: tau = dU/dtheta at rest."""
    assume(well_conditioned(p))
    theta = ROBOT.inverse_kinematics(p)
    tau = ROBOT.gravity_torques(theta, model=model)
    h = 1e-6
    grad = np.empty(3)
    for i in range(3):
        e = np.eye(3)[i] * h
        U = [reference(ROBOT, model).energy(ROBOT.forward_kinematics(theta + s * e), np.zeros(3))[1] for s in (1, -1)]
        grad[i] = (U[0] - U[1]) / (2 * h)
    assert np.allclose(tau, grad, rtol=0, atol=1e-6 * np.abs(tau).max())
    # and the same torques from inverse_dynamics at rest, every method
    for method in ("lagrange", "virtual_work", "newton_euler"):
        assert np.allclose(ROBOT.inverse_dynamics(p, np.zeros(3), np.zeros(3), model=model, method=method), tau,
                           rtol=0, atol=1e-12 * np.abs(tau).max())


@given(n=st.integers(0, 4), single=st.booleans(), dtype=st.sampled_from([np.float64, np.float32]), model=MODEL)
def test_shapes_and_dtypes(n, single, dtype, model):
    rng = np.random.default_rng(n)
    p = np.column_stack([rng.uniform(-0.2, 0.2, n), rng.uniform(-0.2, 0.2, n), rng.uniform(-1.0, -0.7, n)])
    pd, pdd = rng.uniform(-1, 1, (n, 3)), rng.uniform(-5, 5, (n, 3))
    if single:
        assume(n > 0)
        p, pd, pdd = p[0], pd[0], pdd[0]
    p, pd, pdd = (x.astype(dtype) for x in (p, pd, pdd))
    lead = p.shape[:-1]
    theta = ROBOT.inverse_kinematics(p)
    thd = ROBOT.joint_velocity(p, pd)
    results = {
        "inverse_kinematics": (theta, (3,)),
        "forward_kinematics": (ROBOT.forward_kinematics(theta), (3,)),
        "jacobian": (ROBOT.jacobian(p), (3, 3)),
        "joint_velocity": (thd, (3,)),
        "joint_acceleration": (ROBOT.joint_acceleration(p, pd, pdd), (3,)),
        "inverse_dynamics": (ROBOT.inverse_dynamics(p, pd, pdd, model=model), (3,)),
        "inverse_dynamics_joint": (ROBOT.inverse_dynamics_joint(theta, thd, thd, model=model), (3,)),
        "mass_matrix": (ROBOT.mass_matrix(theta, model=model), (3, 3)),
        "bias": (ROBOT.bias(theta, thd, model=model), (3,)),
        "gravity_torques": (ROBOT.gravity_torques(theta, model=model), (3,)),
        "forward_dynamics": (ROBOT.forward_dynamics(theta, thd, thd, model=model), (3,)),
        "lagrange_multipliers": (ROBOT.lagrange_multipliers(p, pd, pdd, model=model), (3,)),
    }
    for k, v in ROBOT.internal_forces(p, pd, pdd, model=model).items():
        results["internal_forces." + k] = (v, v.shape[len(lead):])
    for name, (value, tail) in results.items():
        assert value.shape == lead + tail, name
        if not name.endswith("rods_resolved"):
            assert value.dtype == dtype, name
            assert np.all(np.isfinite(value)), name
    if dtype == np.float32 and n > 0:  # the float kernels agree with the double ones
        tau64 = ROBOT.inverse_dynamics(p.astype(float), pd.astype(float), pdd.astype(float), model=model)
        tau32 = results["inverse_dynamics"][0]
        assert np.allclose(tau32, tau64, rtol=0, atol=1e-3 * np.abs(tau64).max())


ANY = st.floats(allow_nan=True, allow_infinity=True, width=64)


@given(p=hnp.arrays(np.float64, st.tuples(st.integers(1, 5), st.just(3)), elements=ANY),
       pd=hnp.arrays(np.float64, st.just(3), elements=ANY), model=MODEL, method=METHOD)
def test_bad_input_raises_never_nan(p, pd, model, method):
    n = p.shape[0]
    calls = [
        lambda: ROBOT.inverse_kinematics(p),
        lambda: ROBOT.forward_kinematics(p),
        lambda: ROBOT.jacobian(p),
        lambda: ROBOT.joint_velocity(p, np.tile(pd, (n, 1))),
        lambda: ROBOT.inverse_dynamics(p, np.tile(pd, (n, 1)), p, model=model, method=method),
        lambda: ROBOT.inverse_dynamics_joint(p, np.tile(pd, (n, 1)), p, model=model, method=method),
        lambda: ROBOT.mass_matrix(p, model=model),
        lambda: ROBOT.forward_dynamics(p, p, p, model=model),
        lambda: ROBOT.internal_forces(p, p, p, model=model)["elbow_joint"],
    ]
    for call in calls:
        try:
            out = call()
        except ValueError as e:
            msg = str(e)
            assert any(w in msg for w in ("unreachable", "singular", "non-finite", "not converged")), msg
            if n > 1:
                assert "row" in msg, msg
            continue
        assert np.all(np.isfinite(out))


@given(shape=st.lists(st.integers(0, 5), min_size=0, max_size=3))
def test_wrong_shape_raises(shape):
    a = np.zeros(shape)
    assume(not (len(shape) == 1 and shape[0] == 3) and not (len(shape) == 2 and shape[1] == 3))
    with pytest.raises(ValueError, match="wrong shape"):
        ROBOT.inverse_kinematics(a)
    with pytest.raises(ValueError, match="wrong shape"):
        ROBOT.inverse_dynamics(np.array([0, 0, -0.9]), a, np.zeros(3))
