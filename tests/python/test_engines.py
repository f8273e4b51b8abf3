"""pardyn against the engines nobody here wrote: Pinocchio and MuJoCo (docs/engines.md).

Pinocchio: the Delta as a spanning tree + 3 loop closures, inverse dynamics by RNEA and the
closure solve, must give pardyn's complete-model torques to 1e-9 relative on thousands of
states (and forward dynamics by its rigid-constraint KKT system must give pardyn's). MuJoCo:
the exported MJCF must carry the same inertia (mass matrix = Pinocchio's), follow a trajectory
when driven open-loop by pardyn's torques, and give accelerations close to pardyn's forward
dynamics, within what its soft constraints allow. Figures are printed (pytest -s) and bounded.
"""
import json
import math
import pathlib

import numpy as np
import pytest

import pardyn
from pardyn import engines
from pardyn.engines import compare

DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "delta_brinker2015_reference.json"


def robots():
    """brinker2015, and a robot exercising every parameter (RUU azimuths, rotor, elbow mass,
    counterweighted arm, offset platform centre of mass, another gravity)."""
    return {
        "brinker2015": pardyn.Delta.brinker2015(),
        "everything": pardyn.Delta(R=0.18, r=0.05, L=0.30, l=0.80, m1=0.9, m2=0.30, mP=1.2, c1=0.11, I1=0.01,
                                   Im=2e-3, mE=0.05, gamma=np.radians([-90.0, 30.0, 150.0]), g=9.7,
                                   rP=np.array([0.01, -0.02, 0.03])),
    }


@pytest.fixture(scope="module", params=list(robots()))
def robot(request):
    return robots()[request.param]


def report(name, figures):
    print(f"\n[engines] {name}: " + ", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}"
                                              for k, v in figures.items()))


# -- Pinocchio --------------------------------------------------------------------------------
def test_pinocchio_tree_is_assembled_and_has_mobility_three(robot):
    pin_delta = engines.PinocchioDelta(robot)
    p, _, _ = compare.random_platform_states(robot, 50, seed=5)
    for row in p:
        q = engines.tree_configuration(robot, row)
        assert np.max(np.abs(pin_delta.closure_error(q))) < 1e-12
        np.testing.assert_allclose(q[list(engines.ACTUATED)], robot.inverse_kinematics(row), atol=1e-12)
        assert np.linalg.matrix_rank(pin_delta.closure_jacobian(q), tol=1e-9) == 9


def test_pinocchio_matches_outside_reference_torques():
    ref = json.loads(DATA.read_text())
    pin_delta = engines.PinocchioDelta(ref["params"])
    for traj in ref["trajectories"]:
        tau = pin_delta.inverse_dynamics(np.array(traj["p"]), np.array(traj["pdot"]), np.array(traj["pddot"]))
        err = np.max(np.abs(tau - np.array(traj["tau"]["complete"]))) / traj["tau_scale"]
        assert err < 1e-9, traj["name"]


def test_pinocchio_matches_pardyn_complete_model(robot):
    figures = compare.pinocchio_agreement(robot, n=2000, seed=11)
    report("pinocchio inverse dynamics vs pardyn (complete)", figures)
    for method in ("lagrange", "virtual_work", "newton_euler"):
        assert figures[f"tau_rel_{method}"] < 1e-9, method


def test_pinocchio_misses_when_a_mass_is_wrong():
    """The agreement is not vacuous: a 1 % heavier forearm in Pinocchio is seen."""
    base = pardyn.Delta.brinker2015()
    heavy = pardyn.Delta(R=base.R, r=base.r, L=base.L, l=base.l, m1=base.m1, m2=1.01 * base.m2, mP=base.mP)
    p, pd, pdd = compare.random_platform_states(base, 100, seed=3)
    tau_heavy = engines.PinocchioDelta(heavy).inverse_dynamics(p, pd, pdd)
    assert compare.relative_error(tau_heavy, base.inverse_dynamics(p, pd, pdd)) > 1e-4


def test_pinocchio_forward_dynamics_matches_pardyn(robot):
    figures = compare.pinocchio_forward_agreement(robot, n=300, seed=12)
    report("pinocchio constrained forward dynamics vs pardyn", figures)
    assert figures["thetadd_rel"] < 1e-9


# -- MuJoCo -----------------------------------------------------------------------------------
def test_mjcf_carries_pardyn_inertia(robot):
    figures = compare.mujoco_mass_matrix_agreement(robot, n=50)
    report("mujoco mass matrix vs pinocchio", figures)
    assert figures["mass_matrix_rel"] < 1e-9
    expected = robot.mP + 3 * (robot.m1 + robot.mE + robot.m2)
    assert figures["total_mass"] == pytest.approx(expected, rel=1e-12)


def test_delta_to_mjcf_loads_in_mujoco():
    import mujoco

    xml = pardyn.Delta.brinker2015().to_mjcf()
    model = mujoco.MjModel.from_xml_string(xml)
    assert (model.nq, model.nv, model.nu, model.neq) == (12, 12, 3, 3)
    assert model.opt.timestep == pytest.approx(1e-4)


TRACKS = {
    "quintic_line": (compare.quintic_line([-0.2, -0.1, -0.78], [0.2, 0.2, -1.0], 0.5), 0.6),
    "circle": (None, 0.5),  # built per robot around its workspace centre
}


@pytest.mark.parametrize("name", list(TRACKS))
def test_mujoco_follows_pardyn_torques(name):
    robot = pardyn.Delta.brinker2015()
    traj, duration = TRACKS[name]
    if traj is None:
        traj = compare.circle([0.0, 0.0, -0.9], 0.15, 0.5)  # 1.9 m/s, 11.8 g centripetal
    figures = compare.mujoco_tracking(robot, traj, duration)
    report(f"mujoco tracking ({name})", figures)
    assert figures["max_position_error_m"] < 1e-6
    assert figures["max_theta_error_rad"] < 1e-5
    assert figures["max_closure_gap_m"] < 1e-7


def test_mujoco_tracking_degrades_with_soft_constraints():
    """Settings matter: MuJoCo's default solref/solimp let the loops open far more."""
    robot = pardyn.Delta.brinker2015()
    traj = compare.quintic_line([-0.2, -0.1, -0.78], [0.2, 0.2, -1.0], 0.5)
    stiff = compare.mujoco_tracking(robot, traj, 0.3)
    soft = compare.mujoco_tracking(robot, traj, 0.3, solref=(0.02, 1.0), solimp=(0.9, 0.95, 0.001, 0.5, 2.0))
    report("mujoco tracking, MuJoCo default constraint softness", soft)
    assert soft["max_closure_gap_m"] > 10 * stiff["max_closure_gap_m"]


def test_mujoco_accelerations_close_to_pardyn_forward_dynamics(robot):
    figures = compare.mujoco_acceleration_difference(robot, n=300)
    report("mujoco mj_forward vs pardyn forward dynamics", figures)
    # Soft constraints: d = solimp = 0.9999 leaves a regularisation of order (1 - d) / d.
    assert figures["thetadd_rel"] < 1e-2
    assert math.isfinite(figures["thetadd_rel_median"])
