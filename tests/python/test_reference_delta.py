"""The C++ kernels against the SymPy-derived reference on random reachable states, and the
reference itself against the outside data (tests/data/delta_brinker2015_reference.json)."""
import numpy as np
import pytest

from conftest import METHODS, MODELS, TOL, reference, random_states, rel_err

N = 1000


@pytest.fixture(scope="module")
def states(robot):
    return random_states(robot, N, seed=20150101)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("model", MODELS, ids=str)
def test_torques_match_reference(robot, states, model, method):
    p, pd, pdd = states
    assert p.shape == (N, 3)
    ref = reference(robot, model).inverse_dynamics(p, pd, pdd)
    tau = robot.inverse_dynamics(p, pd, pdd, model=model, method=method)
    err = rel_err(tau, ref)
    print("\n  torques %-8s %-12s %d states: max relative error %.2e" % (model, method, N, err))
    assert err < TOL


@pytest.mark.parametrize("model", MODELS, ids=str)
def test_multipliers_match_reference(robot, states, model):
    p, pd, pdd = states
    _, lam_ref = reference(robot, model).inverse_dynamics(p, pd, pdd, multipliers=True)
    lam = robot.lagrange_multipliers(p, pd, pdd, model=model)
    assert rel_err(lam, lam_ref, floor=1.0) < TOL


def test_kinematics_match_reference(robot, states):
    p, pd, pdd = states
    ref = reference(robot, "complete")
    th, thd, thdd = ref.joint_states(p, pd, pdd)
    assert np.max(np.abs(robot.inverse_kinematics(p) - th)) < 1e-11
    assert rel_err(robot.joint_velocity(p, pd), thd, floor=1e-2) < TOL
    assert rel_err(robot.joint_acceleration(p, pd, pdd), thdd, floor=1e-1) < TOL
    assert rel_err(robot.jacobian(p), ref.jacobian(p), floor=1e-2) < TOL
    assert np.max(np.abs(robot.forward_kinematics(th) - p)) < 1e-11
    q, qd, qdd = robot.platform_motion(th, thd, thdd)
    assert rel_err(q, p) < TOL and rel_err(qd, pd, floor=1e-2) < TOL and rel_err(qdd, pdd, floor=1e-1) < TOL


@pytest.mark.parametrize("model", MODELS, ids=str)
def test_joint_space_matches_reference(robot, states, model):
    """inverse_dynamics_joint, mass_matrix, bias, gravity_torques and forward_dynamics at the
    reference's joint states: tau = M thetadd + h, with M = G^T M_q G from the SymPy energies."""
    p, pd, pdd = states
    ref = reference(robot, model)
    th, thd, thdd = ref.joint_states(p, pd, pdd)
    tau_ref = ref.inverse_dynamics(p, pd, pdd)
    M_ref = ref.mass_matrix(p)
    h_ref = tau_ref - np.einsum("nij,nj->ni", M_ref, thdd)
    for method in METHODS:
        assert rel_err(robot.inverse_dynamics_joint(th, thd, thdd, model=model, method=method), tau_ref) < TOL
    assert rel_err(robot.mass_matrix(th, model=model), M_ref, floor=1e-3) < TOL
    assert rel_err(robot.bias(th, thd, model=model), h_ref) < TOL
    assert rel_err(robot.gravity_torques(th, model=model), ref.inverse_dynamics(p, 0 * pd, 0 * pdd)) < TOL
    assert rel_err(robot.forward_dynamics(th, thd, tau_ref, model=model), thdd, floor=1e-1) < 1e-8


def test_reference_matches_outside_data(brinker, brinker_data):
    """The reference is right: it reproduces an outside computation (two other references)."""
    for traj in brinker_data["trajectories"]:
        p, pd, pdd = (np.array(traj[k]) for k in ("p", "pdot", "pddot"))
        for model in ("complete", "A", "B"):
            tau = reference(brinker, model).inverse_dynamics(p, pd, pdd)
            err = np.max(np.abs(tau - np.array(traj["tau"][model]))) / traj["tau_scale"]
            assert err < TOL, (traj["name"], model, err)
        th, thd, thdd = reference(brinker, "complete").joint_states(p, pd, pdd)
        assert np.max(np.abs(th - np.array(traj["theta"]))) < 1e-10


def test_reference_simplified_models_are_the_point_mass_split(brinker):
    """With nu1 = 1/2 the forearm is two point masses m2/2: moving m2/2 of every forearm to the
    platform (three forearms) and keeping m2/2 at each elbow must give the same torques as a
    robot with no forearm mass, mP + 3 m2/2 and mE + m2/2 (a check of the reference alone)."""
    p, pd, pdd = random_states(brinker, 200, seed=7)
    params = dict(R=brinker.R, r=brinker.r, L=brinker.L, l=brinker.l, m1=brinker.m1, m2=brinker.m2, mP=brinker.mP,
                  g0=brinker.g)
    from pardyn.reference import DeltaReference

    lumped = DeltaReference(dict(params, m2=0.0, mP=brinker.mP + 1.5 * brinker.m2, mE=brinker.m2 / 2), "complete")
    assert rel_err(reference(brinker, "B").inverse_dynamics(p, pd, pdd), lumped.inverse_dynamics(p, pd, pdd)) < 1e-11
