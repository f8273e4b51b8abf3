#pragma once
// Principle of virtual work (Staicu, Eqs. 19-24; docs/rps3.md, "Virtual work"). Each
// body's required wrench (inertia plus weight, Eqs. 19-20, 24) is paired with the body's
// virtual velocity for a unit rate of each task coordinate; the sum F_x is the
// generalized force on x = (z, alpha1, alpha2), and the actuators of either scheme give it
// back through their Jacobian: J^T tau = F_x. With J's columns being the virtual
// velocities of the actuated joints this is Eqs. 21-22 for all three actuators at once.
#include "pardyn/rps3/energy.hpp"

namespace pardyn {
namespace rps3 {

// Leg i's generalized forces on its own joint coordinates (psi_i, rho_i).
template <class S>
void leg_forces(const RPS3Model<S>& m, const RPS3Motion<S>& mo, int i, S& Q_psi, S& Q_rho) noexcept {
  const auto& q = m.params();
  const LegPose<S>& leg = mo.pose.legs[i];
  const Vec3<S>& g = m.gravity();
  const S w = mo.phid(i), wd = mo.phidd(i), sd = mo.lambdad(i), sdd = mo.lambdadd(i);
  const S s = piston_centre(m, leg.rho);
  // Cylinder: centre c1 d_i, acceleration c1 (wd t - w^2 d); angular velocity w k_i.
  const Vec3<S> f1 = q.m1 * (q.c1 * (wd * leg.tangent - w * w * leg.dir) - g);
  // Piston: centre s d_i, acceleration (sdd - s w^2) d + (s wd + 2 sd w) t.
  const Vec3<S> f2 = q.m2 * ((sdd - s * w * w) * leg.dir + (s * wd + S(2) * sd * w) * leg.tangent - g);
  // Moments about the centres, projected on the virtual angular velocity k_i:
  // k . (J alpha + omega x J omega) = Jxx wd since both vectors lie along k.
  Q_psi = q.c1 * leg.tangent.dot(f1) + s * leg.tangent.dot(f2) + (q.J1(0, 0) + q.J2(0, 0)) * wd;
  Q_rho = leg.dir.dot(f2);
}

// Generalized force F_x on the task coordinates.
template <class S>
void task_forces(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Vec3<S>& F) noexcept {
  const auto& q = m.params();
  const RPS3Pose<S>& pose = mo.pose;
  const Mat3<S> Iw = pose.Q * q.Jp * pose.Q.transpose();
  const Vec3<S> fp = q.mp * (mo.pdd - m.gravity());
  const Vec3<S> np = Iw * mo.omegad + mo.omega.cross(Iw * mo.omega);
  F = pose.Gv.transpose() * fp + pose.Gw.transpose() * np;
  for (int i = 0; i < 3; ++i) {
    S Q_psi, Q_rho;
    leg_forces(m, mo, i, Q_psi, Q_rho);
    F += pose.J_phi.row(i).transpose() * Q_psi + pose.J_lambda.row(i).transpose() * Q_rho;
  }
}

// Actuator efforts of scheme `a`: tau = J^-T F_x. The pose's scheme must be regular.
template <class S>
void virtual_work(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Actuation a, Vec3<S>& tau) noexcept {
  Vec3<S> F;
  task_forces(m, mo, F);
  tau = jacobian_inverse(mo.pose, a).transpose() * F;
}

}  // namespace rps3
}  // namespace pardyn
