// The simulation layer (include/pardyn/sim/) against bad and edge input: each TEST is a row
// of docs/robustness.md, "Simulation". The plant is the default Delta (brinker2015).
#include <cmath>
#include <cstring>
#include <limits>

#include "pardyn/sim.hpp"
#include "robustness/robustness_helpers.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::sim;
using pardyn_test::all_finite;
using pardyn_test::all_zero;
using V = Vec3<double>;
using Traits = delta::DeltaTraits<double>;
using Motors = DCMotorSet<double, 3>;
using Torques = IdealTorqueSet<double, 3>;
using Pid3 = Pid<double, 3>;
using PidC3 = PidController<double, 3>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kMax = std::numeric_limits<double>::max();

bool bit_equal(const PlantState<double, 3>& a, const PlantState<double, 3>& b) {
  return std::memcmp(a.q.data(), b.q.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.qd.data(), b.qd.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.current.data(), b.current.data(), sizeof(double) * 3) == 0;
}

// A Delta at rest at the centre of its workspace, driven by motors or torque sources.
struct Rig {
  delta::DeltaModel<double> m;
  Motors motors;
  Torques torques;
  Plant<Traits, Motors> plant;
  Plant<Traits, Torques> tplant;
  PlantState<double, 3> x;
  Rig() {
    DCMotorParams<double> mp;
    mp.gear = 30;
    EXPECT_EQ(Motors::create(mp, motors), Status::Ok);
    EXPECT_EQ(Torques::create(V::Constant(kInf), V::Constant(1e-3), torques), Status::Ok);
    plant.model = &m;
    plant.actuators = &motors;
    tplant.model = &m;
    tplant.actuators = &torques;
    EXPECT_EQ(delta::inverse_kinematics(m, V(0.05, -0.03, -0.8), x.q), Status::Ok);
  }
};

// The controller a broken upstream would be: a constant command.
struct ConstantCommand {
  V u = V::Zero();
  Status update(const double&, const V&, const V&, const JointReference<double, 3>&, V& command) noexcept {
    command = u;
    return Status::Ok;
  }
};

struct HoldReference {
  Status operator()(const double&, JointReference<double, 3>& r) const noexcept {
    r = JointReference<double, 3>();
    return Status::Ok;
  }
};

struct FiniteSink {
  long n = 0;
  bool finite = true;
  bool operator()(const Sample<double, 3>& s) noexcept {
    ++n;
    finite = finite && all_finite(s.q) && all_finite(s.qd) && all_finite(s.tau) && all_finite(s.current) &&
             all_finite(s.command) && std::isfinite(s.t);
    return true;
  }
};

// Motor parameters that describe no motor, and a reflected inertia n^2 J that overflows:
// refused at configuration, the set left as it was.
TEST(SimEdge, MotorInvalidParametersAreRefused) {
  Rig rig;
  const V arm = rig.motors.armature();
  for (int field = 0; field < 7; ++field)
    for (double bad : {0.0, -1.0, -1e-300, kNaN, kInf, -kInf}) {
      DCMotorParams<double> p;
      double* f[7] = {&p.R, &p.L, &p.Kt, &p.J, &p.b, &p.gear, &p.v_supply};
      *f[field] = bad;
      const bool allowed_zero = bad == 0.0 && (field == 1 || field == 3 || field == 4);  // L, J, b may be 0
      EXPECT_EQ(Motors::create(p, rig.motors), allowed_zero ? Status::Ok : Status::InvalidParameters)
          << field << " " << bad;
      if (!allowed_zero) {
        EXPECT_TRUE(rig.motors.armature() == arm);
      }
      DCMotorParams<double> mp;
      mp.gear = 30;
      ASSERT_EQ(Motors::create(mp, rig.motors), Status::Ok);
    }
  DCMotorParams<double> p;
  p.gear = 1e200;  // n^2 J = 1e396
  EXPECT_EQ(Motors::create(p, rig.motors), Status::InvalidParameters);
  EXPECT_TRUE(rig.motors.armature() == arm);
  EXPECT_EQ(Torques::create(V(1, 1, 0), V::Zero(), rig.torques), Status::InvalidParameters);
  EXPECT_EQ(Torques::create(V(1, 1, kNaN), V::Zero(), rig.torques), Status::InvalidParameters);
  EXPECT_EQ(Torques::create(V(1, 1, 1), V(0, 0, -1), rig.torques), Status::InvalidParameters);
  EXPECT_EQ(Torques::create(V(1, 1, 1), V(0, 0, kInf), rig.torques), Status::InvalidParameters);
}

