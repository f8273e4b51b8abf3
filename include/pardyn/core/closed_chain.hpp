#pragma once
// Closed kinematic chains on redundant coordinates q = (u, a): Nu passive coordinates u
// and Na actuated coordinates a, held by Nc = Nu independent constraints Phi(q) = 0
// (non-redundant mechanism, mobility Na). With the constraint Jacobian split as
// [Phi_u Phi_a] and the velocity-product term gamma = (d/dt Phi_q) qd:
//   velocities:     Phi_u ud  = -Phi_a ad
//   accelerations:  Phi_u udd = -Phi_a add - gamma
//   Lagrange (first kind), E(q, qd, qdd) = d/dt dL/dqd - dL/dq (generalized inertia and gravity):
//                   E_u = Phi_u^T lambda,   tau = E_a - Phi_a^T lambda
//   virtual work:   tau = E_a + (du/da)^T E_u with du/da = -Phi_u^-1 Phi_a (the same
//                   numbers, reached through the passive-coordinate Jacobian).
#include <Eigen/Core>

#include "pardyn/core/linear_solve.hpp"

namespace pardyn {

template <class S, int Nu, int Na>
struct ClosedChainJacobian {
  Eigen::Matrix<S, Nu, Nu> Phi_u;
  Eigen::Matrix<S, Nu, Na> Phi_a;
};

// du/da = -Phi_u^-1 Phi_a.
template <class S, int Nu, int Na>
Status passive_velocity_map(const ClosedChainJacobian<S, Nu, Na>& J, const S& min_pivot_ratio,
                            Eigen::Matrix<S, Nu, Na>& du_da) noexcept {
  const Eigen::Matrix<S, Nu, Na> rhs = -J.Phi_a;
  return detail::lu_solve<S, Nu, Na>(J.Phi_u, rhs, min_pivot_ratio, du_da);
}

// udd from add and the velocity-product term gamma.
template <class S, int Nu, int Na>
Status passive_acceleration(const ClosedChainJacobian<S, Nu, Na>& J, const Eigen::Matrix<S, Na, 1>& add,
                            const Eigen::Matrix<S, Nu, 1>& gamma, const S& min_pivot_ratio,
                            Eigen::Matrix<S, Nu, 1>& udd) noexcept {
  const Eigen::Matrix<S, Nu, 1> rhs = -(J.Phi_a * add + gamma);
  return detail::lu_solve<S, Nu, 1>(J.Phi_u, rhs, min_pivot_ratio, udd);
}

// Actuator efforts and multipliers from the generalized forces E = (E_u, E_a).
template <class S, int Nu, int Na>
Status lagrange_efforts(const ClosedChainJacobian<S, Nu, Na>& J, const Eigen::Matrix<S, Nu, 1>& E_u,
                        const Eigen::Matrix<S, Na, 1>& E_a, const S& min_pivot_ratio, Eigen::Matrix<S, Na, 1>& tau,
                        Eigen::Matrix<S, Nu, 1>& lambda) noexcept {
  const Eigen::Matrix<S, Nu, Nu> Phi_uT = J.Phi_u.transpose();
  const Status st = detail::lu_solve<S, Nu, 1>(Phi_uT, E_u, min_pivot_ratio, lambda);
  if (!ok(st)) { tau.setZero(); return st; }
  tau = E_a - J.Phi_a.transpose() * lambda;
  if (!detail::all_finite(tau)) { tau.setZero(); lambda.setZero(); return Status::NonFiniteInput; }
  return Status::Ok;
}

// The same efforts by virtual work: tau = E_a + (du/da)^T E_u.
template <class S, int Nu, int Na>
Status virtual_work_efforts(const Eigen::Matrix<S, Nu, Na>& du_da, const Eigen::Matrix<S, Nu, 1>& E_u,
                            const Eigen::Matrix<S, Na, 1>& E_a, Eigen::Matrix<S, Na, 1>& tau) noexcept {
  tau = E_a + du_da.transpose() * E_u;
  if (!detail::all_finite(tau)) { tau.setZero(); return Status::NonFiniteInput; }
  return Status::Ok;
}

}  // namespace pardyn
