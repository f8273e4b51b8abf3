#pragma once
// Kinetic and potential energy of the Delta (Brinker Eqs. 58-66, with the forearm model of
// forearm_model.hpp). Used by the simulator's energy monitor and by the power-balance tests;
// computed from body velocities, independently of the torque kernels.
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"

namespace pardyn {
namespace delta {

template <class S>
S kinetic_energy(const DeltaModel<S>& m, const DeltaPose<S>& pose, const In3<S>& thetad, const In3<S>& pd,
                 const ForearmModel<S>& f) noexcept {
  const auto& q = m.params();
  S T = q.mP * pd.squaredNorm() / S(2);
  for (int i = 0; i < 3; ++i) {
    const Vec3<S> vE = pose.legs[i].tangent * thetad(i);
    T += m.arm_inertia() * thetad(i) * thetad(i) / S(2);
    T += q.m2 * (f.cEE() * vE.squaredNorm() + S(2) * f.cEP() * vE.dot(pd) + f.cPP() * pd.squaredNorm()) / S(2);
  }
  return T;
}

// Potential energy relative to the base plane (z = 0).
template <class S>
S potential_energy(const DeltaModel<S>& m, const DeltaPose<S>& pose, const ForearmModel<S>& f) noexcept {
  const auto& q = m.params();
  const S g0 = q.g0;
  S U = q.mP * g0 * (pose.p.z() + q.rP.z());
  for (int i = 0; i < 3; ++i) {
    const S zE = pose.legs[i].arm.z();
    U += g0 * (q.m1 * q.c1 / q.L + q.mE) * zE;
    U += q.m2 * g0 * ((S(1) - f.s) * zE + f.s * pose.p.z());
  }
  return U;
}

}  // namespace delta
}  // namespace pardyn
