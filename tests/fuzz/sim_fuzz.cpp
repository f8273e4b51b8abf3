// libFuzzer harness for the simulation layer (docs/robustness.md, "Simulation" and
// "Fuzzing"): DC motor and ideal torque sets with arbitrary parameters, the PID with
// arbitrary gains, limits and errors, the computed-torque and feed-forward controllers, both
// integrator steps with any dt, the references, and a short scenario run on the Delta.
// Asserts: no crash or UB; every Status-returning call gives finite outputs when Ok and
// zeroed ones otherwise; an integrator step leaves the state unchanged when it fails; a
// run never leaves a non-finite state or records a non-finite sample when it ends Ok.
#include <algorithm>

#include "fuzz_common.hpp"
#include "pardyn/sim.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::sim;
using pardyn_fuzz::check_outputs;
using pardyn_fuzz::finite;
using pardyn_fuzz::Reader;

template <class S>
bool same_state(const PlantState<S, 3>& a, const PlantState<S, 3>& b) {
  // Bitwise, so that a NaN state (a caller's) also compares equal to itself.
  return std::memcmp(a.q.data(), b.q.data(), sizeof(S) * 3) == 0 && std::memcmp(a.qd.data(), b.qd.data(), sizeof(S) * 3) == 0 &&
         std::memcmp(a.current.data(), b.current.data(), sizeof(S) * 3) == 0;
}

template <class S>
bool state_finite(const PlantState<S, 3>& x) {
  return finite(x.q) && finite(x.qd) && finite(x.current);
}

// A finite sample and a limit of +-1e30 (the PID's default): a run that ends Ok records
// finite numbers.
template <class S>
struct CheckingSink {
  long n = 0;
  bool all_finite = true;
  bool operator()(const Sample<S, 3>& s) noexcept {
    ++n;
    all_finite = all_finite && finite(s.q) && finite(s.qd) && finite(s.command) && finite(s.applied) && finite(s.tau) &&
                 finite(s.current) && std::isfinite(double(s.t));
    return n < 64;
  }
};

