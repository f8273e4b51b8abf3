#pragma once
// Physics checks that hold for every robot family, written once against the traits
// contract of core/joint_space.hpp (plus its optional energy functions).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <pardyn/core/joint_space.hpp>

namespace pardyn_test {

template <class Traits>
using JV = typename Traits::JointVector;

// M symmetric positive definite, and tau = M qdd + h.
template <class Traits>
void check_mass_matrix_and_bias(const typename Traits::Model& m, const JV<Traits>& q, const JV<Traits>& qd,
                                const JV<Traits>& qdd, const typename Traits::Options& opt, double tol) {
  pardyn::JointMatrix<Traits> M;
  JV<Traits> h, tau;
  ASSERT_EQ(pardyn::mass_matrix<Traits>(m, q, M, opt), pardyn::Status::Ok);
  ASSERT_EQ(pardyn::bias<Traits>(m, q, qd, h, opt), pardyn::Status::Ok);
  ASSERT_EQ(pardyn::inverse_dynamics_joint<Traits>(m, q, qd, qdd, tau, opt), pardyn::Status::Ok);
  const double scale = 1.0 + tau.norm() + (M * qdd).norm() + h.norm();
  EXPECT_LT((tau - (M * qdd + h)).norm() / scale, tol);
  EXPECT_LT((M - M.transpose()).norm() / (1.0 + M.norm()), tol);
  // g: gravity_torques (the family's closed form, when it has one) = the efforts at rest.
  JV<Traits> g, g_rest;
  ASSERT_EQ(pardyn::gravity_torques<Traits>(m, q, g, opt), pardyn::Status::Ok);
  ASSERT_EQ(pardyn::bias<Traits>(m, q, JV<Traits>::Zero(), g_rest, opt), pardyn::Status::Ok);
  EXPECT_LT((g - g_rest).norm() / (1.0 + g_rest.norm()), tol);
  Eigen::SelfAdjointEigenSolver<pardyn::JointMatrix<Traits>> eig(M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// Total energy along q(t) = q + qd t + qdd t^2/2: dE/dt at t = 0 equals tau . qd.
template <class Traits>
void check_power_balance(const typename Traits::Model& m, const JV<Traits>& q, const JV<Traits>& qd,
                         const JV<Traits>& qdd, const typename Traits::Options& opt, double tol) {
  auto energy = [&](double t) {
    const JV<Traits> qt = q + qd * t + qdd * (t * t / 2), qdt = qd + qdd * t;
    typename Traits::Configuration cfg;
    EXPECT_EQ(Traits::configure(m, qt, cfg, opt), pardyn::Status::Ok);
    return Traits::kinetic_energy(m, cfg, qdt, opt) + Traits::potential_energy(m, cfg, opt);
  };
  const double h = 1e-4;
  // Fourth-order central difference.
  const double dEdt = (-energy(2 * h) + 8 * energy(h) - 8 * energy(-h) + energy(-2 * h)) / (12 * h);
  JV<Traits> tau;
  ASSERT_EQ(pardyn::inverse_dynamics_joint<Traits>(m, q, qd, qdd, tau, opt), pardyn::Status::Ok);
  const double power = tau.dot(qd);
  EXPECT_NEAR(power, dEdt, tol * (1.0 + tau.cwiseAbs().dot(qd.cwiseAbs())));
}

// Gravity torques balance the potential: tau_g = dU/dq.
template <class Traits>
void check_static_equilibrium(const typename Traits::Model& m, const JV<Traits>& q,
                              const typename Traits::Options& opt, double tol) {
  JV<Traits> tau_g;
  ASSERT_EQ(pardyn::gravity_torques<Traits>(m, q, tau_g, opt), pardyn::Status::Ok);
  const double h = 1e-5;
  for (int j = 0; j < Traits::kDof; ++j) {
    auto U = [&](double dq) {
      typename Traits::Configuration cfg;
      EXPECT_EQ(Traits::configure(m, JV<Traits>(q + dq * JV<Traits>::Unit(j)), cfg, opt), pardyn::Status::Ok);
      return Traits::potential_energy(m, cfg, opt);
    };
    const double dU = (-U(2 * h) + 8 * U(h) - 8 * U(-h) + U(-2 * h)) / (12 * h);
    EXPECT_NEAR(tau_g(j), dU, tol * (1.0 + tau_g.norm())) << "joint " << j;
  }
}

// Forward dynamics inverts inverse dynamics.
template <class Traits>
void check_forward_inverse(const typename Traits::Model& m, const JV<Traits>& q, const JV<Traits>& qd,
                           const JV<Traits>& qdd, const typename Traits::Options& opt, double tol) {
  JV<Traits> tau, qdd2;
  ASSERT_EQ(pardyn::inverse_dynamics_joint<Traits>(m, q, qd, qdd, tau, opt), pardyn::Status::Ok);
  ASSERT_EQ(pardyn::forward_dynamics<Traits>(m, q, qd, tau, qdd2, opt), pardyn::Status::Ok);
  EXPECT_LT((qdd2 - qdd).norm() / (1.0 + qdd.norm()), tol);
}

}  // namespace pardyn_test
