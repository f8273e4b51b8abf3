// Forward dynamics driven by pardyn's inverse-dynamics torques of a smooth trajectory
// reproduces the trajectory, with an error that shrinks at the integrator's order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pardyn/sim.hpp"
#include "robots.hpp"

namespace {

using pardyn::Vec3;
using pardyn::delta::DynamicsOptions;
using pardyn::delta::Method;
using Traits = pardyn::delta::DeltaTraits<double>;

// theta_i(t) = theta0_i + a_i sin(w_i t + phi_i) around the RUU robot's workspace centre.
struct Trajectory {
  Vec3<double> theta0, a{0.15, 0.12, 0.10}, w{3.0, 4.0, 5.0}, phi{0.3, 1.1, 2.0};
  void operator()(double t, Vec3<double>& q, Vec3<double>& qd, Vec3<double>& qdd) const {
    for (int i = 0; i < 3; ++i) {
      const double s = std::sin(w(i) * t + phi(i)), c = std::cos(w(i) * t + phi(i));
      q(i) = theta0(i) + a(i) * s;
      qd(i) = a(i) * w(i) * c;
      qdd(i) = -a(i) * w(i) * w(i) * s;
    }
  }
};

// Torques from one formulation at the stage times, forward dynamics from another.
struct Driven {
  const pardyn::delta::DeltaModel<double>* m;
  DynamicsOptions<double> id_opt, fd_opt;
  Vec3<double> armature = Vec3<double>::Zero();
  Trajectory traj;
  pardyn::Status operator()(double t, const pardyn::sim::PlantState<double, 3>& x,
                            pardyn::sim::PlantRate<double, 3>& r) const {
    Vec3<double> q, qd, qdd, tau;
    traj(t, q, qd, qdd);
    const pardyn::Status st = pardyn::delta::inverse_dynamics_joint(*m, q, qd, qdd, tau, id_opt);
    if (!pardyn::ok(st)) return st;
    tau += armature.cwiseProduct(qdd);
    r.current_rate.setZero();
    return pardyn::sim::loaded_forward_dynamics<Traits>(*m, fd_opt, x.q, x.qd, tau, armature, r.qdd);
  }
};

struct Errors {
  double joint = 0;     // max_t |theta - theta_ref| [rad]
  double platform = 0;  // max_t |p - p_ref| [m]
};

Errors replay(pardyn::sim::Integrator method, double h, Method id_method, Method fd_method,
              pardyn::delta::ForearmModel<double> forearm = pardyn::delta::ForearmModel<double>::complete()) {
  const auto m = simtest::model(simtest::ruu_params(2.0));
  Driven f{&m, {}, {}, Vec3<double>::Constant(0.03), {}};
  f.id_opt.method = id_method;
  f.fd_opt.method = fd_method;
  f.id_opt.forearm = f.fd_opt.forearm = forearm;
  EXPECT_EQ(pardyn::delta::inverse_kinematics(m, Vec3<double>(0.01, -0.02, -0.30), f.traj.theta0), pardyn::Status::Ok);
  pardyn::sim::PlantState<double, 3> x;
  Vec3<double> qdd;
  f.traj(0.0, x.q, x.qd, qdd);
  Errors e;
  const double duration = 1.0;
  const long n = std::lround(duration / h);
  for (long k = 0; k < n; ++k) {
    EXPECT_EQ(pardyn::sim::integrate_step(method, f, double(k) * h, h, x), pardyn::Status::Ok);
    Vec3<double> q, qd, p, p_ref;
    f.traj(double(k + 1) * h, q, qd, qdd);
    e.joint = std::max(e.joint, (x.q - q).cwiseAbs().maxCoeff());
    EXPECT_EQ(pardyn::delta::forward_kinematics(m, x.q, p), pardyn::Status::Ok);
    EXPECT_EQ(pardyn::delta::forward_kinematics(m, q, p_ref), pardyn::Status::Ok);
    e.platform = std::max(e.platform, (p - p_ref).norm());
  }
  return e;
}

TEST(SimConsistency, Rk4ReproducesTrajectoryAtFourthOrder) {
  const double hs[] = {4e-3, 2e-3, 1e-3};
  Errors e[3];
  for (int i = 0; i < 3; ++i) e[i] = replay(pardyn::sim::Integrator::RK4, hs[i], Method::Lagrange, Method::Lagrange);
  for (int i = 0; i < 3; ++i)
    std::printf("[consistency] RK4 h=%.0e: max joint error %.3e rad, platform %.3e m\n", hs[i], e[i].joint, e[i].platform);
  EXPECT_LT(e[2].joint, 1e-8);
  for (int i = 0; i < 2; ++i) {
    const double ratio = e[i].joint / e[i + 1].joint;
    EXPECT_GT(ratio, 11.0);
    EXPECT_LT(ratio, 22.0);
  }
}

TEST(SimConsistency, SemiImplicitEulerReproducesTrajectoryAtFirstOrder) {
  const double hs[] = {1e-3, 5e-4, 2.5e-4};
  Errors e[3];
  for (int i = 0; i < 3; ++i)
    e[i] = replay(pardyn::sim::Integrator::SemiImplicitEuler, hs[i], Method::Lagrange, Method::Lagrange);
  for (int i = 0; i < 3; ++i)
    std::printf("[consistency] semi-implicit Euler h=%.1e: max joint error %.3e rad, platform %.3e m\n", hs[i], e[i].joint,
                e[i].platform);
  EXPECT_LT(e[0].joint, 1e-2);
  for (int i = 0; i < 2; ++i) {
    const double ratio = e[i].joint / e[i + 1].joint;
    EXPECT_GT(ratio, 1.7);
    EXPECT_LT(ratio, 2.3);
  }
}

// Torques of one formulation replayed through the forward dynamics of another, for the
// complete and a simplified forearm model.
TEST(SimConsistency, FormulationsAgreeThroughTheSimulation) {
  const Method pairs[][2] = {{Method::NewtonEuler, Method::Lagrange}, {Method::VirtualWork, Method::NewtonEuler}};
  for (const auto& pr : pairs) {
    const Errors c = replay(pardyn::sim::Integrator::RK4, 1e-3, pr[0], pr[1]);
    const Errors s = replay(pardyn::sim::Integrator::RK4, 1e-3, pr[0], pr[1], pardyn::delta::ForearmModel<double>::model_A());
    EXPECT_LT(c.joint, 1e-8);
    EXPECT_LT(s.joint, 1e-8);
  }
}

// Replaying the complete model's torques through the simplified model shows the model error.
TEST(SimConsistency, SimplifiedModelDriftsFromCompleteTorques) {
  const auto m = simtest::model(simtest::ruu_params(2.0));
  Driven f{&m, {}, {}, Vec3<double>::Constant(0.03), {}};
  f.fd_opt.forearm = pardyn::delta::ForearmModel<double>::model_A();
  EXPECT_EQ(pardyn::delta::inverse_kinematics(m, Vec3<double>(0.01, -0.02, -0.30), f.traj.theta0), pardyn::Status::Ok);
  pardyn::sim::PlantState<double, 3> x;
  Vec3<double> qdd, q, qd;
  f.traj(0.0, x.q, x.qd, qdd);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(pardyn::sim::rk4_step(f, k * 1e-3, 1e-3, x), pardyn::Status::Ok);
  f.traj(0.2, q, qd, qdd);
  EXPECT_GT((x.q - q).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
