// Pinocchio and MuJoCo behind engines::EngineCases (delta_cases.hpp), compiled once.
#include <mujoco/mujoco.h>

#include <random>
#include <stdexcept>
#include <string>

#include "delta_cases.hpp"
#include "delta_pinocchio.hpp"
#include "pardyn/delta.hpp"

namespace engines {
namespace {

// Reachable, well-conditioned states of the brinker2015 Delta, fixed seed.
std::vector<DeltaSample> make_samples(const pardyn::delta::DeltaModel<double>& m, PinocchioDeltaRoute& route,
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

}  // namespace

struct EngineCases::Impl {
  PinocchioDeltaRoute route;
  MujocoDelta mujoco;
  std::vector<DeltaSample> samples;
  Impl(const pardyn::delta::DeltaModel<double>& model, const char* path, int n)
      : route(model), mujoco(path), samples(make_samples(model, route, n)) {}
};

EngineCases::EngineCases(const char* mjcf_path, int n) : impl_(new Impl(model_, mjcf_path, n)) {}
EngineCases::~EngineCases() = default;
const std::vector<DeltaSample>& EngineCases::samples() const { return impl_->samples; }

Eigen::Vector3d EngineCases::pinocchio_inverse_dynamics(const DeltaSample& s) {
  Eigen::Vector3d tau;
  (void)impl_->route.inverse_dynamics(s.p, s.pd, s.pdd, tau);
  return tau;
}
Eigen::Vector3d EngineCases::mujoco_forward(const DeltaSample& s) {
  impl_->mujoco.forward(s);
  return impl_->mujoco.actuated_acceleration();
}

}  // namespace engines
