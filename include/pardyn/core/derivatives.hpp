#pragma once
// Exact derivatives of the generic joint-space kernels (core/joint_space.hpp) by forward-mode
// dual numbers (core/dual.hpp) through the family's own scalar-templated kernels; derivations
// and costs in docs/derivatives.md.
//   inverse_dynamics_joint_derivatives: dtau/dq, dtau/dqd (the family's closed form when its
//     traits have efforts_jacobians, else one DualVec<S, 2n> pass through configure + efforts),
//     dtau/dqdd = M(q);
//   forward_dynamics_derivatives: qdd = M^-1 (tau - h); differentiating M qdd + h = tau at the
//     solution, dqdd/dq = -M^-1 dtau/dq, dqdd/dqd = -M^-1 dtau/dqd, dqdd/dtau = M^-1;
//   coriolis_matrix: C_ij = 1/2 sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k (Christoffel
//     symbols of the first kind, dM/dq_k by one DualVec<S, n> pass), so that C qd is the velocity
//     part of h and Mdot - 2C is skew-symmetric; with a family's closed-form efforts Jacobians,
//     the same C as 1/2 dh/dqd;
//   kinetic_energy: T = 1/2 qd^T M(q) qd.
// A family opts in by specializing ScalarRebind (its traits, model and options in another
// scalar); delta/, rps3/ and carpal/derivatives.hpp do.
#include <type_traits>
#include <utility>

#include "pardyn/core/dual.hpp"
#include "pardyn/core/joint_space.hpp"
#include "pardyn/core/linear_solve.hpp"

namespace pardyn {

// Customization point: the traits of a family in scalar T, with
//   using type = <the traits in T>;
//   static Status model(const typename Traits::Model&, typename type::Model&) noexcept;
//   static void options(const typename Traits::Options&, typename type::Options&) noexcept;
// and optionally, for a family whose configure iterates (the 3-RPS's Newton forward kinematics),
//   static void seed(const typename Traits::Configuration&, typename type::Options&) noexcept;
// which starts the dual configure at the plain one's solution: the dual iteration then stops
// at once and the derivative comes from one implicit-function step (rps3/derivatives.hpp),
// instead of every Newton iteration in dual numbers; or, for a family whose configuration has
// closed-form derivatives (the Delta's),
//   static Status lift(const typename type::Model&, const typename Traits::Configuration& plain,
//                      const typename type::JointVector& q, typename type::Configuration&) noexcept;
// which forms the dual configuration at q from the plain one at q's value, in place of the
// dual configure (delta/derivatives.hpp).
template <class Traits, class T>
struct ScalarRebind;

template <class Traits>
using JointVectorOf = typename Traits::JointVector;

namespace detail {

// The family's model in the dual scalar with N infinitesimals (the cast is validated again in
// that scalar: DeltaModel::create and its trigonometry, a fifth of a Delta derivative call).
template <class Traits, int N>
struct DualModel {
  using S = typename Traits::Scalar;
  using D = DualVec<S, N>;
  using Rebind = ScalarRebind<Traits, D>;
  using DT = typename Rebind::type;
  typename DT::Model model;
  Status status = Status::InvalidParameters;

  DualModel() noexcept = default;
  explicit DualModel(const typename Traits::Model& m) noexcept : status(Rebind::model(m, model)) {}
};

// The family in the dual scalar: the model of a DualModel (cast per call by the kernels that
// take a model, once by a DerivativeWorkspace), the options cast per call (they carry
// per-call data: the 3-RPS's seed).
template <class Traits, int N>
struct DualFamily {
  using Cast = DualModel<Traits, N>;
  using D = typename Cast::D;
  using DT = typename Cast::DT;
  const typename DT::Model& model;
  typename DT::Options opt;
  Status status;

