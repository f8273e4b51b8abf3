// Simulation bindings: pardyn._core.simulate_delta, the engine of pardyn.sim (docs/simulation.md).
// One closed-loop run of a Delta (given as Delta.to_dict()) with DC motors or ideal torque
// sources, a PID / feed-forward PID / computed-torque controller and a sampled joint or
// platform reference; the loop runs in C++ (pardyn::sim::run) with the GIL released and
// writes straight into NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>

#include "pardyn/delta.hpp"
#include "pardyn/sim.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

namespace dl = pardyn::delta;
namespace ps = pardyn::sim;
using V3 = pardyn::Vec3<double>;
using Traits = dl::DeltaTraits<double>;
using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;

// One number (bool, str, None and arrays of several values refused with a TypeError naming it).
double number(py::handle o, const std::string& name) {
  if (o.is_none() || py::isinstance<py::bool_>(o) || py::isinstance<py::str>(o) ||
      !(py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) || py::hasattr(o, "__float__")))
    throw py::type_error("simulate: " + name + " must be a number, got " + py::repr(o).cast<std::string>());
  try {
    return o.cast<double>();
  } catch (const std::exception&) {  // an array of two numbers has __float__; 2**2000 overflows
    throw py::type_error("simulate: " + name + " must be one number, got " + py::repr(o).cast<std::string>());
  }
}
double num(const py::dict& d, const char* key, double fallback) {
  return d.contains(key) && !d[key].is_none() ? number(d[key], key) : fallback;
}

// A scalar (broadcast to the three joints) or three values, not NaN (inf only where allowed:
// the "no limit" defaults of u_max and tau_max).
V3 vec3(py::handle o, const char* name, bool allow_inf = false) {
  Arr a;
  bool real = true;
  if (py::isinstance<py::str>(o) || py::isinstance<py::bool_>(o) || o.is_none()) real = false;
  if (real) {
    py::array any = py::array::ensure(o);
    if (!any) PyErr_Clear();
    if (!any || any.dtype().kind() == 'c' || any.dtype().kind() == 'U' || any.dtype().kind() == 'S' ||
        any.dtype().kind() == 'V' || any.dtype().kind() == 'O')
      real = false;
  }
  if (real) {
    try {
      a = py::cast<Arr>(o);
    } catch (const std::exception&) {
      real = false;
    }
  }
  if (!real) throw py::type_error(std::string("simulate: ") + name + " must be a number or three numbers, got " +
                                  py::repr(o).cast<std::string>());
  V3 v;
  if (a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == 1)) v = V3::Constant(a.data()[0]);
  else if (a.ndim() == 1 && a.shape(0) == 3) v = V3(a.at(0), a.at(1), a.at(2));
  else throw py::value_error(std::string("simulate: ") + name + " must be a number or three numbers");
  for (int i = 0; i < 3; ++i)
    if (std::isnan(v(i)) || (!allow_inf && !std::isfinite(v(i))))
      throw py::value_error(std::string("simulate: ") + name + (allow_inf ? " must not be NaN" : " must be finite"));
  return v;
}
V3 vec3(const py::dict& d, const char* key, double fallback, bool allow_inf = false) {
  return d.contains(key) && !d[key].is_none() ? vec3(d[key], key, allow_inf) : V3::Constant(fallback);
}

dl::DeltaParams<double> params_from(const py::dict& d, double payload) {
  dl::DeltaParams<double> p;
  for (const char* key : {"R", "r", "L", "l", "m1", "m2", "mP"})
    if (!d.contains(key)) throw py::value_error(std::string("simulate: robot must be Delta.to_dict(), it has no ") + key);
  p.R = number(d["R"], "R");
  p.r = number(d["r"], "r");
  p.L = number(d["L"], "L");
  p.l = number(d["l"], "l");
  p.m1 = number(d["m1"], "m1");
  p.m2 = number(d["m2"], "m2");
  p.mP = number(d["mP"], "mP") + payload;
  dl::apply_default_inertia(p);
  p.c1 = num(d, "c1", p.c1);
  p.I1 = num(d, "I1", p.I1);
  p.Im = num(d, "Im", 0.0);
  p.mE = num(d, "mE", 0.0);
  p.w = num(d, "w", p.w);
  p.g0 = num(d, "g", 9.81);
  if (d.contains("gamma") && !d["gamma"].is_none()) p.gamma = vec3(d["gamma"], "gamma");
  if (d.contains("rP") && !d["rP"].is_none()) p.rP = vec3(d["rP"], "rP");
  return p;
}

