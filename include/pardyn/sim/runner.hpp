#pragma once
// The scenario runner: a plant (mechanism + actuators + joint damping), a controller, a
// reference and a sink, stepped at a fixed period. Every control_every integration steps
// the reference is sampled and the controller updated; its command is held over the steps
// in between (zero-order hold). Every record_every steps, and at the end, one Sample goes
// to the sink. No heap; the caller instantiates the template with its own types.
//   Controller: Status update(const S& t, const Vec& q, const Vec& qd, const JointReference&, Vec& command)
//   Reference:  Status operator()(const S& t, JointReference&)
//   TaskMap:    bool operator()(const Model&, const JointVector& q, Vec3& x)   (optional)
#include "pardyn/sim/integrators.hpp"
#include "pardyn/sim/plant.hpp"
#include "pardyn/sim/sinks.hpp"

namespace pardyn {
namespace sim {

template <class S>
struct RunSettings {
  S dt = S(1e-3);           // integration step [s]
  S t0 = S(0);              // time of the initial state [s]
  long steps = 1000;        // integration steps
  int control_every = 1;    // control period = control_every * dt
  int record_every = 1;     // one sample every record_every steps (and the final state)
  Integrator integrator = Integrator::RK4;
};

struct RunResult {
  Status status = Status::Ok;  // first failure of the reference, controller or plant
  long steps = 0;              // integration steps completed
  long samples = 0;            // samples the sink accepted
  bool sink_full = false;      // the sink refused a sample (the run went on)
};

// No task-space output.
struct NoTaskMap {
  template <class M, class V, class X>
  bool operator()(const M&, const V&, X&) const noexcept { return false; }
};

template <class Traits, class Actuators, class Controller, class Reference, class Sink, class TaskMap = NoTaskMap>
RunResult run(const Plant<Traits, Actuators>& plant, Controller& controller, const Reference& reference,
              const RunSettings<typename Traits::Scalar>& rs, PlantState<typename Traits::Scalar, Traits::kDof>& state,
              Sink& sink, const TaskMap& task = TaskMap()) noexcept {
  using S = typename Traits::Scalar;
  constexpr int N = Traits::kDof;
  RunResult res;
  if (!plant.model || !plant.actuators || !(rs.dt > S(0)) || !pardyn::detail::is_finite(rs.dt) ||
      !pardyn::detail::is_finite(rs.t0) || rs.steps < 0 || rs.control_every < 1 ||
      rs.record_every < 1) {
    res.status = Status::InvalidParameters;
    return res;
  }
  // A non-finite initial state is a broken sensor or a caller's bug: no sample is made of it.
  if (!(pardyn::detail::all_finite(state.q) && pardyn::detail::all_finite(state.qd) &&
        pardyn::detail::all_finite(state.current))) {
    res.status = Status::NonFiniteInput;
    return res;
  }
  HeldCommandDynamics<Traits, Actuators> dyn;
  dyn.plant = &plant;
  JointReference<S, N> ref;
  PlantOutputs<S, N> out;
  Sample<S, N> smp;
  for (long k = 0;; ++k) {
    const S t = rs.t0 + S(k) * rs.dt;
    if (k % rs.control_every == 0) {
      Status st = reference(t, ref);
      if (ok(st)) st = controller.update(t, state.q, state.qd, ref, dyn.command);
      if (ok(st) && !pardyn::detail::all_finite(dyn.command)) st = Status::NonFiniteInput;
      if (!ok(st)) { dyn.command.setZero(); res.status = st; break; }
    }
    if (k % rs.record_every == 0 || k == rs.steps) {
      plant_outputs(plant, state, dyn.command, out);
      // A finite state whose actuator outputs overflow (a current of 1e300 A) ends the run.
      if (!(pardyn::detail::all_finite(out.tau) && pardyn::detail::all_finite(out.current) &&
            pardyn::detail::all_finite(out.applied) && pardyn::detail::is_finite(t))) {
        res.status = Status::NonFiniteInput;
        break;
      }
      smp.t = t;
      smp.q = state.q;
      smp.qd = state.qd;
      smp.q_ref = ref.q;
      smp.qd_ref = ref.qd;
      smp.command = dyn.command;
      smp.applied = out.applied;
      smp.tau = out.tau;
      smp.current = out.current;
      smp.has_x = task(*plant.model, state.q, smp.x);
      if (!smp.has_x) smp.x.setZero();
      smp.has_x_ref = ref.has_x;
      smp.x_ref = ref.x;
      if (sink(smp)) ++res.samples;
      else res.sink_full = true;
    }
    if (k == rs.steps) break;
    const Status st = integrate_step(rs.integrator, dyn, t, rs.dt, state);
    if (!ok(st)) { res.status = st; break; }
    res.steps = k + 1;
  }
  return res;
}

}  // namespace sim
}  // namespace pardyn
