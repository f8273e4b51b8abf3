#pragma once
// The other robot families' kernels in the firmware, when their headers are present
// (the build defines PARDYN_FW_WITH_RPS3 / PARDYN_FW_WITH_CARPAL): 3-RPS with prismatic
// actuation, and the Carpal Wrist, each behind non-inlined functions like kernels.hpp's.
#include "kernels.hpp"

#if PARDYN_FW_WITH_RPS3
#include "pardyn/rps3/params.hpp"
#endif
#if PARDYN_FW_WITH_CARPAL
#include "pardyn/carpal/params.hpp"
#endif

namespace pardyn_fw {

#if PARDYN_FW_WITH_RPS3
using RPS3Model = pardyn::rps3::RPS3Model<Scalar>;
// Prismatic stroke of each leg from the task coordinates x = (z, alpha1, alpha2).
pardyn::Status rps3_inverse_kinematics(const RPS3Model& m, const Vec3& x, Vec3& q) noexcept;
// Prismatic actuator forces for a task state (default method: virtual work).
pardyn::Status rps3_inverse_dynamics(const RPS3Model& m, const Vec3& x, const Vec3& xd, const Vec3& xdd,
                                     Vec3& tau) noexcept;
#endif

#if PARDYN_FW_WITH_CARPAL
using CarpalModel = pardyn::carpal::CarpalModel<Scalar>;
// Actuator angles from the tool coordinates x = (alpha, beta, plunge).
pardyn::Status carpal_inverse_kinematics(const CarpalModel& m, const Vec3& x, Vec3& theta) noexcept;
// Actuator moments for a tool state (default method: virtual work).
pardyn::Status carpal_inverse_dynamics(const CarpalModel& m, const Vec3& x, const Vec3& xd, const Vec3& xdd,
                                       Vec3& tau) noexcept;
#endif

}  // namespace pardyn_fw
