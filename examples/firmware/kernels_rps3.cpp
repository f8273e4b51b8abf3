// Out-of-line instances of the 3-RPS kernels for the firmware (kernels_families.hpp).
#include "kernels_families.hpp"

#if PARDYN_FW_WITH_RPS3
#include "pardyn/rps3/dynamics.hpp"
#endif

#if PARDYN_FW_WITH_RPS3
namespace pardyn_fw {

__attribute__((noinline)) pardyn::Status rps3_inverse_kinematics(const RPS3Model& m, const Vec3& x, Vec3& q) noexcept {
  pardyn::rps3::RPS3Pose<Scalar> pose;
  const pardyn::Status st = pardyn::rps3::inverse_kinematics(m, x, pose);
  q = pardyn::rps3::joints(pose, pardyn::rps3::Actuation::Prismatic);
  return st;
}

__attribute__((noinline)) pardyn::Status rps3_inverse_dynamics(const RPS3Model& m, const Vec3& x, const Vec3& xd,
                                                               const Vec3& xdd, Vec3& tau) noexcept {
  return pardyn::rps3::inverse_dynamics(m, pardyn::rps3::Actuation::Prismatic, x, xd, xdd, tau);
}

}  // namespace pardyn_fw
#endif
