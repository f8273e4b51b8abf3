#pragma once
// The Carpal Wrist kernels as named, uniform callables over a ring of precomputed states:
// shared by the Google Benchmark program and the callgrind instruction counter.
#include <cstdio>
#include <random>

#include <pardyn/carpal.hpp>

namespace pardyn_bench_carpal {

using namespace pardyn;
using namespace pardyn::carpal;

template <class S>
struct CarpalStates {
  static constexpr int kCount = 256;
  Vec3<S> x[kCount], xd[kCount], xdd[kCount], th[kCount], thd[kCount], thdd[kCount];
  CarpalModel<S> tool;  // the source's tool-mass model
  CarpalModel<S> full;  // with legs, nodes and rotors

  CarpalStates() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ua(-3.14159, 3.14159), ub(0.0, 1.6), up(0.02, 0.05);
    std::normal_distribution<double> n(0.0, 1.0);
    const CarpalModel<double> md;
    Tolerances<double> tol;
    tol.min_serial = tol.min_parallel = 0.05;
    for (int k = 0; k < kCount;) {
      const Vec3<double> q(ua(rng), ub(rng), up(rng)), v(n(rng), n(rng), 0.01 * n(rng)), a(10 * n(rng), 10 * n(rng), 0.1 * n(rng));
      CarpalMotion<double> mo;
      if (!ok(motion_from_tool(md, q, v, a, mo, tol))) continue;
      x[k] = q.cast<S>(); xd[k] = v.cast<S>(); xdd[k] = a.cast<S>();
      th[k] = mo.pose.theta.cast<S>(); thd[k] = mo.thetad.cast<S>(); thdd[k] = mo.thetadd.cast<S>();
      ++k;
    }
    tool = md.cast<S>();
    CarpalParams<double> p = md.params();
    p.base_leg = slender_leg(0.06, p.l);
    p.distal_leg = slender_leg(0.05, p.l);
    p.node_mass = 0.015;
    CarpalModel<double> mf;
    (void)CarpalModel<double>::create(p, mf);
    full = mf.cast<S>();
  }
};

template <class S>
DynamicsOptions<S> options(Method method) {
  DynamicsOptions<S> o;
  o.method = method;
  return o;
}

template <class S>
struct Kernel {
  const char* name;
  S (*run)(const CarpalStates<S>&, int);
};

template <class S, int MethodIndex, bool Full>
S id_joint(const CarpalStates<S>& s, int k) {
  Vec3<S> tau;
  inverse_dynamics_joint(Full ? s.full : s.tool, s.th[k], s.thd[k], s.thdd[k], tau, options<S>(static_cast<Method>(MethodIndex)));
  return tau(0) + tau(2);
}

template <class S>
const Kernel<S>* kernels(int& count) {
  static const Kernel<S> list[] = {
      {"inverse_kinematics", [](const CarpalStates<S>& s, int k) { Vec3<S> t; inverse_kinematics(s.tool, s.x[k], t); return t(0) + t(2); }},
      {"forward_kinematics", [](const CarpalStates<S>& s, int k) { Vec3<S> x; forward_kinematics(s.tool, s.th[k], x); return x(0) + x(2); }},
      {"jacobian", [](const CarpalStates<S>& s, int k) { Mat3<S> J; jacobian(s.tool, s.th[k], J); return J(0, 0) + J(2, 1); }},
      {"motion_from_tool", [](const CarpalStates<S>& s, int k) { CarpalMotion<S> m; motion_from_tool(s.tool, s.x[k], s.xd[k], s.xdd[k], m); return m.thetadd(1); }},
      {"motion_from_joints", [](const CarpalStates<S>& s, int k) { CarpalMotion<S> m; motion_from_joints(s.tool, s.th[k], s.thd[k], s.thdd[k], m); return m.sdd(1); }},
      {"id_tool_virtual_work", [](const CarpalStates<S>& s, int k) { Vec3<S> t; inverse_dynamics(s.tool, s.x[k], s.xd[k], s.xdd[k], t); return t(0) + t(2); }},
      {"id_joint_tool_virtual_work", id_joint<S, 0, false>},
      {"id_joint_tool_lagrange", id_joint<S, 1, false>},
      {"id_joint_full_virtual_work", id_joint<S, 0, true>},
      {"id_joint_full_lagrange", id_joint<S, 1, true>},
      {"mass_matrix_full", [](const CarpalStates<S>& s, int k) { Mat3<S> M; mass_matrix(s.full, s.th[k], M); return M(0, 0) + M(1, 2); }},
      {"bias_full", [](const CarpalStates<S>& s, int k) { Vec3<S> h; bias(s.full, s.th[k], s.thd[k], h); return h(0) + h(2); }},
      {"gravity_full", [](const CarpalStates<S>& s, int k) { Vec3<S> g; gravity_torques(s.full, s.th[k], g); return g(0) + g(2); }},
      {"forward_dynamics_full", [](const CarpalStates<S>& s, int k) { Vec3<S> a; forward_dynamics(s.full, s.th[k], s.thd[k], s.thdd[k], a); return a(0) + a(2); }},
  };
  count = static_cast<int>(sizeof(list) / sizeof(list[0]));
  return list;
}

}  // namespace pardyn_bench_carpal
