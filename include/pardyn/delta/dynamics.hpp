#pragma once
// Delta inverse dynamics entry points and the traits that plug the Delta into the generic
// joint-space kernels (core/joint_space.hpp).
#include "pardyn/core/joint_space.hpp"
#include "pardyn/delta/energy.hpp"
#include "pardyn/delta/joint_space.hpp"
#include "pardyn/delta/lagrange.hpp"
#include "pardyn/delta/lagrange_jacobians.hpp"
#include "pardyn/delta/newton_euler.hpp"
#include "pardyn/delta/virtual_work.hpp"

namespace pardyn {
namespace delta {

template <class S>
struct DynamicsOptions {
  ForearmModel<S> forearm = ForearmModel<S>::complete();
  Method method = Method::Lagrange;
  Tolerances<S> tol = {};
};

template <class S>
void efforts(const DeltaModel<S>& m, const DeltaMotion<S>& mo, const DynamicsOptions<S>& opt, Vec3<S>& tau) noexcept {
  switch (opt.method) {
    case Method::Lagrange: lagrange(m, mo, opt.forearm, tau); return;
    case Method::VirtualWork: virtual_work(m, mo, opt.forearm, tau); return;
    case Method::NewtonEuler: newton_euler(m, mo, opt.forearm, tau); return;
  }
  tau.setZero();
}

// Actuator torques for a platform state (p, pd, pdd).
template <class S>
Status inverse_dynamics(const DeltaModel<S>& m, const In3<S>& p, const In3<S>& pd, const In3<S>& pdd,
                        Vec3<S>& tau, const DynamicsOptions<S>& opt = {}) noexcept {
  if (!opt.forearm.valid()) { tau.setZero(); return Status::InvalidParameters; }
  if (opt.method == Method::Lagrange) return lagrange_from_platform(m, p, pd, pdd, opt.forearm, opt.tol, tau);
  DeltaMotion<S> mo;
  // The torques need the legs' sines and cosines, not the angles.
  const Status st = detail::platform_motion(m, p, pd, pdd, mo, opt.tol, false);
  if (!ok(st)) { tau.setZero(); return st; }
  efforts(m, mo, opt, tau);
  return pardyn::detail::finite_or_zero(tau);
}

// Traits for the generic joint-space kernels: configuration = forward kinematics + factors.
template <class S>
struct DeltaTraits {
  using Scalar = S;
  static constexpr int kDof = 3;
  using Model = DeltaModel<S>;
  using Options = DynamicsOptions<S>;
  using JointVector = Vec3<S>;
  using Configuration = DeltaPose<S>;

  static Status configure(const Model& m, const JointVector& theta, Configuration& pose, const Options& opt) noexcept {
    if (!opt.forearm.valid()) return Status::InvalidParameters;
    Status st = forward_kinematics(m, theta, pose);
    if (ok(st)) st = factorize(m, pose, opt.tol);
    return st;
  }

  static Status efforts(const Model& m, const Configuration& pose, const JointVector& thetad,
                        const JointVector& thetadd, const Options& opt, JointVector& tau) noexcept {
    // Lagrange needs no DeltaMotion. pd and pdd are computed in each branch on purpose:
    // computed once above the branch, GCC 12 spends ~230 more instructions per forward_dynamics.
    if (opt.method == Method::Lagrange) {
      Vec3<S> pd, pdd;
      platform_velocity(pose, thetad, pd);
      platform_acceleration(pose, pd, thetad, thetadd, pdd);
      lagrange(m, pose, thetad, thetadd, pdd, opt.forearm, tau);
      return Status::Ok;
    }
    DeltaMotion<S> mo;
    mo.pose = pose;
    mo.thetad = thetad;
    mo.thetadd = thetadd;
    platform_velocity(pose, thetad, mo.pd);
    platform_acceleration(pose, mo.pd, thetad, thetadd, mo.pdd);
    body_motion(m, mo);
    delta::efforts(m, mo, opt, tau);
    return Status::Ok;  // overflow is caught by the generic layer's finite check
  }