  DualFamily(const Cast& cast, const typename Traits::Options& o) noexcept : model(cast.model), status(cast.status) {
    Cast::Rebind::options(o, opt);
  }
};

template <class Rebind, class Cfg, class Opt, class = void>
struct HasSeed : std::false_type {};
template <class Rebind, class Cfg, class Opt>
struct HasSeed<Rebind, Cfg, Opt, std::void_t<decltype(Rebind::seed(std::declval<const Cfg&>(), std::declval<Opt&>()))>>
    : std::true_type {};

// Seeds the dual options of `fam` with the plain configuration, when the family takes a seed.
template <class Traits, class F>
void seed_dual(F& fam, const typename Traits::Configuration* plain) noexcept {
  using Rebind = typename F::Cast::Rebind;
  if constexpr (HasSeed<Rebind, typename Traits::Configuration, typename F::DT::Options>::value) {
    if (plain) Rebind::seed(*plain, fam.opt);
  } else {
    (void)fam;
    (void)plain;
  }
}

template <class Rebind, class Cfg, class DT, class = void>
struct HasLift : std::false_type {};
template <class Rebind, class Cfg, class DT>
struct HasLift<Rebind, Cfg, DT,
               std::void_t<decltype(Rebind::lift(std::declval<const typename DT::Model&>(), std::declval<const Cfg&>(),
                                                 std::declval<const typename DT::JointVector&>(),
                                                 std::declval<typename DT::Configuration&>()))>> : std::true_type {};

// Whether a plain configure is worth computing only to seed or lift the dual pass.
template <class Traits, int N>
constexpr bool uses_plain_configuration() noexcept {
  using Cast = DualModel<Traits, N>;
  return HasSeed<typename Cast::Rebind, typename Traits::Configuration, typename Cast::DT::Options>::value ||
         HasLift<typename Cast::Rebind, typename Traits::Configuration, typename Cast::DT>::value;
}

// The dual configuration at q: lifted from the plain one when the family can, else configured.
template <class Traits, class F>
Status dual_configure(const F& fam, const typename F::DT::JointVector& q, const typename Traits::Configuration* plain,
                      typename F::DT::Configuration& cfg) noexcept {
  using Rebind = typename F::Cast::Rebind;
  if constexpr (HasLift<Rebind, typename Traits::Configuration, typename F::DT>::value) {
    if (plain) return Rebind::lift(fam.model, *plain, q, cfg);
  }
  return configure_checked<typename F::DT>(fam.model, q, cfg, fam.opt);
}

// Lifts v to duals; component j carries eps_{offset + j} when offset >= 0, none otherwise.
template <class D, class V, int N = V::RowsAtCompileTime>
Eigen::Matrix<D, N, 1> lift(const V& v, int offset) noexcept {
  Eigen::Matrix<D, N, 1> out;
  for (int j = 0; j < N; ++j) out(j) = offset >= 0 ? D::variable(v(j), offset + j) : D(v(j));
  return out;
}

// Columns [offset, offset + cols) of the Jacobian of a dual vector.
template <class D, int R, class Out>
void extract(const Eigen::Matrix<D, R, 1>& y, int offset, Out& J) noexcept {
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < J.cols(); ++j) J(i, j) = y(i).d[offset + j];
}

// dtau/dq and dtau/dqd at (q, qd, qdd) by one dual pass of 2n infinitesimals; inputs checked.
// `plain`: the configuration at q in the plain scalar, when the caller has it (a seed).
template <class Traits>
Status efforts_jacobians(const DualModel<Traits, 2 * Traits::kDof>& source, const JointVectorOf<Traits>& q,
                         const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& qdd,
                         const typename Traits::Options& opt, JointMatrix<Traits>& dq,
                         JointMatrix<Traits>& dqd, const typename Traits::Configuration* plain = nullptr) noexcept {
  constexpr int n = Traits::kDof;
  using F = DualFamily<Traits, 2 * n>;
  using D = typename F::D;
  using DT = typename F::DT;
  F fam(source, opt);
  seed_dual<Traits>(fam, plain);
  Status st = fam.status;
  typename DT::Configuration cfg;
  typename DT::JointVector tau;
  if (ok(st)) st = dual_configure<Traits>(fam, lift<D>(q, 0), plain, cfg);
  if (ok(st)) st = DT::efforts(fam.model, cfg, lift<D>(qd, n), lift<D>(qdd, -1), fam.opt, tau);
  if (!ok(st)) {
    dq.setZero();
    dqd.setZero();
    return st;
  }
  extract(tau, 0, dq);
  extract(tau, n, dqd);
  return Status::Ok;
}

// The same with the model cast here (the kernels called with a model instead of a workspace).
template <class Traits>
Status efforts_jacobians(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                         const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& qdd,
                         const typename Traits::Options& opt, JointMatrix<Traits>& dq,
                         JointMatrix<Traits>& dqd, const typename Traits::Configuration* plain = nullptr) noexcept {
  const DualModel<Traits, 2 * Traits::kDof> cast(model);
  return efforts_jacobians<Traits>(cast, q, qd, qdd, opt, dq, dqd, plain);
}

// Optional part of the contract: static Status efforts_jacobians(const Model&, const
// Configuration&, const JointVector& qd, const JointVector& qdd, const Options&, JointMatrix&
// dtau_dq, JointMatrix& dtau_dqd) forms the efforts' Jacobians in closed form at a configured q
// (the Delta's lagrange_jacobians); else they come from the dual pass above.
template <class Traits, class = void>
struct has_efforts_jacobians : std::false_type {};
template <class Traits>
struct has_efforts_jacobians<Traits, std::void_t<decltype(Traits::efforts_jacobians(
                                         std::declval<const typename Traits::Model&>(),
                                         std::declval<const typename Traits::Configuration&>(),
                                         std::declval<const typename Traits::JointVector&>(),
                                         std::declval<const typename Traits::JointVector&>(),
                                         std::declval<const typename Traits::Options&>(),
                                         std::declval<JointMatrix<Traits>&>(), std::declval<JointMatrix<Traits>&>()))>>
    : std::true_type {};

template <class... M>
void zero_all(M&... m) noexcept {
  (m.setZero(), ...);
}

template <class... M>
bool finite_all(const M&... m) noexcept {
  return (all_finite(m) && ...);
}

// qdd = M^-1 (tau - h), with M and its Cholesky factor, from a joint state.
template <class Traits>
Status forward_dynamics_factored(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                                 const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                                 const typename Traits::Options& opt, JointVectorOf<Traits>& qdd,
                                 JointMatrix<Traits>& M, SmallCholesky<typename Traits::Scalar, Traits::kDof>& llt,
                                 typename Traits::Configuration& cfg) noexcept {
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st) && !(all_finite(qd) && all_finite(tau))) st = Status::NonFiniteInput;
  JointVectorOf<Traits> h;
  if (ok(st)) st = mass_matrix_and_bias<Traits>(model, cfg, qd, opt, M, h);
  if (ok(st)) {
    if (!llt.compute(M)) st = Status::Singular;
  }
  if (ok(st)) {
    qdd = llt.solve(JointVectorOf<Traits>(tau - h));
    if (!all_finite(qdd)) st = Status::Singular;
  }
  if (!ok(st)) qdd.setZero();
  return st;
}

}  // namespace detail

