// DC motor model against its closed-form responses on a pure inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "inertia_traits.hpp"
#include "pardyn/sim.hpp"

namespace {

using Traits = simtest::InertiaTraits<1>;
using Motors = pardyn::sim::DCMotorSet<double, 1>;
using V1 = Eigen::Matrix<double, 1, 1>;

struct Response {
  double omega, current;
};

// Joint speed and current after t seconds of a constant voltage, from rest, by RK4 at h.
struct MotorRig {
  pardyn::sim::DCMotorParams<double> p;
  double load = 2e-3;  // joint-side inertia [kg m^2]
  Traits::Model model;
  Motors motors;
  pardyn::sim::Plant<Traits, Motors> plant;
  pardyn::sim::HeldCommandDynamics<Traits, Motors> f;
  pardyn::sim::PlantState<double, 1> x;

  void setup(double volts) {
    ASSERT_EQ(Motors::create(p, motors), pardyn::Status::Ok);
    model.inertia(0) = load;
    plant.model = &model;
    plant.actuators = &motors;
    f.plant = &plant;
    f.command(0) = volts;
  }
  void advance(double t, double h) {
    const long n = std::lround(t / h);
    for (long k = 0; k < n; ++k) ASSERT_EQ(pardyn::sim::rk4_step(f, double(k) * h, h, x), pardyn::Status::Ok);
  }
  double j_eff() const { return load + p.gear * p.gear * p.J; }
};

TEST(SimMotor, FirstOrderMotorMatchesClosedForm) {
  MotorRig rig;
  rig.p.L = 0;  // no inductance: omega(t) = omega_ss (1 - exp(-t / tau_m))
  rig.p.gear = 3;
  rig.p.b = 1e-5;
  rig.setup(12.0);
  const auto& p = rig.p;
  const double n = p.gear;
  const double omega_ss = p.Kt * 12.0 / (n * (p.Kt * p.Kt + p.R * p.b));
  const double tau_m = rig.j_eff() * p.R / (n * n * (p.Kt * p.Kt + p.R * p.b));
  double t = 0, worst = 0;
  for (int i = 0; i < 20; ++i) {
    rig.advance(0.01, 1e-4);
    t += 0.01;
    worst = std::max(worst, std::fabs(rig.x.qd(0) - omega_ss * (1 - std::exp(-t / tau_m))) / omega_ss);
  }
  rig.advance(20 * tau_m, 1e-4);
  std::printf("[motor] L=0: omega_ss %.6f rad/s (closed form %.6f), tau_m %.5f s, max rel error %.2e\n", rig.x.qd(0),
              omega_ss, tau_m, worst);
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(rig.x.qd(0), omega_ss, 1e-9 * omega_ss);
}

// With inductance the speed is the step response of J L s^2 + (J R + L n^2 b) s + n^2 (Kt^2 + R b).
TEST(SimMotor, SecondOrderMotorMatchesClosedForm) {
  MotorRig rig;  // the paper's Table 3 motor, gear 3, on 2e-3 kg m^2
  rig.p.gear = 3;
  rig.p.b = 2e-5;
  const double volts = 24.0;
  rig.setup(volts);
  const auto& p = rig.p;
  const double n = p.gear, J = rig.j_eff();
  const double a2 = J * p.L, a1 = J * p.R + p.L * n * n * p.b, a0 = n * n * (p.Kt * p.Kt + p.R * p.b);
  const double disc = a1 * a1 - 4 * a2 * a0;
  ASSERT_GT(disc, 0);  // two real poles for these values
  const double l1 = (-a1 + std::sqrt(disc)) / (2 * a2), l2 = (-a1 - std::sqrt(disc)) / (2 * a2);
  const double omega_ss = n * p.Kt * volts / a0;
  const double i_ss = n * p.b * omega_ss / p.Kt;
  auto omega = [&](double t) { return omega_ss * (1 + (l2 * std::exp(l1 * t) - l1 * std::exp(l2 * t)) / (l1 - l2)); };
  double t = 0, worst = 0;
  for (int i = 0; i < 40; ++i) {
    rig.advance(0.005, 5e-5);
    t += 0.005;
    worst = std::max(worst, std::fabs(rig.x.qd(0) - omega(t)) / omega_ss);
  }
  rig.advance(30.0 / -l1, 5e-5);
  std::printf("[motor] L=5mH: poles %.3f, %.3f 1/s (time constant %.5f s), omega_ss %.6f (closed form %.6f), max rel err %.2e\n",
              l1, l2, -1 / l1, rig.x.qd(0), omega_ss, worst);
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(rig.x.qd(0), omega_ss, 1e-8 * omega_ss);
  EXPECT_NEAR(rig.x.current(0), i_ss, 1e-8 + 1e-8 * i_ss);
}

TEST(SimMotor, SupplySaturatesTheVoltage) {
  MotorRig a, b;
  a.p.L = b.p.L = 0;
  a.setup(100.0);
  b.setup(a.p.v_supply);
  a.advance(0.2, 1e-4);
  b.advance(0.2, 1e-4);
  EXPECT_DOUBLE_EQ(a.x.qd(0), b.x.qd(0));
  V1 v;
  a.motors.applied(V1::Constant(-100.0), v);
  EXPECT_DOUBLE_EQ(v(0), -a.p.v_supply);
}

TEST(SimMotor, CommandForTorqueInvertsTheSettledMotor) {
  pardyn::sim::DCMotorParams<double> p;
  p.L = 0;
  p.gear = 7;
  p.b = 3e-5;
  Motors m;
  ASSERT_EQ(Motors::create(p, m), pardyn::Status::Ok);
  const V1 tau = V1::Constant(0.37), qd = V1::Constant(-1.3);
  V1 cmd, out, rate, cur;
  m.command_for_torque(tau, qd, cmd);
  m.rates(cmd, qd, V1::Zero(), out, rate, cur);
  EXPECT_NEAR(out(0), tau(0), 1e-14);
  EXPECT_NEAR(m.armature()(0), 49 * p.J, 1e-18);
}

TEST(SimMotor, InvalidParametersRefused) {
  pardyn::sim::DCMotorParams<double> p;
  Motors m;
  p.R = 0;
  EXPECT_EQ(Motors::create(p, m), pardyn::Status::InvalidParameters);
  p = {};
  p.gear = -1;
  EXPECT_EQ(Motors::create(p, m), pardyn::Status::InvalidParameters);
  p = {};
  p.L = std::nan("");
  EXPECT_EQ(Motors::create(p, m), pardyn::Status::InvalidParameters);
}

}  // namespace