// Saturation holds for every command, inf and the largest double included; a NaN command
// is no voltage: the step that would apply it fails with NonFiniteInput, state unchanged.
TEST(SimEdge, SaturationHoldsForAnyCommandAndNaNStopsTheStep) {
  Rig rig;
  V v;
  for (double c : {kInf, -kInf, kMax, -kMax, 1e30, -25.0, 25.0}) {
    rig.motors.applied(V::Constant(c), v);
    EXPECT_LE(v.cwiseAbs().maxCoeff(), 24.0) << c;
    EXPECT_EQ(v(0), c > 0 ? 24.0 : -24.0);
  }
  rig.torques.applied(V(kMax, -kMax, 3), v);
  EXPECT_EQ(v, V(kMax, -kMax, 3));  // tau_max = inf: no limit, but finite in, finite out
  for (int which = 0; which < 2; ++which) {
    HeldCommandDynamics<Traits, Motors> f;
    f.plant = &rig.plant;
    f.command = V(1, kNaN, 1);
    PlantState<double, 3> y = rig.x;
    EXPECT_EQ(integrate_step(which ? Integrator::RK4 : Integrator::SemiImplicitEuler, f, 0.0, 1e-3, y),
              Status::NonFiniteInput);
    EXPECT_TRUE(bit_equal(y, rig.x));
  }
}

// A tiny inductance makes L di/dt overflow: the plant's right-hand side is NonFiniteInput
// with both rates zero (it was Ok with an infinite current rate).
TEST(SimEdge, OverflowingCurrentRateIsNonFinite) {
  Rig rig;
  DCMotorParams<double> p;
  p.L = 1e-320;  // denormal, legal (>= 0)
  ASSERT_EQ(Motors::create(p, rig.motors), Status::Ok);
  HeldCommandDynamics<Traits, Motors> f;
  f.plant = &rig.plant;
  f.command = V(24, 24, 24);
  PlantRate<double, 3> r;
  EXPECT_EQ(f(0.0, rig.x, r), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(r.qdd));
  EXPECT_TRUE(all_zero(r.current_rate));
}

// PID gains: NaN/inf are NonFiniteInput, a filter gain kd n or pole n dt beyond the scalar's
// range InvalidParameters (it was accepted and gave NaN at the first change of error).
TEST(SimEdge, PidRefusesNonFiniteAndOverflowingGains) {
  using G = PidGains<double, 3>;
  Pid<double, 3> pid;
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int field = 0; field < 5; ++field) {
      G g = G::uniform(10, 1, 0.1, 100, 24);
      V* f[5] = {&g.kp, &g.ki, &g.kd, &g.n, &g.kaw};
      (*f[field])(1) = bad;
      EXPECT_EQ(Pid3::create(g, 1e-3, pid), Status::NonFiniteInput) << field;
    }
    EXPECT_EQ(Pid3::create(G::uniform(10, 1, 0.1, 100, 24), bad, pid), Status::NonFiniteInput);
  }
  EXPECT_EQ(Pid3::create(G::uniform(10, 1, 0.1, 100, kNaN), 1e-3, pid), Status::InvalidParameters);
  EXPECT_EQ(Pid3::create(G::uniform(10, 1, 1e200, 1e200, 24), 1e-3, pid), Status::InvalidParameters);
  EXPECT_EQ(Pid3::create(G::uniform(10, 1, 0.1, 1e300, 24), 1e10, pid), Status::InvalidParameters);
  EXPECT_EQ(Pid3::create(G::uniform(10, 1, 0.1, 100, 24), -1e-3, pid), Status::InvalidParameters);
  // u_max = inf is legal (no saturation).
  EXPECT_EQ(Pid3::create(G::uniform(10, 1, 0.1, 100, kInf), 1e-3, pid), Status::Ok);
}

