#pragma once
// The pardyn kernels this firmware calls, each behind one non-inlined function: one call
// of such a function is the unit whose flash, stack and instruction count docs/embedded.md
// reports. PARDYN_FW_SCALAR is float on the Cortex-M4F build and double on the Cortex-M7.
#include "pardyn/delta/params.hpp"  // the model type only: callers need not parse the kernels

#ifndef PARDYN_FW_SCALAR
#define PARDYN_FW_SCALAR float
#endif

namespace pardyn_fw {

using Scalar = PARDYN_FW_SCALAR;
using Vec3 = pardyn::Vec3<Scalar>;
using DeltaModel = pardyn::delta::DeltaModel<Scalar>;

// Delta inverse kinematics: platform position -> joint angles.
pardyn::Status delta_inverse_kinematics(const DeltaModel& m, const Vec3& p, Vec3& theta) noexcept;
// Delta forward kinematics: joint angles -> platform position.
pardyn::Status delta_forward_kinematics(const DeltaModel& m, const Vec3& theta, Vec3& p) noexcept;
// Complete-model (uniform forearm rod) Lagrange inverse dynamics from a platform state,
// inverse kinematics and the velocity / acceleration analysis included.
pardyn::Status delta_inverse_dynamics(const DeltaModel& m, const Vec3& p, const Vec3& pd, const Vec3& pdd,
                                      Vec3& tau) noexcept;
// The same torques from a joint state (forward kinematics inside).
pardyn::Status delta_inverse_dynamics_joint(const DeltaModel& m, const Vec3& theta, const Vec3& thetad,
                                            const Vec3& thetadd, Vec3& tau) noexcept;
// Joint accelerations from torques (mass matrix, bias, 3x3 Cholesky solve).
pardyn::Status delta_forward_dynamics(const DeltaModel& m, const Vec3& theta, const Vec3& thetad, const Vec3& tau,
                                      Vec3& thetadd) noexcept;

}  // namespace pardyn_fw
