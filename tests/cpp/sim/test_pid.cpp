// The discrete PID against closed forms: step response on a pure inertia (matrix
// exponential of the continuous loop), filtered derivative of a ramp, saturation and
// anti-windup.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inertia_traits.hpp"
#include "pardyn/sim.hpp"

namespace {

using Traits = simtest::InertiaTraits<1>;
using Torque = pardyn::sim::IdealTorqueSet<double, 1>;
using V1 = Eigen::Matrix<double, 1, 1>;
using Gains = pardyn::sim::PidGains<double, 1>;
using PidD = pardyn::sim::Pid<double, 1>;
using PidC = pardyn::sim::PidController<double, 1>;

// The paper's gains (Kp 5, Ki 30, Kd 0.1, N 300) on a 0.01 kg m^2 inertia, unit step.
constexpr double kJ = 0.01, kKp = 5, kKi = 30, kKd = 0.1, kN = 300;

// q(t) of the continuous loop J q'' = kp e + ki int e + D, D' = n (kd e' - D), D(0) = 0.
double continuous_step(double t) {
  // w = (q, qd, I, xf, r) with D = kd n (e - n xf), xf' = e - n xf, xf(0) = r/n.
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  A(0, 1) = 1;
  A(1, 0) = -(kKp + kKd * kN) / kJ;
  A(1, 2) = kKi / kJ;
  A(1, 3) = -kKd * kN * kN / kJ;
  A(1, 4) = (kKp + kKd * kN) / kJ;
  A(2, 0) = -1;
  A(2, 4) = 1;
  A(3, 0) = -1;
  A(3, 3) = -kN;
  A(3, 4) = 1;
  Eigen::Matrix<double, 5, 1> w0;
  w0 << 0, 0, 0, 1 / kN, 1;
  return (simtest::expm<5>(A * t) * w0)(0);
}

double max_step_error(double dt, double* overshoot = nullptr) {
  Traits::Model model;
  model.inertia(0) = kJ;
  Torque act;
  EXPECT_EQ(Torque::create(V1::Constant(1e30), V1::Zero(), act), pardyn::Status::Ok);
  pardyn::sim::Plant<Traits, Torque> plant;
  plant.model = &model;
  plant.actuators = &act;
  pardyn::sim::PidController<double, 1> pid;
  EXPECT_EQ(PidC::create(Gains::uniform(kKp, kKi, kKd, kN, 1e30), dt, pid),
            pardyn::Status::Ok);
  pardyn::sim::StepReference<double, 1> ref;
  ref.q_initial = ref.q_final = V1::Constant(1.0);
  pardyn::sim::RunSettings<double> rs;
  rs.dt = dt;
  rs.steps = std::lround(1.5 / dt);
  pardyn::sim::PlantState<double, 1> x;
  double worst = 0, peak = 0;
  auto check = [&](const pardyn::sim::Sample<double, 1>& s) {
    worst = std::max(worst, std::fabs(s.q(0) - continuous_step(s.t)));
    peak = std::max(peak, s.q(0));
    return true;
  };
  pardyn::sim::CallbackSink<decltype(check)> sink{check};
  rs.record_every = int(std::lround(0.01 / dt));
  const pardyn::sim::RunResult r = pardyn::sim::run(plant, pid, ref, rs, x, sink);
  EXPECT_EQ(r.status, pardyn::Status::Ok);
  if (overshoot) *overshoot = peak - 1;
  return worst;
}

TEST(SimPid, StepOnPureInertiaMatchesContinuousLoop) {
  double os_cont = 0;
  for (int k = 0; k <= 1500; ++k) os_cont = std::max(os_cont, continuous_step(k * 1e-3) - 1);
  double os = 0;
  const double e1 = max_step_error(2e-4, &os), e2 = max_step_error(1e-4), e3 = max_step_error(5e-5);
  std::printf("[pid] step on J=%.2g: overshoot %.4f (continuous %.4f); max |q - q_cont| %.2e, %.2e, %.2e at dt 2e-4, 1e-4, 5e-5\n",
              kJ, os, os_cont, e1, e2, e3);
  EXPECT_LT(e3, 2e-3);
  EXPECT_NEAR(e1 / e2, 2.0, 0.3);  // zero-order hold and Euler sampling: first order in dt
  EXPECT_NEAR(e2 / e3, 2.0, 0.3);
  EXPECT_GT(os_cont, 0.01);  // a real transient, not a trivial one
}

TEST(SimPid, FilteredDerivativeOfARampSettlesToKdTimesSlope) {
  pardyn::sim::Pid<double, 1> pid;
  ASSERT_EQ(PidD::create(Gains::uniform(0, 0, 0.4, 50, 1e30), 1e-3, pid), pardyn::Status::Ok);
  V1 u;
  for (int k = 0; k < 2000; ++k) pid.update(V1::Constant(2.5 * k * 1e-3), u);
  EXPECT_NEAR(u(0), 0.4 * 2.5, 1e-10);
}

TEST(SimPid, ClampingHoldsTheIntegralWhileSaturated) {
  pardyn::sim::Pid<double, 1> pid;
  ASSERT_EQ(PidD::create(Gains::uniform(10, 50, 0, 100, 2.0), 1e-3, pid), pardyn::Status::Ok);
  V1 u;
  for (int k = 0; k < 1000; ++k) pid.update(V1::Constant(1.0), u);
  EXPECT_DOUBLE_EQ(u(0), 2.0);
  EXPECT_DOUBLE_EQ(pid.integral()(0), 0.0);
  // Error reverses: the output leaves saturation at once (no wound-up integral to unwind).
  pid.update(V1::Constant(-0.1), u);
  EXPECT_NEAR(u(0), -1.0, 1e-12);
}

// Limits passed per call (the share a feed-forward leaves): output and anti-windup use them.
TEST(SimPid, PerCallLimitsBoundOutputAndIntegral) {
  PidD pid;
  ASSERT_EQ(PidD::create(Gains::uniform(10, 50, 0, 100, 24.0), 1e-3, pid), pardyn::Status::Ok);
  V1 u;
  for (int k = 0; k < 1000; ++k) pid.update(V1::Constant(1.0), V1::Constant(-24.0 - 20.0), V1::Constant(24.0 - 20.0), u);
  EXPECT_DOUBLE_EQ(u(0), 4.0);                  // 24 V supply minus a 20 V feed-forward
  EXPECT_DOUBLE_EQ(pid.integral()(0), 0.0);     // held: the sum is saturated
}

TEST(SimPid, BackCalculationSettlesAtItsFixedPoint) {
  Gains g = Gains::uniform(10, 50, 0, 100, 2.0);
  g.anti_windup = pardyn::sim::AntiWindup::BackCalculation;
  g.kaw.setConstant(20);
  pardyn::sim::Pid<double, 1> pid;
  ASSERT_EQ(PidD::create(g, 1e-3, pid), pardyn::Status::Ok);
  V1 u;
  for (int k = 0; k < 20000; ++k) pid.update(V1::Constant(1.0), u);
  // ki e + kaw (u_max - kp e - I) = 0
  EXPECT_NEAR(pid.integral()(0), 2.0 - 10.0 + 50.0 / 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(u(0), 2.0);
}

TEST(SimPid, InvalidGainsRefused) {
  pardyn::sim::Pid<double, 1> pid;
  EXPECT_EQ(PidD::create(Gains::uniform(1, 1, 1, 0, 1), 1e-3, pid), pardyn::Status::InvalidParameters);
  EXPECT_EQ(PidD::create(Gains::uniform(1, 1, 1, 10, 1), 0.0, pid), pardyn::Status::InvalidParameters);
  EXPECT_EQ(PidD::create(Gains::uniform(std::nan(""), 1, 1, 10, 1), 1e-3, pid),
            pardyn::Status::NonFiniteInput);
}

}  // namespace
