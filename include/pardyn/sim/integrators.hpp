#pragma once
// Fixed-step integrators of a joint-space plant, for a control loop: semi-implicit
// (symplectic) Euler, first order, and classical Runge-Kutta 4. The right-hand side is any
// callable  Status f(const S& t, const PlantState<S, N>& x, PlantRate<S, N>& rate)  that
// fills qdd and the actuator-state rate; dq/dt = qd is the integrator's own business.
// On failure the state keeps its value from before the step (finite, never NaN). A step
// h that is not a positive finite number is InvalidParameters (a controller's period is).
#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

enum class Integrator { SemiImplicitEuler, RK4 };

// qd and the actuator state advance with the rates at the start of the step, then q with
// the new rate: x_{k+1} = x_k + h qd_{k+1} (symplectic Euler, order 1).
template <class S, int N, class Rates>
Status semi_implicit_euler_step(Rates& f, const S& t, const S& h, PlantState<S, N>& x) noexcept {
  if (!(h > S(0)) || !pardyn::detail::is_finite(h)) return Status::InvalidParameters;
  PlantRate<S, N> r;
  const Status st = f(t, x, r);
  if (!ok(st)) return st;
  PlantState<S, N> next;
  next.qd = x.qd + h * r.qdd;
  next.current = x.current + h * r.current_rate;
  next.q = x.q + h * next.qd;
  if (!(pardyn::detail::all_finite(next.q) && pardyn::detail::all_finite(next.qd) && pardyn::detail::all_finite(next.current)))
    return Status::NonFiniteInput;
  x = next;
  return Status::Ok;
}

template <class S, int N, class Rates>
Status rk4_step(Rates& f, const S& t, const S& h, PlantState<S, N>& x) noexcept {
  if (!(h > S(0)) || !pardyn::detail::is_finite(h)) return Status::InvalidParameters;
  const S half = h / S(2);
  PlantRate<S, N> k1, k2, k3, k4;
  PlantState<S, N> x2, x3, x4;
  Status st = f(t, x, k1);
  if (!ok(st)) return st;
  x2.q = x.q + half * x.qd;
  x2.qd = x.qd + half * k1.qdd;
  x2.current = x.current + half * k1.current_rate;
  st = f(t + half, x2, k2);
  if (!ok(st)) return st;
  x3.q = x.q + half * x2.qd;
  x3.qd = x.qd + half * k2.qdd;
  x3.current = x.current + half * k2.current_rate;
  st = f(t + half, x3, k3);
  if (!ok(st)) return st;
  x4.q = x.q + h * x3.qd;
  x4.qd = x.qd + h * k3.qdd;
  x4.current = x.current + h * k3.current_rate;
  st = f(t + h, x4, k4);
  if (!ok(st)) return st;
  const S w = h / S(6);
  PlantState<S, N> next;
  next.q = x.q + w * (x.qd + S(2) * x2.qd + S(2) * x3.qd + x4.qd);
  next.qd = x.qd + w * (k1.qdd + S(2) * k2.qdd + S(2) * k3.qdd + k4.qdd);
  next.current = x.current + w * (k1.current_rate + S(2) * k2.current_rate + S(2) * k3.current_rate + k4.current_rate);
  if (!(pardyn::detail::all_finite(next.q) && pardyn::detail::all_finite(next.qd) && pardyn::detail::all_finite(next.current)))
    return Status::NonFiniteInput;
  x = next;
  return Status::Ok;
}

template <class S, int N, class Rates>
Status integrate_step(Integrator method, Rates& f, const S& t, const S& h, PlantState<S, N>& x) noexcept {
  switch (method) {
    case Integrator::SemiImplicitEuler: return semi_implicit_euler_step(f, t, h, x);
    case Integrator::RK4: return rk4_step(f, t, h, x);
  }
  return Status::InvalidParameters;
}

}  // namespace sim
}  // namespace pardyn
