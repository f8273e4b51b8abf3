// pardyn's two kernels behind engines::EngineCases (delta_cases.hpp), in a translation unit of
// their own so that they are compiled as in a user's program.
#include "delta_cases.hpp"
#include "pardyn/delta.hpp"

namespace engines {

Eigen::Vector3d EngineCases::pardyn_inverse_dynamics(const DeltaSample& s) {
  Eigen::Vector3d tau;
  (void)pardyn::delta::inverse_dynamics(model_, s.p, s.pd, s.pdd, tau);
  return tau;
}

Eigen::Vector3d EngineCases::pardyn_forward_dynamics(const DeltaSample& s) {
  Eigen::Vector3d thetadd;
  (void)pardyn::delta::forward_dynamics(model_, s.theta, s.thetad, s.tau, thetadd);
  return thetadd;
}

}  // namespace engines
