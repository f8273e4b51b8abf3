// Energy of the free Delta (tau = 0, no damping) under the fixed-step integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pardyn/sim.hpp"
#include "robots.hpp"

namespace {

using pardyn::Vec3;
using Traits = pardyn::delta::DeltaTraits<double>;
using Torque = pardyn::sim::IdealTorqueSet<double, 3>;

struct DriftResult {
  double max_drift = 0;   // max_t |E(t) - E(0)| [J]
  double max_kinetic = 0; // max_t T(t) [J], the energy exchanged with gravity
  double first_half = 0, second_half = 0;
  bool ok = true;
};

// The pendulum Delta released at rest about 4 cm from its hanging equilibrium swings for
// `duration` seconds; motor armature 0.01 kg m^2 at every joint (part of T).
DriftResult free_swing(pardyn::sim::Integrator method, double h, double duration) {
  const auto m = simtest::model(simtest::pendulum_params());
  Torque act;
  EXPECT_EQ(Torque::create(Vec3<double>::Constant(1e30), Vec3<double>::Constant(0.01), act), pardyn::Status::Ok);
  pardyn::sim::Plant<Traits, Torque> plant;
  plant.model = &m;
  plant.actuators = &act;
  pardyn::sim::HeldCommandDynamics<Traits, Torque> f;
  f.plant = &plant;  // command zero: tau = 0
  pardyn::sim::PlantState<double, 3> x;
  EXPECT_EQ(pardyn::delta::inverse_kinematics(m, Vec3<double>(0.03, 0.02, -0.785), x.q), pardyn::Status::Ok);
  auto energy = [&](double& T) {
    EXPECT_EQ(pardyn::sim::kinetic_energy<Traits>(m, plant.options, x.q, x.qd, act.armature(), T), pardyn::Status::Ok);
    return T + simtest::potential_energy(m, x.q);
  };
  double T = 0;
  const double E0 = energy(T);
  DriftResult r;
  const long n = std::lround(duration / h);
  for (long k = 0; k < n; ++k) {
    if (!pardyn::ok(pardyn::sim::integrate_step(method, f, double(k) * h, h, x))) { r.ok = false; break; }
    const double d = std::fabs(energy(T) - E0);
    r.max_drift = std::max(r.max_drift, d);
    r.max_kinetic = std::max(r.max_kinetic, T);
    (k < n / 2 ? r.first_half : r.second_half) = std::max(k < n / 2 ? r.first_half : r.second_half, d);
  }
  return r;
}

TEST(SimEnergy, Rk4At1msDriftsLessThan1e6Over10s) {
  const DriftResult r = free_swing(pardyn::sim::Integrator::RK4, 1e-3, 10.0);
  ASSERT_TRUE(r.ok);
  ASSERT_GT(r.max_kinetic, 0.05);  // it really swings
  const double rel = r.max_drift / r.max_kinetic;
  std::printf("[energy] RK4 h=1ms 10s: max |dE| = %.3e J, max T = %.4f J, relative %.3e\n", r.max_drift, r.max_kinetic, rel);
  EXPECT_LT(rel, 1e-6);
}

TEST(SimEnergy, Rk4DriftShrinksAtFourthOrder) {
  const DriftResult a = free_swing(pardyn::sim::Integrator::RK4, 8e-3, 2.0);
  const DriftResult b = free_swing(pardyn::sim::Integrator::RK4, 4e-3, 2.0);
  ASSERT_TRUE(a.ok && b.ok);
  const double ratio = a.max_drift / b.max_drift;
  std::printf("[energy] RK4 drift 8ms/4ms over 2s: %.3e / %.3e = %.1f\n", a.max_drift, b.max_drift, ratio);
  EXPECT_GT(ratio, 10.0);  // 2^4 = 16 asymptotically
  EXPECT_LT(ratio, 40.0);
}

// Symplectic Euler: the energy error stays bounded (no secular growth) and is first order.
TEST(SimEnergy, SemiImplicitEulerErrorBoundedAndFirstOrder) {
  const DriftResult a = free_swing(pardyn::sim::Integrator::SemiImplicitEuler, 1e-3, 10.0);
  const DriftResult b = free_swing(pardyn::sim::Integrator::SemiImplicitEuler, 5e-4, 10.0);
  ASSERT_TRUE(a.ok && b.ok);
  std::printf("[energy] semi-implicit Euler 10s: h=1ms rel %.3e, h=0.5ms rel %.3e; halves %.3e / %.3e\n",
              a.max_drift / a.max_kinetic, b.max_drift / b.max_kinetic, a.first_half, a.second_half);
  EXPECT_LT(a.max_drift / a.max_kinetic, 1e-2);
  EXPECT_LT(a.second_half, 1.5 * a.first_half);  // bounded, not growing
  const double ratio = a.max_drift / b.max_drift;
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.5);
}

}  // namespace
