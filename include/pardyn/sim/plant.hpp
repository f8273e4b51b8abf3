#pragma once
// The simulated plant: a robot family's mechanism (through its traits, core/joint_space.hpp),
// one actuator per joint, and viscous damping at the actuated joints. Its equations of
// motion in joint space (docs/simulation.md, "Plant"):
//   (M(q) + diag(a)) qdd = tau_act(command, qd, i) - b o qd - h(q, qd)
// with a the actuators' reflected inertia and b the joint damping.

#include "pardyn/core/joint_space.hpp"
#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

template <class Traits, class Actuators>
struct Plant {
  using Scalar = typename Traits::Scalar;
  static constexpr int kDof = Traits::kDof;
  using Vec = Vector<Scalar, kDof>;

  const typename Traits::Model* model = nullptr;  // not owned; must outlive the plant
  typename Traits::Options options{};
  const Actuators* actuators = nullptr;           // not owned
  Vec joint_damping = Vec::Zero();                // [N m s/rad], >= 0
};

// Quantities of the plant at one state and command, for recording.
template <class S, int N>
struct PlantOutputs {
  Vector<S, N> tau = Vector<S, N>::Zero();      // actuator torque at the joints
  Vector<S, N> current = Vector<S, N>::Zero();  // armature current (0 for torque sources)
  Vector<S, N> applied = Vector<S, N>::Zero();  // applied command after saturation (V or N m)
};

// qdd = (M(q) + diag(armature))^-1 (tau - h(q, qd)); Singular when the loaded mass matrix
// is not numerically positive definite or the configuration is refused by the family.
template <class Traits>
Status loaded_forward_dynamics(const typename Traits::Model& model, const typename Traits::Options& opt,
                               const typename Traits::JointVector& q, const typename Traits::JointVector& qd,
                               const typename Traits::JointVector& tau, const typename Traits::JointVector& armature,
                               typename Traits::JointVector& qdd) noexcept {
  using V = typename Traits::JointVector;
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st) && !(pardyn::detail::all_finite(qd) && pardyn::detail::all_finite(tau))) st = Status::NonFiniteInput;
  if (!ok(st)) { qdd.setZero(); return st; }
  V h;
  JointMatrix<Traits> M;
  st = mass_matrix_and_bias<Traits>(model, cfg, qd, opt, M, h);
  if (!ok(st)) { qdd.setZero(); return st; }
  M.diagonal() += armature;
  const pardyn::detail::SmallCholesky<typename Traits::Scalar, Traits::kDof> llt(M);
  if (!llt.positive_definite()) { qdd.setZero(); return Status::Singular; }
  qdd = llt.solve(V(tau - h));
  if (!pardyn::detail::all_finite(qdd)) { qdd.setZero(); return Status::Singular; }
  return Status::Ok;
}

// Kinetic energy 1/2 qd^T (M + diag(armature)) qd.
template <class Traits>
Status kinetic_energy(const typename Traits::Model& model, const typename Traits::Options& opt,
                      const typename Traits::JointVector& q, const typename Traits::JointVector& qd,
                      const typename Traits::JointVector& armature, typename Traits::Scalar& energy) noexcept {
  JointMatrix<Traits> M;
  const Status st = mass_matrix<Traits>(model, q, M, opt);
  if (!ok(st)) { energy = typename Traits::Scalar(0); return st; }
  M.diagonal() += armature;
  energy = qd.dot(M * qd) / typename Traits::Scalar(2);
  // Finite rates can still overflow the energy (qd = 1e200, sim_fuzz): refused, not returned.
  if (!pardyn::detail::is_finite(energy)) { energy = typename Traits::Scalar(0); return Status::NonFiniteInput; }
  return Status::Ok;
}

// Actuator torques, currents and applied commands at a state (no dynamics solve).
template <class Traits, class Actuators>
void plant_outputs(const Plant<Traits, Actuators>& plant, const PlantState<typename Traits::Scalar, Traits::kDof>& x,
                   const Vector<typename Traits::Scalar, Traits::kDof>& command,
                   PlantOutputs<typename Traits::Scalar, Traits::kDof>& out) noexcept {
  Vector<typename Traits::Scalar, Traits::kDof> rate;
  plant.actuators->rates(command, x.qd, x.current, out.tau, rate, out.current);
  plant.actuators->applied(command, out.applied);
}

// Right-hand side of the plant for a command held over the step (zero-order hold, as a
// digital controller applies it). Callable as an integrator's f(t, x, rate).
template <class Traits, class Actuators>
struct HeldCommandDynamics {
  using S = typename Traits::Scalar;
  static constexpr int N = Traits::kDof;
  const Plant<Traits, Actuators>* plant = nullptr;
  Vector<S, N> command = Vector<S, N>::Zero();

  Status operator()(const S& /*t*/, const PlantState<S, N>& x, PlantRate<S, N>& r) const noexcept {
    Vector<S, N> tau, current;
    plant->actuators->rates(command, x.qd, x.current, tau, r.current_rate, current);
    tau -= plant->joint_damping.cwiseProduct(x.qd);
    const Status st =
        loaded_forward_dynamics<Traits>(*plant->model, plant->options, x.q, x.qd, tau, plant->actuators->armature(), r.qdd);
    if (ok(st) && !pardyn::detail::all_finite(r.current_rate)) {  // L di/dt overflows (L tiny)
      r.qdd.setZero();
      r.current_rate.setZero();
      return Status::NonFiniteInput;
    }
    if (!ok(st)) r.current_rate.setZero();
    return st;
  }
};

}  // namespace sim
}  // namespace pardyn
