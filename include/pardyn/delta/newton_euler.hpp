#pragma once
// Newton-Euler: the chain cut at every joint, forearms (B1), platform (B2) and upper arms
// (B3) in turn (Brinker Sec. IV.B, Eqs. 47-57; docs/delta.md, "Newton-Euler"). Also
// returns the internal forces, including the split between the two parallelogram rods.
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"

namespace pardyn {
namespace delta {

template <class S>
struct InternalForces {
  Vec3<S> platform_joint[3];  // force of the platform on forearm i at P_i (whole parallelogram)
  Vec3<S> elbow_joint[3];     // force of upper arm i on forearm i at E_i
  Vec3<S> tangential[3];      // F_T,i: part of platform_joint normal to the rod (Eq. 47)
  Vec3<S> axial = Vec3<S>::Zero();  // rod-axis component of platform_joint, > 0 in tension [N]
  // The two rods of parallelogram i carry axial (axial_i +- rod_difference_i) / 2; the
  // difference balances the platform's moment (Eq. 51). Zero with rods_resolved false
  // when the rods' moment arms are degenerate.
  Vec3<S> rod_difference = Vec3<S>::Zero();
  bool rods_resolved = false;
};

template <class S>
void newton_euler(const DeltaModel<S>& m, const DeltaMotion<S>& mo, const ForearmModel<S>& f, Vec3<S>& tau,
                  InternalForces<S>* out = nullptr) noexcept {
  const auto& q = m.params();
  const Vec3<S>& g = m.gravity();
  const S inv_l2 = S(1) / (q.l * q.l);
  const S rod_inertia = q.m2 * f.k * q.l * q.l;
  InternalForces<S> local;
  InternalForces<S>& F = out ? *out : local;
  // B1: moment balance of forearm i about its elbow joint gives the normal force at P:
  //   n x F_P = s n x m2 (a_G - g) + I2 alpha2 + omega2 x I2 omega2.
  Vec3<S> platform_rhs = q.mP * (g - mo.pdd);
  Vec3<S> aG[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3<S>& n = mo.pose.legs[i].rod;
    const Vec3<S> n_hat = n / q.l;
    const Mat3<S> I2 = rod_inertia * (Mat3<S>::Identity() - n_hat * n_hat.transpose());
    aG[i] = (S(1) - f.s) * mo.elbow_acc[i] + f.s * mo.pdd;
    const Vec3<S>& w2 = mo.forearm_omega[i];
    const Vec3<S> ME = f.s * n.cross(q.m2 * (aG[i] - g)) + I2 * mo.forearm_alpha[i] + w2.cross(I2 * w2);
    F.tangential[i] = ME.cross(n) * inv_l2;
    platform_rhs -= F.tangential[i];
  }
  // B2: platform force balance sum_i (F_T,i + sigma_i n_i) = mP (g - pdd) for sigma = axial/l.
  const Vec3<S> sigma = mo.pose.rods_inv * platform_rhs;
  F.axial = sigma * q.l;
  Vec3<S> moment = q.mP * q.rP.cross(g - mo.pdd);
  Mat3<S> arms;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = mo.pose.legs[i];
    F.platform_joint[i] = F.tangential[i] + sigma(i) * leg.rod;
    // Forearm's Newton equation: F_E + F_P + m2 g = m2 a_G (Eq. 55).
    F.elbow_joint[i] = q.m2 * (aG[i] - g) - F.platform_joint[i];
    // B3: moment of arm i about u_i: tau = J thetadd - (m1 c1/L + mE) t.g + t.F_E (Eq. 56).
    tau(i) = m.arm_inertia() * mo.thetadd(i) - m.arm_gravity_lever() * leg.tangent.dot(g) +
             leg.tangent.dot(F.elbow_joint[i]);
    moment -= q.r * m.e(i).cross(F.platform_joint[i]);
    arms.col(i) = q.w * m.u(i).cross(leg.rod / q.l);
  }
  // Platform moment balance about p: sum_i w D_i (u_i x n_hat_i) = rP x mP (g - pdd) - r sum e_i x F_P,i.
  if (out) {
    Mat3<S> arms_inv;
    S measure;
    F.rods_resolved = ok(pardyn::detail::inverse3(arms, S(1e-6), arms_inv, measure));
    F.rod_difference = F.rods_resolved ? Vec3<S>(arms_inv * moment) : Vec3<S>::Zero();
  }
}

}  // namespace delta
}  // namespace pardyn