// The model of a family with its casts to the dual scalars of the derivative kernels, made
// once (create) and reused by every derivative call that takes it: a controller's
// derivative context. Fixed size, no heap; copyable. Measured on the Delta: the cast is a
// fifth of inverse_dynamics_joint_derivatives and forward_dynamics_derivatives and four of
// them in an RK4 transition_jacobians (docs/performance.md).
template <class Traits>
class DerivativeWorkspace {
 public:
  static constexpr int n = Traits::kDof;
  using Model = typename Traits::Model;

  // Ok, or the status of the model's cast (a parameter not representable in the dual scalar).
  static Status create(const Model& m, DerivativeWorkspace& out) noexcept {
    out.model_ = m;
    out.rates_ = detail::DualModel<Traits, 2 * n>(m);
    out.joints_ = detail::DualModel<Traits, n>(m);
    out.status_ = ok(out.rates_.status) ? out.joints_.status : out.rates_.status;
    return out.status_;
  }
  Status status() const noexcept { return status_; }
  const Model& model() const noexcept { return model_; }
  // In DualVec<S, 2n> (d/dq and d/dqd at once) and DualVec<S, n> (d/dq).
  const detail::DualModel<Traits, 2 * n>& rates() const noexcept { return rates_; }
  const detail::DualModel<Traits, n>& joints() const noexcept { return joints_; }

 private:
  Model model_;
  detail::DualModel<Traits, 2 * n> rates_;
  detail::DualModel<Traits, n> joints_;
  Status status_ = Status::InvalidParameters;
};

namespace detail {

// The double-scalar model and the DualVec<S, 2n> / DualVec<S, n> sources of a model or workspace.
template <class Traits>
const typename Traits::Model& plain_model(const typename Traits::Model& m) noexcept { return m; }
template <class Traits>
const typename Traits::Model& plain_model(const DerivativeWorkspace<Traits>& w) noexcept { return w.model(); }
template <class Traits>
const typename Traits::Model& rates_source(const typename Traits::Model& m) noexcept { return m; }
template <class Traits>
const DualModel<Traits, 2 * Traits::kDof>& rates_source(const DerivativeWorkspace<Traits>& w) noexcept {
  return w.rates();
}
}  // namespace detail

