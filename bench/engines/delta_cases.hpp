#pragma once
// The states, engine handles and per-call kernels shared by engines_bench (Google Benchmark)
// and engines_instructions (callgrind): pardyn and Pinocchio computing the same Delta torques
// from the same platform states, pardyn's forward dynamics and MuJoCo's mj_forward on the
// exported model (docs/engines.md, "Speed").
#include <mujoco/mujoco.h>

#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "delta_pinocchio.hpp"
#include "pardyn/delta.hpp"

namespace engines {

struct DeltaSample {
  Eigen::Vector3d p, pd, pdd;          // platform state
  Eigen::Vector3d theta, thetad, tau;  // the same state in joint space, pardyn's torques
  Eigen::Vector3d thetadd;             // pardyn's joint accelerations at (p, pd, pdd)
  TreeVector q, v;                     // the tree state (Pinocchio's q = MuJoCo's qpos)
};

// Reachable, well-conditioned states of the brinker2015 Delta, fixed seed.
inline std::vector<DeltaSample> make_samples(const pardyn::delta::DeltaModel<double>& m, PinocchioDeltaRoute& route,
                                             int n, unsigned seed = 20151) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), Z(-1.10, -0.65);
  std::vector<DeltaSample> out;
  while (static_cast<int>(out.size()) < n) {
    DeltaSample s;
    s.p = Eigen::Vector3d(0.3 * U(rng), 0.3 * U(rng), Z(rng));
    s.pd = 1.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    s.pdd = 20.0 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    pardyn::delta::DeltaMotion<double> mo;
    if (!pardyn::ok(pardyn::delta::motion_from_platform(m, s.p, s.pd, s.pdd, mo))) continue;
    if (mo.pose.parallel_measure < 0.2 || mo.pose.serial_measure < 0.2) continue;
    if (!pardyn::ok(pardyn::delta::inverse_dynamics(m, s.p, s.pd, s.pdd, s.tau))) continue;
    Eigen::Vector3d tau_pin;
    if (!route.inverse_dynamics(s.p, s.pd, s.pdd, tau_pin)) continue;
    s.theta = mo.pose.theta;
    s.thetad = mo.thetad;
    s.thetadd = mo.thetadd;
    s.q = route.q();
    s.v = route.v();
    out.push_back(s);
  }
  return out;
}

// The exported MJCF model (written at configure time by export_mjcf.py) and its data.
class MujocoDelta {
 public:
  explicit MujocoDelta(const char* path) {
    char err[1000] = "";
    m_ = mj_loadXML(path, nullptr, err, sizeof err);
    if (!m_) throw std::runtime_error(std::string("MuJoCo could not load ") + path + ": " + err);
    d_ = mj_makeData(m_);
    if (m_->nq != kTreeDof || m_->nv != kTreeDof || m_->nu != 3) throw std::runtime_error("unexpected MJCF layout");
  }
  MujocoDelta(const MujocoDelta&) = delete;
  MujocoDelta& operator=(const MujocoDelta&) = delete;
  ~MujocoDelta() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  // One forward-dynamics evaluation at a sample: set the state and controls, mj_forward.
  void forward(const DeltaSample& s) {
    for (int k = 0; k < kTreeDof; ++k) {
      d_->qpos[k] = s.q(k);
      d_->qvel[k] = s.v(k);
    }
    for (int i = 0; i < 3; ++i) d_->ctrl[i] = s.tau(i);
    mj_forward(m_, d_);
  }
  Eigen::Vector3d actuated_acceleration() const {
    return Eigen::Vector3d(d_->qacc[leg_index(0)], d_->qacc[leg_index(1)], d_->qacc[leg_index(2)]);
  }
  const mjModel* model() const { return m_; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

// The four kernels, one call each; the results are returned so that nothing is optimized away.
inline Eigen::Vector3d pardyn_inverse_dynamics(const pardyn::delta::DeltaModel<double>& m, const DeltaSample& s) {
  Eigen::Vector3d tau;
  (void)pardyn::delta::inverse_dynamics(m, s.p, s.pd, s.pdd, tau);
  return tau;
}
inline Eigen::Vector3d pinocchio_inverse_dynamics(PinocchioDeltaRoute& route, const DeltaSample& s) {
  Eigen::Vector3d tau;
  (void)route.inverse_dynamics(s.p, s.pd, s.pdd, tau);
  return tau;
}
inline Eigen::Vector3d pardyn_forward_dynamics(const pardyn::delta::DeltaModel<double>& m, const DeltaSample& s) {
  Eigen::Vector3d thetadd;
  (void)pardyn::delta::forward_dynamics(m, s.theta, s.thetad, s.tau, thetadd);
  return thetadd;
}
inline Eigen::Vector3d mujoco_forward(MujocoDelta& mj, const DeltaSample& s) {
  mj.forward(s);
  return mj.actuated_acceleration();
}

}  // namespace engines