dl::DeltaModel<double> model_from(const py::dict& d, double payload, const char* what) {
  if (!std::isfinite(payload) || payload < 0) throw py::value_error(std::string("simulate: ") + what + " must be >= 0");
  dl::DeltaModel<double> m;
  const pardyn::Status st = dl::DeltaModel<double>::create(params_from(d, payload), m);
  if (!pardyn::ok(st)) throw py::value_error(std::string("simulate: invalid robot (") + pardyn::to_string(st) + ")");
  return m;
}

dl::DynamicsOptions<double> options_from(const py::object& forearm) {
  dl::DynamicsOptions<double> opt;
  if (py::isinstance<py::str>(forearm)) {
    const std::string s = forearm.cast<std::string>();
    if (s == "complete") opt.forearm = dl::ForearmModel<double>::complete();
    else if (s == "A") opt.forearm = dl::ForearmModel<double>::model_A();
    else if (s == "B") opt.forearm = dl::ForearmModel<double>::model_B();
    else throw py::value_error("simulate: model must be \"complete\", \"A\", \"B\" or nu1 in [0, 1]");
  } else {
    const double nu1 = number(forearm, "model (\"complete\", \"A\", \"B\" or nu1 in [0, 1])");
    if (!(nu1 >= 0 && nu1 <= 1)) throw py::value_error("simulate: model nu1 must be in [0, 1]");
    opt.forearm = dl::ForearmModel<double>::simplified(nu1);
  }
  return opt;
}

ps::PidGains<double, 3> pid_gains(const py::dict& g) {
  ps::PidGains<double, 3> out;
  out.kp = vec3(g, "kp", 0);
  out.ki = vec3(g, "ki", 0);
  out.kd = vec3(g, "kd", 0);
  out.n = vec3(g, "n", 100);
  out.u_max = vec3(g, "u_max", std::numeric_limits<double>::infinity(), true);
  out.kaw = vec3(g, "kaw", 0);
  if (g.contains("anti_windup") && !py::isinstance<py::str>(g["anti_windup"]))
    throw py::type_error("simulate: anti_windup must be \"clamping\" or \"back_calculation\"");
  const std::string aw = g.contains("anti_windup") ? g["anti_windup"].cast<std::string>() : "clamping";
  if (aw == "clamping") out.anti_windup = ps::AntiWindup::Clamping;
  else if (aw == "back_calculation") out.anti_windup = ps::AntiWindup::BackCalculation;
  else throw py::value_error("simulate: anti_windup must be \"clamping\" or \"back_calculation\"");
  return out;
}

// The recorded time series are allocated up front (11 arrays of 3 doubles per sample): a
// bound that keeps a mistyped duration from asking for terabytes.
constexpr long kMaxSamples = 10000000;

Arr rows(py::ssize_t n, py::ssize_t w) { return w == 1 ? Arr({n}) : Arr({n, w}); }

struct Inputs {
  dl::DeltaModel<double> plant_model, control_model;
  dl::DynamicsOptions<double> options;
  V3 joint_damping;
  std::string controller;
  py::dict gains;
  bool preload = true;
  V3 q0;
  ps::RunSettings<double> rs;
  Arr ref_q, ref_qd, ref_qdd, ref_x;
  bool has_x = false;
  double ref_dt = 1e-3;
};

