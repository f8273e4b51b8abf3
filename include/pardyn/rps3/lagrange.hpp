#pragma once
// Lagrange's equations with multipliers (Staicu, Eqs. 25-28; docs/rps3.md, "Lagrange")
// on the 12 redundant coordinates q = (x0, y0, z0, alpha1..3, psi_A..C, rho_A..C) with the
// 9 loop-closure constraints Phi_i = A1_i + rho_i d(psi_i) - (p + Q b_i) = 0. With
// E(q) = d/dt dT/dqd - dT/dq + dV/dq the generic closed-chain algebra
// (core/closed_chain.hpp) gives E_u = Phi_u^T lambda, tau = E_a - Phi_a^T lambda, with
// the passive/actuated split of the chosen scheme.
#include "pardyn/rps3/energy.hpp"

namespace pardyn {
namespace rps3 {

template <class S>
using LagrangeJacobian = ClosedChainJacobian<S, 9, 3>;

// E on the pose coordinates (6) and on each leg's (psi_i, rho_i), from the energies.
template <class S>
void lagrange_forces(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Eigen::Matrix<S, 6, 1>& E_pose, Vec3<S>& E_psi,
                     Vec3<S>& E_rho) noexcept {
  using std::cos;
  using std::sin;
  const auto& q = m.params();
  const RPS3Pose<S>& pose = mo.pose;
  // Platform: T = mp/2 |pd|^2 + 1/2 alphad^T E^T Iw E alphad, V = mp g0 z0. Its Lagrange
  // expression in the Euler angles is E^T (Iw omegad + omega x Iw omega) (docs/rps3.md).
  const Mat3<S> Iw = pose.Q * q.Jp * pose.Q.transpose();
  E_pose.template head<3>() = q.mp * (mo.pdd - m.gravity());
  E_pose.template tail<3>() = pose.E.transpose() * (Iw * mo.omegad + mo.omega.cross(Iw * mo.omega));
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    const S s = piston_centre(m, leg.rho);
    const S w = mo.phid(i), sd = mo.lambdad(i);
    // T_i = 1/2 (I0 + m2 s^2) psid^2 + m2/2 sd^2,  V_i = g0 (m1 c1 + m2 s) cos psi.
    E_psi(i) = (m.leg_axis_inertia() + q.m2 * s * s) * mo.phidd(i) + S(2) * q.m2 * s * sd * w -
               q.g0 * (q.m1 * q.c1 + q.m2 * s) * sin(leg.psi);
    E_rho(i) = q.m2 * (mo.lambdadd(i) - s * w * w) + q.m2 * q.g0 * cos(leg.psi);
  }
}

// Constraint Jacobian split for scheme `a`: columns (pose 6, passive leg joints 3) and
// (actuated leg joints 3). Rows 3i..3i+2 belong to leg i.
template <class S>
void lagrange_jacobian(const RPS3Pose<S>& pose, Actuation a, LagrangeJacobian<S>& J) noexcept {
  J.Phi_u.setZero();
  J.Phi_a.setZero();
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    J.Phi_u.template block<3, 3>(3 * i, 0) = -Mat3<S>::Identity();
    J.Phi_u.template block<3, 3>(3 * i, 3) = pardyn::detail::skew(leg.offset) * pose.E;  // -d(Q b_i)/d alpha
    const Vec3<S> d_psi = leg.rho * leg.tangent, d_rho = leg.dir;
    J.Phi_u.template block<3, 1>(3 * i, 6 + i) = a == Actuation::Revolute ? d_rho : d_psi;
    J.Phi_a.template block<3, 1>(3 * i, i) = a == Actuation::Revolute ? d_psi : d_rho;
  }
}

// Actuator efforts of scheme `a` and, optionally, the nine multipliers (the closure
// forces on the legs at the spherical joints, base frame, leg by leg).
template <class S>
Status lagrange(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Actuation a, Vec3<S>& tau,
                const Tolerances<S>& tol = {}, Eigen::Matrix<S, 9, 1>* multipliers = nullptr) noexcept {
  Eigen::Matrix<S, 6, 1> E_pose;
  Vec3<S> E_psi, E_rho;
  lagrange_forces(m, mo, E_pose, E_psi, E_rho);
  LagrangeJacobian<S> J;
  lagrange_jacobian(mo.pose, a, J);
  Eigen::Matrix<S, 9, 1> E_u;
  E_u.template head<6>() = E_pose;
  E_u.template tail<3>() = a == Actuation::Revolute ? E_rho : E_psi;
  const Vec3<S>& E_a = a == Actuation::Revolute ? E_psi : E_rho;
  // Phi_u^T lambda = E_u in the robot's units: the rows of the orientation (columns skew(Q b_i) E
  // of Phi_u, lengths ~ r) and, for prismatic actuation, of the passive leg angles (rho t_i, ~ l0)
  // over those lengths, so that the LU's pivot-ratio test compares numbers of one unit. Scaling a
  // row and its E_u entry leaves lambda and tau as they are; unscaled, a similar robot of 1e15 m
  // (or 1e-15 m) was Singular in double (round2_fuzz_test, SimilarRobotsHaveTheSameTorques).
  const S inv_r = S(1) / m.params().r, inv_l0 = S(1) / m.params().l0;
  J.Phi_u.template middleCols<3>(3) *= inv_r;
  E_u.template segment<3>(3) *= inv_r;
  if (a == Actuation::Prismatic) {
    J.Phi_u.template rightCols<3>() *= inv_l0;
    E_u.template tail<3>() *= inv_l0;
  }
  Eigen::Matrix<S, 9, 1> lambda;
  const Status st = lagrange_efforts<S, 9, 3>(J, E_u, E_a, tol.min_pivot_ratio, tau, lambda);
  if (multipliers) *multipliers = ok(st) ? lambda : Eigen::Matrix<S, 9, 1>::Zero();
  return st;
}

}  // namespace rps3
}  // namespace pardyn
