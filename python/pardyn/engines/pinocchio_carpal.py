"""A Pinocchio model of a pardyn Carpal Wrist and its closed-loop inverse dynamics.

Spanning tree (15 DoF, docs/engines.md, "Carpal Wrist"): each branch i is the wrist's chain of
five revolutes from the base,

    universe -RY(at b_i, frame E_i Ry(pi), E_i = (e_i, u_i, z))- base leg i (mass, com along its
             local x, principal inertia in (x, y, z) = (along, axis, normal); node mass at (l, 0, 0);
             rotor inertia as armature)
             -RY(at the node)-RZ-RX- distal leg i (local x from the node to the distal joint, y the
             distal revolute axis Q u_i; com at l - com_D, principal inertia in (x, y, z))
             -RY(at (l, 0, 0))- distal plate copy i (frame plate_i = SE3(E_i^T, (-b, 0, 0)); a third
             of the tool's mass and inertia about G in {D})

The three revolutes at the node intersect there (a hinge parallel to u_i, a tilt about the leg's
normal, a roll about the distal leg's axis); the node bearing is a point mass, as in pardyn's
full model. On the mirror-symmetric assembly the tree's coordinates are
q_i = (theta_i, a_i, b_i, c_i, theta_i) with Ry(a) Rz(b) Rx(c) = B_i^T Q B_i diag(-1, 1, 1) (B_i the
base leg's frame, Q the midplane reflection; tree_carpal.py). Closures: plate_1 and plate_2 welded to plate_0 (6 equations each; the
three thirds of the tool then move as one rigid tool),
12 equations on 15 coordinates, mobility 3. Inverse dynamics: the tree state from the joint
state (closed-form q, closure Jacobian solves for v and a), RNEA, and the 15 x 15 solve of
tau_tree = S^T tau + J_c^T lambda.
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from .tree_carpal import (ACTUATED, JOINT_NAMES, NODE_AXES, NQ, PASSIVE, CarpalSpec, _ry, carpal_spec, leg_index,
                          plate_placement, tree_configuration)

__all__ = ["PinocchioCarpal", "build_model", "tree_configuration", "carpal_spec", "CarpalSpec", "NQ",
           "ACTUATED", "PASSIVE", "leg_index"]


def build_model(wrist) -> pin.Model:
    """The Pinocchio spanning tree of the Carpal Wrist, with frames plate_0..2 and node_0..2."""
    s = carpal_spec(wrist)
    model = pin.Model()
    model.name = "pardyn_carpal"
    model.gravity = pin.Motion(np.asarray(s.gravity, float), np.zeros(3))
    I = pin.SE3.Identity()
    x_l = np.array([s.l, 0.0, 0.0])
    for i in range(3):
        j1 = model.addJoint(0, pin.JointModelRY(), pin.SE3(s.E(i) @ _ry(math.pi), s.b * s.e(i)), f"theta_{i}")
        model.appendBodyToJoint(j1, pin.Inertia(s.base_leg_mass, np.array([s.base_leg_com, 0.0, 0.0]),
                                                np.diag(s.base_leg_inertia)), I)
        model.appendBodyToJoint(j1, pin.Inertia(s.node_mass, x_l, np.zeros((3, 3))), I)
        model.armature[model.idx_vs[j1]] = s.rotor_inertia
        model.addFrame(pin.Frame(f"node_{i}", j1, pin.SE3(np.eye(3), x_l), pin.FrameType.OP_FRAME))
        kinds = {"x": pin.JointModelRX, "y": pin.JointModelRY, "z": pin.JointModelRZ}
        j4 = j1
        for k, axis in enumerate(NODE_AXES):
            place = pin.SE3(np.eye(3), x_l) if k == 0 else I
            j4 = model.addJoint(j4, kinds[axis](), place, f"{JOINT_NAMES[1 + k]}_{i}")
        model.appendBodyToJoint(j4, pin.Inertia(s.distal_leg_mass, np.array([s.l - s.distal_leg_com, 0.0, 0.0]),
                                                np.diag(s.distal_leg_inertia)), I)
        j5 = model.addJoint(j4, pin.JointModelRY(), pin.SE3(np.eye(3), x_l), f"distal_{i}")
        X = pin.SE3(*plate_placement(s, i))
        # A third of the tool on each branch's plate frame: the three are welded, so this is the
        # tool exactly, and no tree body is massless (MuJoCo's soft welds need that, mjcf_carpal.py).
        model.appendBodyToJoint(j5, pin.Inertia(s.tool_mass / 3.0, s.tool_com, s.tool_inertia / 3.0), X)
        model.addFrame(pin.Frame(f"plate_{i}", j5, X, pin.FrameType.OP_FRAME))
    assert model.nq == NQ and model.nv == NQ
    for i in range(3):
        assert model.idx_vs[model.getJointId(f"theta_{i}")] == leg_index(i)
    return model


class PinocchioCarpal:
    """Closed-loop inverse and forward dynamics of a Carpal Wrist through Pinocchio's spanning tree."""

    def __init__(self, wrist):
        self.wrist = wrist
        self.spec = carpal_spec(wrist)
        self.model = build_model(self.spec)
        self.data = self.model.createData()
        self._plates = [self.model.getFrameId(f"plate_{i}") for i in range(3)]
        self.S = np.zeros((NQ, 3))
        for i in range(3):
            self.S[leg_index(i), i] = 1.0

    # -- closure -----------------------------------------------------------------------
    def closure_error(self, q) -> np.ndarray:
        """(12,) position and rotation (log3, world axes) of plate_1 and plate_2 relative to plate_0."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, float))
        o = self.data.oMf
        p0 = o[self._plates[0]]
        return np.concatenate([np.concatenate([o[f].translation - p0.translation,
                                               pin.log3(o[f].rotation @ p0.rotation.T)]) for f in self._plates[1:]])

    def closure_jacobian(self, q) -> np.ndarray:
        """J_c (12, 15): the world-aligned twists of plate_1 and plate_2 minus plate_0's."""
        pin.computeJointJacobians(self.model, self.data, np.asarray(q, float))
        pin.updateFramePlacements(self.model, self.data)
        rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        J = [pin.getFrameJacobian(self.model, self.data, f, rf) for f in self._plates]
        return np.vstack([J[1] - J[0], J[2] - J[0]])

    def closure_bias(self, q, v) -> np.ndarray:
        """gamma (12,) = Jdot_c v: classical linear and angular accelerations at zero tree acceleration."""
        pin.forwardKinematics(self.model, self.data, np.asarray(q, float), np.asarray(v, float), np.zeros(NQ))
        pin.updateFramePlacements(self.model, self.data)
        rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        a = [pin.getFrameClassicalAcceleration(self.model, self.data, f, rf).vector for f in self._plates]
        return np.concatenate([a[1] - a[0], a[2] - a[0]])

    def locked_singularity_measure(self, theta) -> float:
        """sigma_min / sigma_max of J_c's passive block (translation rows scaled by 1/l), in [0, 1].

        Zero where the tree's passive joints admit a motion with the actuators locked: a
        constraint singularity of legs whose node revolutes meet at one point, at which the plate
        may leave the mirror-symmetric family. pardyn's model takes the symmetry as given, so its
        serial and parallel measures do not see it (docs/engines.md, "Carpal Wrist")."""
        Jc = self.closure_jacobian(tree_configuration(self.spec, theta))
        W = np.tile(np.r_[np.full(3, 1.0 / self.spec.l), np.ones(3)], 2)
        sv = np.linalg.svd(W[:, None] * Jc[:, list(PASSIVE)], compute_uv=False)
        return float(sv[-1] / sv[0])

    def plate_pose(self, q):
        """(R, c) of the distal plate (branch 0's plate_0 frame)."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, float))
        M = self.data.oMf[self._plates[0]]
        return M.rotation.copy(), M.translation.copy()

    # -- tree state from the joint state --------------------------------------------------
    def tree_state(self, theta, thetad, thetadd):
        """(q, v, a) of the tree realising the joint motion with the loops closed."""
        q = tree_configuration(self.spec, theta)
        Jc = self.closure_jacobian(q)
        Jp, Ja = Jc[:, list(PASSIVE)], Jc[:, list(ACTUATED)]
        lu = np.linalg.inv(Jp)  # 12 x 12, regular away from the parallel singularities
        v = np.zeros(NQ)
        v[list(ACTUATED)] = thetad
        v[list(PASSIVE)] = -lu @ (Ja @ np.asarray(thetad, float))
        gamma = self.closure_bias(q, v)
        a = np.zeros(NQ)
        a[list(ACTUATED)] = thetadd
        a[list(PASSIVE)] = -lu @ (Ja @ np.asarray(thetadd, float) + gamma)
        return q, v, a

    # -- dynamics -----------------------------------------------------------------------
    def inverse_dynamics_one(self, theta, thetad, thetadd):
        """Actuator moments (3,) and closure wrenches lambda (12,) for one joint state."""
        q, v, a = self.tree_state(theta, thetad, thetadd)
        tau_tree = pin.rnea(self.model, self.data, q, v, a)
        x = np.linalg.solve(np.hstack([self.S, self.closure_jacobian(q).T]), tau_tree)
        return x[:3], x[3:]

    def inverse_dynamics_joint(self, theta, thetad, thetadd):
        """Actuator moments for one joint state (3,) or a trajectory (N, 3)."""
        th, thd, thdd = (np.asarray(z, float) for z in (theta, thetad, thetadd))
        if th.ndim == 1:
            return self.inverse_dynamics_one(th, thd, thdd)[0]
        return np.array([self.inverse_dynamics_one(*row)[0] for row in zip(th, thd, thdd)])

    def inverse_dynamics(self, x, xd, xdd):
        """Actuator moments for tool-space states (alpha, beta, p_d); pardyn's IK maps them to joints."""
        w = self.wrist
        return self.inverse_dynamics_joint(w.inverse_kinematics(x), w.joint_velocity(x, xd),
                                           w.joint_acceleration(x, xd, xdd))

    def forward_dynamics_tree(self, q, v, tau):
        """Constrained tree accelerations (15,) for actuator moments tau (3,) (rigid KKT system)."""
        q, v = np.asarray(q, float), np.asarray(v, float)
        M = pin.crba(self.model, self.data, q)
        M = np.triu(M) + np.triu(M, 1).T
        h = pin.nonLinearEffects(self.model, self.data, q, v)
        Jc = self.closure_jacobian(q)
        gamma = self.closure_bias(q, v)
        K = np.block([[M, -Jc.T], [Jc, np.zeros((12, 12))]])
        return np.linalg.solve(K, np.concatenate([self.S @ np.asarray(tau, float) - h, -gamma]))[:NQ]

    def rigid_constraint_models(self):
        """The two plate welds as Pinocchio RigidConstraintModels (CONTACT_6D, LOCAL), with their data."""
        frames = [self.model.frames[f] for f in self._plates]
        models, datas = pin.StdVec_RigidConstraintModel(), pin.StdVec_RigidConstraintData()
        for f in frames[1:]:
            cm = pin.RigidConstraintModel(pin.ContactType.CONTACT_6D, self.model, f.parentJoint, f.placement,
                                          frames[0].parentJoint, frames[0].placement, pin.ReferenceFrame.LOCAL)
            models.append(cm)
            datas.append(cm.createData())
        return models, datas

    def forward_dynamics_constrained(self, theta, thetad, tau):
        """Joint accelerations (3,) by Pinocchio's own rigid-constraint dynamics (constraintDynamics)
        with the plate welds as RigidConstraintModels: Pinocchio's closure, not J_c of this class."""
        if not hasattr(self, "_constraints"):
            self._constraints = self.rigid_constraint_models()
            self._cdata = self.model.createData()
            pin.initConstraintDynamics(self.model, self._cdata, *self._constraints)
            self._prox = pin.ProximalSettings(1e-14, 1e-12, 20)
        q, v, _ = self.tree_state(theta, thetad, np.zeros(3))
        a = pin.constraintDynamics(self.model, self._cdata, q, v, self.S @ np.asarray(tau, float), *self._constraints,
                                   self._prox)
        return np.asarray(a)[list(ACTUATED)]

    def forward_dynamics(self, theta, thetad, tau):
        """Joint accelerations (3,) of the closed loop under actuator moments tau (3,)."""
        q, v, _ = self.tree_state(theta, thetad, np.zeros(3))
        return self.forward_dynamics_tree(q, v, tau)[list(ACTUATED)]
