#pragma once
// A plant of N decoupled pure inertias in the traits form of core/joint_space.hpp, for the
// closed-form checks of motors and controllers.
#include <Eigen/Core>

#include "pardyn/core/status.hpp"

namespace simtest {

template <int N>
struct InertiaTraits {
  using Scalar = double;
  static constexpr int kDof = N;
  struct Model {
    Eigen::Matrix<double, N, 1> inertia = Eigen::Matrix<double, N, 1>::Ones();
  };
  struct Options {};
  using JointVector = Eigen::Matrix<double, N, 1>;
  struct Configuration {};
  static pardyn::Status configure(const Model&, const JointVector&, Configuration&, const Options&) noexcept {
    return pardyn::Status::Ok;
  }
  static pardyn::Status efforts(const Model& m, const Configuration&, const JointVector&, const JointVector& qdd,
                                const Options&, JointVector& tau) noexcept {
    tau = m.inertia.cwiseProduct(qdd);
    return pardyn::Status::Ok;
  }
};

// exp(A) by scaling and squaring of a Taylor series (A small and well scaled here).
template <int K>
Eigen::Matrix<double, K, K> expm(const Eigen::Matrix<double, K, K>& A) {
  using M = Eigen::Matrix<double, K, K>;
  const double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  int s = 0;
  while (norm / double(1 << s) > 0.1) ++s;
  const M B = A / double(1 << s);
  M E = M::Identity(), term = M::Identity();
  for (int k = 1; k < 30; ++k) {
    term = (term * B / double(k)).eval();
    E += term;
  }
  for (int i = 0; i < s; ++i) E = (E * E).eval();
  return E;
}

}  // namespace simtest