namespace detail {

template <class Traits>
Status source_status(const typename Traits::Model&) noexcept { return Status::Ok; }
template <class Traits>
Status source_status(const DerivativeWorkspace<Traits>& w) noexcept { return w.status(); }

// dtau/dq and dtau/dqd at q, configured as cfg: the family's closed form when its traits have
// one (efforts_jacobians), else the dual pass lifted or seeded from cfg. A workspace whose cast
// failed is refused on both routes.
template <class Traits, class Source>
Status configured_efforts_jacobians(const Source& src, const JointVectorOf<Traits>& q, const JointVectorOf<Traits>& qd,
                                    const JointVectorOf<Traits>& qdd, const typename Traits::Options& opt,
                                    const typename Traits::Configuration& cfg, JointMatrix<Traits>& dq,
                                    JointMatrix<Traits>& dqd) noexcept {
  if constexpr (has_efforts_jacobians<Traits>::value) {
    (void)q;
    Status st = source_status<Traits>(src);
    if (ok(st)) st = Traits::efforts_jacobians(plain_model<Traits>(src), cfg, qd, qdd, opt, dq, dqd);
    if (!ok(st)) zero_all(dq, dqd);
    return st;
  } else {
    return efforts_jacobians<Traits>(rates_source<Traits>(src), q, qd, qdd, opt, dq, dqd, &cfg);
  }
}

template <class Traits, class Source>
Status inverse_dynamics_joint_derivatives_from(const Source& src, const JointVectorOf<Traits>& q,
                                               const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& qdd,
                                               JointMatrix<Traits>& dtau_dq, JointMatrix<Traits>& dtau_dqd,
                                               JointMatrix<Traits>& dtau_dqdd, const typename Traits::Options& opt) noexcept {
  Status st = all_finite(qd) && all_finite(qdd) ? Status::Ok : Status::NonFiniteInput;
  // The plain configuration first: M is formed at it, and it seeds the dual pass.
  typename Traits::Configuration cfg;
  if (ok(st)) st = configure_checked<Traits>(plain_model<Traits>(src), q, cfg, opt);
  if (ok(st)) st = configured_efforts_jacobians<Traits>(src, q, qd, qdd, opt, cfg, dtau_dq, dtau_dqd);
  if (ok(st)) st = configured_mass_matrix<Traits>(plain_model<Traits>(src), cfg, opt, dtau_dqdd);
  if (ok(st) && !finite_all(dtau_dq, dtau_dqd, dtau_dqdd)) st = Status::NonFiniteInput;
  if (!ok(st)) zero_all(dtau_dq, dtau_dqd, dtau_dqdd);
  return st;
}

template <class Traits, class Source>
Status forward_dynamics_derivatives_from(const Source& src, const JointVectorOf<Traits>& q,
                                         const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                                         JointMatrix<Traits>& dqdd_dq, JointMatrix<Traits>& dqdd_dqd,
                                         JointMatrix<Traits>& dqdd_dtau, const typename Traits::Options& opt,
                                         JointVectorOf<Traits>* qdd_out) noexcept {
  JointVectorOf<Traits> qdd;
  JointMatrix<Traits> M;
  detail::SmallCholesky<typename Traits::Scalar, Traits::kDof> llt;
  typename Traits::Configuration cfg;
  Status st = forward_dynamics_factored<Traits>(plain_model<Traits>(src), q, qd, tau, opt, qdd, M, llt, cfg);
  if (ok(st)) st = configured_efforts_jacobians<Traits>(src, q, qd, qdd, opt, cfg, dqdd_dq, dqdd_dqd);
  if (ok(st)) {
    // Column by column, as forward_dynamics solves (core/linear_solve.hpp, SmallCholesky).
    using Column = JointVectorOf<Traits>;
    for (int c = 0; c < Traits::kDof; ++c) {
      const Column a = dqdd_dq.col(c), b = dqdd_dqd.col(c);
      dqdd_dq.col(c) = -llt.solve(a);
      dqdd_dqd.col(c) = -llt.solve(b);
      dqdd_dtau.col(c) = llt.solve(Column(Column::Unit(c)));
    }
    if (!finite_all(dqdd_dq, dqdd_dqd, dqdd_dtau)) st = Status::NonFiniteInput;
  }
  if (!ok(st)) {
    zero_all(dqdd_dq, dqdd_dqd, dqdd_dtau);
    qdd.setZero();
  }
  if (qdd_out) *qdd_out = qdd;
  return st;
}

template <class Traits>
Status mass_matrix_derivatives_from(const typename Traits::Model& plain, const DualModel<Traits, Traits::kDof>& cast,
                                    const JointVectorOf<Traits>& q, JointMatrix<Traits> (&dM)[Traits::kDof],
                                    const typename Traits::Options& opt, JointMatrix<Traits>* M_out) noexcept {
  constexpr int n = Traits::kDof;
  using F = DualFamily<Traits, n>;
  using DT = typename F::DT;
  F fam(cast, opt);
  Status st = fam.status;
  typename Traits::Configuration cfg;
  const typename Traits::Configuration* known = nullptr;
  if constexpr (uses_plain_configuration<Traits, n>()) {  // a plain configure costs less than the dual one
    if (ok(st)) st = configure_checked<Traits>(plain, q, cfg, opt);
    if (ok(st)) {
      seed_dual<Traits>(fam, &cfg);
      known = &cfg;
    }
  } else {
    (void)plain;
  }
  JointMatrix<DT> Md;
  typename DT::Configuration dcfg;
  if (ok(st)) st = dual_configure<Traits>(fam, lift<typename F::D>(q, 0), known, dcfg);
  if (ok(st)) st = configured_mass_matrix<DT>(fam.model, dcfg, fam.opt, Md);
  if (ok(st)) st = finite_or_zero(Md);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) dM[k](i, j) = ok(st) ? Md(i, j).d[k] : typename Traits::Scalar(0);
    if (ok(st) && !all_finite(dM[k])) st = Status::NonFiniteInput;
  }
  if (!ok(st))
    for (auto& m : dM) m.setZero();
  if (M_out) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) (*M_out)(i, j) = ok(st) ? Md(i, j).v : typename Traits::Scalar(0);
  }
  return st;
}

}  // namespace detail

