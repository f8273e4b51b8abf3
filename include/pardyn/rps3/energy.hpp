#pragma once
// Kinetic and potential energy of the 3-RPS (the Lagrangian of Eq. 27, docs/rps3.md,
// "Energies"): used by the Lagrange formulation's checks and the power-balance tests.
#include "pardyn/rps3/kinematics.hpp"

namespace pardyn {
namespace rps3 {

// Distance of the piston's centre of mass from the base pivot: s_i = rho_i - l2 + c2.
template <class S>
S piston_centre(const RPS3Model<S>& m, const S& rho) noexcept {
  return rho - m.params().l2 + m.params().c2;
}

template <class S>
S kinetic_energy(const RPS3Model<S>& m, const RPS3Motion<S>& mo) noexcept {
  const auto& q = m.params();
  const Mat3<S> Iw = mo.pose.Q * q.Jp * mo.pose.Q.transpose();
  S T = (q.mp * mo.pd.squaredNorm() + mo.omega.dot(Iw * mo.omega)) / S(2);
  for (int i = 0; i < 3; ++i) {
    const S s = piston_centre(m, mo.pose.legs[i].rho);
    const S w = mo.phid(i), sd = mo.lambdad(i);
    T += ((m.leg_axis_inertia() + q.m2 * s * s) * w * w + q.m2 * sd * sd) / S(2);
  }
  return T;
}

// Zero at the base plane.
template <class S>
S potential_energy(const RPS3Model<S>& m, const RPS3Pose<S>& pose) noexcept {
  using std::cos;
  const auto& q = m.params();
  S V = q.mp * pose.p.z();
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    V += (q.m1 * q.c1 + q.m2 * piston_centre(m, leg.rho)) * leg.dir.z();
  }
  return q.g0 * V;
}

}  // namespace rps3
}  // namespace pardyn
