#pragma once
// The Delta in Pinocchio (C++): the spanning tree of python/pardyn/engines/pinocchio_delta.py
// and the closed-loop inverse dynamics route a Pinocchio user would write (docs/engines.md):
// tree state from the platform state (closed-form positions, closure Jacobians for the rates,
// second-order forward kinematics at zero acceleration for Jdot v), RNEA on the tree, then the
// 12 x 12 solve of tau_tree = S^T tau + J_c^T lambda.
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <Eigen/LU>
#include <string>

#include "delta_tree.hpp"

namespace engines {

inline pinocchio::Model build_pinocchio_delta(const pardyn::delta::DeltaModel<double>& m) {
  namespace pin = pinocchio;
  const auto& d = m.params();
  pin::Model model;
  model.gravity = pin::Motion(Eigen::Vector3d(0, 0, -d.g0), Eigen::Vector3d::Zero());
  const pin::SE3 I = pin::SE3::Identity();
  const auto jx = model.addJoint(0, pin::JointModelPX(), I, "platform_x");
  const auto jy = model.addJoint(jx, pin::JointModelPY(), I, "platform_y");
  const auto jz = model.addJoint(jy, pin::JointModelPZ(), I, "platform_z");
  model.appendBodyToJoint(jz, pin::Inertia(d.mP, d.rP, Eigen::Matrix3d::Zero()), I);
  for (int i = 0; i < 3; ++i)
    model.addFrame(pin::Frame("platform_" + std::to_string(i), jz, pin::SE3(Eigen::Matrix3d::Identity(), d.r * m.e(i)),
                              pin::OP_FRAME));
  const double It = d.m2 * d.l * d.l / 12;
  for (int i = 0; i < 3; ++i) {
    const std::string s = std::to_string(i);
    const auto ja = model.addJoint(0, pin::JointModelRY(), pin::SE3(leg_rotation(m, i), d.R * m.e(i)), "theta_" + s);
    model.appendBodyToJoint(ja, pin::Inertia(d.m1, Eigen::Vector3d(d.c1, 0, 0), Eigen::Vector3d(0, d.I1, d.I1).asDiagonal()), I);
    if (d.mE > 0) model.appendBodyToJoint(ja, pin::Inertia(d.mE, Eigen::Vector3d(d.L, 0, 0), Eigen::Matrix3d::Zero()), I);
    model.armature[model.idx_vs[ja]] = d.Im;
    const auto j1 = model.addJoint(ja, pin::JointModelRY(), pin::SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(d.L, 0, 0)),
                                   "alpha_" + s);
    const auto j2 = model.addJoint(j1, pin::JointModelRZ(), I, "beta_" + s);
    model.appendBodyToJoint(j2, pin::Inertia(d.m2, Eigen::Vector3d(d.l / 2, 0, 0), Eigen::Vector3d(0, It, It).asDiagonal()), I);
    model.addFrame(pin::Frame("tip_" + s, j2, pin::SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(d.l, 0, 0)), pin::OP_FRAME));
  }
  return model;
}

// Workspace and results of the route, allocated once.
class PinocchioDeltaRoute {
 public:
  explicit PinocchioDeltaRoute(const pardyn::delta::DeltaModel<double>& m)
      : delta_(m), model_(build_pinocchio_delta(m)), data_(model_), J6_(6, kTreeDof), Jc_(9, kTreeDof),
        q_(kTreeDof), v_(kTreeDof), a_(kTreeDof), zero_(kTreeDof) {
    for (int i = 0; i < 3; ++i) {
      tip_[i] = model_.getFrameId("tip_" + std::to_string(i));
      plat_[i] = model_.getFrameId("platform_" + std::to_string(i));
    }
    J6_.setZero();
    zero_.setZero();
  }

  const pinocchio::Model& model() const { return model_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  const TreeVector& tau_and_lambda() const { return x_; }

  // Actuator torques for the platform state (p, pd, pdd); false if p is out of reach.
  bool inverse_dynamics(const Eigen::Vector3d& p, const Eigen::Vector3d& pd, const Eigen::Vector3d& pdd,
                        Eigen::Vector3d& tau) {
    namespace pin = pinocchio;
    TreeVector qt;
    if (!tree_configuration(delta_, p, qt)) return false;
    q_ = qt;
    // Closure Jacobian J_c = d(tip_i - platform_i)/dq, world-aligned.
    pin::computeJointJacobians(model_, data_, q_);
    for (int i = 0; i < 3; ++i) {
      J6_.setZero();
      pin::getFrameJacobian(model_, data_, tip_[i], pin::LOCAL_WORLD_ALIGNED, J6_);
      Jc_.middleRows<3>(3 * i) = J6_.topRows<3>();
      J6_.setZero();
      pin::getFrameJacobian(model_, data_, plat_[i], pin::LOCAL_WORLD_ALIGNED, J6_);
      Jc_.middleRows<3>(3 * i) -= J6_.topRows<3>();
    }
    // Rates: J_leg v_leg + J_p pd = 0, one 3 x 3 block per leg.
    v_.head<3>() = pd;
    for (int i = 0; i < 3; ++i) {
      const int k = leg_index(i);
      const Eigen::Matrix3d Jl = Jc_.block<3, 3>(3 * i, k);
      v_.segment<3>(k) = Jl.partialPivLu().solve(-Jc_.block<3, 3>(3 * i, 0) * pd);
    }
    // Jdot_c v from second-order kinematics at zero acceleration.
    pin::forwardKinematics(model_, data_, q_, v_, zero_);
    a_.head<3>() = pdd;
    for (int i = 0; i < 3; ++i) {
      const int k = leg_index(i);
      const Eigen::Vector3d gamma =
          pin::getFrameClassicalAcceleration(model_, data_, tip_[i], pin::LOCAL_WORLD_ALIGNED).linear() -
          pin::getFrameClassicalAcceleration(model_, data_, plat_[i], pin::LOCAL_WORLD_ALIGNED).linear();
      const Eigen::Matrix3d Jl = Jc_.block<3, 3>(3 * i, k);
      a_.segment<3>(k) = Jl.partialPivLu().solve(-Jc_.block<3, 3>(3 * i, 0) * pdd - gamma);
    }
    // RNEA on the tree, then tau_tree = S^T tau + J_c^T lambda (a fixed-size 12 x 12 LU).
    pin::rnea(model_, data_, q_, v_, a_);
    A_.setZero();
    for (int i = 0; i < 3; ++i) A_(leg_index(i), i) = 1;
    A_.rightCols<9>() = Jc_.transpose();
    lu_.compute(A_);
    x_ = lu_.solve(data_.tau);
    tau = x_.head<3>();
    return true;
  }

 private:
  pardyn::delta::DeltaModel<double> delta_;
  pinocchio::Model model_;
  pinocchio::Data data_;
  pinocchio::FrameIndex tip_[3] = {0, 0, 0}, plat_[3] = {0, 0, 0};
  Eigen::MatrixXd J6_, Jc_;
  Eigen::Matrix<double, kTreeDof, kTreeDof> A_;
  Eigen::PartialPivLU<Eigen::Matrix<double, kTreeDof, kTreeDof>> lu_;
  Eigen::VectorXd q_, v_, a_, zero_;
  TreeVector x_;
};

}  // namespace engines
