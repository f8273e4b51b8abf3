#pragma once
// Discrete per-joint PID with a filtered derivative, anti-windup and output saturation
// (docs/simulation.md, "PID"). Continuous law it samples, per joint:
//   u = kp e + ki int(e) + D,   D(s) = kd n s / (s + n) e(s)     (Simulink's parallel form)
// Discretization at period dt: the integral by forward Euler, the derivative filter by
// backward Euler (stable for every n dt), d_k = (d_{k-1} + kd n (e_k - e_{k-1})) / (1 + n dt).
// The first update after reset() takes e_{-1} = e_0 (no derivative kick from the initial state).
#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

enum class AntiWindup {
  Clamping,         // conditional integration: hold the integral while the output saturates outward
  BackCalculation,  // integrate ki e + kaw (u_sat - u)
};

template <class S, int N>
struct PidGains {
  using Vec = Vector<S, N>;
  Vec kp = Vec::Zero(), ki = Vec::Zero(), kd = Vec::Zero();
  Vec n = Vec::Constant(S(100));       // derivative filter coefficient [1/s], > 0
  Vec u_max = Vec::Constant(S(1e30));  // output saturation, |u| <= u_max
  AntiWindup anti_windup = AntiWindup::Clamping;
  Vec kaw = Vec::Zero();               // back-calculation gain [1/s]

  static PidGains uniform(const S& kp_, const S& ki_, const S& kd_, const S& n_, const S& u_max_) noexcept {
    PidGains g;
    g.kp.setConstant(kp_);
    g.ki.setConstant(ki_);
    g.kd.setConstant(kd_);
    g.n.setConstant(n_);
    g.u_max.setConstant(u_max_);
    return g;
  }
};

template <class S, int N>
class Pid {
 public:
  using Vec = Vector<S, N>;

  static Status create(const PidGains<S, N>& g, const S& dt, Pid& out) noexcept {
    const bool finite = pardyn::detail::all_finite(g.kp) && pardyn::detail::all_finite(g.ki) && pardyn::detail::all_finite(g.kd) &&
                        pardyn::detail::all_finite(g.n) && pardyn::detail::all_finite(g.kaw) && pardyn::detail::is_finite(dt);
    if (!finite) return Status::NonFiniteInput;
    if (!(dt > S(0))) return Status::InvalidParameters;
    for (int i = 0; i < N; ++i)
      if (!(g.n(i) > S(0)) || !(g.u_max(i) > S(0)) || !(g.kaw(i) >= S(0))) return Status::InvalidParameters;
    // The filter's gain kd n and pole n dt must exist in the scalar (kd = n = 1e200 overflows).
    for (int i = 0; i < N; ++i)
      if (!pardyn::detail::is_finite(g.kd(i) * g.n(i)) || !pardyn::detail::is_finite(g.n(i) * dt))
        return Status::InvalidParameters;
    out.g_ = g;
    out.dt_ = dt;
    out.reset();
    return Status::Ok;
  }

  void reset() noexcept {
    integral_.setZero();
    deriv_.setZero();
    prev_error_.setZero();
    primed_ = false;
  }

  // One sample: error e = reference - measurement; the saturated output in u. A non-finite
  // error, or one for which the law overflows (kp e, the integral or the derivative beyond
  // the scalar's range), gives NonFiniteInput, u zero and the controller's state unchanged,
  // so that one bad sample does not poison the integral for the rest of the run.
  Status update(const Vec& e, Vec& u) noexcept {
    const Vec hi = g_.u_max;
    const Vec lo = -g_.u_max;
    return update(e, lo, hi, u);
  }

  // The same with the output held in [lo, hi] as well (lo <= 0 <= hi is not required): a
  // caller that adds its own term c to u passes lo = -u_sat - c, hi = u_sat - c, so that
  // anti-windup acts on the saturation of the sum.
  Status update(const Vec& e, const Vec& lo_in, const Vec& hi_in, Vec& u) noexcept {
    if (!pardyn::detail::all_finite(e)) { u.setZero(); return Status::NonFiniteInput; }
    const Vec& prev = primed_ ? prev_error_ : e;
    Vec deriv, integral, out;
    bool finite = true;
    for (int i = 0; i < N; ++i) {
      const S nd = g_.n(i) * dt_;
      deriv(i) = (deriv_(i) + g_.kd(i) * g_.n(i) * (e(i) - prev(i))) / (S(1) + nd);
      const S raw = g_.kp(i) * e(i) + integral_(i) + deriv(i);
      const S hi = hi_in(i) < g_.u_max(i) ? hi_in(i) : g_.u_max(i);
      const S lo_cap = lo_in(i) > -g_.u_max(i) ? lo_in(i) : -g_.u_max(i);
      const S lo = lo_cap < hi ? lo_cap : hi;
      const S sat = raw > hi ? hi : (raw < lo ? lo : raw);
      out(i) = sat;
      const S di = g_.ki(i) * e(i);
      integral(i) = integral_(i);
      if (g_.anti_windup == AntiWindup::BackCalculation) {
        integral(i) += dt_ * (di + g_.kaw(i) * (sat - raw));
      } else {
        const bool outward = (raw > hi && di > S(0)) || (raw < lo && di < S(0));
        if (!outward) integral(i) += dt_ * di;
      }
      finite = finite && pardyn::detail::is_finite(raw) && pardyn::detail::is_finite(sat);
    }
    if (!(finite && pardyn::detail::all_finite(deriv) && pardyn::detail::all_finite(integral))) {
      u.setZero();
      return Status::NonFiniteInput;
    }
    u = out;
    deriv_ = deriv;
    integral_ = integral;
    prev_error_ = e;
    primed_ = true;
    return Status::Ok;
  }

  const Vec& integral() const noexcept { return integral_; }
  // Presets the integral term (e.g. to the holding command of a robot at rest, for a
  // bumpless start).
  void set_integral(const Vec& v) noexcept { integral_ = v; }
  const PidGains<S, N>& gains() const noexcept { return g_; }
  const S& period() const noexcept { return dt_; }

 private:
  PidGains<S, N> g_;
  S dt_ = S(1e-3);
  Vec integral_ = Vec::Zero(), deriv_ = Vec::Zero(), prev_error_ = Vec::Zero();
  bool primed_ = false;
};

// The runner's controller interface around a PID on the joint position error:
//   Status update(t, q, qd, reference, command).
template <class S, int N>
class PidController {
 public:
  using Vec = Vector<S, N>;
  static Status create(const PidGains<S, N>& g, const S& dt, PidController& out) noexcept {
    return Pid<S, N>::create(g, dt, out.pid_);
  }
  void reset() noexcept { pid_.reset(); }
  Status update(const S& /*t*/, const Vec& q, const Vec& /*qd*/, const JointReference<S, N>& ref, Vec& command) noexcept {
    return pid_.update(ref.q - q, command);
  }
  const Pid<S, N>& pid() const noexcept { return pid_; }
  Pid<S, N>& pid() noexcept { return pid_; }

 private:
  Pid<S, N> pid_;
};

}  // namespace sim
}  // namespace pardyn
