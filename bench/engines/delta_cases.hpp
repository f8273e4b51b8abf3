#pragma once
// The states and the four per-call kernels shared by engines_bench (Google Benchmark) and
// engines_instructions (callgrind): pardyn and Pinocchio computing the same Delta torques from
// the same platform states, pardyn's forward dynamics and MuJoCo's mj_forward on the exported
// model (docs/engines.md, "Speed"). Pinocchio and MuJoCo are compiled once, in
// engines_cases.cpp, pardyn's kernels in engines_pardyn.cpp (a small translation unit, as in
// a user's program: in the huge Pinocchio one GCC's unit-growth limits stop inlining);
// every kernel is one out-of-line call from here.
#include <memory>
#include <vector>

#include "delta_tree.hpp"

namespace engines {

struct DeltaSample {
  Eigen::Vector3d p, pd, pdd;          // platform state
  Eigen::Vector3d theta, thetad, tau;  // the same state in joint space, pardyn's torques
  Eigen::Vector3d thetadd;             // pardyn's joint accelerations at (p, pd, pdd)
  TreeVector q, v;                     // the tree state (Pinocchio's q = MuJoCo's qpos)
};

class EngineCases {
 public:
  // The brinker2015 Delta, `n` reachable well-conditioned states (fixed seed), the Pinocchio
  // model and the MuJoCo model loaded from `mjcf_path`. Throws if MuJoCo cannot load it.
  EngineCases(const char* mjcf_path, int n);
  ~EngineCases();
  EngineCases(const EngineCases&) = delete;
  EngineCases& operator=(const EngineCases&) = delete;

  const std::vector<DeltaSample>& samples() const;
  Eigen::Vector3d pardyn_inverse_dynamics(const DeltaSample& s);
  Eigen::Vector3d pinocchio_inverse_dynamics(const DeltaSample& s);
  Eigen::Vector3d pardyn_forward_dynamics(const DeltaSample& s);
  Eigen::Vector3d mujoco_forward(const DeltaSample& s);  // MuJoCo's qacc of the actuated joints

 private:
  struct Impl;
  pardyn::delta::DeltaModel<double> model_;  // brinker2015
  std::unique_ptr<Impl> impl_;
};

}  // namespace engines
