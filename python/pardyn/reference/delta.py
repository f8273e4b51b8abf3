"""Delta robot reference: equations of motion derived by SymPy from the energies.

Coordinates are redundant, q = (x, y, z, theta_0, theta_1, theta_2), tied by the three
closures Gamma_i(q) = |P_i - E_i|^2 - l^2 = 0. With the Lagrangian T - U, Lagrange's
equations of the first kind read

    d/dt dT/dqdot - dT/dq + dU/dq = Q + Phi_q^T lambda,     Phi = (Gamma_0, Gamma_1, Gamma_2),

with the generalized forces Q = (0, 0, 0, tau_0, tau_1, tau_2): the three platform rows give
lambda, the three joint rows give tau. SymPy forms T, U and Phi from the body positions
(frames and names of docs/conventions.md) and does every differentiation; NumPy evaluates the
lambdified results on whole arrays of states. Nothing here is taken from the C++ kernels.

Forearm models: "complete" integrates the kinetic energy of a uniform rod from E_i to P_i,
T = m2/2 * int_0^1 |v_E + s (v_P - v_E)|^2 ds; a number nu1 (or "A" = 2/3, "B" = 1/2) puts
nu1 m2 at the elbow and (1 - nu1) m2 at the platform joint as point masses.
"""
from __future__ import annotations

import functools

import numpy as np
import sympy as sp

PARAM_NAMES = ("R", "r", "L", "l", "m1", "m2", "mP", "c1", "I1", "Im", "mE", "g0", "gamma0", "gamma1", "gamma2", "nu1")
FOREARM_NU1 = {"A": 2.0 / 3.0, "B": 0.5}


@functools.lru_cache(maxsize=None)
def derive_delta(forearm: str = "complete"):
    """Symbolic derivation, cached per process. forearm: "complete" or "point" (nu1 symbolic).

    Returns a dict of lambdified NumPy functions, each f(q, qd, qdd, params) with q, qd, qdd
    sequences of six arrays and params the PARAM_NAMES values (see DeltaReference).
    """
    if forearm not in ("complete", "point"):
        raise ValueError("forearm must be 'complete' or 'point'")
    q = sp.symbols("x y z th0 th1 th2", real=True)
    qd = sp.symbols("xd yd zd thd0 thd1 thd2", real=True)
    qdd = sp.symbols("xdd ydd zdd thdd0 thdd1 thdd2", real=True)
    R, r, L, l, m1, m2, mP, c1, I1, Im, mE, g0, ga0, ga1, ga2, nu1 = sp.symbols(" ".join(PARAM_NAMES), real=True)
    s = sp.Symbol("s", real=True)
    qv, qdv, qddv = sp.Matrix(q), sp.Matrix(qd), sp.Matrix(qdd)
    zhat = sp.Matrix([0, 0, 1])
    p = sp.Matrix(q[:3])

    def velocity(pos):
        return pos.jacobian(qv) * qdv

    # Uniform rod E -> P: T = m2/2 int_0^1 |v_E + s (v_P - v_E)|^2 ds, integrated once with
    # placeholder vectors a = v_E, b = v_P - v_E and substituted per leg.
    a, b = sp.symbols("a1:4", real=True), sp.symbols("b1:4", real=True)
    v_s = sp.Matrix(a) + s * sp.Matrix(b)
    rod_energy = sp.integrate(sp.expand(m2 / 2 * v_s.dot(v_s)), (s, 0, 1))
    T = sp.Rational(1, 2) * mP * (velocity(p).T * velocity(p))[0]
    U = mP * g0 * p[2]
    closures = []
    for i, gam in enumerate((ga0, ga1, ga2)):
        th = q[3 + i]
        e = sp.Matrix([sp.cos(gam), sp.sin(gam), 0])
        arm_dir = sp.cos(th) * e - sp.sin(th) * zhat  # theta > 0 moves the elbow down
        A = R * e
        E = A + L * arm_dir
        G1 = A + c1 * arm_dir  # upper-arm centre of mass
        P = p + r * e
        vE, vG1, vP = velocity(E), velocity(G1), velocity(P)
        T += sp.Rational(1, 2) * (m1 * vG1.dot(vG1) + (I1 + Im) * qd[3 + i] ** 2 + mE * vE.dot(vE))
        U += g0 * (m1 * G1[2] + mE * E[2])
        if forearm == "complete":
            T += rod_energy.subs(dict(zip(a + b, list(vE) + list(vP - vE))), simultaneous=True)
            U += g0 * sp.integrate(m2 * (E[2] + s * (P[2] - E[2])), (s, 0, 1))
        else:
            T += sp.Rational(1, 2) * m2 * (nu1 * vE.dot(vE) + (1 - nu1) * vP.dot(vP))
            U += g0 * m2 * (nu1 * E[2] + (1 - nu1) * P[2])
        closures.append((P - E).dot(P - E) - l**2)

    Phi = sp.Matrix(closures)
    Phi_q = Phi.jacobian(qv)  # 3 x 6
    # Second-order closure: Phi_q qdd + (d/dt Phi_q) qd = 0, with (d/dt Phi_q) qd = d(Phi_q qd)/dq qd.
    accel_bias = (Phi_q * qdv).jacobian(qv) * qdv
    dT_dqd = sp.Matrix([sp.diff(T, v) for v in qd])
    ddt_dT_dqd = dT_dqd.jacobian(qv) * qdv + dT_dqd.jacobian(qdv) * qddv
    eom = ddt_dT_dqd - sp.Matrix([sp.diff(T, v) for v in q]) + sp.Matrix([sp.diff(U, v) for v in q])
    mass_q = dT_dqd.jacobian(qdv)  # 6 x 6 mass matrix of the unconstrained coordinates

    params = sp.symbols(" ".join(PARAM_NAMES), real=True)
    args = (q, qd, qdd, params)

    def lamb(expr):
        return sp.lambdify(args, expr.tolist(), modules="numpy", cse=True)

    return {
        "phi": lamb(Phi),
        "phi_q": lamb(Phi_q),
        "accel_bias": lamb(accel_bias),
        "eom": lamb(eom),
        "mass_q": lamb(mass_q),
        "energy": lamb(sp.Matrix([T, U])),
    }


