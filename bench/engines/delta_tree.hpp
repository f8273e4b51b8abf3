#pragma once
// The Delta's spanning tree shared by the Pinocchio model and the exported MJCF
// (python/pardyn/engines/tree.py; docs/engines.md, "The spanning tree"):
// q = (x, y, z, theta_0, alpha_0, beta_0, theta_1, ...), 12 coordinates.
#include <cmath>

#include <Eigen/Core>

#include "pardyn/delta/params.hpp"

namespace engines {

constexpr int kTreeDof = 12;
using TreeVector = Eigen::Matrix<double, kTreeDof, 1>;
inline int leg_index(int i) { return 3 + 3 * i; }

// Rotation whose columns are (e_i, u_i, z): leg i's frame at theta_i = 0.
inline Eigen::Matrix3d leg_rotation(const pardyn::delta::DeltaModel<double>& m, int i) {
  Eigen::Matrix3d R;
  R.col(0) = m.e(i);
  R.col(1) = m.u(i);
  R.col(2) = Eigen::Vector3d::UnitZ();
  return R;
}

// Tree coordinates of the assembled robot at platform position p (elbow-out branch):
// theta_i in closed form (docs/conventions.md), then the universal joint from the forearm
// direction d = (R_i Ry(theta_i))^T (P_i - E_i) / l = Ry(alpha) Rz(beta) x. False if unreachable.
inline bool tree_configuration(const pardyn::delta::DeltaModel<double>& m, const Eigen::Vector3d& p, TreeVector& q) {
  const auto& d = m.params();
  q.head<3>() = p;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& e = m.e(i);
    const Eigen::Vector3d w = p - (d.R - d.r) * e;
    const double a = w.dot(e), b = w.dot(m.u(i)), c = w.z();
    const double K = (a * a + b * b + c * c + d.L * d.L - d.l * d.l) / (2 * d.L);
    const double rho = std::hypot(a, c);
    if (!(rho > std::abs(K))) return false;
    const double th = -std::atan2(c, a) - std::acos(K / rho);
    const double ct = std::cos(th), st = std::sin(th);
    const Eigen::Vector3d E = d.R * e + d.L * (ct * e - st * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d n_leg = leg_rotation(m, i).transpose() * (p + d.r * e - E) / d.l;
    // Ry(theta)^T n_leg
    const Eigen::Vector3d dir(ct * n_leg.x() - st * n_leg.z(), n_leg.y(), st * n_leg.x() + ct * n_leg.z());
    const int k = leg_index(i);
    q(k) = th;
    q(k + 1) = std::atan2(-dir.z(), dir.x());
    q(k + 2) = std::asin(std::max(-1.0, std::min(1.0, dir.y())));
  }
  return true;
}

}  // namespace engines
