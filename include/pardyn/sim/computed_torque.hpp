#pragma once
// Model-based controllers built on a family's own inverse dynamics (Traits::efforts), so
// that the same kernels that run in firmware tell how much a model buys
// (docs/simulation.md, "Controllers"). Both turn the torque they want into an actuator
// command through the actuator set's command_for_torque (a DC motor: the voltage that gives
// that torque once the current settles).
//   FeedForwardPid:  tau_ff = M(q_r) qdd_r + h(q_r, qd_r) + a o qdd_r + b o qd_r along the
//                    reference, command = PID(q_r - q) + command_for_torque(tau_ff, qd_r).
//   ComputedTorque:  v = qdd_r + kd (qd_r - qd) + kp (q_r - q) + ki int(q_r - q),
//                    tau = M(q) v + h(q, qd) + a o v + b o qd, command = command_for_torque(tau, qd).
// The model (its payload, its forearm approximation) is the controller's belief and may
// differ from the plant's.
#include "pardyn/core/joint_space.hpp"
#include "pardyn/sim/pid.hpp"

namespace pardyn {
namespace sim {

template <class Traits>
struct ControlModel {
  using Vec = Vector<typename Traits::Scalar, Traits::kDof>;
  const typename Traits::Model* model = nullptr;  // not owned
  typename Traits::Options options{};
  Vec armature = Vec::Zero();       // reflected rotor inertia the controller assumes
  Vec joint_damping = Vec::Zero();  // joint damping the controller compensates
};

namespace detail {
// tau = M(q) qdd + h(q, qd) + a o qdd + b o qd from the family's inverse dynamics.
template <class Traits>
Status model_torque(const ControlModel<Traits>& cm, const typename Traits::JointVector& q,
                    const typename Traits::JointVector& qd, const typename Traits::JointVector& qdd,
                    typename Traits::JointVector& tau) noexcept {
  const Status st = inverse_dynamics_joint<Traits>(*cm.model, q, qd, qdd, tau, cm.options);
  if (!ok(st)) return st;
  tau += cm.armature.cwiseProduct(qdd) + cm.joint_damping.cwiseProduct(qd);
  return Status::Ok;
}
}  // namespace detail

template <class Traits, class Actuators>
class FeedForwardPid {
 public:
  using S = typename Traits::Scalar;
  static constexpr int N = Traits::kDof;
  using Vec = Vector<S, N>;

  static Status create(const ControlModel<Traits>& cm, const Actuators& act, const PidGains<S, N>& g, const S& dt,
                       FeedForwardPid& out) noexcept {
    if (!cm.model) return Status::InvalidParameters;
    out.cm_ = cm;
    out.act_ = &act;
    return Pid<S, N>::create(g, dt, out.pid_);
  }
  void reset() noexcept { pid_.reset(); }
  Pid<S, N>& pid() noexcept { return pid_; }

  Status update(const S& /*t*/, const Vec& q, const Vec& /*qd*/, const JointReference<S, N>& ref, Vec& command) noexcept {
    Vec tau_ff, u_ff, u_fb;
    const Status st = detail::model_torque<Traits>(cm_, ref.q, ref.qd, ref.qdd, tau_ff);
    if (!ok(st)) { command.setZero(); return st; }
    act_->command_for_torque(tau_ff, ref.qd, u_ff);
    // A torque the actuator's inverse cannot express (tau / gear overflows) is no command.
    if (!pardyn::detail::all_finite(u_ff)) { command.setZero(); return Status::NonFiniteInput; }
    // Anti-windup on the saturation of the sum: the PID's share is limited to what the
    // actuator has left beside the feed-forward.
    const Vec lim = act_->command_limit();
    const Status fb = pid_.update(ref.q - q, -lim - u_ff, lim - u_ff, u_fb);
    command = u_ff + u_fb;
    if (!ok(fb) || !pardyn::detail::all_finite(command)) {
      command.setZero();
      return ok(fb) ? Status::NonFiniteInput : fb;
    }
    return Status::Ok;
  }

 private:
  ControlModel<Traits> cm_;
  const Actuators* act_ = nullptr;
  Pid<S, N> pid_;
};

template <class S, int N>
struct ComputedTorqueGains {
  using Vec = Vector<S, N>;
  Vec kp = Vec::Constant(S(400));  // [1/s^2]
  Vec kd = Vec::Constant(S(40));   // [1/s]
  Vec ki = Vec::Zero();            // [1/s^3]
  // Natural frequency w [rad/s] and damping ratio z of the error dynamics
  // e'' + kd e' + kp e (+ ki int e) = 0 with ki = 0: kp = w^2, kd = 2 z w.
  static ComputedTorqueGains from_bandwidth(const S& w, const S& z) noexcept {
    ComputedTorqueGains g;
    g.kp.setConstant(w * w);
    g.kd.setConstant(S(2) * z * w);
    g.ki.setZero();
    return g;
  }
};

template <class Traits, class Actuators>
class ComputedTorque {
 public:
  using S = typename Traits::Scalar;
  static constexpr int N = Traits::kDof;
  using Vec = Vector<S, N>;

  static Status create(const ControlModel<Traits>& cm, const Actuators& act, const ComputedTorqueGains<S, N>& g,
                       const S& dt, ComputedTorque& out) noexcept {
    if (!cm.model) return Status::InvalidParameters;
    if (!(pardyn::detail::all_finite(g.kp) && pardyn::detail::all_finite(g.kd) && pardyn::detail::all_finite(g.ki) && pardyn::detail::is_finite(dt)))
      return Status::NonFiniteInput;
    if (!(dt > S(0))) return Status::InvalidParameters;
    out.cm_ = cm;
    out.act_ = &act;
    out.g_ = g;
    out.dt_ = dt;
    out.reset();
    return Status::Ok;
  }
  void reset() noexcept { integral_.setZero(); }

  Status update(const S& /*t*/, const Vec& q, const Vec& qd, const JointReference<S, N>& ref, Vec& command) noexcept {
    const Vec e = ref.q - q;
    const Vec v = ref.qdd + g_.kd.cwiseProduct(ref.qd - qd) + g_.kp.cwiseProduct(e) + g_.ki.cwiseProduct(integral_);
    Vec tau;
    const Status st = detail::model_torque<Traits>(cm_, q, qd, v, tau);
    if (!ok(st)) { command.setZero(); return st; }
    act_->command_for_torque(tau, qd, command);
    if (!pardyn::detail::all_finite(command)) { command.setZero(); return Status::NonFiniteInput; }
    // Anti-windup: integrate only while the actuator is not saturated (and the integral
    // exists in the scalar).
    Vec applied;
    act_->applied(command, applied);
    const Vec next = integral_ + dt_ * e;
    if ((applied - command).cwiseAbs().maxCoeff() == S(0) && pardyn::detail::all_finite(next)) integral_ = next;
    return Status::Ok;
  }

  const Vec& integral() const noexcept { return integral_; }

 private:
  ControlModel<Traits> cm_;
  const Actuators* act_ = nullptr;
  ComputedTorqueGains<S, N> g_;
  S dt_ = S(1e-3);
  Vec integral_ = Vec::Zero();
};

}  // namespace sim
}  // namespace pardyn
