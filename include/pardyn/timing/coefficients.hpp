#pragma once
// The torque along a path as a function of the path speed, exactly from a family's inverse
// dynamics (docs/timing.md, "Dynamics along a path"). With q(s) on the path, qd = q' sd and
// qdd = q' sdd + q'' sd^2; tau(q, qd, qdd) = M(q) qdd + C(q, qd) + g(q) with C quadratic in qd, so
//   tau = a(s) sdd + b(s) sd^2 + c(s),  a = M q' = tau(q, 0, q') - c,
//   b = M q'' + C(q, q') = tau(q, q', q'') - c,  c = g(q) = tau(q, 0, 0):
// three inverse-dynamics calls at one configured pose (c from the family's closed form when
// it has one: configured_gravity; a and b together when it has path_terms, as the Delta does:
// configured_path_terms), no finite differences.
#include <Eigen/Core>

#include "pardyn/core/joint_space.hpp"
#include "pardyn/timing/status.hpp"

namespace pardyn {
namespace timing {

template <class S, int N, int P>
struct PathPoint {
  using VecN = Eigen::Matrix<S, N, 1>;
  using VecP = Eigen::Matrix<S, P, 1>;
  VecP p = VecP::Zero(), dp = VecP::Zero(), ddp = VecP::Zero();  // path point and its s-derivatives
  VecN q = VecN::Zero(), dq = VecN::Zero(), ddq = VecN::Zero();  // joints and their s-derivatives
  VecN a = VecN::Zero(), b = VecN::Zero(), c = VecN::Zero();     // tau = a sdd + b sd^2 + c

  void set_zero() noexcept { *this = PathPoint(); }
  bool finite() const noexcept {
    return pardyn::detail::all_finite(p) && pardyn::detail::all_finite(dp) && pardyn::detail::all_finite(ddp) &&
           pardyn::detail::all_finite(q) && pardyn::detail::all_finite(dq) && pardyn::detail::all_finite(ddq) &&
           pardyn::detail::all_finite(a) && pardyn::detail::all_finite(b) && pardyn::detail::all_finite(c);
  }
};

// A joint-space path: (q, q', q'') given; one configuration, three efforts calls.
template <class Traits>
Status joint_path_point(const typename Traits::Model& model, const typename Traits::JointVector& q,
                        const typename Traits::JointVector& dq, const typename Traits::JointVector& ddq,
                        const typename Traits::Options& opt,
                        PathPoint<typename Traits::Scalar, Traits::kDof, Traits::kDof>& out) noexcept {
  using V = typename Traits::JointVector;
  typename Traits::Configuration cfg;
  pardyn::Status st = configure_checked<Traits>(model, q, cfg, opt);
  V g, a, b;
  if (ok(st)) st = configured_path_terms<Traits>(model, cfg, dq, ddq, opt, g, a, b);
  if (!ok(st)) { out.set_zero(); return from_kernel(st); }
  out.p = q; out.dp = dq; out.ddp = ddq;
  out.q = q; out.dq = dq; out.ddq = ddq;
  out.c = g;
  out.a = a;
  out.b = b;
  if (!out.finite()) { out.set_zero(); return Status::NonFiniteInput; }
  return Status::Ok;
}

// A task-space path: (x, x', x'') given; Task::motion (timing/task.hpp) at (x, x', x'') gives
// q, q' (the joint rates at unit path speed), q'' and b + c, and the pose, at which two
// efforts calls give c and a + c as on a joint path: one inverse kinematics per point, not
// three (the Delta's gate at 200 intervals: see docs/performance.md, "Time-optimal").
template <class Task, int P>
Status task_path_point(const typename Task::Traits::Model& model, const Eigen::Matrix<typename Task::Traits::Scalar, P, 1>& x,
                       const Eigen::Matrix<typename Task::Traits::Scalar, P, 1>& dx,
                       const Eigen::Matrix<typename Task::Traits::Scalar, P, 1>& ddx,
                       const typename Task::Traits::Options& opt,
                       PathPoint<typename Task::Traits::Scalar, Task::Traits::kDof, P>& out) noexcept {
  using Tr = typename Task::Traits;
  using V = typename Tr::JointVector;
  typename Tr::Configuration cfg;
  V q, q_s, q_ss, t0, ta, tb;
  pardyn::Status st = Task::motion(model, x, dx, ddx, q, q_s, q_ss, tb, opt, &cfg);
  if (ok(st)) st = configured_gravity<Tr>(model, cfg, opt, t0);
  if (ok(st)) st = Tr::efforts(model, cfg, V::Zero(), q_s, opt, ta);
  if (!ok(st)) { out.set_zero(); return from_kernel(st); }
  out.p = x; out.dp = dx; out.ddp = ddx;
  out.q = q; out.dq = q_s; out.ddq = q_ss;  // qd at (x, x', x'') is q', qdd there is q''
  out.c = t0;
  out.a = ta - t0;
  out.b = tb - t0;
  if (!out.finite()) { out.set_zero(); return Status::NonFiniteInput; }
  return Status::Ok;
}
}  // namespace timing
}  // namespace pardyn
