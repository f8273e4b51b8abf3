#pragma once
// The state a joint-space simulation carries, and the joint reference a controller tracks.
// Generic in the scalar and the number of actuated joints; no robot family appears here.
#include <Eigen/Core>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace sim {

template <class S, int N>
using Vector = Eigen::Matrix<S, N, 1>;

// Joint positions and rates of the mechanism plus one first-order actuator state per joint
// (the armature current of a DC motor; unused by an ideal torque source). The platform is
// never integrated: it follows from q by the family's closed-form forward kinematics, so
// the state stays on the constraint manifold by construction.
template <class S, int N>
struct PlantState {
  Vector<S, N> q = Vector<S, N>::Zero();
  Vector<S, N> qd = Vector<S, N>::Zero();
  Vector<S, N> current = Vector<S, N>::Zero();
};

// Time derivative of a PlantState apart from dq/dt = qd.
template <class S, int N>
struct PlantRate {
  Vector<S, N> qdd = Vector<S, N>::Zero();
  Vector<S, N> current_rate = Vector<S, N>::Zero();
};

// What a controller tracks at one instant: joint positions, rates and accelerations, and
// (when the reference was given in task space) the task-space point it came from.
template <class S, int N>
struct JointReference {
  Vector<S, N> q = Vector<S, N>::Zero();
  Vector<S, N> qd = Vector<S, N>::Zero();
  Vector<S, N> qdd = Vector<S, N>::Zero();
  Vec3<S> x = Vec3<S>::Zero();
  bool has_x = false;
};

namespace detail {
template <class S, int N>
void clamp(const Vector<S, N>& v, const Vector<S, N>& lo, const Vector<S, N>& hi, Vector<S, N>& out) noexcept {
  for (int i = 0; i < N; ++i) out(i) = v(i) < lo(i) ? lo(i) : (v(i) > hi(i) ? hi(i) : v(i));
}
}  // namespace detail

}  // namespace sim
}  // namespace pardyn
