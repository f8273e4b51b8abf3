#pragma once
// The Carpal Wrist case of engines_bench and engines_instructions: pardyn's forward dynamics
// against MuJoCo's mj_forward on the exported prototype (canfield1997, tool-mass model), at
// the assembled tree states stored as keyframes in its MJCF (export_carpal_mjcf.py;
// docs/engines.md, "Carpal Wrist"). MuJoCo is called in carpal_cases.cpp, pardyn's kernel in
// carpal_pardyn.cpp (a small translation unit, as in a user's program).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "pardyn/carpal/params.hpp"

namespace engines {

struct CarpalSample {
  int key = 0;                         // the MJCF keyframe holding the tree state (qpos, qvel)
  Eigen::Vector3d theta, thetad, tau;  // the joint state and the moments applied
};

class CarpalCases {
 public:
  // Loads the MJCF at `mjcf_path`; one sample per keyframe on which pardyn's forward dynamics
  // is Ok. Throws if MuJoCo cannot load the model.
  explicit CarpalCases(const char* mjcf_path);
  ~CarpalCases();
  CarpalCases(const CarpalCases&) = delete;
  CarpalCases& operator=(const CarpalCases&) = delete;

  const std::vector<CarpalSample>& samples() const;
  Eigen::Vector3d pardyn_forward_dynamics(const CarpalSample& s);
  Eigen::Vector3d mujoco_forward(const CarpalSample& s);  // MuJoCo's qacc of the actuated joints

 private:
  struct Impl;
  pardyn::carpal::CarpalModel<double> model_;  // canfield1997
  std::unique_ptr<Impl> impl_;
};

}  // namespace engines