// d tau / d(q, qd, qdd) of tau = M(q) qdd + h(q, qd); the last is M(q). Every kernel below
// also takes a DerivativeWorkspace in place of the model (the same results, without the
// per-call cast of the model to the dual scalar).
template <class Traits>
Status inverse_dynamics_joint_derivatives(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                                          const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& qdd,
                                          JointMatrix<Traits>& dtau_dq, JointMatrix<Traits>& dtau_dqd,
                                          JointMatrix<Traits>& dtau_dqdd,
                                          const typename Traits::Options& opt = {}) noexcept {
  return detail::inverse_dynamics_joint_derivatives_from<Traits>(model, q, qd, qdd, dtau_dq, dtau_dqd, dtau_dqdd, opt);
}
template <class Traits>
Status inverse_dynamics_joint_derivatives(const DerivativeWorkspace<Traits>& ws, const JointVectorOf<Traits>& q,
                                          const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& qdd,
                                          JointMatrix<Traits>& dtau_dq, JointMatrix<Traits>& dtau_dqd,
                                          JointMatrix<Traits>& dtau_dqdd,
                                          const typename Traits::Options& opt = {}) noexcept {
  return detail::inverse_dynamics_joint_derivatives_from<Traits>(ws, q, qd, qdd, dtau_dq, dtau_dqd, dtau_dqdd, opt);
}

// d qdd / d(q, qd, tau) of the forward dynamics qdd = M^-1 (tau - h). `qdd` (optional) receives
// the accelerations themselves.
template <class Traits>
Status forward_dynamics_derivatives(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                                    const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                                    JointMatrix<Traits>& dqdd_dq, JointMatrix<Traits>& dqdd_dqd,
                                    JointMatrix<Traits>& dqdd_dtau, const typename Traits::Options& opt = {},
                                    JointVectorOf<Traits>* qdd_out = nullptr) noexcept {
  return detail::forward_dynamics_derivatives_from<Traits>(model, q, qd, tau, dqdd_dq, dqdd_dqd, dqdd_dtau, opt,
                                                           qdd_out);
}
template <class Traits>
Status forward_dynamics_derivatives(const DerivativeWorkspace<Traits>& ws, const JointVectorOf<Traits>& q,
                                    const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                                    JointMatrix<Traits>& dqdd_dq, JointMatrix<Traits>& dqdd_dqd,
                                    JointMatrix<Traits>& dqdd_dtau, const typename Traits::Options& opt = {},
                                    JointVectorOf<Traits>* qdd_out = nullptr) noexcept {
  return detail::forward_dynamics_derivatives_from<Traits>(ws, q, qd, tau, dqdd_dq, dqdd_dqd, dqdd_dtau, opt, qdd_out);
}

