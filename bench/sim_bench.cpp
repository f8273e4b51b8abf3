// Google Benchmark of the simulation layer (docs/performance.md, "Simulation"): one
// simulated second of the RUU Delta's three-motor closed loop at 1 kHz, against real time.
// The counter sim_s_per_s is simulated seconds per wall-clock second (the real-time factor).
#include <benchmark/benchmark.h>

#include <cmath>

#include "pardyn/delta.hpp"
#include "pardyn/sim.hpp"

namespace {

using pardyn::Vec3;
using Traits = pardyn::delta::DeltaTraits<double>;
using Motors = pardyn::sim::DCMotorSet<double, 3>;
using Circle = pardyn::sim::DeltaPlatformReference<double, pardyn::sim::CirclePath<double>>;
constexpr double kPi = 3.14159265358979323846;

// The example's robot (docs/simulation.md): RUU Delta, 3 kg payload, Table 3 motors at 30:1,
// the paper's PID gains on the motor angle, the Eq. 25 circle of radius 0.1 m.
struct Loop {
  pardyn::delta::DeltaModel<double> m;
  Motors motors;
  pardyn::sim::Plant<Traits, Motors> plant;
  Circle circle;
  pardyn::sim::PlantState<double, 3> x0;
  Vec3<double> v_hold = Vec3<double>::Zero();

  Loop() {
    pardyn::delta::DeltaParams<double> p;
    p.R = 0.46072 * std::sqrt(3.0) / 6;
    p.r = 0.1645 / std::sqrt(3.0);
    p.L = 0.292;
    p.l = 0.372;
    p.gamma = Vec3<double>(-kPi / 2, kPi / 6, 5 * kPi / 6);
    p.m1 = 0.38278;
    p.m2 = 2 * 0.33927;
    p.mP = 0.75751 + 3.0;
    pardyn::delta::apply_default_inertia(p);
    (void)pardyn::delta::DeltaModel<double>::create(p, m);
    pardyn::sim::DCMotorParams<double> mp;
    mp.gear = 30;
    (void)Motors::create(mp, motors);
    plant.model = &m;
    plant.actuators = &motors;
    plant.joint_damping.setConstant(0.01);
    circle.model = &m;
    circle.path.radius = 0.1;
    (void)pardyn::delta::inverse_kinematics(m, circle.path.centre, x0.q);
    Vec3<double> tg;
    (void)pardyn::delta::gravity_torques(m, x0.q, tg);
    motors.command_for_torque(tg, Vec3<double>::Zero(), v_hold);
    x0.current = v_hold / mp.R;
  }
};

const Loop& loop() {
  static const Loop l;
  return l;
}

void one_second(benchmark::State& st, pardyn::sim::Integrator method, int controller) {
  const Loop& l = loop();
  pardyn::sim::RunSettings<double> rs;
  rs.dt = 1e-3;
  rs.steps = 1000;
  rs.integrator = method;
  pardyn::sim::NullSink sink;
  pardyn::sim::PidController<double, 3> pid;
  (void)pardyn::sim::PidController<double, 3>::create(
      pardyn::sim::PidGains<double, 3>::uniform(5 * 30, 30 * 30, 0.1 * 30, 300, 24), rs.dt, pid);
  pardyn::sim::ControlModel<Traits> cm;
  cm.model = &l.m;
  cm.armature = l.motors.armature();
  cm.joint_damping = l.plant.joint_damping;
  pardyn::sim::ComputedTorque<Traits, Motors> ct;
  (void)pardyn::sim::ComputedTorque<Traits, Motors>::create(
      cm, l.motors, pardyn::sim::ComputedTorqueGains<double, 3>::from_bandwidth(30, 1), rs.dt, ct);
  for (auto _ : st) {
    pardyn::sim::PlantState<double, 3> x = l.x0;
    pardyn::sim::RunResult r;
    if (controller == 0) {
      pid.reset();
      pid.pid().set_integral(l.v_hold);
      r = pardyn::sim::run(l.plant, pid, l.circle, rs, x, sink);
    } else {
      ct.reset();
      r = pardyn::sim::run(l.plant, ct, l.circle, rs, x, sink);
    }
    if (!pardyn::ok(r.status)) st.SkipWithError("run failed");
    benchmark::DoNotOptimize(x);
  }
  st.counters["sim_s_per_s"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["steps_per_s"] = benchmark::Counter(1000.0 * double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_OneSecond_PID_RK4(benchmark::State& st) { one_second(st, pardyn::sim::Integrator::RK4, 0); }
void BM_OneSecond_PID_SemiImplicitEuler(benchmark::State& st) { one_second(st, pardyn::sim::Integrator::SemiImplicitEuler, 0); }
void BM_OneSecond_ComputedTorque_RK4(benchmark::State& st) { one_second(st, pardyn::sim::Integrator::RK4, 1); }
BENCHMARK(BM_OneSecond_PID_RK4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OneSecond_PID_SemiImplicitEuler)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OneSecond_ComputedTorque_RK4)->Unit(benchmark::kMicrosecond);

// The pieces: one loaded forward dynamics (mass matrix + bias + Cholesky) and one RK4 step.
void BM_LoadedForwardDynamics(benchmark::State& st) {
  const Loop& l = loop();
  const Vec3<double> qd(0.3, -0.2, 0.1), tau(-8, -7, -9);
  Vec3<double> qdd;
  for (auto _ : st) {
    benchmark::DoNotOptimize(pardyn::sim::loaded_forward_dynamics<Traits>(l.m, {}, l.x0.q, qd, tau, l.motors.armature(), qdd));
    benchmark::DoNotOptimize(qdd);
  }
}
BENCHMARK(BM_LoadedForwardDynamics)->Unit(benchmark::kNanosecond);

void BM_Rk4Step(benchmark::State& st) {
  const Loop& l = loop();
  pardyn::sim::HeldCommandDynamics<Traits, Motors> f;
  f.plant = &l.plant;
  f.command = l.v_hold;
  for (auto _ : st) {
    pardyn::sim::PlantState<double, 3> x = l.x0;
    benchmark::DoNotOptimize(pardyn::sim::rk4_step(f, 0.0, 1e-3, x));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Rk4Step)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
