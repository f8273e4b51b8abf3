// The scenario runner on the RUU Delta with three DC motors: sinks, failure reporting,
// power balance of the whole loop, PID vs computed torque, float instantiation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "pardyn/sim.hpp"
#include "robots.hpp"

namespace {

using pardyn::Vec3;
using Traits = pardyn::delta::DeltaTraits<double>;
using Motors = pardyn::sim::DCMotorSet<double, 3>;
using Pid3 = pardyn::sim::PidController<double, 3>;
using Ct3 = pardyn::sim::ComputedTorque<Traits, Motors>;
using Ff3 = pardyn::sim::FeedForwardPid<Traits, Motors>;
using PidF = pardyn::sim::PidController<float, 3>;
using Circle = pardyn::sim::DeltaPlatformReference<double, pardyn::sim::CirclePath<double>>;

// The example's setup: Table 3 motors behind a 30:1 gear, the paper's PID gains acting on
// the motor angle (x 30 at the joint), joint damping 0.01 N m s/rad.
struct Rig {
  pardyn::delta::DeltaModel<double> m;
  Motors motors;
  pardyn::sim::Plant<Traits, Motors> plant;
  pardyn::sim::PlantState<double, 3> x;
  Circle circle;
  explicit Rig(double payload, double damping = 0.01) : m(simtest::model(simtest::ruu_params(payload))) {
    pardyn::sim::DCMotorParams<double> mp;
    mp.gear = 30;
    EXPECT_EQ(Motors::create(mp, motors), pardyn::Status::Ok);
    plant.model = &m;
    plant.actuators = &motors;
    plant.joint_damping.setConstant(damping);
    circle.model = &m;
    circle.path.radius = 0.1;
  }
  // At rest at the workspace centre, holding current flowing.
  Vec3<double> start_at_rest() {
    EXPECT_EQ(pardyn::delta::inverse_kinematics(m, circle.path.centre, x.q), pardyn::Status::Ok);
    x.qd.setZero();
    Vec3<double> tg, v;
    EXPECT_EQ(pardyn::delta::gravity_torques(m, x.q, tg), pardyn::Status::Ok);
    motors.command_for_torque(tg, Vec3<double>::Zero(), v);
    x.current = v / motors.motor(0).R;
    return v;
  }
  pardyn::sim::PidController<double, 3> pid() {
    pardyn::sim::PidController<double, 3> c;
    EXPECT_EQ(Pid3::create(
                  pardyn::sim::PidGains<double, 3>::uniform(5 * 30, 30 * 30, 0.1 * 30, 300, 24), 1e-3, c),
              pardyn::Status::Ok);
    return c;
  }
};

struct Tracking {
  double rms = 0, max = 0;
  long n = 0;
  bool operator()(const pardyn::sim::Sample<double, 3>& s) {
    if (s.t > 1.0) {
      const double e = (s.x - s.x_ref).norm();
      rms += e * e;
      max = std::max(max, e);
      ++n;
    }
    return true;
  }
  double rms_value() const { return std::sqrt(rms / double(n)); }
};

TEST(SimRunner, BufferSinkLayoutAndCapacity) {
  Rig rig(0);
  auto pid = rig.pid();
  pid.pid().set_integral(rig.start_at_rest());
  pardyn::sim::RunSettings<double> rs;
  rs.steps = 100;
  rs.record_every = 10;
  std::vector<double> t(8), q(24), x(24), xr(24);
  pardyn::sim::BufferSink<double, 3> sink;
  sink.t = t.data();
  sink.q = q.data();
  sink.x = x.data();
  sink.x_ref = xr.data();
  sink.capacity = 8;
  const auto r = pardyn::sim::run(rig.plant, pid, rig.circle, rs, rig.x, sink, pardyn::sim::DeltaPlatformPoint<double>());
  EXPECT_EQ(r.status, pardyn::Status::Ok);
  EXPECT_EQ(r.steps, 100);
  EXPECT_EQ(r.samples, 8);  // 11 offered (0, 10, ..., 100), 8 kept
  EXPECT_TRUE(r.sink_full);
  EXPECT_NEAR(t[7], 0.07, 1e-12);
  Vec3<double> p;
  ASSERT_EQ(pardyn::delta::forward_kinematics(rig.m, Vec3<double>(q[21], q[22], q[23]), p), pardyn::Status::Ok);
  EXPECT_NEAR(p.x(), x[21], 1e-14);
  EXPECT_NEAR(p.z(), x[23], 1e-14);
  EXPECT_NEAR(xr[2], -0.2944106, 1e-12);
}

TEST(SimRunner, FixedSeriesAndFinalSample) {
  Rig rig(0);
  auto pid = rig.pid();
  pid.pid().set_integral(rig.start_at_rest());
  pardyn::sim::RunSettings<double> rs;
  rs.steps = 25;
  rs.record_every = 10;
  auto series = std::make_unique<pardyn::sim::FixedSeries<double, 3, 16>>();
  const auto r = pardyn::sim::run(rig.plant, pid, rig.circle, rs, rig.x, *series);
  EXPECT_EQ(r.samples, 4);  // 0, 10, 20 and the final state at 25
  EXPECT_NEAR(series->samples[3].t, 0.025, 1e-12);
  EXPECT_EQ(series->samples[3].q, rig.x.q);
}

TEST(SimRunner, UnreachableReferenceStopsTheRun) {
  Rig rig(0);
  auto pid = rig.pid();
  rig.start_at_rest();
  rig.circle.path.radius = 5.0;
  pardyn::sim::NullSink sink;
  pardyn::sim::RunSettings<double> rs;
  const auto r = pardyn::sim::run(rig.plant, pid, rig.circle, rs, rig.x, sink);
  EXPECT_EQ(r.status, pardyn::Status::Unreachable);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(pardyn::detail::all_finite(rig.x.q));
}

// d/dt (T + U + sum L i^2 / 2) = sum (V i - R i^2 - n^2 b qd^2 - b_joint qd^2), integrated over
// each held-voltage step by the trapezoid rule on 0.1 ms samples.
TEST(SimRunner, PowerBalanceOfMotorsAndMechanism) {
  Rig rig(5.0, 0.05);
  pardyn::sim::DCMotorParams<double> mp;
  mp.gear = 30;
  mp.b = 2e-5;
  ASSERT_EQ(Motors::create(mp, rig.motors), pardyn::Status::Ok);
  auto pid = rig.pid();
  pid.pid().set_integral(rig.start_at_rest());
  pardyn::sim::RunSettings<double> rs;
  rs.dt = 1e-4;
  rs.steps = 20000;
  std::vector<pardyn::sim::Sample<double, 3>> samples;
  samples.reserve(size_t(rs.steps) + 1);
  auto keep = [&](const pardyn::sim::Sample<double, 3>& s) {
    samples.push_back(s);
    return true;
  };
  pardyn::sim::CallbackSink<decltype(keep)> sink{keep};
  const auto r = pardyn::sim::run(rig.plant, pid, rig.circle, rs, rig.x, sink);
  ASSERT_EQ(r.status, pardyn::Status::Ok);
  auto stored = [&](const pardyn::sim::Sample<double, 3>& s) {
    double T = 0;
    EXPECT_EQ(pardyn::sim::kinetic_energy<Traits>(rig.m, {}, s.q, s.qd, rig.motors.armature(), T), pardyn::Status::Ok);
    return T + simtest::potential_energy(rig.m, s.q) + 0.5 * mp.L * s.current.squaredNorm();
  };
  const double bj = rig.plant.joint_damping(0), n2b = mp.gear * mp.gear * mp.b;
  auto loss = [&](const pardyn::sim::Sample<double, 3>& s) {
    return mp.R * s.current.squaredNorm() + (n2b + bj) * s.qd.squaredNorm();
  };
  double work = 0, dissipated = 0, flow = 0;
  for (size_t k = 0; k + 1 < samples.size(); ++k) {
    const auto &a = samples[k], &b = samples[k + 1];
    work += 0.5 * rs.dt * a.applied.dot(a.current + b.current);  // voltage held over the step
    dissipated += 0.5 * rs.dt * (loss(a) + loss(b));
    flow += 0.5 * rs.dt * (a.applied.cwiseAbs().dot(a.current.cwiseAbs()) + a.applied.cwiseAbs().dot(b.current.cwiseAbs()));
  }
  const double change = stored(samples.back()) - stored(samples.front());
  const double residual = change - (work - dissipated);
  std::printf("[power] 2 s circle, 5 kg: dE = %.6f J, work in %.6f J, losses %.6f J, residual %.2e J (%.2e of energy flow %.3f J)\n",
              change, work, dissipated, residual, std::fabs(residual) / flow, flow);
  EXPECT_LT(std::fabs(residual), 1e-6 * flow);
}

TEST(SimRunner, ComputedTorqueTracksBetterThanPidUnderPayload) {
  const double payload = 10.0;
  Rig rig(payload);
  pardyn::sim::RunSettings<double> rs;
  rs.steps = 6000;
  auto pid = rig.pid();
  pid.pid().set_integral(rig.start_at_rest());
  Tracking e_pid;
  auto r = pardyn::sim::run(rig.plant, pid, rig.circle, rs, rig.x, e_pid, pardyn::sim::DeltaPlatformPoint<double>());
  ASSERT_EQ(r.status, pardyn::Status::Ok);

  pardyn::sim::ControlModel<Traits> cm;
  cm.model = &rig.m;  // knows the payload
  cm.armature = rig.motors.armature();
  cm.joint_damping = rig.plant.joint_damping;
  pardyn::sim::ComputedTorque<Traits, Motors> ct;
  ASSERT_EQ(Ct3::create(
                cm, rig.motors, pardyn::sim::ComputedTorqueGains<double, 3>::from_bandwidth(30, 1), 1e-3, ct),
            pardyn::Status::Ok);
  rig.start_at_rest();
  Tracking e_ct;
  r = pardyn::sim::run(rig.plant, ct, rig.circle, rs, rig.x, e_ct, pardyn::sim::DeltaPlatformPoint<double>());
  ASSERT_EQ(r.status, pardyn::Status::Ok);
  std::printf("[runner] %g kg circle after 1 s: PID rms %.3e m max %.3e m; computed torque rms %.3e m max %.3e m\n", payload,
              e_pid.rms_value(), e_pid.max, e_ct.rms_value(), e_ct.max);
  EXPECT_LT(e_ct.rms_value(), 0.2 * e_pid.rms_value());
  EXPECT_LT(e_pid.rms_value(), 0.05);  // PID does track, just less well
}

TEST(SimRunner, PidHoldsAPointWithZeroSteadyError) {
  Rig rig(8.0);
  auto pid = rig.pid();  // integral not preset: the robot sags, then recovers
  rig.start_at_rest();
  pardyn::sim::StepReference<double, 3> step;
  step.q_initial = step.q_final = rig.x.q;
  pardyn::sim::RunSettings<double> rs;
  rs.steps = 15000;
  const Vec3<double> target = rig.x.q;
  double sag = 0, late = 0;
  auto watch = [&](const pardyn::sim::Sample<double, 3>& s) {
    const double e = (s.q - target).cwiseAbs().maxCoeff();
    sag = std::max(sag, e);
    if (s.t > 14.0) late = std::max(late, e);
    return true;
  };
  pardyn::sim::CallbackSink<decltype(watch)> sink{watch};
  const auto r = pardyn::sim::run(rig.plant, pid, step, rs, rig.x, sink);
  ASSERT_EQ(r.status, pardyn::Status::Ok);
  std::printf("[runner] PID hold at 8 kg: largest sag %.3e rad, error after 14 s %.3e rad\n", sag, late);
  EXPECT_GT(sag, 1e-3);
  EXPECT_LT(late, 1e-3 * sag);
}

TEST(SimRunner, FloatInstantiation) {
  using TF = pardyn::delta::DeltaTraits<float>;
  using MF = pardyn::sim::DCMotorSet<float, 3>;
  const auto m = simtest::model(simtest::ruu_params(0)).cast<float>();
  pardyn::sim::DCMotorParams<float> mp;
  mp.gear = 30.f;
  MF motors;
  ASSERT_EQ(MF::create(mp, motors), pardyn::Status::Ok);
  pardyn::sim::Plant<TF, MF> plant;
  plant.model = &m;
  plant.actuators = &motors;
  pardyn::sim::PidController<float, 3> pid;
  ASSERT_EQ(PidF::create(
                pardyn::sim::PidGains<float, 3>::uniform(150.f, 900.f, 3.f, 300.f, 24.f), 1e-3f, pid),
            pardyn::Status::Ok);
  pardyn::sim::DeltaPlatformReference<float, pardyn::sim::CirclePath<float>> ref;
  ref.model = &m;
  ref.path.radius = 0.1f;
  pardyn::sim::PlantState<float, 3> x;
  ASSERT_EQ(pardyn::delta::inverse_kinematics(m, ref.path.centre, x.q), pardyn::Status::Ok);
  pardyn::sim::RunSettings<float> rs;
  rs.steps = 2000;
  pardyn::sim::NullSink sink;
  const auto r = pardyn::sim::run(plant, pid, ref, rs, x, sink);
  EXPECT_EQ(r.status, pardyn::Status::Ok);
  Vec3<float> p;
  ASSERT_EQ(pardyn::delta::forward_kinematics(m, x.q, p), pardyn::Status::Ok);
  EXPECT_LT(std::fabs(p.z() - ref.path.centre.z()), 0.05f);
}

}  // namespace
