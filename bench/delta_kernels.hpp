#pragma once
// The Delta kernels as named, uniform callables over a ring of precomputed states: shared by
// the Google Benchmark program and the callgrind instruction counter, so both measure the
// same thing.
#include <cstdio>
#include <random>

#include <pardyn/delta.hpp>

namespace pardyn_bench {

using namespace pardyn;
using namespace pardyn::delta;

template <class S>
struct DeltaStates {
  static constexpr int kCount = 256;
  Vec3<S> p[kCount], pd[kCount], pdd[kCount], th[kCount], thd[kCount], thdd[kCount];
  DeltaModel<S> model;

  DeltaStates() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3), uz(-1.05, -0.7);
    std::normal_distribution<double> n(0.0, 1.0);
    const DeltaModel<double> md;
    for (int k = 0; k < kCount;) {
      const Vec3<double> pp(u(rng), u(rng), uz(rng)), v(n(rng), n(rng), n(rng)), a(10 * n(rng), 10 * n(rng), 10 * n(rng));
      DeltaMotion<double> mo;
      if (!ok(motion_from_platform(md, pp, v, a, mo, Tolerances<double>{0.05, 0.05}))) continue;
      p[k] = pp.cast<S>(); pd[k] = v.cast<S>(); pdd[k] = a.cast<S>();
      th[k] = mo.pose.theta.cast<S>(); thd[k] = mo.thetad.cast<S>(); thdd[k] = mo.thetadd.cast<S>();
      ++k;
    }
    model = md.cast<S>();
  }
};

template <class S>
DynamicsOptions<S> options(Method method, const ForearmModel<S>& f) {
  DynamicsOptions<S> o;
  o.method = method;
  o.forearm = f;
  return o;
}

// Each kernel: S f(const DeltaStates<S>&, int k) returning something that depends on the output.
template <class S>
struct Kernel {
  const char* name;
  S (*run)(const DeltaStates<S>&, int);
};

template <class S, int MethodIndex, int ModelIndex>
S id_platform(const DeltaStates<S>& s, int k) {
  const ForearmModel<S> f = ModelIndex == 0 ? ForearmModel<S>::complete()
                            : ModelIndex == 1 ? ForearmModel<S>::model_A() : ForearmModel<S>::model_B();
  Vec3<S> tau;
  inverse_dynamics(s.model, s.p[k], s.pd[k], s.pdd[k], tau, options(static_cast<Method>(MethodIndex), f));
  return tau(0) + tau(2);
}

template <class S>
const Kernel<S>* kernels(int& count) {
  static const Kernel<S> list[] = {
      {"inverse_kinematics", [](const DeltaStates<S>& s, int k) { Vec3<S> t; inverse_kinematics(s.model, s.p[k], t); return t(0) + t(2); }},
      {"forward_kinematics", [](const DeltaStates<S>& s, int k) { Vec3<S> p; forward_kinematics(s.model, s.th[k], p); return p(0) + p(2); }},
      {"jacobian", [](const DeltaStates<S>& s, int k) { Mat3<S> J; jacobian(s.model, s.p[k], J); return J(0, 0) + J(2, 1); }},
      {"motion_from_platform", [](const DeltaStates<S>& s, int k) { DeltaMotion<S> m; motion_from_platform(s.model, s.p[k], s.pd[k], s.pdd[k], m); return m.thetadd(1); }},
      {"id_lagrange_complete", id_platform<S, 0, 0>},
      {"id_virtual_work_complete", id_platform<S, 1, 0>},
      {"id_newton_euler_complete", id_platform<S, 2, 0>},
      {"id_lagrange_A", id_platform<S, 0, 1>},
      {"id_virtual_work_A", id_platform<S, 1, 1>},
      {"id_newton_euler_A", id_platform<S, 2, 1>},
      {"id_lagrange_B", id_platform<S, 0, 2>},
      {"id_joint_lagrange_complete", [](const DeltaStates<S>& s, int k) { Vec3<S> t; inverse_dynamics_joint(s.model, s.th[k], s.thd[k], s.thdd[k], t); return t(1); }},
      {"mass_matrix", [](const DeltaStates<S>& s, int k) { Mat3<S> M; mass_matrix(s.model, s.th[k], M); return M(0, 1); }},
      {"bias", [](const DeltaStates<S>& s, int k) { Vec3<S> h; bias(s.model, s.th[k], s.thd[k], h); return h(2); }},
      {"forward_dynamics", [](const DeltaStates<S>& s, int k) { Vec3<S> a; forward_dynamics(s.model, s.th[k], s.thd[k], s.thdd[k], a); return a(0); }},
  };
  count = static_cast<int>(sizeof(list) / sizeof(list[0]));
  return list;
}

}  // namespace pardyn_bench