// dM/dq_k, k = 0..n-1, by one dual pass (the closed form when the family has one).
template <class Traits>
Status mass_matrix_derivatives(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                               JointMatrix<Traits> (&dM)[Traits::kDof], const typename Traits::Options& opt = {},
                               JointMatrix<Traits>* M_out = nullptr) noexcept {
  const detail::DualModel<Traits, Traits::kDof> cast(model);
  return detail::mass_matrix_derivatives_from<Traits>(model, cast, q, dM, opt, M_out);
}
template <class Traits>
Status mass_matrix_derivatives(const DerivativeWorkspace<Traits>& ws, const JointVectorOf<Traits>& q,
                               JointMatrix<Traits> (&dM)[Traits::kDof], const typename Traits::Options& opt = {},
                               JointMatrix<Traits>* M_out = nullptr) noexcept {
  return detail::mass_matrix_derivatives_from<Traits>(ws.model(), ws.joints(), q, dM, opt, M_out);
}

namespace detail {

template <class Traits, class Source>
Status coriolis_matrix_from(const Source& src, const JointVectorOf<Traits>& q, const JointVectorOf<Traits>& qd,
                            JointMatrix<Traits>& C, const typename Traits::Options& opt) noexcept {
  constexpr int n = Traits::kDof;
  using S = typename Traits::Scalar;
  Status st = all_finite(qd) ? Status::Ok : Status::NonFiniteInput;
  if constexpr (has_efforts_jacobians<Traits>::value) {
    // C = 1/2 dh/dqd: the velocity part of h_i is qd^T Gamma_i qd with Gamma_ijk symmetric in j, k,
    // so dh_i/dqd_j = 2 sum_k Gamma_ijk qd_k = 2 C_ij (the family's closed-form Jacobians).
    typename Traits::Configuration cfg;
    JointMatrix<Traits> dq;
    if (ok(st)) st = source_status<Traits>(src);  // a failed workspace first, as the dual route
    if (ok(st)) st = configure_checked<Traits>(plain_model<Traits>(src), q, cfg, opt);
    if (ok(st)) st = configured_efforts_jacobians<Traits>(src, q, qd, JointVectorOf<Traits>::Zero(), opt, cfg, dq, C);
    if (!ok(st)) { C.setZero(); return st; }
    C /= S(2);
    return finite_or_zero(C);
  }
  JointMatrix<Traits> dM[n];
  if (ok(st)) st = pardyn::mass_matrix_derivatives<Traits>(src, q, dM, opt);
  if (!ok(st)) { C.setZero(); return st; }
  // C_ij = 1/2 sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k, term by term.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      S c = S(0);
      for (int k = 0; k < n; ++k) c += (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd(k);
      C(i, j) = c / S(2);
    }
  return finite_or_zero(C);
}

}  // namespace detail

// Coriolis matrix by the Christoffel symbols of M: C(q, qd) qd = h(q, qd) - g(q), Mdot - 2C skew.
template <class Traits>
Status coriolis_matrix(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                       const JointVectorOf<Traits>& qd, JointMatrix<Traits>& C,
                       const typename Traits::Options& opt = {}) noexcept {
  return detail::coriolis_matrix_from<Traits>(model, q, qd, C, opt);
}
template <class Traits>
Status coriolis_matrix(const DerivativeWorkspace<Traits>& ws, const JointVectorOf<Traits>& q,
                       const JointVectorOf<Traits>& qd, JointMatrix<Traits>& C,
                       const typename Traits::Options& opt = {}) noexcept {
  return detail::coriolis_matrix_from<Traits>(ws, q, qd, C, opt);
}

// Joint-space kinetic energy 1/2 qd^T M(q) qd.
template <class Traits>
Status kinetic_energy(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                      const JointVectorOf<Traits>& qd, typename Traits::Scalar& T,
                      const typename Traits::Options& opt = {}) noexcept {
  using S = typename Traits::Scalar;
  JointMatrix<Traits> M;
  Status st = detail::all_finite(qd) ? Status::Ok : Status::NonFiniteInput;
  if (ok(st)) st = mass_matrix<Traits>(model, q, M, opt);
  if (ok(st)) {
    T = qd.dot(M * qd) / S(2);
    if (!detail::is_finite(T)) st = Status::NonFiniteInput;
  }
  if (!ok(st)) T = S(0);
  return st;
}

}  // namespace pardyn
