#pragma once
// The Delta's adapters for the simulation layer: its traits are pardyn::delta::DeltaTraits;
// here are a task-space (platform) reference converted by the Delta's inverse kinematics
// and the platform point recorded by the runner.
#include <cmath>

#include "pardyn/delta/dynamics.hpp"
#include "pardyn/delta/kinematics.hpp"
#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

// Platform path p(t) on a horizontal circle (the RUU paper's Eq. 25 with its phase):
// p = c + rho (cos(w t + phi), sin(w t + phi), 0).
template <class S>
struct CirclePath {
  Vec3<S> centre = Vec3<S>(S(0), S(0), S(-0.2944106));
  S radius = S(0.05);
  S omega = S(2 * 3.14159265358979323846 / 5);  // one turn in 5 s
  S phase = S(-1.3 * 3.14159265358979323846);

  void operator()(const S& t, Vec3<S>& p, Vec3<S>& pd, Vec3<S>& pdd) const noexcept {
    using std::cos;
    using std::sin;
    const S a = omega * t + phase;
    const S c = cos(a), s = sin(a);
    p = centre + radius * Vec3<S>(c, s, S(0));
    pd = radius * omega * Vec3<S>(-s, c, S(0));
    pdd = -radius * omega * omega * Vec3<S>(c, s, S(0));
  }
};

// A platform reference, path(t, p, pd, pdd), turned into a joint reference by the Delta's
// closed-form inverse kinematics and velocity/acceleration analysis.
template <class S, class Path>
struct DeltaPlatformReference {
  const delta::DeltaModel<S>* model = nullptr;  // not owned
  Path path{};
  delta::Tolerances<S> tol{};

  Status operator()(const S& t, JointReference<S, 3>& out) const noexcept {
    out = JointReference<S, 3>();
    Vec3<S> p, pd, pdd;
    path(t, p, pd, pdd);
    delta::DeltaMotion<S> mo;
    const Status st = delta::motion_from_platform(*model, p, pd, pdd, mo, tol);
    if (!ok(st)) return st;
    out.q = mo.pose.theta;
    out.qd = mo.thetad;
    out.qdd = mo.thetadd;
    out.x = p;
    out.has_x = true;
    return Status::Ok;
  }
};

// Task map for the runner: the platform position by forward kinematics.
template <class S>
struct DeltaPlatformPoint {
  bool operator()(const delta::DeltaModel<S>& m, const Vec3<S>& theta, Vec3<S>& p) const noexcept {
    return ok(delta::forward_kinematics(m, theta, p));
  }
};

}  // namespace sim
}  // namespace pardyn