template <class Actuators>
py::dict run_with(const Inputs& in, const Actuators& act, const V3& armature) {
  ps::Plant<Traits, Actuators> plant;
  plant.model = &in.plant_model;
  plant.options = in.options;
  plant.actuators = &act;
  plant.joint_damping = in.joint_damping;

  ps::SampledReference<double, 3> ref;
  ref.q = in.ref_q.data();
  ref.qd = in.ref_qd.data();
  ref.qdd = in.ref_qdd.data();
  ref.x = in.has_x ? in.ref_x.data() : nullptr;
  ref.count = long(in.ref_q.shape(0));
  ref.dt = in.ref_dt;
  ref.t0 = in.rs.t0;

  // Initial state: at rest at q0; with preload, the motors already carry the holding
  // current and the PID integral the holding command (a bumpless start).
  ps::PlantState<double, 3> x;
  x.q = in.q0;
  V3 tau_g = V3::Zero(), hold = V3::Zero();
  if (in.preload) {
    const pardyn::Status st = dl::gravity_torques(in.plant_model, in.q0, tau_g, in.options);
    if (!pardyn::ok(st)) throw py::value_error(std::string("simulate: start configuration: ") + pardyn::to_string(st));
    act.command_for_torque(tau_g, V3::Zero(), hold);
    V3 t, r;
    act.rates(hold, V3::Zero(), V3::Zero(), t, r, x.current);
  }

  const double dt_c = in.rs.dt * in.rs.control_every;
  ps::ControlModel<Traits> cm;
  cm.model = &in.control_model;
  cm.options = in.options;
  cm.armature = armature;
  cm.joint_damping = in.joint_damping;

  const long capacity = in.rs.steps / in.rs.record_every + 2;
  Arr t({py::ssize_t(capacity)});
  Arr q = rows(capacity, 3), qd = rows(capacity, 3), q_ref = rows(capacity, 3), qd_ref = rows(capacity, 3),
      command = rows(capacity, 3), applied = rows(capacity, 3), tau = rows(capacity, 3), current = rows(capacity, 3),
      p = rows(capacity, 3), p_ref = rows(capacity, 3);
  ps::BufferSink<double, 3> sink;
  sink.t = t.mutable_data();
  sink.q = q.mutable_data();
  sink.qd = qd.mutable_data();
  sink.q_ref = q_ref.mutable_data();
  sink.qd_ref = qd_ref.mutable_data();
  sink.command = command.mutable_data();
  sink.applied = applied.mutable_data();
  sink.tau = tau.mutable_data();
  sink.current = current.mutable_data();
  sink.x = p.mutable_data();
  sink.x_ref = p_ref.mutable_data();
  sink.capacity = capacity;

  ps::RunResult res;
  const ps::DeltaPlatformPoint<double> task;
  if (in.controller == "pid") {
    ps::PidController<double, 3> c;
    if (!pardyn::ok(ps::PidController<double, 3>::create(pid_gains(in.gains), dt_c, c)))
      throw py::value_error("simulate: invalid PID gains");
    if (in.preload) c.pid().set_integral(hold);
    py::gil_scoped_release nogil;
    res = ps::run(plant, c, ref, in.rs, x, sink, task);
  } else if (in.controller == "feedforward_pid") {
    ps::FeedForwardPid<Traits, Actuators> c;
    if (!pardyn::ok(ps::FeedForwardPid<Traits, Actuators>::create(cm, act, pid_gains(in.gains), dt_c, c)))
      throw py::value_error("simulate: invalid PID gains");
    py::gil_scoped_release nogil;
    res = ps::run(plant, c, ref, in.rs, x, sink, task);
  } else if (in.controller == "computed_torque") {
    ps::ComputedTorqueGains<double, 3> g;
    g.kp = vec3(in.gains, "kp", 400);
    g.kd = vec3(in.gains, "kd", 40);
    g.ki = vec3(in.gains, "ki", 0);
    ps::ComputedTorque<Traits, Actuators> c;
    if (!pardyn::ok(ps::ComputedTorque<Traits, Actuators>::create(cm, act, g, dt_c, c)))
      throw py::value_error("simulate: invalid computed-torque gains");
    py::gil_scoped_release nogil;
    res = ps::run(plant, c, ref, in.rs, x, sink, task);
  } else {
    throw py::value_error("simulate: controller must be \"pid\", \"feedforward_pid\" or \"computed_torque\"");
  }
  const py::ssize_t n = py::ssize_t(sink.size);
  auto cut = [n](Arr& a) { a.resize(a.ndim() == 1 ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{n, 3}); return a; };
  return py::dict("t"_a = cut(t), "q"_a = cut(q), "qd"_a = cut(qd), "q_ref"_a = cut(q_ref), "qd_ref"_a = cut(qd_ref),
                  "command"_a = cut(command), "applied"_a = cut(applied), "tau"_a = cut(tau), "current"_a = cut(current),
                  "p"_a = cut(p), "p_ref"_a = cut(p_ref), "status"_a = std::string(pardyn::to_string(res.status)),
                  "steps"_a = res.steps, "tau_gravity_start"_a = std::vector<double>{tau_g(0), tau_g(1), tau_g(2)});
}

