// pardyn's Carpal kernel behind engines::CarpalCases (carpal_cases.hpp), in a translation unit
// of its own so that it is compiled as in a user's program.
#include "carpal_cases.hpp"
#include "pardyn/carpal/dynamics.hpp"

namespace engines {

Eigen::Vector3d CarpalCases::pardyn_forward_dynamics(const CarpalSample& s) {
  Eigen::Vector3d thetadd;
  (void)pardyn::carpal::forward_dynamics(model_, s.theta, s.thetad, s.tau, thetadd);
  return thetadd;
}

}  // namespace engines
