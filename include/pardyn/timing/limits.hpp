#pragma once
// Limits and options of a time-optimal parameterization (docs/timing.md).
#include <Eigen/Core>
#include <limits>

#include "pardyn/core/math.hpp"
#include "pardyn/sim/dc_motor.hpp"

namespace pardyn {
namespace timing {

// min / eps (1e-31 in float, 1e-292 in double): below it, the planner's products of a limit or
// a grid step with the path's coefficients fall among the subnormals, where rounding is no
// longer relative (docs/robustness.md, bug table).
template <class S>
inline S smallest_resolvable() noexcept {
  return std::numeric_limits<S>::min() / std::numeric_limits<S>::epsilon();
}

// N actuators, P path coordinates (the task coordinates of a task-space path, the joints of a
// joint-space one). An infinite entry is no limit.
template <class S, int N, int P>
struct Limits {
  using VecN = Eigen::Matrix<S, N, 1>;
  using VecP = Eigen::Matrix<S, P, 1>;
  static S inf() noexcept { return std::numeric_limits<S>::infinity(); }

  VecN tau_lo = VecN::Constant(-inf());   // joint torque (force) bounds, tau_lo <= tau <= tau_hi
  VecN tau_hi = VecN::Constant(inf());
  VecN thetad_max = VecN::Constant(inf());  // |thetad_i| <= thetad_max_i
  VecP pd_max = VecP::Constant(inf());      // |pd_j| <= pd_max_j (path coordinates)
  VecP pdd_max = VecP::Constant(inf());     // |pdd_j| <= pdd_max_j
  // Reflected rotor inertia added to every joint: the limited torque is tau + armature o thetadd.
  VecN armature = VecN::Zero();
  // DC motors (sim/dc_motor.hpp): |V_i| <= v_supply with V = R i + Kt n thetad,
  // i = (tau + n^2 J thetadd + b n^2 thetad) / (n Kt); their n^2 J is added to the armature.
  bool use_motors = false;
  sim::DCMotorParams<S> motor[N];

  static Limits symmetric(const VecN& tau_max) noexcept {
    Limits l;
    l.tau_hi = tau_max;
    l.tau_lo = -tau_max;
    return l;
  }

  // A nonzero limit below min / eps: its products with the path's coefficients (of relative
  // size down to eps) fall among the subnormals, where the LPs' rounding is no longer relative
  // (timing_fuzz, CI clone of session 5: a float path-acceleration limit of 7e-45 planned a
  // deceleration of 1.3e-44 against it). Such a limit is no limit a machine has.
  static bool resolvable(const S& v) noexcept {
    return v == S(0) || !(pardyn::detail::abs_value(v) < smallest_resolvable<S>());
  }

  bool valid() const noexcept {
    for (int i = 0; i < N; ++i) {
      if (!(tau_lo(i) <= tau_hi(i)) || !(thetad_max(i) > S(0)) || !(armature(i) >= S(0)) ||
          !pardyn::detail::is_finite(armature(i)))
        return false;
      if (!resolvable(tau_lo(i)) || !resolvable(tau_hi(i)) || !resolvable(thetad_max(i))) return false;
      if (use_motors && !motor[i].valid()) return false;
    }
    for (int j = 0; j < P; ++j)
      if (!(pd_max(j) > S(0)) || !(pdd_max(j) > S(0)) || !resolvable(pd_max(j)) || !resolvable(pdd_max(j)))
        return false;
    return true;
  }
};

template <class S>
struct Options {
  int grid = 200;          // grid intervals N (grid points N + 1), <= the planner's MaxGrid
  // Constraint points per interval minus one: 1 = the ends only (toppra's "interpolation"
  // scheme: limits may be exceeded between grid points); 2 (default) or any even number = ends and
  // midpoints, imposed through the Bernstein bound that holds over the whole interval.
  int subdivisions = 2;
  S start_speed = S(0);    // path speed ds/dt at the start and at the end (rest to rest by default)
  S end_speed = S(0);
  S sd_max = S(1e4);       // cap on the path speed (path units per second): keeps every LP bounded
  int voltage_passes = 2;  // re-linearizations of the back-EMF term (motors only)
};

}  // namespace timing
}  // namespace pardyn
