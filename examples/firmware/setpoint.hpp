#pragma once
// The setpoint stream of the example controller: a platform circle, with its velocity and
// acceleration in closed form. Shared by the firmware and the host reference
// (host_reference.cpp), so that both evaluate the same setpoints in the same scalar.
#include <cmath>

#include "pardyn/core/math.hpp"

namespace pardyn_fw {

template <class S>
struct Setpoint {
  pardyn::Vec3<S> p, pd, pdd;  // platform position [m], velocity [m/s], acceleration [m/s^2]
};

constexpr int kControlRateHz = 1000;  // the control loop's fixed rate
constexpr int kCycles = 250;          // cycles the example runs before it reports and stops

// Setpoint of cycle k: a circle of radius 0.1 m about (0, 0, -0.8) at 2 Hz (peak
// acceleration 16 m/s^2, 1.6 g), the z coordinate bobbing by 0.05 m at 1 Hz.
template <class S>
Setpoint<S> setpoint(int k) noexcept {
  using std::cos;
  using std::sin;
  const S t = S(k) / S(kControlRateHz);
  const S two_pi = S(6.283185307179586);
  const S w = S(2) * two_pi, wz = two_pi;
  const S rc = S(0.1), az = S(0.05);
  const S c = cos(w * t), s = sin(w * t), cz = cos(wz * t), sz = sin(wz * t);
  Setpoint<S> sp;
  sp.p = pardyn::Vec3<S>(rc * c, rc * s, S(-0.8) + az * sz);
  sp.pd = pardyn::Vec3<S>(-rc * w * s, rc * w * c, az * wz * cz);
  sp.pdd = pardyn::Vec3<S>(-rc * w * w * c, -rc * w * w * s, -az * wz * wz * sz);
  return sp;
}

}  // namespace pardyn_fw

namespace pardyn_fw {

// One task state of each other family, measured once (main.cpp) and compared with the
// host (host_compare.cpp): 3-RPS x = (z, alpha1, alpha2), Carpal Wrist x = (alpha, beta,
// plunge); both near the middle of the workspace, moving.
template <class S>
Setpoint<S> rps3_state() noexcept {
  return {pardyn::Vec3<S>(S(1.15), S(0.08), S(-0.05)), pardyn::Vec3<S>(S(0.1), S(0.3), S(-0.2)),
          pardyn::Vec3<S>(S(0.8), S(-1.5), S(2.0))};
}
template <class S>
Setpoint<S> carpal_state() noexcept {
  return {pardyn::Vec3<S>(S(0.3), S(0.5), S(0.05)), pardyn::Vec3<S>(S(0.5), S(-0.4), S(0.02)),
          pardyn::Vec3<S>(S(2.0), S(1.0), S(0.1))};
}

}  // namespace pardyn_fw
