#pragma once
// Lagrange's equations of the first kind on the redundant coordinates (p, theta) with the
// closure constraints Gamma_i = |P_i - E_i|^2 - l^2 = 0 (Brinker Sec. IV.C, Eqs. 58-89;
// docs/delta.md, "Lagrange"). With E(q) = d/dt dT/dqdot - dT/dq + dU/dq:
//   p rows:     E_p = sum_i lambda_i dGamma_i/dp = sum_i 2 lambda_i n_i     (solve for lambda)
//   theta rows: tau_i = E_theta_i - lambda_i dGamma_i/dtheta_i = E_theta_i + 2 lambda_i d_i
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"

namespace pardyn {
namespace delta {

template <class S>
void lagrange(const DeltaModel<S>& m, const DeltaMotion<S>& mo, const ForearmModel<S>& f, Vec3<S>& tau,
              Vec3<S>* multipliers = nullptr) noexcept {
  const auto& q = m.params();
  const Vec3<S>& g = m.gravity();
  const S cEE = q.m2 * f.cEE(), cEP = q.m2 * f.cEP(), cPP = q.m2 * f.cPP();
  // dT/dp of the forearms gives cEP a_E + cPP pdd per leg; U gives -(mP + 3 s m2) g.
  Vec3<S> Ep = (q.mP + S(3) * cPP) * mo.pdd - (q.mP + S(3) * q.m2 * f.s) * g;
  Vec3<S> Eth;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = mo.pose.legs[i];
    const Vec3<S>& aE = mo.elbow_acc[i];
    Ep += cEP * aE;
    // Arm: J thetadd - (m1 c1/L + mE) g.t ; forearm: t.(cEE aE + cEP pdd - (1-s) m2 g).
    Eth(i) = m.arm_inertia() * mo.thetadd(i) +
             leg.tangent.dot(cEE * aE + cEP * mo.pdd - (m.arm_gravity_lever() + q.m2 * (S(1) - f.s)) * g);
  }
  const Vec3<S> two_lambda = mo.pose.rods_inv * Ep;  // N (2 lambda) = E_p
  for (int i = 0; i < 3; ++i) tau(i) = Eth(i) + two_lambda(i) * mo.pose.legs[i].lever;
  if (multipliers) *multipliers = two_lambda / S(2);
}

}  // namespace delta
}  // namespace pardyn