  // Optional part of the contract: M(theta) in closed form (delta/joint_space.hpp), used by the
  // generic kernels instead of kDof + 1 inverse-dynamics calls. Every method shares it.
  static Status mass_matrix(const Model& m, const Configuration& pose, const Options& opt, Mat3<S>& M) noexcept {
    closed_form_mass_matrix(m, pose, opt.forearm, M);
    return Status::Ok;
  }

  // Optional part of the contract: the torques at rest in closed form (lagrange_gravity, for
  // every method), used by gravity_torques and the planner's c(s) (docs/timing.md).
  static Status gravity(const Model& m, const Configuration& pose, const Options& opt, JointVector& g) noexcept {
    lagrange_gravity(m, pose, opt.forearm, g);
    return Status::Ok;  // overflow is caught by the generic layer's finite check
  }

  // Optional part of the contract: d tau / d theta and d tau / d thetad at a configured pose in
  // closed form (lagrange_jacobians, for every method), used by the derivative kernels
  // (core/derivatives.hpp) instead of a DualVec<S, 6> pass through configure and efforts.
  static Status efforts_jacobians(const Model& m, const Configuration& pose, const JointVector& thetad,
                                  const JointVector& thetadd, const Options& opt, Mat3<S>& dtau_dtheta,
                                  Mat3<S>& dtau_dthetad) noexcept {
    lagrange_jacobians(m, pose, thetad, thetadd, opt.forearm, dtau_dtheta, dtau_dthetad);
    return Status::Ok;  // overflow is caught by the generic layer's finite check
  }

  // Optional part of the contract: the path terms a = M q', b = M q'' + C(q, q') q' in one
  // pass (lagrange_path_terms, for every method), used by the planner's joint paths.
  static Status path_terms(const Model& m, const Configuration& pose, const JointVector& dq, const JointVector& ddq,
                           const Options& opt, JointVector& a, JointVector& b) noexcept {
    lagrange_path_terms(m, pose, dq, ddq, opt.forearm, a, b);
    return Status::Ok;  // overflow is caught by the generic layer's finite check
  }

  // Optional part of the contract, used by the simulator and the generic tests.
  static S kinetic_energy(const Model& m, const Configuration& pose, const JointVector& thetad,
                          const Options& opt) noexcept {
    Vec3<S> pd;
    platform_velocity(pose, thetad, pd);
    return delta::kinetic_energy(m, pose, thetad, pd, opt.forearm);
  }
  static S potential_energy(const Model& m, const Configuration& pose, const Options& opt) noexcept {
    return delta::potential_energy(m, pose, opt.forearm);
  }
};

// Convenience wrappers with the Delta's types spelled out.
template <class S>
Status inverse_dynamics_joint(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad,
                              const In3<S>& thetadd, Vec3<S>& tau, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::inverse_dynamics_joint<DeltaTraits<S>>(m, theta, thetad, thetadd, tau, opt);
}
template <class S>
Status mass_matrix(const DeltaModel<S>& m, const In3<S>& theta, Mat3<S>& M, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::mass_matrix<DeltaTraits<S>>(m, theta, M, opt);
}
template <class S>
Status bias(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad, Vec3<S>& h,
            const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::bias<DeltaTraits<S>>(m, theta, thetad, h, opt);
}
template <class S>
Status gravity_torques(const DeltaModel<S>& m, const In3<S>& theta, Vec3<S>& tau_g,
                       const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::gravity_torques<DeltaTraits<S>>(m, theta, tau_g, opt);
}
template <class S>
Status forward_dynamics(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad, const In3<S>& tau,
                        Vec3<S>& thetadd, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::forward_dynamics<DeltaTraits<S>>(m, theta, thetad, tau, thetadd, opt);
}

}  // namespace delta
}  // namespace pardyn
