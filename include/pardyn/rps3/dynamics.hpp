#pragma once
// 3-RPS inverse dynamics entry points, actuator power, and the traits that plug the
// 3-RPS into the generic joint-space kernels (core/joint_space.hpp), one traits type per
// actuation scheme.
#include "pardyn/core/joint_space.hpp"
#include "pardyn/rps3/lagrange.hpp"
#include "pardyn/rps3/virtual_work.hpp"

namespace pardyn {
namespace rps3 {

enum class Method { VirtualWork = 0, Lagrange = 1 };

template <class S>
struct DynamicsOptions {
  Method method = Method::VirtualWork;
  Tolerances<S> tol = {};
  // Joint-space kernels start forward kinematics from `seed` (task coordinates
  // (z, alpha1, alpha2), e.g. the previous control cycle's) when use_seed is set, from
  // the central configuration (h, 0, 0) otherwise.
  bool use_seed = false;
  Vec3<S> seed = Vec3<S>::Zero();
  ForwardOptions<S> fk = {};
};

template <class S>
Vec3<S> start_pose(const RPS3Model<S>& m, const DynamicsOptions<S>& opt) noexcept {
  return opt.use_seed ? opt.seed : Vec3<S>(m.params().h, S(0), S(0));
}

// Efforts of scheme `a` for a computed motion; the pose's scheme must be regular.
template <class S>
Status efforts(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Actuation a, const DynamicsOptions<S>& opt,
               Vec3<S>& tau) noexcept {
  if (opt.method == Method::Lagrange) return lagrange(m, mo, a, tau, opt.tol);
  virtual_work(m, mo, a, tau);
  return Status::Ok;
}

// Power of each actuator, p_i = tau_i qd_i (the paper's p_10^i or p_21^i).
template <class S>
Vec3<S> actuator_power(const RPS3Motion<S>& mo, Actuation a, const Vec3<S>& tau) noexcept {
  return tau.cwiseProduct(joint_rates(mo, a));
}

// Actuator efforts of scheme `a` for a task state (x, xd, xdd), x = (z, alpha1, alpha2);
// optionally each actuator's power.
template <class S>
Status inverse_dynamics(const RPS3Model<S>& m, Actuation a, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd,
                        Vec3<S>& tau, const DynamicsOptions<S>& opt = {}, Vec3<S>* power = nullptr) noexcept {
  RPS3Motion<S> mo;
  Status st = motion_from_platform(m, x, xd, xdd, mo, opt.tol);
  if (ok(st)) st = actuation_status(mo.pose, a);
  if (ok(st)) st = efforts(m, mo, a, opt, tau);
  if (ok(st) && !pardyn::detail::all_finite(tau)) st = Status::NonFiniteInput;  // finite rates can overflow
  Vec3<S> pw = Vec3<S>::Zero();
  if (ok(st) && power) {
    pw = actuator_power(mo, a, tau);
    // tau_i qd_i overflows for finite huge rates (rps3_fuzz): the whole result is refused.
    if (!pardyn::detail::all_finite(pw)) { st = Status::NonFiniteInput; pw.setZero(); }
  }
  if (!ok(st)) tau.setZero();
  if (power) *power = pw;
  return st;
}

// Traits for the generic joint-space kernels: joints = the actuated variables of scheme
// A (phi or lambda), configuration = forward kinematics from start_pose() + factors.
template <class S, Actuation A>
struct RPS3Traits {
  using Scalar = S;
  static constexpr int kDof = 3;
  static constexpr Actuation kActuation = A;
  using Model = RPS3Model<S>;
  using Options = DynamicsOptions<S>;
  using JointVector = Vec3<S>;
  using Configuration = RPS3Pose<S>;

  static Status configure(const Model& m, const JointVector& q, Configuration& pose, const Options& opt) noexcept {
    return forward_kinematics(m, A, q, start_pose(m, opt), pose, opt.fk, opt.tol);
  }

