#pragma once
// Actuator sets: one actuator per joint, each turning a command into a joint torque.
//   DCMotorSet: permanent-magnet DC motors behind an ideal H-bridge (docs/simulation.md,
//     "DC motor"): the command is a voltage, saturated at +-v_supply; armature
//     L di/dt = V - R i - Kt n qd; joint torque n (Kt i - b n qd); rotor inertia n^2 J is
//     added to the mechanism's mass matrix by the plant (sim/plant.hpp).
//   IdealTorqueSet: the command is the joint torque, saturated at +-tau_max.
// Both expose the same interface, used by the plant and by model-based controllers:
//   armature(), rates(command, qd, current, tau, current_rate, current_used),
//   applied(command, out), command_limit(), command_for_torque(tau, qd, command).
#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

// One motor. The defaults are the RUU Delta paper's Table 3 (24 V motors, no gearbox).
template <class S>
struct DCMotorParams {
  S R = S(1);          // armature resistance [ohm], > 0
  S L = S(0.005);      // armature inductance [H], >= 0 (0: the current follows the voltage at once)
  S Kt = S(0.05);      // torque constant [N m/A], = back-EMF constant [V s/rad] in SI, > 0
  S J = S(1e-4);       // rotor inertia [kg m^2], >= 0
  S b = S(0);          // rotor viscous damping [N m s/rad], >= 0
  S gear = S(1);       // gear ratio n = motor angle / joint angle, > 0 (ideal, lossless)
  S v_supply = S(24);  // supply of the H-bridge [V], > 0: |V| <= v_supply

  bool valid() const noexcept {
    const bool finite = pardyn::detail::is_finite(R) && pardyn::detail::is_finite(L) && pardyn::detail::is_finite(Kt) && pardyn::detail::is_finite(J) &&
                        pardyn::detail::is_finite(b) && pardyn::detail::is_finite(gear) && pardyn::detail::is_finite(v_supply);
    return finite && R > S(0) && L >= S(0) && Kt > S(0) && J >= S(0) && b >= S(0) && gear > S(0) && v_supply > S(0);
  }
};

template <class S, int N>
class DCMotorSet {
 public:
  using Vec = Vector<S, N>;

  // All joints with the same motor.
  static Status create(const DCMotorParams<S>& p, DCMotorSet& out) noexcept {
    DCMotorParams<S> all[N];
    for (int i = 0; i < N; ++i) all[i] = p;
    return create(all, out);
  }
  static Status create(const DCMotorParams<S> (&p)[N], DCMotorSet& out) noexcept {
    for (int i = 0; i < N; ++i)
      if (!p[i].valid() || !pardyn::detail::is_finite(p[i].gear * p[i].gear * p[i].J)) return Status::InvalidParameters;
    for (int i = 0; i < N; ++i) {
      out.m_[i] = p[i];
      out.armature_(i) = p[i].gear * p[i].gear * p[i].J;
    }
    return Status::Ok;
  }

  const DCMotorParams<S>& motor(int i) const noexcept { return m_[i]; }
  // Rotor inertia reflected to the joints, n^2 J.
  const Vec& armature() const noexcept { return armature_; }

  // Symmetric command limit per joint: the supply voltage.
  Vec command_limit() const noexcept {
    Vec v;
    for (int i = 0; i < N; ++i) v(i) = m_[i].v_supply;
    return v;
  }

  // Voltage the H-bridge applies for a commanded voltage.
  void applied(const Vec& command, Vec& v) const noexcept {
    for (int i = 0; i < N; ++i) {
      const S vs = m_[i].v_supply;
      v(i) = command(i) > vs ? vs : (command(i) < -vs ? -vs : command(i));
    }
  }

  // Joint torques and current rates at joint rate qd and armature current `current`.
  // With L = 0 the current is algebraic, (V - Kt n qd)/R, and its rate is zero.
  void rates(const Vec& command, const Vec& qd, const Vec& current, Vec& tau, Vec& current_rate,
             Vec& current_used) const noexcept {
    Vec v;
    applied(command, v);
    for (int i = 0; i < N; ++i) {
      const DCMotorParams<S>& m = m_[i];
      const S omega = m.gear * qd(i);  // rotor speed
      const S emf = m.Kt * omega;
      if (m.L > S(0)) {
        current_used(i) = current(i);
        current_rate(i) = (v(i) - m.R * current(i) - emf) / m.L;
      } else {
        current_used(i) = (v(i) - emf) / m.R;
        current_rate(i) = S(0);
      }
      tau(i) = m.gear * (m.Kt * current_used(i) - m.b * omega);
    }
  }

  // The voltage that yields joint torque tau at joint rate qd once the current has settled
  // (L di/dt neglected): i = (tau/n + b n qd)/Kt, V = R i + Kt n qd. Not saturated here.
  void command_for_torque(const Vec& tau, const Vec& qd, Vec& command) const noexcept {
    for (int i = 0; i < N; ++i) {
      const DCMotorParams<S>& m = m_[i];
      const S omega = m.gear * qd(i);
      const S cur = (tau(i) / m.gear + m.b * omega) / m.Kt;
      command(i) = m.R * cur + m.Kt * omega;
    }
  }

 private:
  DCMotorParams<S> m_[N];
  Vec armature_ = Vec::Zero();
};

// Ideal torque sources with a symmetric limit and an optional reflected inertia.
template <class S, int N>
class IdealTorqueSet {
 public:
  using Vec = Vector<S, N>;

  // tau_max > 0 per joint (may be +infinity), armature >= 0.
  static Status create(const Vec& tau_max, const Vec& armature, IdealTorqueSet& out) noexcept {
    for (int i = 0; i < N; ++i)
      if (!(tau_max(i) > S(0)) || !(armature(i) >= S(0)) || !pardyn::detail::is_finite(armature(i)))
        return Status::InvalidParameters;
    out.tau_max_ = tau_max;
    out.armature_ = armature;
    return Status::Ok;
  }

  const Vec& armature() const noexcept { return armature_; }
  const Vec& tau_max() const noexcept { return tau_max_; }
  Vec command_limit() const noexcept { return tau_max_; }

  void applied(const Vec& command, Vec& tau) const noexcept {
    const Vec lo = -tau_max_;
    detail::clamp(command, lo, tau_max_, tau);
  }

  void rates(const Vec& command, const Vec& /*qd*/, const Vec& /*current*/, Vec& tau, Vec& current_rate,
             Vec& current_used) const noexcept {
    applied(command, tau);
    current_rate.setZero();
    current_used.setZero();
  }

  void command_for_torque(const Vec& tau, const Vec& /*qd*/, Vec& command) const noexcept { command = tau; }

 private:
  Vec tau_max_ = Vec::Constant(S(1e30));
  Vec armature_ = Vec::Zero();
};

}  // namespace sim
}  // namespace pardyn