template <class S>
void run(Reader& in, std::uint8_t flags) {
  using Vec = Vec3<S>;
  using Traits = delta::DeltaTraits<S>;
  const bool raw = flags & 2;

  // The mechanism: the default Delta, or one carrying a fuzzed payload.
  delta::DeltaModel<S> m;
  if (flags & 4) {
    delta::DeltaModel<S> heavy;
    if (ok(m.with_payload(in.value<S>(raw, -1, 10), heavy))) m = heavy;
  }

  // Actuators: DC motors with fuzzed parameters, and ideal torque sources.
  DCMotorParams<S> mp;
  if (flags & 8) {
    mp.R = in.value<S>(raw, -0.1, 10);
    mp.L = in.value<S>(raw, -1e-3, 0.05);
    mp.Kt = in.value<S>(raw, -0.01, 0.5);
    mp.J = in.value<S>(raw, -1e-4, 1e-3);
    mp.b = in.value<S>(raw, -1e-3, 1e-2);
    mp.gear = in.value<S>(raw, -1, 100);
    mp.v_supply = in.value<S>(raw, -1, 48);
  }
  DCMotorSet<S, 3> motors;
  const Status mst = DCMotorSet<S, 3>::create(mp, motors);
  if (ok(mst)) PARDYN_FUZZ_CHECK(finite(motors.armature()), "motor armature finite when Ok");
  IdealTorqueSet<S, 3> torques;
  const Vec tau_max = in.vec<S, 3>(raw, -10, 100), arm = in.vec<S, 3>(raw, -1e-3, 1e-2);
  const Status tst = IdealTorqueSet<S, 3>::create(tau_max, arm, torques);

  // Actuator maps: saturation never exceeds the limit; the settled-motor inverse.
  const Vec command = in.vec<S, 3>(raw, -60, 60), qd0 = in.vec<S, 3>(raw, -20, 20), cur0 = in.vec<S, 3>(raw, -30, 30);
  if (ok(mst)) {
    Vec v, tau, rate, used;
    motors.applied(command, v);
    for (int i = 0; i < 3; ++i)
      if (!std::isnan(double(command(i))))
        PARDYN_FUZZ_CHECK(std::abs(double(v(i))) <= double(motors.motor(i).v_supply), "H-bridge saturation");
    motors.rates(command, qd0, cur0, tau, rate, used);
    motors.command_for_torque(command, qd0, v);
  }
  if (ok(tst)) {
    Vec tau;
    torques.applied(command, tau);
    for (int i = 0; i < 3; ++i)
      if (!std::isnan(double(command(i))))
        PARDYN_FUZZ_CHECK(std::abs(double(tau(i))) <= double(torques.tau_max()(i)), "torque saturation");
  }

  // PID: arbitrary gains, period, errors and per-call limits.
  const std::uint8_t kind = in.byte();
  PidGains<S, 3> g;
  g.kp = in.vec<S, 3>(raw, -10, 1000);
  g.ki = in.vec<S, 3>(raw, -10, 1000);
  g.kd = in.vec<S, 3>(raw, -1, 50);
  g.n = in.vec<S, 3>(raw, -10, 1000);
  g.u_max = in.vec<S, 3>(raw, -1, 100);
  g.anti_windup = (kind & 1) ? AntiWindup::BackCalculation : AntiWindup::Clamping;
  g.kaw = in.vec<S, 3>(raw, -1, 100);
  const S dt = in.value<S>(raw, -1e-3, 1e-2);
  Pid<S, 3> pid;
  if (ok(Pid<S, 3>::create(g, dt, pid))) {
    for (int k = 0; k < 4; ++k) {
      const Vec e = in.vec<S, 3>(raw, -10, 10);
      Vec u = Vec::Constant(S(7));
      Status st;
      // Upper bound of the output: u_max, or the per-call hi where it is lower (a window
      // that lies below -u_max is the caller's, e.g. the feed-forward PID's: u = hi then).
      Vec top = g.u_max;
      if (kind & 2) {
        const Vec lo = in.vec<S, 3>(raw, -100, 10), hi = in.vec<S, 3>(raw, -10, 100);
        st = pid.update(e, lo, hi, u);
        for (int i = 0; i < 3; ++i)
          if (hi(i) < top(i)) top(i) = hi(i);
      } else {
        st = pid.update(e, u);
        for (int i = 0; i < 3; ++i)
          if (ok(st)) PARDYN_FUZZ_CHECK(std::abs(double(u(i))) <= double(g.u_max(i)), "pid saturation");
      }
      check_outputs(ok(st), u, "pid output");
      if (ok(st))
        for (int i = 0; i < 3; ++i) PARDYN_FUZZ_CHECK(u(i) <= top(i), "pid upper limit");
      PARDYN_FUZZ_CHECK(finite(pid.integral()), "pid integral stays finite");
    }
  }

  // Model-based controllers on the Delta.
  ControlModel<Traits> cm;
  cm.model = &m;
  cm.armature = motors.armature();
  JointReference<S, 3> ref;
  ref.q = in.vec<S, 3>(raw, -0.5, 1.5);
  ref.qd = in.vec<S, 3>(raw, -5, 5);
  ref.qdd = in.vec<S, 3>(raw, -50, 50);
  const Vec q = in.vec<S, 3>(raw, -0.5, 1.5), qd = in.vec<S, 3>(raw, -5, 5);
  ComputedTorqueGains<S, 3> cg;
  cg.kp = in.vec<S, 3>(raw, -10, 1e4);
  cg.kd = in.vec<S, 3>(raw, -10, 300);
  cg.ki = in.vec<S, 3>(raw, -10, 1e4);
  if (ok(mst)) {
    ComputedTorque<Traits, DCMotorSet<S, 3>> ct;
    if (ok(ComputedTorque<Traits, DCMotorSet<S, 3>>::create(cm, motors, cg, dt, ct))) {
      for (int k = 0; k < 2; ++k) {
        Vec u = Vec::Constant(S(7));
        const Status st = ct.update(S(0), q, qd, ref, u);
        check_outputs(ok(st), u, "computed torque command");
        PARDYN_FUZZ_CHECK(finite(ct.integral()), "computed torque integral stays finite");
      }
    }
    FeedForwardPid<Traits, DCMotorSet<S, 3>> ff;
    if (ok(FeedForwardPid<Traits, DCMotorSet<S, 3>>::create(cm, motors, g, dt, ff))) {
      Vec u = Vec::Constant(S(7));
      const Status st = ff.update(S(0), q, qd, ref, u);
      check_outputs(ok(st), u, "feed-forward PID command");
    }
  }

  // Integrator steps and a short run of the closed loop.
  Plant<Traits, DCMotorSet<S, 3>> plant;
  plant.model = &m;
  plant.actuators = &motors;
  plant.joint_damping = in.vec<S, 3>(raw, -0.01, 0.1);
  PlantState<S, 3> x;
  x.q = q;
  x.qd = qd;
  x.current = cur0;
  const S h = in.value<S>(raw, -1e-3, 1e-2);
  if (ok(mst)) {
    HeldCommandDynamics<Traits, DCMotorSet<S, 3>> f;
    f.plant = &plant;
    f.command = command;
    for (int method = 0; method < 2; ++method) {
      PlantState<S, 3> y = x;
      const Status st = integrate_step(method ? Integrator::RK4 : Integrator::SemiImplicitEuler, f, S(0), h, y);
      if (ok(st)) {
        PARDYN_FUZZ_CHECK(state_finite(y), "integrator: finite state when Ok");
      } else {
        PARDYN_FUZZ_CHECK(same_state(x, y), "integrator: state unchanged on failure");
      }
      PlantRate<S, 3> r;
      r.qdd.setConstant(S(7));
      r.current_rate.setConstant(S(7));
      const Status fs = f(S(0), x, r);
      check_outputs(ok(fs), r.qdd, "plant qdd");
      check_outputs(ok(fs), r.current_rate, "plant current rate");
    }

    RunSettings<S> rs;
    rs.dt = h;
    rs.t0 = in.value<S>(raw, -1, 1);
    rs.steps = long(in.byte() % 12);
    rs.control_every = 1 + in.byte() % 3;
    rs.record_every = 1 + in.byte() % 3;
    rs.integrator = (kind & 4) ? Integrator::RK4 : Integrator::SemiImplicitEuler;
    StepReference<S, 3> step;
    step.q_initial = q;
    step.q_final = ref.q;
    step.t_step = in.value<S>(raw, -0.01, 0.02);
    PidController<S, 3> pc;
    if (ok(PidController<S, 3>::create(g, dt, pc))) {
      PlantState<S, 3> y = x;
      CheckingSink<S> sink;
      const RunResult res = sim::run(plant, pc, step, rs, y, sink);
      if (state_finite(x)) PARDYN_FUZZ_CHECK(state_finite(y), "run: the state stays finite");
      if (ok(res.status)) PARDYN_FUZZ_CHECK(sink.all_finite, "run Ok: finite samples");
      PARDYN_FUZZ_CHECK(res.steps >= 0 && res.steps <= rs.steps, "run: step count");
    }
    // A sampled reference read at arbitrary times (before, after, NaN, huge).
    S samples[6] = {q(0), q(1), q(2), ref.q(0), ref.q(1), ref.q(2)};
    SampledReference<S, 3> sr;
    sr.q = samples;
    sr.count = 2;
    sr.t0 = rs.t0;
    sr.dt = in.value<S>(raw, -1e-3, 1e-2);
    JointReference<S, 3> out;
    const Status st = sr(in.value<S>(raw, -1, 1), out);
    if (ok(st)) {
      PARDYN_FUZZ_CHECK(std::memcmp(out.q.data(), samples, sizeof(S) * 3) == 0 ||
                            std::memcmp(out.q.data(), samples + 3, sizeof(S) * 3) == 0,
                        "sampled reference returns one of its samples");
    } else {
      check_outputs(false, out.q, "sampled reference");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  if (flags & 1) run<float>(in, flags); else run<double>(in, flags);
  return 0;
}
