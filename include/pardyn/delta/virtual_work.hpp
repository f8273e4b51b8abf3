#pragma once
// Principle of virtual work with the platform velocity as independent coordinates
// (Brinker Sec. IV.A, Eqs. 28-46; docs/delta.md, "Virtual work"). Each body's required
// wrench W_b = (m (a_G - g), I alpha + omega x I omega) is mapped through its link
// Jacobian J_b (v_G = J_b,v pd, omega = J_b,w pd), and J_theta^T tau = sum_b J_b^T W_b
// with J_theta = dtheta/dp = diag(1/d) N^T (Eq. 46).
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"

namespace pardyn {
namespace delta {

template <class S>
void virtual_work(const DeltaModel<S>& m, const DeltaMotion<S>& mo, const ForearmModel<S>& f, Vec3<S>& tau) noexcept {
  const auto& q = m.params();
  const Vec3<S>& g = m.gravity();
  const S inv_l2 = S(1) / (q.l * q.l);
  const S rod_inertia = q.m2 * f.k * q.l * q.l;  // transverse inertia of the forearm about its centre of mass
  const Mat3<S> I3 = Mat3<S>::Identity();
  // Platform (translation only): link Jacobian = identity.
  Vec3<S> F = q.mP * (mo.pdd - g);
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = mo.pose.legs[i];
    const Vec3<S> j = leg.rod / leg.lever;  // thetad_i = j . pd
    // Upper arm: v_G1 = (c1/L) t j^T pd, omega_1 = u j^T pd; rotor and elbow mass ride on it.
    const Mat3<S> J1v = (q.c1 / q.L) * leg.tangent * j.transpose();
    const Mat3<S> J1w = m.u(i) * j.transpose();
    const Mat3<S> JEv = leg.tangent * j.transpose();
    const Vec3<S> f1 = q.m1 * ((q.c1 / q.L) * mo.elbow_acc[i] - g);
    const Vec3<S> n1 = (q.I1 + q.Im) * mo.thetadd(i) * m.u(i);
    const Vec3<S> fE = q.mE * (mo.elbow_acc[i] - g);
    // Forearm: v_G2 = ((1-s) t j^T + s I) pd, omega_2 = [n]x (I - t j^T) pd / l^2.
    const Mat3<S> J2v = (S(1) - f.s) * leg.tangent * j.transpose() + f.s * I3;
    const Mat3<S> J2w = pardyn::detail::skew(leg.rod) * (I3 - leg.tangent * j.transpose()) * inv_l2;
    const Vec3<S> n_hat = leg.rod / q.l;
    const Mat3<S> I2 = rod_inertia * (I3 - n_hat * n_hat.transpose());
    const Vec3<S> aG2 = (S(1) - f.s) * mo.elbow_acc[i] + f.s * mo.pdd;
    const Vec3<S> f2 = q.m2 * (aG2 - g);
    const Vec3<S>& w2 = mo.forearm_omega[i];
    const Vec3<S> n2 = I2 * mo.forearm_alpha[i] + w2.cross(I2 * w2);
    F += J1v.transpose() * f1 + J1w.transpose() * n1 + JEv.transpose() * fE + J2v.transpose() * f2 +
         J2w.transpose() * n2;
  }
  // J_theta^T tau = F  <=>  N diag(1/d) tau = F.
  const Vec3<S> y = mo.pose.rods_inv * F;
  for (int i = 0; i < 3; ++i) tau(i) = mo.pose.legs[i].lever * y(i);
}

}  // namespace delta
}  // namespace pardyn