// A NaN/inf error sample, or one whose law overflows (kp e, the integral, the filtered
// derivative), gives NonFiniteInput and u = 0, and leaves the PID's state as it was: the
// controller continues bit-identically to a twin that never saw the bad sample (before,
// u was NaN and the integral stayed NaN for the rest of the run).
TEST(SimEdge, PidBadSampleIsRefusedWithoutPoisoningItsState) {
  for (AntiWindup aw : {AntiWindup::Clamping, AntiWindup::BackCalculation}) {
    PidGains<double, 3> g = PidGains<double, 3>::uniform(1e300, 1e300, 0.1, 100, 24);
    g.anti_windup = aw;
    g.kaw.setConstant(5);
    Pid<double, 3> a, b;
    ASSERT_EQ(Pid3::create(g, 1e-3, a), Status::Ok);
    ASSERT_EQ(Pid3::create(g, 1e-3, b), Status::Ok);
    V ua, ub;
    ASSERT_EQ(a.update(V(1e-300, 0, 0), ua), Status::Ok);
    ASSERT_EQ(b.update(V(1e-300, 0, 0), ub), Status::Ok);
    for (const V& bad : {V(kNaN, 0, 0), V(0, kInf, 0), V(0, 0, 1e10) /* kp e = 1e310 */}) {
      ua.setConstant(7);
      EXPECT_EQ(a.update(bad, ua), Status::NonFiniteInput);
      EXPECT_TRUE(all_zero(ua));
      EXPECT_TRUE(all_finite(a.integral()));
    }
    for (int k = 0; k < 5; ++k) {
      const V e(1e-300 * k, -2e-300, 3e-301);
      ASSERT_EQ(a.update(e, ua), Status::Ok);
      ASSERT_EQ(b.update(e, ub), Status::Ok);
      EXPECT_TRUE(pardyn_test::bit_equal(ua, ub));
      EXPECT_TRUE(pardyn_test::bit_equal(a.integral(), b.integral()));
    }
  }
  // A NaN setpoint reaches the PID controller as a NaN error: the same.
  PidController<double, 3> pc;
  ASSERT_EQ(PidC3::create(PidGains<double, 3>::uniform(10, 1, 0.1, 100, 24), 1e-3, pc), Status::Ok);
  JointReference<double, 3> ref;
  ref.q = V(0.1, kNaN, 0.2);
  V u = V::Constant(7);
  EXPECT_EQ(pc.update(0.0, V::Zero(), V::Zero(), ref, u), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(u));
}

// Integrator steps: h <= 0, NaN or inf is InvalidParameters (it integrated backwards, or
// gave NaN); a finite h so large that the state overflows is NonFiniteInput. The state is
// unchanged on every failure.
TEST(SimEdge, IntegratorRefusesBadStepsAndKeepsTheState) {
  Rig rig;
  rig.x.qd = V(10, -10, 10);
  HeldCommandDynamics<Traits, Motors> f;
  f.plant = &rig.plant;
  for (Integrator method : {Integrator::SemiImplicitEuler, Integrator::RK4}) {
    for (double h : {0.0, -0.0, -1e-3, -kInf, kNaN, kInf}) {
      PlantState<double, 3> y = rig.x;
      EXPECT_EQ(integrate_step(method, f, 0.0, h, y), Status::InvalidParameters) << h;
      EXPECT_TRUE(bit_equal(y, rig.x));
    }
    PlantState<double, 3> y = rig.x;
    EXPECT_EQ(integrate_step(method, f, 0.0, kMax, y), Status::NonFiniteInput);
    EXPECT_TRUE(bit_equal(y, rig.x));
    EXPECT_EQ(integrate_step(method, f, 0.0, 1e-4, y), Status::Ok);  // an ordinary step still works
    EXPECT_TRUE(all_finite(y.q) && all_finite(y.qd));
  }
  // The runner refuses the same periods, and a non-finite start time, before any step.
  ConstantCommand c;
  FiniteSink sink;
  for (double dt : {0.0, -1e-3, kNaN, kInf}) {
    RunSettings<double> rs;
    rs.dt = dt;
    PlantState<double, 3> y = rig.x;
    const RunResult r = run(rig.plant, c, HoldReference(), rs, y, sink);
    EXPECT_EQ(r.status, Status::InvalidParameters);
    EXPECT_EQ(r.steps, 0);
    EXPECT_TRUE(bit_equal(y, rig.x));
  }
  RunSettings<double> rs;
  rs.t0 = kNaN;
  PlantState<double, 3> y = rig.x;
  EXPECT_EQ(run(rig.plant, c, HoldReference(), rs, y, sink).status, Status::InvalidParameters);
  EXPECT_EQ(sink.n, 0);
}