def _broadcast_matrix(rows, n):
    """A lambdified Matrix gives nested lists of scalars or (n,) arrays: make an (n, a, b) array."""
    return np.stack([np.stack([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in row], axis=-1)
                     for row in rows], axis=-2)


class DeltaReference:
    """NumPy evaluation of the SymPy-derived Delta model on arrays of shape (N, 3).

    params: a mapping with the CONVENTIONS names R, r, L, l, m1, m2, mP, c1, I1, Im, mE, g0 (or g),
    gamma; model: "complete", "A", "B" or a number nu1.
    """

    def __init__(self, params, model="complete"):
        P = dict(params)
        if "g0" not in P:
            P["g0"] = P.get("g", 9.81)
        gamma = P.get("gamma")
        if gamma is None:
            gamma = [0.0, 2 * np.pi / 3, 4 * np.pi / 3]
        P.setdefault("c1", P["L"] / 2)
        P.setdefault("I1", P["m1"] * P["L"] ** 2 / 12)
        P.setdefault("Im", 0.0)
        P.setdefault("mE", 0.0)
        if isinstance(model, str) and model == "complete":
            self._f = derive_delta("complete")
            nu1 = 0.0
        else:
            nu1 = FOREARM_NU1[model] if isinstance(model, str) else float(model)
            self._f = derive_delta("point")
        values = dict(P, gamma0=gamma[0], gamma1=gamma[1], gamma2=gamma[2], nu1=nu1)
        self.params = tuple(float(values[k]) for k in PARAM_NAMES)
        self._p = dict(zip(PARAM_NAMES, self.params))

    # -- helpers ---------------------------------------------------------------------------
    def _call(self, name, q, qd=None, qdd=None):
        n = q.shape[0]
        zeros = np.zeros_like(q)
        out = self._f[name](tuple(q.T), tuple((zeros if qd is None else qd).T), tuple((zeros if qdd is None else qdd).T),
                            self.params)
        return _broadcast_matrix(out, n)

    @staticmethod
    def _rows(x):
        x = np.asarray(x, dtype=float)
        return np.atleast_2d(x), x.ndim == 1

    # -- kinematics ------------------------------------------------------------------------
    def inverse_kinematics(self, p):
        """theta on the assembly branch (P - E) . dE/dtheta > 0, i.e. dGamma_i/dtheta_i < 0.

        Leg i's closure is A cos(theta) + B sin(theta) = C; with t = tan(theta/2) it becomes
        (C + A) t^2 - 2 B t + (C - A) = 0. Both roots are tried and the branch picked by the sign
        of the SymPy derivative dGamma_i/dtheta_i. Unreachable positions give NaN.
        """
        P, single = self._rows(p)
        k = self._p
        theta = np.empty_like(P)
        roots = []
        for i in range(3):
            g = k["gamma%d" % i]
            e = np.array([np.cos(g), np.sin(g), 0.0])
            v = P + (k["r"] - k["R"]) * e
            A = 2 * k["L"] * (v @ e)
            B = -2 * k["L"] * v[:, 2]
            C = (v * v).sum(axis=1) + k["L"] ** 2 - k["l"] ** 2
            disc = B**2 - (C**2 - A**2)
            sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
            roots.append([2 * np.arctan((B + sq) / (C + A)), 2 * np.arctan((B - sq) / (C + A))])
        # Pick per leg the root with dGamma_i/dtheta_i < 0.
        cand = [np.column_stack([roots[i][j] for i in range(3)]) for j in range(2)]
        grads = [np.diagonal(self._call("phi_q", np.hstack([P, c]))[:, :, 3:], axis1=1, axis2=2) for c in cand]
        theta = np.where(grads[0] < 0, cand[0], cand[1])
        theta = np.where(np.isfinite(theta), theta, np.nan)
        return theta[0] if single else theta

    def _factors(self, P, theta):
        Phi_q = self._call("phi_q", np.hstack([P, theta]))
        return Phi_q[:, :, :3], np.diagonal(Phi_q[:, :, 3:], axis1=1, axis2=2)

    def jacobian(self, p):
        """J = dp/dtheta = -Phi_p^-1 Phi_theta."""
        P, single = self._rows(p)
        theta = self.inverse_kinematics(P)
        Phi_p, phi_th = self._factors(P, theta)
        J = -np.linalg.solve(Phi_p, phi_th[:, :, None] * np.eye(3))
        return J[0] if single else J

    def joint_states(self, p, pd, pdd):
        """(theta, thetad, thetadd) of platform states, from the closure and its derivatives."""
        P, single = self._rows(p)
        Pd, _ = self._rows(pd)
        Pdd, _ = self._rows(pdd)
        theta = self.inverse_kinematics(P)
        Phi_p, phi_th = self._factors(P, theta)
        thetad = -np.einsum("nij,nj->ni", Phi_p, Pd) / phi_th
        q, qd = np.hstack([P, theta]), np.hstack([Pd, thetad])
        bias = self._call("accel_bias", q, qd)[:, :, 0]
        thetadd = -(np.einsum("nij,nj->ni", Phi_p, Pdd) + bias) / phi_th
        if single:
            return theta[0], thetad[0], thetadd[0]
        return theta, thetad, thetadd

    # -- dynamics --------------------------------------------------------------------------
    def inverse_dynamics(self, p, pd, pdd, multipliers=False):
        """Actuator torques (and the closure multipliers lambda if asked)."""
        P, single = self._rows(p)
        Pd, _ = self._rows(pd)
        Pdd, _ = self._rows(pdd)
        theta, thetad, thetadd = self.joint_states(P, Pd, Pdd)
        q, qd, qdd = np.hstack([P, theta]), np.hstack([Pd, thetad]), np.hstack([Pdd, thetadd])
        E = self._call("eom", q, qd, qdd)[:, :, 0]
        Phi_p, phi_th = self._factors(P, theta)
        lam = np.linalg.solve(np.transpose(Phi_p, (0, 2, 1)), E[:, :3, None])[:, :, 0]  # platform rows: Q = 0
        tau = E[:, 3:] - phi_th * lam
        if single:
            tau, lam = tau[0], lam[0]
        return (tau, lam) if multipliers else tau

    def mass_matrix(self, p):
        """Joint-space mass matrix G^T M_q G with G = [J; I] (qdot = G thetadot)."""
        P, single = self._rows(p)
        theta = self.inverse_kinematics(P)
        J = self.jacobian(P)
        Mq = self._call("mass_q", np.hstack([P, theta]))
        G = np.concatenate([J, np.broadcast_to(np.eye(3), J.shape)], axis=1)
        M = np.einsum("nai,nab,nbj->nij", G, Mq, G)
        return M[0] if single else M

    def energy(self, p, pd):
        """(T, U): kinetic and potential energy of platform states."""
        P, single = self._rows(p)
        Pd, _ = self._rows(pd)
        theta, thetad, _ = self.joint_states(P, Pd, np.zeros_like(P))
        TU = self._call("energy", np.hstack([P, theta]), np.hstack([Pd, thetad]))[:, :, 0]
        return (TU[0, 0], TU[0, 1]) if single else (TU[:, 0], TU[:, 1])
