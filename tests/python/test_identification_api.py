"""The regressors through the one Python layer (issue 14's Python names): tau = Y pi for every
formulation and model of every family, the joint-state regressor against the task-state one,
parameters() / with_parameters() round trips and the parameters that do not map named."""
import numpy as np
import pytest

import pardyn
from test_api_families import CUSTOM, ROBOTS, _states

FAMILY = pytest.mark.parametrize("name", sorted(ROBOTS))
CASES = {
    "delta": [dict(model=m, method=k) for m in ("complete", "A", "B", 0.3)
              for k in ("lagrange", "virtual_work", "newton_euler")],
    "rps3": [dict(actuation=a, method=k) for a in ("revolute", "prismatic") for k in ("lagrange", "virtual_work")],
    "carpal": [dict(method=k) for k in ("lagrange", "virtual_work")],
}


def _ident(options):
    return {k: v for k, v in options.items() if k != "method"}


@FAMILY
@pytest.mark.parametrize("make", ["default", "custom"])
def test_regressor_times_parameters_is_every_formulation(name, make):
    robot = (ROBOTS if make == "default" else CUSTOM)[name]()
    p, pd, pdd = _states(robot, n=200, seed=11)
    pi = robot.parameters()
    P = len(robot.parameter_names())
    assert pi.shape == (P,) and len(robot.parameter_units()) == P
    for options in CASES[name]:
        Y = robot.regressor(p, pd, pdd, **_ident(options))
        assert Y.shape == (len(p), 3, P)
        tau = robot.inverse_dynamics(p, pd, pdd, **options)
        err = np.abs(Y @ pi - tau).max() / np.abs(tau).max()
        assert err < 1e-12, (options, err)
    assert robot.regressor(p[0], pd[0], pdd[0], **_ident(CASES[name][0])).shape == (3, P)


@FAMILY
def test_joint_regressor_equals_task_regressor(name):
    robot = CUSTOM[name]()
    p, pd, pdd = _states(robot, n=100, seed=5)
    for options in CASES[name][::2]:
        kin = {k: v for k, v in options.items() if k == "actuation"}
        theta = robot.inverse_kinematics(p, **kin)
        thetad = robot.joint_velocity(p, pd, **kin)
        thetadd = robot.joint_acceleration(p, pd, pdd, **kin)
        Yq = robot.regressor_joint(theta, thetad, thetadd, **_ident(options))
        Yp = robot.regressor(p, pd, pdd, **_ident(options))
        assert np.abs(Yq - Yp).max() < 1e-8 * max(1.0, np.abs(Yp).max())


@FAMILY
def test_with_parameters_round_trip_and_what_does_not_map(name):
    robot = CUSTOM[name]()
    pi = robot.parameters()
    back = robot.with_parameters(pi)
    assert back == robot
    p, pd, pdd = _states(robot)
    np.testing.assert_allclose(back.inverse_dynamics(p, pd, pdd), robot.inverse_dynamics(p, pd, pdd), rtol=1e-13)
    names = robot.parameter_names()
    legs = pi.copy()
    legs[0] *= 1.2  # leg 0 differs from the others: no symmetric model carries that
    with pytest.raises(ValueError, match=f"do not map onto the model: .*{names[0]}"):
        robot.with_parameters(legs)
    friction = pi.copy()
    k = next(i for i, n in enumerate(names) if n.startswith("fv"))
    friction[k] = 0.1
    with pytest.raises(ValueError, match=names[k]):
        robot.with_parameters(friction)
    with pytest.raises(ValueError, match=r"pi must have shape \(%d,\)" % len(pi)):
        robot.with_parameters(pi[:-1])
    with pytest.raises(TypeError, match="unexpected keyword argument 'method'"):
        robot.regressor(p, pd, pdd, method="lagrange")


def test_parameters_that_overflow_are_refused_by_name():
    """A valid robot whose standard parameters overflow double (m1 c1^2 of a 1e300 kg arm with
    its centre of mass 1e10 m out; identify_fuzz found the C++ kernel returning inf): parameters()
    raises instead of returning inf, parameter_names() still works, the payload estimator refuses."""
    robot = pardyn.Delta(R=0.2, r=0.05, L=0.4, l=0.9, m1=1e300, m2=0.3, mP=1.0, c1=1e10)
    assert robot.parameter_names()[0] == "J1_0"
    with pytest.raises(ValueError, match="Delta.parameters: the standard parameters of this robot overflow"):
        robot.parameters()
    with pytest.raises(ValueError, match="overflow"):
        pardyn.PayloadEstimator(robot)
    assert np.isfinite(pardyn.Delta.brinker2015().parameters()).all()
