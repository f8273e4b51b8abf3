#pragma once
// Carpal Wrist inverse dynamics entry points and the traits that plug the wrist into the
// generic joint-space kernels (core/joint_space.hpp).
#include "pardyn/carpal/lagrange.hpp"
#include "pardyn/carpal/virtual_work.hpp"
#include "pardyn/core/joint_space.hpp"

namespace pardyn {
namespace carpal {

enum class Method : int {
  VirtualWork = 0,  // wrench projection on the closure Jacobian (fast; the default)
  Lagrange = 1,     // the source's Lagrange equations from the energies (exact dual-number derivatives)
};

template <class S>
struct DynamicsOptions {
  Method method = Method::VirtualWork;
  Tolerances<S> tol = {};
};

template <class S>
Status efforts(const CarpalModel<S>& m, const CarpalMotion<S>& mo, const DynamicsOptions<S>& opt, Vec3<S>& tau) noexcept {
  switch (opt.method) {
    case Method::VirtualWork: return virtual_work(m, mo, tau);
    case Method::Lagrange: lagrange(m, mo.pose.theta, mo.thetad, mo.thetadd, tau); return Status::Ok;
  }
  tau.setZero();
  return Status::InvalidParameters;
}

// Actuator moments for a tool-space state x = (alpha, beta, p_d) and its rates.
template <class S>
Status inverse_dynamics(const CarpalModel<S>& m, const In3<S>& x, const In3<S>& xd, const In3<S>& xdd,
                        Vec3<S>& tau, const DynamicsOptions<S>& opt = {}) noexcept {
  CarpalMotion<S> mo;
  Status st = motion_from_tool(m, x, xd, xdd, mo, opt.tol);
  if (ok(st)) st = efforts(m, mo, opt, tau);
  if (ok(st) && !pardyn::detail::all_finite(tau)) st = Status::NonFiniteInput;  // finite rates can overflow
  if (!ok(st)) tau.setZero();
  return st;
}

// Traits for the generic joint-space kernels: configuration = forward kinematics + factors.
template <class S>
struct CarpalTraits {
  using Scalar = S;
  static constexpr int kDof = 3;
  using Model = CarpalModel<S>;
  using Options = DynamicsOptions<S>;
  using JointVector = Vec3<S>;
  using Configuration = CarpalPose<S>;

  static Status configure(const Model& m, const JointVector& theta, Configuration& pose, const Options& opt) noexcept {
    Status st = forward_kinematics(m, theta, pose, opt.tol);
    if (ok(st)) st = factorize(m, pose, opt.tol);
    return st;
  }

  static Status efforts(const Model& m, const Configuration& pose, const JointVector& thetad,
                        const JointVector& thetadd, const Options& opt, JointVector& tau) noexcept {
    if (opt.method == Method::Lagrange) {
      lagrange(m, pose.theta, thetad, thetadd, tau);
      return Status::Ok;  // overflow is caught by the generic layer's finite check
    }
    CarpalMotion<S> mo;
    mo.pose = pose;
    mo.thetad = thetad;
    mo.thetadd = thetadd;
    normal_velocity(pose, thetad, mo.sd);
    normal_acceleration(pose, m.params().l, mo.sd, thetad, thetadd, mo.sdd);
    plate_motion(mo);
    return virtual_work(m, mo, tau);
  }

  // Optional part of the contract (energy monitors, generic tests).
  static S kinetic_energy(const Model& m, const Configuration& pose, const JointVector& thetad, const Options&) noexcept {
    return energy<S>(m, pose.theta, thetad).kinetic;
  }
  static S potential_energy(const Model& m, const Configuration& pose, const Options&) noexcept {
    return energy<S>(m, pose.theta, JointVector::Zero().eval()).potential;
  }
};

// Convenience wrappers with the wrist's types spelled out.
template <class S>
Status inverse_dynamics_joint(const CarpalModel<S>& m, const In3<S>& theta, const In3<S>& thetad,
                              const In3<S>& thetadd, Vec3<S>& tau, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::inverse_dynamics_joint<CarpalTraits<S>>(m, theta, thetad, thetadd, tau, opt);
}
template <class S>
Status mass_matrix(const CarpalModel<S>& m, const In3<S>& theta, Mat3<S>& M, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::mass_matrix<CarpalTraits<S>>(m, theta, M, opt);
}
template <class S>
Status bias(const CarpalModel<S>& m, const In3<S>& theta, const In3<S>& thetad, Vec3<S>& h,
            const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::bias<CarpalTraits<S>>(m, theta, thetad, h, opt);
}
template <class S>
Status gravity_torques(const CarpalModel<S>& m, const In3<S>& theta, Vec3<S>& tau_g,
                       const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::gravity_torques<CarpalTraits<S>>(m, theta, tau_g, opt);
}
template <class S>
Status forward_dynamics(const CarpalModel<S>& m, const In3<S>& theta, const In3<S>& thetad, const In3<S>& tau,
                        Vec3<S>& thetadd, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::forward_dynamics<CarpalTraits<S>>(m, theta, thetad, tau, thetadd, opt);
}

}  // namespace carpal
}  // namespace pardyn
