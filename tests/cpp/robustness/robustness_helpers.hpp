#pragma once
// Shared checks of the robustness tests (docs/robustness.md): every failure leaves its
// outputs zeroed, every success leaves them finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "pardyn/delta.hpp"

namespace pardyn_test {

template <class Derived>
bool all_zero(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v.derived().data()[i] == 0)) return false;
  return true;
}

template <class Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(static_cast<double>(v.derived().data()[i]))) return false;
  return true;
}

// Bitwise equality (distinguishes -0 from +0 and compares NaN payloads).
template <class Derived>
bool bit_equal(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  return std::memcmp(a.derived().data(), b.derived().data(), sizeof(typename Derived::Scalar) * a.size()) == 0;
}

template <class S>
bool pose_is_zero(const pardyn::delta::DeltaPose<S>& pose) {
  bool z = all_zero(pose.p) && all_zero(pose.theta) && all_zero(pose.rods_inv);
  for (const auto& leg : pose.legs) z = z && all_zero(leg.rod) && all_zero(leg.arm) && leg.lever == 0;
  return z;
}

// The fields inverse / forward kinematics fill (rods_inv and the measures are factorize's).
template <class S>
bool pose_is_finite(const pardyn::delta::DeltaPose<S>& pose) {
  bool f = all_finite(pose.p) && all_finite(pose.theta);
  for (const auto& leg : pose.legs) f = f && all_finite(leg.rod) && all_finite(leg.arm) && all_finite(leg.tangent);
  return f;
}

// Largest closure residual | |P_i - E_i| - l | of a Delta pose, recomputed from p and theta.
template <class S>
double delta_closure_residual(const pardyn::delta::DeltaModel<S>& m, const pardyn::delta::DeltaPose<S>& pose) {
  const auto& q = m.params();
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    const double th = static_cast<double>(pose.theta(i));
    const double ex = static_cast<double>(m.e(i).x()), ey = static_cast<double>(m.e(i).y());
    const double R = static_cast<double>(q.R), r = static_cast<double>(q.r), L = static_cast<double>(q.L);
    const double px = static_cast<double>(pose.p.x()), py = static_cast<double>(pose.p.y()),
                 pz = static_cast<double>(pose.p.z());
    const double dx = px + (r - R) * ex - L * std::cos(th) * ex;
    const double dy = py + (r - R) * ey - L * std::cos(th) * ey;
    const double dz = pz + L * std::sin(th);
    const double res = std::abs(std::sqrt(dx * dx + dy * dy + dz * dz) - static_cast<double>(q.l));
    if (res > worst) worst = res;
  }
  return worst;
}

template <class S> S nan() { return std::numeric_limits<S>::quiet_NaN(); }
template <class S> S inf() { return std::numeric_limits<S>::infinity(); }

// The non-finite values every input component is tried with.
template <class S> const S* non_finite_values() {
  static const S v[3] = {nan<S>(), inf<S>(), -inf<S>()};
  return v;
}

}  // namespace pardyn_test