Arr checked_rows(const py::object& o, const char* name, py::ssize_t n) {
  Arr a;
  py::array any = py::array::ensure(o);
  if (!any) PyErr_Clear();
  bool real = any && any.dtype().kind() != 'c' && any.dtype().kind() != 'U' && any.dtype().kind() != 'S' &&
              any.dtype().kind() != 'V' && any.dtype().kind() != 'O';
  try {
    if (real) a = py::cast<Arr>(o);
  } catch (const std::exception&) {
    real = false;
  }
  if (!real) throw py::type_error(std::string("simulate: ") + name + " must be an array of real numbers");
  if (a.ndim() != 2 || a.shape(1) != 3 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string("simulate: ") + name + " must have shape (K, 3) like the others");
  const double* v = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(v[i]))
      throw py::value_error(std::string("simulate: ") + name + ": sample " + std::to_string(i / 3) + " is not finite");
  return a;
}

py::dict simulate_delta(const py::dict& robot, double payload, const py::object& model, const py::object& motors,
                        const py::object& tau_max, const py::object& joint_damping, const std::string& controller,
                        const py::dict& gains, const py::object& controller_payload, const std::string& reference,
                        const py::object& r0, const py::object& r1, const py::object& r2, double ref_dt,
                        const py::object& q0, bool preload, double dt, long steps, int control_every, int record_every,
                        const std::string& integrator) {
  Inputs in;
  in.plant_model = model_from(robot, payload, "payload");
  in.control_model =
      model_from(robot, controller_payload.is_none() ? payload : number(controller_payload, "controller_payload"),
                 "controller_payload");
  in.options = options_from(model);
  in.joint_damping = vec3(joint_damping, "joint_damping");
  if (!(in.joint_damping.minCoeff() >= 0)) throw py::value_error("simulate: joint_damping must be >= 0");
  in.controller = controller;
  in.gains = gains;
  in.preload = preload;
  if (!(dt > 0) || !std::isfinite(dt) || steps < 0 || control_every < 1 || record_every < 1 || !(ref_dt > 0) ||
      !std::isfinite(ref_dt))
    throw py::value_error("simulate: dt and ref_dt must be > 0, steps >= 0, control_every and record_every >= 1");
  in.rs.dt = dt;
  in.rs.steps = steps;
  in.rs.control_every = control_every;
  in.rs.record_every = record_every;
  if (steps / record_every > kMaxSamples)
    throw py::value_error("simulate: steps / record_every must be at most " + std::to_string(kMaxSamples) +
                          " recorded samples; raise record_every or shorten the run");
  if (integrator == "rk4") in.rs.integrator = ps::Integrator::RK4;
  else if (integrator == "semi_implicit_euler") in.rs.integrator = ps::Integrator::SemiImplicitEuler;
  else throw py::value_error("simulate: integrator must be \"rk4\" or \"semi_implicit_euler\"");
  in.ref_dt = ref_dt;

  Arr a0 = checked_rows(r0, "reference", -1);
  const py::ssize_t K = a0.shape(0);
  if (K < 1) throw py::value_error("simulate: the reference needs at least one sample");
  Arr a1 = checked_rows(r1, "reference rates", K), a2 = checked_rows(r2, "reference accelerations", K);
  if (reference == "joint") {
    in.ref_q = a0;
    in.ref_qd = a1;
    in.ref_qdd = a2;
  } else if (reference == "platform") {
    in.ref_q = rows(K, 3);
    in.ref_qd = rows(K, 3);
    in.ref_qdd = rows(K, 3);
    in.ref_x = a0;
    in.has_x = true;
    double *q = in.ref_q.mutable_data(), *qd = in.ref_qd.mutable_data(), *qdd = in.ref_qdd.mutable_data();
    const double *p = a0.data(), *pd = a1.data(), *pdd = a2.data();
    for (py::ssize_t k = 0; k < K; ++k) {
      dl::DeltaMotion<double> mo;
      const pardyn::Status st = dl::motion_from_platform(in.control_model, V3(p[3 * k], p[3 * k + 1], p[3 * k + 2]),
                                                         V3(pd[3 * k], pd[3 * k + 1], pd[3 * k + 2]),
                                                         V3(pdd[3 * k], pdd[3 * k + 1], pdd[3 * k + 2]), mo);
      if (!pardyn::ok(st))
        throw py::value_error("simulate: reference sample " + std::to_string(k) + ": " + pardyn::to_string(st));
      for (int j = 0; j < 3; ++j) {
        q[3 * k + j] = mo.pose.theta(j);
        qd[3 * k + j] = mo.thetad(j);
        qdd[3 * k + j] = mo.thetadd(j);
      }
    }
  } else {
    throw py::value_error("simulate: reference must be \"joint\" or \"platform\"");
  }
  in.q0 = q0.is_none() ? V3(in.ref_q.at(0, 0), in.ref_q.at(0, 1), in.ref_q.at(0, 2)) : vec3(q0, "q0");

  if (motors.is_none()) {
    ps::IdealTorqueSet<double, 3> act;
    if (!pardyn::ok(ps::IdealTorqueSet<double, 3>::create(vec3(tau_max, "tau_max", true), V3::Zero(), act)))
      throw py::value_error("simulate: tau_max must be > 0");
    return run_with(in, act, act.armature());
  }
  if (!py::isinstance<py::dict>(motors)) throw py::type_error("simulate: motors must be a dict of DCMotor fields or None");
  const py::dict md = motors.cast<py::dict>();
  ps::DCMotorParams<double> mp;
  mp.R = num(md, "R", mp.R);
  mp.L = num(md, "L", mp.L);
  mp.Kt = num(md, "Kt", mp.Kt);
  mp.J = num(md, "J", mp.J);
  mp.b = num(md, "b", mp.b);
  mp.gear = num(md, "gear", mp.gear);
  mp.v_supply = num(md, "v_supply", mp.v_supply);
  ps::DCMotorSet<double, 3> act;
  if (!pardyn::ok(ps::DCMotorSet<double, 3>::create(mp, act)))
    throw py::value_error("simulate: invalid motor (R, Kt, gear, v_supply > 0; L, J, b >= 0)");
  return run_with(in, act, act.armature());
}

}  // namespace

void bind_sim(py::module_& m) {
  m.def("simulate_delta", &simulate_delta, "robot"_a, "payload"_a, "model"_a, "motors"_a, "tau_max"_a,
        "joint_damping"_a, "controller"_a, "gains"_a, "controller_payload"_a, "reference"_a, "r0"_a, "r1"_a, "r2"_a,
        "ref_dt"_a, "q0"_a, "preload"_a, "dt"_a, "steps"_a, "control_every"_a, "record_every"_a, "integrator"_a,
        "One closed-loop run of a Delta; use pardyn.sim.simulate.");
}
