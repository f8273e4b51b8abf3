"""pardyn.timing.time_optimal (issue 15's Python names) against toppra on the same joint-space
paths and limits, with pardyn's inverse_dynamics_joint as toppra's torque constraint; feasibility
at any sample time (toppra's own output overshoots between grid points); the task-space path;
errors that name the argument and, for an infeasible problem, where and which actuator."""
import numpy as np
import pytest
import toppra
import toppra.algorithm
import toppra.constraint as tc

import pardyn

DELTA = pardyn.Delta.brinker2015()


def _arc(points):
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])


SPEED_PEAK = 1.0  # the peak of toppra's path speed ds'/dt after scaling s' = k s (same curve, same duration)


def toppra_duration(robot, q, tau_max, thetad_max, grid, k, **options):
    """toppra on the natural cubic spline of q over its chord length (pardyn's path parameter
    to within its arc-length re-spacing), the torque constraint from pardyn's joint-space
    inverse dynamics, collocation at `grid` intervals."""
    # The path parameter scaled (s' = k s: the same curve and duration) so that the path speed
    # peaks near SPEED_PEAK: toppra's solver has absolute tolerances and fails on fast paths otherwise.
    path = toppra.SplineInterpolator(k * _arc(q), q, bc_type="natural")
    inv = lambda th, thd, thdd: robot.inverse_dynamics_joint(th, thd, thdd, **options)  # noqa: E731
    cons = [tc.JointTorqueConstraint(inv, np.column_stack([-tau_max, tau_max]), np.zeros(3),
                                     discretization_scheme=tc.DiscretizationType.Collocation)]
    if thetad_max is not None:
        cons.append(tc.JointVelocityConstraint(np.column_stack([-thetad_max, thetad_max])))
    algo = toppra.algorithm.TOPPRA(cons, path, gridpoints=np.linspace(0, path.duration, grid + 1),
                                   parametrizer="ParametrizeConstAccel", solver_wrapper="seidel")
    traj = algo.compute_trajectory(0, 0)
    assert traj is not None
    return traj.duration