// A run pushed out of the workspace by a huge constant torque: it stops at the first step
// whose state has no pose (Unreachable) or is singular (Singular), keeps the last valid
// state (finite, FK Ok) and recorded only finite samples.
TEST(SimEdge, RunLeavingTheWorkspaceStopsCleanly) {
  Rig rig;
  ConstantCommand c;
  c.u = V(400, 400, 400);  // N m on every arm, downwards: the arms swing through full stretch
  FiniteSink sink;
  RunSettings<double> rs;
  rs.steps = 20000;
  const RunResult r = run(rig.tplant, c, HoldReference(), rs, rig.x, sink);
  EXPECT_TRUE(r.status == Status::Unreachable || r.status == Status::Singular) << to_string(r.status);
  EXPECT_LT(r.steps, rs.steps);
  EXPECT_GT(r.steps, 0);
  EXPECT_TRUE(sink.finite);
  EXPECT_TRUE(all_finite(rig.x.q) && all_finite(rig.x.qd));
  V p;
  EXPECT_EQ(delta::forward_kinematics(rig.m, rig.x.q, p), Status::Ok);
}

// A state at (or, by the caller's threshold, near) a singularity: the plant's dynamics are
// Singular, the run stops at its first step and the state is unchanged; a state with no pose
// at all is Unreachable.
TEST(SimEdge, RunFromASingularOrImpossibleStateStopsAtOnce) {
  Rig rig;
  ConstantCommand c;
  FiniteSink sink;
  RunSettings<double> rs;
  rig.tplant.options.tol.min_serial = 0.999;  // every pose of this robot is closer than that
  PlantState<double, 3> y = rig.x;
  RunResult r = run(rig.tplant, c, HoldReference(), rs, y, sink);
  EXPECT_EQ(r.status, Status::Singular);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(bit_equal(y, rig.x));
  rig.tplant.options.tol = delta::Tolerances<double>();
  y.q = V(3, 0, 0);  // the three spheres do not meet
  V p;
  ASSERT_EQ(delta::forward_kinematics(rig.m, y.q, p), Status::Unreachable);
  const PlantState<double, 3> y0 = y;
  r = run(rig.tplant, c, HoldReference(), rs, y, sink);
  EXPECT_EQ(r.status, Status::Unreachable);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(bit_equal(y, y0));
  // A non-finite initial state (sim_fuzz, seed 1: qd = inf with steps = 0 returned Ok and
  // recorded a sample with NaN torques) is refused before any sample.
  for (int steps : {0, 10}) {
    for (int field = 0; field < 3; ++field) {
      PlantState<double, 3> z = rig.x;
      (field == 0 ? z.q : field == 1 ? z.qd : z.current)(1) = field == 1 ? kInf : kNaN;
      FiniteSink fresh;
      RunSettings<double> rz;
      rz.steps = steps;
      r = run(rig.plant, c, HoldReference(), rz, z, fresh);
      EXPECT_EQ(r.status, Status::NonFiniteInput);
      EXPECT_EQ(r.steps, 0);
      EXPECT_EQ(fresh.n, 0);
    }
  }
  // A finite state whose actuator outputs overflow (a current of 1.8e308 A through n Kt = 1.5)
  // ends the run at once, unrecorded.
  PlantState<double, 3> z = rig.x;
  z.current.setConstant(kMax);
  FiniteSink fresh;
  r = run(rig.plant, c, HoldReference(), rs, z, fresh);
  EXPECT_EQ(r.status, Status::NonFiniteInput);
  EXPECT_EQ(fresh.n, 0);
  EXPECT_TRUE(fresh.finite);
}

// A controller that returns Ok with a non-finite command (a caller's own controller) does not
// reach the plant: the run stops with NonFiniteInput.
TEST(SimEdge, RunRefusesANonFiniteCommandFromAnyController) {
  Rig rig;
  ConstantCommand c;
  c.u = V(0, kNaN, 0);
  FiniteSink sink;
  RunSettings<double> rs;
  PlantState<double, 3> y = rig.x;
  const RunResult r = run(rig.plant, c, HoldReference(), rs, y, sink);
  EXPECT_EQ(r.status, Status::NonFiniteInput);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(sink.n, 0);
  EXPECT_TRUE(bit_equal(y, rig.x));
}

