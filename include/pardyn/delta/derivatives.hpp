#pragma once
// Exact derivatives of the Delta's dynamics (core/derivatives.hpp; docs/derivatives.md): the
// Delta in dual scalars, the joint-space derivative kernels with the Delta's types spelled out,
// and the derivatives of the inverse dynamics from a platform state.
#include "pardyn/core/derivatives.hpp"
#include "pardyn/delta/dynamics.hpp"

namespace pardyn {

template <class S, class T>
struct ScalarRebind<delta::DeltaTraits<S>, T> {
  using type = delta::DeltaTraits<T>;
  static Status model(const delta::DeltaModel<S>& m, delta::DeltaModel<T>& out) noexcept { return m.cast(out); }
  static void options(const delta::DynamicsOptions<S>& o, delta::DynamicsOptions<T>& out) noexcept {
    out.forearm = delta::ForearmModel<T>{T(o.forearm.s), T(o.forearm.k)};
    out.method = o.method;
    out.tol = delta::Tolerances<T>{T(o.tol.min_serial), T(o.tol.min_parallel)};
  }
  // The dual pose at theta from the plain pose at its value (core/derivatives.hpp), in place of
  // the forward kinematics and factorize in T (about 70 % of a dual pass: the Delta's configure
  // is 1,024 of the 1,480 instructions of its inverse dynamics). First-order exact: the
  // closure n_i . (dp - t_i dtheta_i) = 0 gives dp = J dtheta with J = N^-T diag(d); leg i's
  // vectors of fill_leg (kinematics.hpp) move with dtheta_i as d(cos, sin) = (-sin, cos),
  // d arm = t, d t = -arm, d n = dp - t, d d = dn . t + n . dt; d(N^-1) = -N^-1 dN N^-1. Every
  // value is the plain pose's; the derivatives are formed in S, one infinitesimal at a time
  // (session 12: refilling the legs and the product in T took a third of a Delta
  // forward_dynamics_derivatives call). The measures keep their plain values (the plain
  // configure tested them with the same tolerances).
  template <int N>
  static Status lift(const delta::DeltaModel<DualVec<S, N>>&, const delta::DeltaPose<S>& plain,
                     const Vec3<DualVec<S, N>>& theta, delta::DeltaPose<DualVec<S, N>>& pose) noexcept {
    using D = DualVec<S, N>;
    using Rates = Eigen::Matrix<S, 3, N>;  // column k: the derivative along eps_k
    Rates dtheta;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < N; ++k) dtheta(i, k) = theta(i).d[k];
    Mat3<S> J;
    delta::jacobian(plain, J);
    const Rates dp = J * dtheta;
    const auto set = [](D& x, const S& value, const auto& derivative) noexcept {
      x.v = value;
      for (int k = 0; k < N; ++k) x.d[k] = derivative(k);
    };
    const auto set3 = [&set](Vec3<D>& x, const Vec3<S>& value, const Rates& derivative) noexcept {
      for (int r = 0; r < 3; ++r) set(x(r), value(r), derivative.row(r));
    };
    set3(pose.p, plain.p, dp);
    Rates drod[3];
    for (int i = 0; i < 3; ++i) {
      const delta::LegPose<S>& leg = plain.legs[i];
      delta::LegPose<D>& out = pose.legs[i];
      const Eigen::Matrix<S, 1, N> dth = dtheta.row(i);
      const Rates darm = leg.tangent * dth, dtangent = -leg.arm * dth;
      drod[i] = dp - darm;
      set(out.cos_theta, leg.cos_theta, Eigen::Matrix<S, 1, N>(-leg.sin_theta * dth));
      set(out.sin_theta, leg.sin_theta, Eigen::Matrix<S, 1, N>(leg.cos_theta * dth));
      set3(out.arm, leg.arm, darm);
      set3(out.tangent, leg.tangent, dtangent);
      set3(out.rod, leg.rod, drod[i]);
      set(out.lever, leg.lever,
          Eigen::Matrix<S, 1, N>(leg.tangent.transpose() * drod[i] + leg.rod.transpose() * dtangent));
    }
    const Mat3<S>& X = plain.rods_inv;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pose.rods_inv(r, c).v = X(r, c);
    for (int k = 0; k < N; ++k) {
      if (dtheta.col(k).isZero(S(0))) {  // eps_k not in theta (the rates' infinitesimals): dN = 0
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) pose.rods_inv(r, c).d[k] = S(0);
        continue;
      }
      Mat3<S> dN;
      for (int i = 0; i < 3; ++i) dN.col(i) = drod[i].col(k);
      const Mat3<S> dX = -(X * dN * X);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) pose.rods_inv(r, c).d[k] = dX(r, c);
    }
    pose.theta = theta;
    pose.serial_measure = D(plain.serial_measure);
    pose.parallel_measure = D(plain.parallel_measure);
    return Status::Ok;
  }
};

namespace delta {

// d tau / d(p, pd, pdd) of inverse_dynamics(p, pd, pdd): one DualVec<S, 9> pass.
template <class S>
Status inverse_dynamics_derivatives(const DeltaModel<S>& m, const In3<S>& p, const In3<S>& pd, const In3<S>& pdd,
                                    Mat3<S>& dtau_dp, Mat3<S>& dtau_dpd, Mat3<S>& dtau_dpdd,
                                    const DynamicsOptions<S>& opt = {}) noexcept {
  using D = DualVec<S, 9>;
  using R = ScalarRebind<DeltaTraits<S>, D>;
  DeltaModel<D> md;
  DynamicsOptions<D> od;
  Status st = R::model(m, md);
  R::options(opt, od);
  Vec3<D> tau;
  if (ok(st))
    st = inverse_dynamics(md, pardyn::detail::lift<D>(p, 0), pardyn::detail::lift<D>(pd, 3),
                          pardyn::detail::lift<D>(pdd, 6), tau, od);
  if (ok(st)) {
    pardyn::detail::extract(tau, 0, dtau_dp);
    pardyn::detail::extract(tau, 3, dtau_dpd);
    pardyn::detail::extract(tau, 6, dtau_dpdd);
    if (!pardyn::detail::finite_all(dtau_dp, dtau_dpd, dtau_dpdd)) st = Status::NonFiniteInput;
  }
  if (!ok(st)) pardyn::detail::zero_all(dtau_dp, dtau_dpd, dtau_dpdd);
  return st;
}

template <class S>
Status inverse_dynamics_joint_derivatives(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad,
                                          const In3<S>& thetadd, Mat3<S>& dtau_dtheta, Mat3<S>& dtau_dthetad,
                                          Mat3<S>& dtau_dthetadd, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::inverse_dynamics_joint_derivatives<DeltaTraits<S>>(m, theta, thetad, thetadd, dtau_dtheta,
                                                                    dtau_dthetad, dtau_dthetadd, opt);
}
template <class S>
Status forward_dynamics_derivatives(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad,
                                    const In3<S>& tau, Mat3<S>& dqdd_dtheta, Mat3<S>& dqdd_dthetad,
                                    Mat3<S>& dqdd_dtau, const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::forward_dynamics_derivatives<DeltaTraits<S>>(m, theta, thetad, tau, dqdd_dtheta, dqdd_dthetad,
                                                              dqdd_dtau, opt);
}
template <class S>
Status coriolis_matrix(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad, Mat3<S>& C,
                       const DynamicsOptions<S>& opt = {}) noexcept {
  return pardyn::coriolis_matrix<DeltaTraits<S>>(m, theta, thetad, C, opt);
}

}  // namespace delta
}  // namespace pardyn
