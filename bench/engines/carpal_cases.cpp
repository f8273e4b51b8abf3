// MuJoCo behind engines::CarpalCases (carpal_cases.hpp).
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "carpal_cases.hpp"
#include "pardyn/carpal/dynamics.hpp"

namespace engines {
namespace {

constexpr int kCarpalTreeDof = 15;                  // python/pardyn/engines/tree_carpal.py
inline int carpal_leg_index(int i) { return 5 * i; }  // theta_i in qpos / qvel

}  // namespace

struct CarpalCases::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<CarpalSample> samples;
  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

CarpalCases::CarpalCases(const char* mjcf_path) : impl_(new Impl) {
  char err[1000] = "";
  impl_->m = mj_loadXML(mjcf_path, nullptr, err, sizeof err);
  if (!impl_->m) throw std::runtime_error(std::string("MuJoCo could not load ") + mjcf_path + ": " + err);
  impl_->d = mj_makeData(impl_->m);
  const mjModel* m = impl_->m;
  if (m->nq != kCarpalTreeDof || m->nv != kCarpalTreeDof || m->nu != 3 || m->nkey < 1)
    throw std::runtime_error("unexpected Carpal MJCF layout");
  for (int k = 0; k < m->nkey; ++k) {
    CarpalSample s;
    s.key = k;
    for (int i = 0; i < 3; ++i) {
      s.theta(i) = m->key_qpos[k * m->nq + carpal_leg_index(i)];
      s.thetad(i) = m->key_qvel[k * m->nv + carpal_leg_index(i)];
    }
    Eigen::Vector3d tau_g, thetadd;
    if (!pardyn::ok(pardyn::carpal::gravity_torques(model_, s.theta, tau_g))) continue;
    s.tau = tau_g + 0.3 * Eigen::Vector3d(std::sin(1.0 * k), std::cos(1.7 * k), std::sin(2.3 * k + 0.5));
    if (!pardyn::ok(pardyn::carpal::forward_dynamics(model_, s.theta, s.thetad, s.tau, thetadd))) continue;
    impl_->samples.push_back(s);
  }
}

CarpalCases::~CarpalCases() = default;
const std::vector<CarpalSample>& CarpalCases::samples() const { return impl_->samples; }

Eigen::Vector3d CarpalCases::mujoco_forward(const CarpalSample& s) {
  const mjModel* m = impl_->m;
  mjData* d = impl_->d;
  for (int j = 0; j < m->nq; ++j) d->qpos[j] = m->key_qpos[s.key * m->nq + j];
  for (int j = 0; j < m->nv; ++j) d->qvel[j] = m->key_qvel[s.key * m->nv + j];
  for (int i = 0; i < 3; ++i) d->ctrl[i] = s.tau(i);
  mj_forward(m, d);
  return Eigen::Vector3d(d->qacc[carpal_leg_index(0)], d->qacc[carpal_leg_index(1)], d->qacc[carpal_leg_index(2)]);
}

}  // namespace engines