CASES = {
    "delta-gate": (DELTA, DELTA.inverse_kinematics(pardyn.trajectories.gate_path(n=121)), 60.0, None, {}),
    "delta-gate-speed": (DELTA, DELTA.inverse_kinematics(pardyn.trajectories.gate_path(n=121)), 60.0, 3.0, {}),
    "delta-diagonal": (DELTA, DELTA.inverse_kinematics(np.linspace([-0.2, -0.15, -0.8], [0.2, 0.15, -1.0], 61)),
                       40.0, None, {"model": "A"}),
    "rps3": (pardyn.RPS3.staicu_example(),
             pardyn.RPS3.staicu_example().inverse_kinematics(np.linspace([1.2, 0.0, 0.0], [1.3, 0.1, -0.05], 61)),
             400.0, None, {}),
    "carpal": (pardyn.CarpalWrist.canfield1997(),
               pardyn.CarpalWrist.canfield1997().inverse_kinematics(
                   np.linspace([0.3, 0.4, 0.035], [1.2, 1.0, 0.045], 61)), 2.0, None, {}),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_duration_agrees_with_toppra_at_converged_grids(case):
    robot, q, tau_max, thetad_max, options = CASES[case]
    lim = np.full(3, tau_max)
    ours = [pardyn.timing.time_optimal(robot, q, tau_max=lim, thetad_max=thetad_max, grid=g, space="joint",
                                       **options).duration for g in (250, 2000)]
    # Path speed of toppra's parameter peaking at 1 (SPEED_PEAK): at 3, toppra's seidel solver returns NaN for
    # the Carpal path's controllable set at grid step 2 of 250 and calls it uncontrollable (docs/timing.md).
    k = SPEED_PEAK / pardyn.timing.time_optimal(robot, q, tau_max=lim, grid=250, space="joint", **options).sd.max()
    theirs = [toppra_duration(robot, q, lim, None if thetad_max is None else np.full(3, thetad_max), g, k, **options)
              for g in (250, 2000)]
    print(f"[timing] {case}: pardyn {ours} s, toppra {theirs} s")
    assert abs(ours[1] - theirs[1]) < 5e-3 * theirs[1]
    assert ours[1] <= ours[0] * (1 + 1e-9)  # refining the grid only lowers the duration


def test_limits_hold_at_any_sample_time_with_a_limit_active():
    res = pardyn.timing.time_optimal(DELTA, pardyn.trajectories.gate_path(), tau_max=60.0, thetad_max=25.0, grid=400)
    t, theta, thetad, thetadd, tau = res.joint(1e-5)
    assert np.abs(tau).max() <= 60.0 * (1 + 1e-3)
    assert np.abs(thetad).max() <= 25.0 * (1 + 1e-3)
    # The efforts are the robot's own inverse dynamics along the sampled motion.
    np.testing.assert_allclose(tau, DELTA.inverse_dynamics_joint(theta, thetad, thetadd), atol=1e-8)
    # Bang-bang: some limit is (nearly) active almost everywhere.
    active = (np.abs(tau).max(axis=1) > 0.95 * 60.0) | (np.abs(thetad).max(axis=1) > 0.95 * 25.0)
    assert active.mean() > 0.85
    assert res.worst_violation() < 1e-9
    tt, p, pd, pdd = res.sample(1e-3)
    np.testing.assert_allclose(p[0], pardyn.trajectories.gate_path()[0], atol=1e-12)
    np.testing.assert_allclose(p[-1], pardyn.trajectories.gate_path()[-1], atol=1e-9)
    assert abs(tt[-1] - res.duration) < 1e-12 and np.abs(pd[[0, -1]]).max() < 1e-9


def test_plans_alive_together_keep_their_own_results():
    # The binding recycles planners (python/src/timing_binding.hpp, pooled<>): a plan's planner
    # returns to the pool only when the plan is gone, so plans made while others are alive, of
    # other paths, limits and grids, must not change them; a dropped plan's planner is reused.
    gate = pardyn.trajectories.gate_path()
    first = pardyn.timing.time_optimal(DELTA, gate, tau_max=60.0, grid=200)
    t1, p1, pd1, pdd1 = first.sample(1e-3)
    _, _, _, _, tau1 = first.joint(1e-3)
    others = [pardyn.timing.time_optimal(DELTA, gate[::-1], tau_max=lim, grid=g)
              for lim, g in ((30.0, 120), (90.0, 700), (45.0, 50), (70.0, 300), (20.0, 90))]
    for _ in range(3):  # drop and remake: the pool's planners are reused
        pardyn.timing.time_optimal(DELTA, gate, tau_max=25.0, grid=150)
    again = pardyn.timing.time_optimal(DELTA, gate, tau_max=60.0, grid=200)
    assert first.duration == again.duration
    t2, p2, pd2, pdd2 = first.sample(1e-3)
    _, _, _, _, tau2 = first.joint(1e-3)
    np.testing.assert_array_equal(t1, t2)
    np.testing.assert_array_equal(p1, p2)
    np.testing.assert_array_equal(tau1, tau2)
    np.testing.assert_array_equal(first.sd, again.sd)
    durations = [o.duration for o in others]
    assert len(set(durations)) == len(durations)  # each kept its own result
    assert durations[1] < durations[0]  # a higher torque limit gives a faster move


def test_task_space_equals_joint_space_of_the_same_motion():
    res = pardyn.timing.time_optimal(DELTA, pardyn.trajectories.gate_path(), tau_max=60.0, grid=300)
    t, p, pd, pdd = res.sample(1e-4)
    _, theta, thetad, thetadd, tau = res.joint(1e-4)
    np.testing.assert_allclose(tau, DELTA.inverse_dynamics(p, pd, pdd), atol=1e-8)
    assert np.abs(tau).max() <= 60.0 * (1 + 1e-3)


def test_motor_voltage_limit_is_kept():
    motor = pardyn.sim.DCMotor(R=0.6, Kt=0.12, J=2e-5, gear=10.0, v_supply=48.0)
    res = pardyn.timing.time_optimal(DELTA, pardyn.trajectories.gate_path(), tau_max=80.0, motor=motor, grid=300)
    v = res.voltage(1e-5)
    assert np.abs(v).max() <= 48.0 * (1 + 1e-3)
    free = pardyn.timing.time_optimal(DELTA, pardyn.trajectories.gate_path(), tau_max=80.0, grid=300)
    assert res.duration >= free.duration


def test_errors_name_the_argument_and_where_it_is_infeasible():
    path = pardyn.trajectories.gate_path()
    with pytest.raises(ValueError, match="infeasible at grid point 0.*actuator"):
        pardyn.timing.time_optimal(DELTA, path, tau_max=1.0)  # gravity alone needs more than 1 N m
    with pytest.raises(ValueError, match=r"path must be an \(M, 3\) array"):
        pardyn.timing.time_optimal(DELTA, path[:, :2], tau_max=60.0)
    bad = path.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite point at row 7"):
        pardyn.timing.time_optimal(DELTA, bad, tau_max=60.0)
    with pytest.raises(ValueError, match="tau_max must be > 0"):
        pardyn.timing.time_optimal(DELTA, path, tau_max=-1.0)
    with pytest.raises(ValueError, match="thetad_max must be > 0"):
        pardyn.timing.time_optimal(DELTA, path, tau_max=60.0, thetad_max=[1, 0, 1])
    with pytest.raises(ValueError, match="unreachable"):
        pardyn.timing.time_optimal(DELTA, path + [0, 0, -2.0], tau_max=60.0)
    with pytest.raises(TypeError, match="'methd'.*'method'"):
        pardyn.timing.time_optimal(DELTA, path, tau_max=60.0, methd="lagrange")
    with pytest.raises(ValueError, match="space must be"):
        pardyn.timing.time_optimal(DELTA, path, tau_max=60.0, space="cartesian")
    for name in ("start_speed", "end_speed"):  # above the planner's path-speed cap (1e4)
        with pytest.raises(ValueError, match=f"{name} must be at most the planner's path-speed cap"):
            pardyn.timing.time_optimal(DELTA, path, tau_max=60.0, **{name: 2e4})
    with pytest.raises(ValueError, match="radius must be in"):
        pardyn.trajectories.gate_path(radius=0.1)
