"""A Pinocchio model of a pardyn Delta and its closed-loop inverse dynamics.

Spanning tree (12 DoF, docs/engines.md, "The spanning tree"):

    universe -PX-PY-PZ- platform (mass mP, centre of mass at p + rP)
    universe -RY(at A_i, frame (e_i, u_i, z))- upper arm i (m1 at c1, I1 about u_i; Im as armature;
             mE at the elbow) -RY-RZ (universal joint at E_i)- forearm i (uniform slender rod along
             its local x: m2, m2 l^2/12 transversally, 0 axially), tip frame at (l, 0, 0)

q = (x, y, z, theta_0, alpha_0, beta_0, theta_1, ...). Each leg's tip must meet the platform
point P_i = p + r e_i: 9 closure equations, mobility 12 - 9 = 3. Inverse dynamics on the tree:
the tree state from the platform state (closed-form position, closure Jacobians for velocity
and acceleration), RNEA, and the solve of tau_tree = S^T tau + J_c^T lambda (12 x 12).
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from ._spec import DeltaSpec, delta_spec
from .tree import ACTUATED, NQ, leg_index, tree_configuration


def build_model(delta) -> pin.Model:
    """The Pinocchio spanning tree of the Delta, with frames tip_i and platform_i."""
    s = delta_spec(delta)
    model = pin.Model()
    model.name = "pardyn_delta"
    model.gravity = pin.Motion(np.array([0.0, 0.0, -s.g0]), np.zeros(3))
    jx = model.addJoint(0, pin.JointModelPX(), pin.SE3.Identity(), "platform_x")
    jy = model.addJoint(jx, pin.JointModelPY(), pin.SE3.Identity(), "platform_y")
    jz = model.addJoint(jy, pin.JointModelPZ(), pin.SE3.Identity(), "platform_z")
    model.appendBodyToJoint(jz, pin.Inertia(s.mP, np.array(s.rP, dtype=float), np.zeros((3, 3))), pin.SE3.Identity())
    for i in range(3):
        model.addFrame(pin.Frame(f"platform_{i}", jz, pin.SE3(np.eye(3), s.r * s.e(i)), pin.FrameType.OP_FRAME))
    for i in range(3):
        place = pin.SE3(s.leg_rotation(i), s.R * s.e(i))
        ja = model.addJoint(0, pin.JointModelRY(), place, f"theta_{i}")
        model.appendBodyToJoint(ja, pin.Inertia(s.m1, np.array([s.c1, 0.0, 0.0]), np.diag([0.0, s.I1, s.I1])),
                                pin.SE3.Identity())
        if s.mE > 0.0:
            model.appendBodyToJoint(ja, pin.Inertia(s.mE, np.array([s.L, 0.0, 0.0]), np.zeros((3, 3))),
                                    pin.SE3.Identity())
        model.armature[model.idx_vs[ja]] = s.Im  # rotor inertia, added by RNEA to the joint's effort
        j1 = model.addJoint(ja, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([s.L, 0.0, 0.0])), f"alpha_{i}")
        j2 = model.addJoint(j1, pin.JointModelRZ(), pin.SE3.Identity(), f"beta_{i}")
        It = s.m2 * s.l * s.l / 12.0
        model.appendBodyToJoint(j2, pin.Inertia(s.m2, np.array([s.l / 2.0, 0.0, 0.0]), np.diag([0.0, It, It])),
                                pin.SE3.Identity())
        model.addFrame(pin.Frame(f"tip_{i}", j2, pin.SE3(np.eye(3), np.array([s.l, 0.0, 0.0])), pin.FrameType.OP_FRAME))
    assert model.nq == NQ and model.nv == NQ
    for i in range(3):
        assert model.idx_vs[model.getJointId(f"theta_{i}")] == leg_index(i)
    return model


class PinocchioDelta:
    """Closed-loop inverse and forward dynamics of a Delta through Pinocchio's spanning tree."""

    def __init__(self, delta):
        self.spec: DeltaSpec = delta_spec(delta)
        self.model = build_model(self.spec)
        self.data = self.model.createData()
        self._tips = [self.model.getFrameId(f"tip_{i}") for i in range(3)]
        self._plats = [self.model.getFrameId(f"platform_{i}") for i in range(3)]
        self.S = np.zeros((NQ, 3))
        for i in range(3):
            self.S[leg_index(i), i] = 1.0

    # -- closure -----------------------------------------------------------------------
    def closure_error(self, q) -> np.ndarray:
        """(9,) stacked tip_i - platform_i positions (zero when assembled)."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        return np.concatenate([self.data.oMf[t].translation - self.data.oMf[f].translation
                               for t, f in zip(self._tips, self._plats)])

    def closure_jacobian(self, q) -> np.ndarray:
        """J_c (9, 12): d(tip_i - platform_i)/dq, world-aligned linear parts."""
        pin.computeJointJacobians(self.model, self.data, np.asarray(q, dtype=float))
        pin.updateFramePlacements(self.model, self.data)
        rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        rows = [pin.getFrameJacobian(self.model, self.data, t, rf)[:3] -
                pin.getFrameJacobian(self.model, self.data, f, rf)[:3] for t, f in zip(self._tips, self._plats)]
        return np.vstack(rows)

    def closure_bias(self, q, v) -> np.ndarray:
        """gamma (9,) = Jdot_c v: the closure's acceleration at zero tree acceleration."""
        pin.forwardKinematics(self.model, self.data, np.asarray(q, float), np.asarray(v, float), np.zeros(NQ))
        pin.updateFramePlacements(self.model, self.data)
        rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        return np.concatenate([pin.getFrameClassicalAcceleration(self.model, self.data, t, rf).linear -
                               pin.getFrameClassicalAcceleration(self.model, self.data, f, rf).linear
                               for t, f in zip(self._tips, self._plats)])

    # -- tree state from the platform state -----------------------------------------------
    def tree_state(self, p, pd, pdd):
        """(q, v, a) of the tree that realise platform motion (p, pd, pdd) with the loops closed."""
        q = tree_configuration(self.spec, p)
        Jc = self.closure_jacobian(q)
        v = np.zeros(NQ)
        v[0:3] = pd
        a = np.zeros(NQ)
        a[0:3] = pdd
        for i in range(3):  # each leg's block is 3 x 3; the platform columns are -I
            k, r = leg_index(i), slice(3 * i, 3 * i + 3)
            v[k:k + 3] = np.linalg.solve(Jc[r, k:k + 3], -Jc[r, 0:3] @ v[0:3])
        gamma = self.closure_bias(q, v)
        for i in range(3):
            k, r = leg_index(i), slice(3 * i, 3 * i + 3)
            a[k:k + 3] = np.linalg.solve(Jc[r, k:k + 3], -Jc[r, 0:3] @ a[0:3] - gamma[r])
        return q, v, a

    # -- dynamics -----------------------------------------------------------------------
    def inverse_dynamics_one(self, p, pd, pdd):
        """Actuator torques (3,) and closure forces lambda (9,) for one platform state."""
        q, v, a = self.tree_state(p, pd, pdd)
        tau_tree = pin.rnea(self.model, self.data, q, v, a)
        A = np.hstack([self.S, self.closure_jacobian(q).T])
        x = np.linalg.solve(A, tau_tree)
        return x[:3], x[3:]

    def inverse_dynamics(self, p, pd, pdd):
        """Actuator torques for one state (3,) or a trajectory (N, 3)."""
        p, pd, pdd = (np.asarray(x, dtype=float) for x in (p, pd, pdd))
        if p.ndim == 1:
            return self.inverse_dynamics_one(p, pd, pdd)[0]
        return np.array([self.inverse_dynamics_one(*row)[0] for row in zip(p, pd, pdd)])

    def forward_dynamics_tree(self, q, v, tau):
        """Constrained tree accelerations (12,) for actuator torques tau (3,) (KKT system)."""
        M = pin.crba(self.model, self.data, np.asarray(q, float))
        M = np.triu(M) + np.triu(M, 1).T
        h = pin.nonLinearEffects(self.model, self.data, np.asarray(q, float), np.asarray(v, float))
        Jc = self.closure_jacobian(q)
        gamma = self.closure_bias(q, v)
        K = np.block([[M, -Jc.T], [Jc, np.zeros((9, 9))]])
        rhs = np.concatenate([self.S @ np.asarray(tau, float) - h, -gamma])
        return np.linalg.solve(K, rhs)[:NQ]

    def tree_state_from_joints(self, theta, thetad, p):
        """(q, v) for actuated angles theta, rates thetad and the matching platform position p."""
        q = tree_configuration(self.spec, p)
        if np.max(np.abs(q[list(ACTUATED)] - np.asarray(theta))) > 1e-8:
            raise ValueError("p does not match theta on the elbow-out branch")
        Jc = self.closure_jacobian(q)
        # Unknowns: platform rates and passive rates; knowns: actuated rates.
        passive = [k for k in range(NQ) if k not in ACTUATED]
        v = np.zeros(NQ)
        v[list(ACTUATED)] = thetad
        v[passive] = np.linalg.solve(Jc[:, passive], -Jc[:, list(ACTUATED)] @ np.asarray(thetad, float))
        return q, v