// Model-based controllers: a torque the actuator's inverse cannot express (tau / (n Kt)
// overflows) gives NonFiniteInput and a zero command (it was Ok with an infinite command);
// NaN in the reference or the measured state likewise.
TEST(SimEdge, ModelBasedControllersRefuseUnrepresentableCommands) {
  Rig rig;
  DCMotorParams<double> p;
  p.Kt = 1e-300;
  p.gear = 1e-10;
  ASSERT_EQ(Motors::create(p, rig.motors), Status::Ok);
  ControlModel<Traits> cm;
  cm.model = &rig.m;
  JointReference<double, 3> ref;
  ref.q = rig.x.q;
  ComputedTorque<Traits, Motors> ct;
  ASSERT_EQ((ComputedTorque<Traits, Motors>::create(cm, rig.motors, ComputedTorqueGains<double, 3>(), 1e-3, ct)), Status::Ok);
  FeedForwardPid<Traits, Motors> ff;
  ASSERT_EQ((FeedForwardPid<Traits, Motors>::create(cm, rig.motors, PidGains<double, 3>::uniform(10, 1, 0.1, 100, 24),
                                                    1e-3, ff)),
            Status::Ok);
  V u = V::Constant(7);
  EXPECT_EQ(ct.update(0.0, rig.x.q, rig.x.qd, ref, u), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(u));
  u.setConstant(7);
  EXPECT_EQ(ff.update(0.0, rig.x.q, rig.x.qd, ref, u), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(u));

  DCMotorParams<double> sane;
  sane.gear = 30;
  ASSERT_EQ(Motors::create(sane, rig.motors), Status::Ok);
  EXPECT_EQ(ct.update(0.0, rig.x.q, rig.x.qd, ref, u), Status::Ok);
  EXPECT_TRUE(all_finite(u));
  for (int k = 0; k < 3; ++k) {
    JointReference<double, 3> bad = ref;
    bad.q(k) = kNaN;
    bad.qdd((k + 1) % 3) = kInf;
    u.setConstant(7);
    EXPECT_NE(ct.update(0.0, rig.x.q, rig.x.qd, bad, u), Status::Ok);
    EXPECT_TRUE(all_zero(u));
    u.setConstant(7);
    EXPECT_NE(ff.update(0.0, rig.x.q, rig.x.qd, bad, u), Status::Ok);
    EXPECT_TRUE(all_zero(u));
  }
  EXPECT_TRUE(all_finite(ct.integral()));
}

// A negative, NaN or infinite payload is refused when the model is built; the plant never
// sees it. A payload that makes the platform enormous but finite still gives finite torques
// or a clean failure.
TEST(SimEdge, NegativeOrNonFinitePayloadIsRefused) {
  Rig rig;
  delta::DeltaModel<double> heavy;
  for (double pay : {-1.0, -1e-300, kNaN, kInf})
    EXPECT_NE(rig.m.with_payload(pay, heavy), Status::Ok) << pay;
  ASSERT_EQ(rig.m.with_payload(1e300, heavy), Status::Ok);
  rig.tplant.model = &heavy;
  HeldCommandDynamics<Traits, Torques> f;
  f.plant = &rig.tplant;
  PlantRate<double, 3> r;
  const Status st = f(0.0, rig.x, r);
  if (ok(st)) {
    EXPECT_TRUE(all_finite(r.qdd));
  } else {
    EXPECT_TRUE(all_zero(r.qdd));
  }
}

// A sampled reference read at any time: before the start the first sample, after the end
// (even (t - t0) / dt = 1e300, which a long cannot hold) the last, NaN time NonFiniteInput,
// and a NaN or infinite t0 / dt InvalidParameters (the conversion of 1e300 or NaN to a
// long was undefined behaviour).
TEST(SimEdge, SampledReferenceAtAnyTime) {
  const double q[6] = {1, 2, 3, 4, 5, 6};
  SampledReference<double, 3> sr;
  sr.q = q;
  sr.count = 2;
  sr.dt = 1e-3;
  JointReference<double, 3> out;
  for (double t : {-kMax, -1.0, 0.0, 0.9e-3}) {
    ASSERT_EQ(sr(t, out), Status::Ok) << t;
    EXPECT_EQ(out.q, V(1, 2, 3)) << t;
  }
  for (double t : {1e-3, 1.0, 1e300, kMax}) {
    ASSERT_EQ(sr(t, out), Status::Ok) << t;
    EXPECT_EQ(out.q, V(4, 5, 6)) << t;
  }
  for (double t : {kNaN, kInf, -kInf}) {
    EXPECT_EQ(sr(t, out), Status::NonFiniteInput);
    EXPECT_TRUE(all_zero(out.q));
  }
  sr.dt = 1e-300;
  ASSERT_EQ(sr(1.0, out), Status::Ok);  // (t - t0) / dt = 1e300
  EXPECT_EQ(out.q, V(4, 5, 6));
  for (double bad : {kNaN, kInf}) {
    sr.dt = bad;
    EXPECT_EQ(sr(0.0, out), Status::InvalidParameters);
    sr.dt = 1e-3;
    sr.t0 = bad;
    EXPECT_EQ(sr(0.0, out), Status::InvalidParameters);
    sr.t0 = 0;
  }
}

}  // namespace
