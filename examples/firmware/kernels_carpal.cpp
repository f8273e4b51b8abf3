// Out-of-line instances of the Carpal Wrist kernels for the firmware (kernels_families.hpp).
#include "kernels_families.hpp"

#if PARDYN_FW_WITH_CARPAL
#include "pardyn/carpal/dynamics.hpp"
#endif

#if PARDYN_FW_WITH_CARPAL
namespace pardyn_fw {

__attribute__((noinline)) pardyn::Status carpal_inverse_kinematics(const CarpalModel& m, const Vec3& x,
                                                                   Vec3& theta) noexcept {
  return pardyn::carpal::inverse_kinematics(m, x, theta);
}

__attribute__((noinline)) pardyn::Status carpal_inverse_dynamics(const CarpalModel& m, const Vec3& x, const Vec3& xd,
                                                                 const Vec3& xdd, Vec3& tau) noexcept {
  return pardyn::carpal::inverse_dynamics(m, x, xd, xdd, tau);
}

}  // namespace pardyn_fw
#endif
