#pragma once
// The 3-RPS kernels as named, uniform callables over a ring of precomputed states, shared
// by the Google Benchmark program and the callgrind instruction counter (as for the Delta).
#include <random>

#include <pardyn/rps3.hpp>

namespace pardyn_bench_rps3 {

using namespace pardyn;
using namespace pardyn::rps3;

template <class S>
struct RPS3States {
  static constexpr int kCount = 256;
  Vec3<S> x[kCount], xd[kCount], xdd[kCount], seed[kCount];
  Vec3<S> phi[kCount], phid[kCount], phidd[kCount], lam[kCount], lamd[kCount], lamdd[kCount];
  RPS3Model<S> model;

  RPS3States() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uz(1.0, 1.4), ua(-0.15, 0.15);
    std::normal_distribution<double> n(0.0, 1.0);
    const RPS3Model<double> md;
    for (int k = 0; k < kCount;) {
      const Vec3<double> p(uz(rng), ua(rng), ua(rng)), v(0.3 * n(rng), n(rng), n(rng)), a(3 * n(rng), 10 * n(rng), 10 * n(rng));
      RPS3Motion<double> mo;
      if (!ok(motion_from_platform(md, p, v, a, mo)) || mo.pose.revolute_measure < 0.3) continue;
      x[k] = p.cast<S>(); xd[k] = v.cast<S>(); xdd[k] = a.cast<S>();
      seed[k] = (p - 1e-3 * v).cast<S>();  // the pose one 1 kHz cycle earlier
      phi[k] = mo.pose.phi.cast<S>(); phid[k] = mo.phid.cast<S>(); phidd[k] = mo.phidd.cast<S>();
      lam[k] = mo.pose.lambda.cast<S>(); lamd[k] = mo.lambdad.cast<S>(); lamdd[k] = mo.lambdadd.cast<S>();
      ++k;
    }
    model = md.cast<S>();
  }
  const Vec3<S>& q(Actuation a, int k) const { return a == Actuation::Revolute ? phi[k] : lam[k]; }
  const Vec3<S>& qd(Actuation a, int k) const { return a == Actuation::Revolute ? phid[k] : lamd[k]; }
  const Vec3<S>& qdd(Actuation a, int k) const { return a == Actuation::Revolute ? phidd[k] : lamdd[k]; }
  DynamicsOptions<S> seeded(int k, Method m = Method::VirtualWork) const {
    DynamicsOptions<S> o;
    o.method = m;
    o.use_seed = true;
    o.seed = seed[k];
    return o;
  }
};

template <class S>
struct Kernel {
  const char* name;
  S (*run)(const RPS3States<S>&, int);
};

constexpr Actuation kRev = Actuation::Revolute, kPri = Actuation::Prismatic;

template <class S, Actuation A, Method M>
S id_platform(const RPS3States<S>& s, int k) {
  DynamicsOptions<S> o;
  o.method = M;
  Vec3<S> tau;
  inverse_dynamics(s.model, A, s.x[k], s.xd[k], s.xdd[k], tau, o);
  return tau(0) + tau(2);
}
template <class S, Actuation A>
S fk(const RPS3States<S>& s, int k) {
  RPS3Pose<S> pose;
  forward_kinematics(s.model, A, s.q(A, k), s.seed[k], pose);
  return pose.x(0) + pose.x(2);
}
template <class S, Actuation A>
S from_joints(const RPS3States<S>& s, int k) {
  RPS3Motion<S> mo;
  motion_from_joints(s.model, A, s.q(A, k), s.qd(A, k), s.qdd(A, k), s.seed[k], mo);
  return mo.xdd(1);
}
template <class S, Actuation A>
S id_joint(const RPS3States<S>& s, int k) {
  Vec3<S> tau;
  inverse_dynamics_joint(s.model, A, s.q(A, k), s.qd(A, k), s.qdd(A, k), tau, s.seeded(k));
  return tau(1);
}
template <class S, Actuation A>
S mass(const RPS3States<S>& s, int k) {
  Mat3<S> M;
  mass_matrix(s.model, A, s.q(A, k), M, s.seeded(k));
  return M(0, 1);
}
template <class S, Actuation A>
S bias_terms(const RPS3States<S>& s, int k) {
  Vec3<S> h;
  bias(s.model, A, s.q(A, k), s.qd(A, k), h, s.seeded(k));
  return h(2);
}
template <class S, Actuation A>
S fd(const RPS3States<S>& s, int k) {
  Vec3<S> a;
  forward_dynamics(s.model, A, s.q(A, k), s.qd(A, k), s.qdd(A, k), a, s.seeded(k));
  return a(0);
}

template <class S>
const Kernel<S>* kernels(int& count) {
  static const Kernel<S> list[] = {
      {"inverse_kinematics", [](const RPS3States<S>& s, int k) { RPS3Pose<S> p; inverse_kinematics(s.model, s.x[k], p); return p.phi(0) + p.lambda(2); }},
      {"ik_jacobians", [](const RPS3States<S>& s, int k) { RPS3Pose<S> p; configure_pose(s.model, s.x[k], kRev, p); return p.J_phi_inv(0, 1) + p.J_lambda_inv(2, 2); }},
      {"forward_kinematics_revolute", fk<S, kRev>},
      {"forward_kinematics_prismatic", fk<S, kPri>},
      {"motion_from_platform", [](const RPS3States<S>& s, int k) { RPS3Motion<S> m; motion_from_platform(s.model, s.x[k], s.xd[k], s.xdd[k], m); return m.phidd(1); }},
      {"motion_from_joints_revolute", from_joints<S, kRev>},
      {"motion_from_joints_prismatic", from_joints<S, kPri>},
      {"id_virtual_work_revolute", id_platform<S, kRev, Method::VirtualWork>},
      {"id_virtual_work_prismatic", id_platform<S, kPri, Method::VirtualWork>},
      {"id_lagrange_revolute", id_platform<S, kRev, Method::Lagrange>},
      {"id_lagrange_prismatic", id_platform<S, kPri, Method::Lagrange>},
      {"id_joint_revolute", id_joint<S, kRev>},
      {"id_joint_prismatic", id_joint<S, kPri>},
      {"mass_matrix_revolute", mass<S, kRev>},
      {"mass_matrix_prismatic", mass<S, kPri>},
      {"bias_revolute", bias_terms<S, kRev>},
      {"bias_prismatic", bias_terms<S, kPri>},
      {"forward_dynamics_revolute", fd<S, kRev>},
      {"forward_dynamics_prismatic", fd<S, kPri>},
  };
  count = static_cast<int>(sizeof(list) / sizeof(list[0]));
  return list;
}

}  // namespace pardyn_bench_rps3