  static Status efforts(const Model& m, const Configuration& pose, const JointVector& qd, const JointVector& qdd,
                        const Options& opt, JointVector& tau) noexcept {
    RPS3Motion<S> mo;
    mo.pose = pose;
    const Mat3<S>& Jinv = jacobian_inverse(pose, A);
    const Vec3<S> xd = Jinv * qd;
    Status st = platform_motion(m, xd, Vec3<S>(Vec3<S>::Zero()), mo);
    if (ok(st)) st = platform_motion(m, xd, Vec3<S>(Jinv * (qdd - joint_accelerations(mo, A))), mo);
    if (ok(st)) st = rps3::efforts(m, mo, A, opt, tau);
    if (!ok(st)) tau.setZero();
    return st;
  }

  // Optional part of the contract (simulator energy monitor, generic tests).
  static Scalar kinetic_energy(const Model& m, const Configuration& pose, const JointVector& qd,
                               const Options&) noexcept {
    RPS3Motion<S> mo;
    mo.pose = pose;
    (void)platform_motion(m, Vec3<S>(jacobian_inverse(pose, A) * qd), Vec3<S>(Vec3<S>::Zero()), mo);
    return rps3::kinetic_energy(m, mo);
  }
  static Scalar potential_energy(const Model& m, const Configuration& pose, const Options&) noexcept {
    return rps3::potential_energy(m, pose);
  }
};

template <class S> using RevoluteTraits = RPS3Traits<S, Actuation::Revolute>;
template <class S> using PrismaticTraits = RPS3Traits<S, Actuation::Prismatic>;

// Joint-space wrappers with the scheme as a run-time argument.
template <class S>
Status inverse_dynamics_joint(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, const Vec3<S>& qd,
                              const Vec3<S>& qdd, Vec3<S>& tau, const DynamicsOptions<S>& opt = {}) noexcept {
  return a == Actuation::Revolute ? pardyn::inverse_dynamics_joint<RevoluteTraits<S>>(m, q, qd, qdd, tau, opt)
                                  : pardyn::inverse_dynamics_joint<PrismaticTraits<S>>(m, q, qd, qdd, tau, opt);
}
template <class S>
Status mass_matrix(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, Mat3<S>& M,
                   const DynamicsOptions<S>& opt = {}) noexcept {
  return a == Actuation::Revolute ? pardyn::mass_matrix<RevoluteTraits<S>>(m, q, M, opt)
                                  : pardyn::mass_matrix<PrismaticTraits<S>>(m, q, M, opt);
}
template <class S>
Status bias(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, const Vec3<S>& qd, Vec3<S>& h,
            const DynamicsOptions<S>& opt = {}) noexcept {
  return a == Actuation::Revolute ? pardyn::bias<RevoluteTraits<S>>(m, q, qd, h, opt)
                                  : pardyn::bias<PrismaticTraits<S>>(m, q, qd, h, opt);
}
template <class S>
Status gravity_efforts(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, Vec3<S>& tau_g,
                       const DynamicsOptions<S>& opt = {}) noexcept {
  return a == Actuation::Revolute ? pardyn::gravity_torques<RevoluteTraits<S>>(m, q, tau_g, opt)
                                  : pardyn::gravity_torques<PrismaticTraits<S>>(m, q, tau_g, opt);
}
template <class S>
Status forward_dynamics(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, const Vec3<S>& qd, const Vec3<S>& tau,
                        Vec3<S>& qdd, const DynamicsOptions<S>& opt = {}) noexcept {
  return a == Actuation::Revolute ? pardyn::forward_dynamics<RevoluteTraits<S>>(m, q, qd, tau, qdd, opt)
                                  : pardyn::forward_dynamics<PrismaticTraits<S>>(m, q, qd, tau, qdd, opt);
}

}  // namespace rps3
}  // namespace pardyn
