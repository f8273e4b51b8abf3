#pragma once
// Generic joint-space terms of any robot family. A family's traits type provides
//   Scalar, kDof, Model, Options, JointVector, Configuration,
//   static Status configure(const Model&, const JointVector& q, Configuration&, const Options&);
//   static Status efforts(const Model&, const Configuration&, const JointVector& qd,
//                         const JointVector& qdd, const Options&, JointVector& tau);
// where efforts() is the inverse dynamics at a configured pose: tau = M(q) qdd + h(q, qd),
// returning why it could not (a family's inner solve refusing an overflowing rate, say).
// Everything below follows from that: M by unit accelerations, h and the gravity terms
// by zero accelerations / rates, forward dynamics by a Cholesky solve. A family may also
// provide M(q) in closed form (static Status mass_matrix(model, cfg, opt, M), detected below):
// then the kernels use it and the column route stays as the fallback and test oracle.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "pardyn/core/dual.hpp"
#include "pardyn/core/linear_solve.hpp"
#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace detail {

// Finite inputs can still overflow (rates near the square root of the largest scalar, huge
// parameters): a result that is not finite is zeroed and reported as NonFiniteInput
// instead of being returned as Ok (docs/robustness.md).
template <class Derived>
Status finite_or_zero(Eigen::MatrixBase<Derived>& out) noexcept {
  if (all_finite(out)) return Status::Ok;
  out.setZero();
  return Status::NonFiniteInput;
}

}  // namespace detail

template <class Traits>
using JointMatrix = Eigen::Matrix<typename Traits::Scalar, Traits::kDof, Traits::kDof>;

namespace detail {

// Optional part of the contract: static Status mass_matrix(const Model&, const Configuration&,
// const Options&, JointMatrix&) forms M(q) directly (the Delta's closed form, say).
template <class Traits, class = void>
struct has_mass_matrix : std::false_type {};
template <class Traits>
struct has_mass_matrix<Traits, std::void_t<decltype(Traits::mass_matrix(
                                   std::declval<const typename Traits::Model&>(),
                                   std::declval<const typename Traits::Configuration&>(),
                                   std::declval<const typename Traits::Options&>(),
                                   std::declval<JointMatrix<Traits>&>()))>> : std::true_type {};

// Optional part of the contract: static Status gravity(const Model&, const Configuration&,
// const Options&, JointVector& g) forms the torques at rest directly (the Delta's closed form,
// a tenth of an inverse-dynamics call); else they are efforts(q, 0, 0).
template <class Traits, class = void>
struct has_gravity : std::false_type {};
template <class Traits>
struct has_gravity<Traits, std::void_t<decltype(Traits::gravity(std::declval<const typename Traits::Model&>(),
                                                                 std::declval<const typename Traits::Configuration&>(),
                                                                 std::declval<const typename Traits::Options&>(),
                                                                 std::declval<typename Traits::JointVector&>()))>>
    : std::true_type {};

// Optional part of the contract: static Status path_terms(const Model&, const Configuration&,
// const JointVector& dq, const JointVector& ddq, const Options&, JointVector& a, JointVector& b)
// forms a = M(q) dq and b = M(q) ddq + C(q, dq) dq together (the Delta's one pass over its legs);
// else they are efforts(q, 0, dq) - g and efforts(q, dq, ddq) - g.
template <class Traits, class = void>
struct has_path_terms : std::false_type {};
template <class Traits>
struct has_path_terms<Traits, std::void_t<decltype(Traits::path_terms(
                                  std::declval<const typename Traits::Model&>(),
                                  std::declval<const typename Traits::Configuration&>(),
                                  std::declval<const typename Traits::JointVector&>(),
                                  std::declval<const typename Traits::JointVector&>(),
                                  std::declval<const typename Traits::Options&>(),
                                  std::declval<typename Traits::JointVector&>(),
                                  std::declval<typename Traits::JointVector&>()))>> : std::true_type {};

}  // namespace detail

// g(q) of a configured pose: the family's closed form when its traits have one, else the
// efforts at zero rates and accelerations.
template <class Traits>
Status configured_gravity(const typename Traits::Model& model, const typename Traits::Configuration& cfg,
                          const typename Traits::Options& opt, typename Traits::JointVector& g) noexcept {
  using V = typename Traits::JointVector;
  Status st;
  if constexpr (detail::has_gravity<Traits>::value)
    st = Traits::gravity(model, cfg, opt, g);
  else
    st = Traits::efforts(model, cfg, V::Zero(), V::Zero(), opt, g);
  if (!ok(st)) g.setZero();
  return st;
}

// The terms of the torque along a path at a configured pose (timing/coefficients.hpp): with
// g = g(q), a = M(q) dq and b = M(q) ddq + C(q, dq) dq, so that at thetad = dq sd and
// thetadd = dq sdd + ddq sd^2 the efforts are a sdd + b sd^2 + g. The family's path_terms
// when its traits have them, else two efforts calls minus g.
template <class Traits>
Status configured_path_terms(const typename Traits::Model& model, const typename Traits::Configuration& cfg,
                             const typename Traits::JointVector& dq, const typename Traits::JointVector& ddq,
                             const typename Traits::Options& opt, typename Traits::JointVector& g,
                             typename Traits::JointVector& a, typename Traits::JointVector& b) noexcept {
  using V = typename Traits::JointVector;
  Status st = configured_gravity<Traits>(model, cfg, opt, g);
  if constexpr (detail::has_path_terms<Traits>::value) {
    if (ok(st)) st = Traits::path_terms(model, cfg, dq, ddq, opt, a, b);
  } else {
    if (ok(st)) st = Traits::efforts(model, cfg, V::Zero(), dq, opt, a);
    if (ok(st)) st = Traits::efforts(model, cfg, dq, ddq, opt, b);
    if (ok(st)) { a -= g; b -= g; }
  }
  if (!ok(st)) { g.setZero(); a.setZero(); b.setZero(); }
  return st;
}

namespace detail {
// 2^-(p/2) for a p-bit significand, about sqrt(eps) (2^-26 in double, 2^-12 in float), exact.
template <class T>
constexpr T sqrt_epsilon() noexcept {
  T r(1);
  for (int i = 0; i < std::numeric_limits<T>::digits / 2; ++i) r /= T(2);
  return r;
}
}  // namespace detail

// M(q) of a configured pose from the efforts at rates qd: tau(qd, qdd) = M qdd + h(qd) is
// affine in qdd, so column j is (tau(qd, c e_j) - h) / c (kDof + 1 inverse-dynamics calls, h too).
// Its rounding is eps |h| / c against |M|: with c = 1 a fast state (h grows with qd^2; a float
// 3-RPS at 540 rad/s has |h| / |M| ~ 1e6) loses every digit of M, and a tiny robot's gravity
// does the same at rest. So when that rounding exceeds sqrt(eps) |M| (|h| > |M| / sqrt(eps):
// 6.7e7 in double, 4,096 in float), or when M's asymmetry does (the efforts' own cancellation,
// which eps |h| does not see), the columns are formed again at c = 2^k near |h| / |M| (a
// power of two: the scaling is exact). A pass whose M is all rounding gains about 1 / eps in c,
// so the passes end within 3 + max_exponent / (digits - 3) (9 in float, 23 in double) with M good to
// sqrt(eps), or with c at the top of the scalar's range and M still rounding: then |h| / |M| is
// beyond the scalar (M's torques at any resolving c would overflow) and the route returns
// NonFiniteInput rather than an M without digits (derivatives_fuzz seed 10: a float Carpal
// Wrist at 1.4e10 rad/s, |h| / |M| ~ 2e20, needed four passes where three were allowed). Below
// the threshold, where every state of a machine is (the Carpal Wrist at rest has
// |g| / |M| ~ 1e2, where a threshold of 64 would double its cost), M is good to eps |h| / |M|
// and a state pays one comparison. The fallback of families without a closed-form M, and the
// test oracle of those with one.
template <class Traits>
Status mass_matrix_and_bias_by_columns(const typename Traits::Model& model, const typename Traits::Configuration& cfg,
                                       const typename Traits::JointVector& qd, const typename Traits::Options& opt,
                                       JointMatrix<Traits>& M, typename Traits::JointVector& h) noexcept {
  using S = typename Traits::Scalar;
  using V = typename Traits::JointVector;
  using Plain = std::decay_t<decltype(dual_value(std::declval<S>()))>;
  V col;
  Status st = Traits::efforts(model, cfg, qd, V::Zero(), opt, h);
  Plain c(1), inv_c(1);
  // c gains about 1 / eps per pass while M is rounding (2^21 or more: the rounding of col - h is a
  // few ulps of h), so these passes reach the top of the range (2^126 in float, 2^1022 in double).
  constexpr int kMaxPasses = 3 + std::numeric_limits<Plain>::max_exponent / (std::numeric_limits<Plain>::digits - 3);
  bool resolved = false;
  for (int pass = 0; pass < kMaxPasses && ok(st); ++pass) {
    for (int j = 0; j < Traits::kDof && ok(st); ++j) {
      st = Traits::efforts(model, cfg, qd, V::Unit(j) * S(c), opt, col);
      M.col(j) = (col - h) * S(inv_c);
    }
    if (!ok(st)) break;
    Plain h_max(0), m_max(0), asym(0);
    using std::abs;
    for (int i = 0; i < Traits::kDof; ++i) {
      h_max = std::max(h_max, Plain(abs(dual_value(h(i)))));
      for (int j = 0; j < Traits::kDof; ++j) {
        m_max = std::max(m_max, Plain(abs(dual_value(M(i, j)))));
        if (j > i) asym = std::max(asym, Plain(abs(dual_value(M(i, j)) - dual_value(M(j, i)))));
      }
    }
    // Two estimates of the columns' rounding: eps |h| / c, and the asymmetry of M (columns i
    // and j round independently), which also sees the cancellation inside the efforts, up to
    // 200 |h| near a singular pose (derivatives_fuzz seed 11: a double Carpal Wrist at
    // 8,600 rad/s, |h| / |M| = 5e7, just below the first test, had M 2.4e-6 off).
    resolved = !(h_max * detail::sqrt_epsilon<Plain>() > c * m_max);
    if (resolved && !(asym > detail::sqrt_epsilon<Plain>() * m_max)) break;
    // M all rounding (or exactly 0) at this c: it is below eps |h| / c, so scale by at least 1 / eps.
    const Plain m_seen = std::max(m_max, std::numeric_limits<Plain>::epsilon() * h_max / c);
    int e = 0;
    std::frexp(h_max / m_seen, &e);  // h_max / m_seen < 2^e
    const Plain next = std::ldexp(Plain(1), std::min(e, std::numeric_limits<Plain>::max_exponent - 2));
    if (!(next > c)) break;  // as far as the scalar goes (or c is already above |h| / |M|)
    c = next;
    inv_c = Plain(1) / next;
  }
  if (ok(st) && !resolved) st = Status::NonFiniteInput;  // |h| / |M| beyond the scalar: no digit of M
  if (!ok(st)) {
    M.setZero();
    h.setZero();
    return st;
  }
  M = (M + M.transpose()).eval() / typename Traits::Scalar(2);  // symmetric by construction; remove rounding
  return Status::Ok;
}

// M(q) of a configured pose: the family's closed form when its traits have one, else by columns.
template <class Traits>
Status configured_mass_matrix(const typename Traits::Model& model, const typename Traits::Configuration& cfg,
                              const typename Traits::Options& opt, JointMatrix<Traits>& M) noexcept {
  Status st;
  if constexpr (detail::has_mass_matrix<Traits>::value) {
    st = Traits::mass_matrix(model, cfg, opt, M);
  } else {
    typename Traits::JointVector h;
    st = mass_matrix_and_bias_by_columns<Traits>(model, cfg, Traits::JointVector::Zero(), opt, M, h);
  }
  if (!ok(st)) M.setZero();
  return st;
}

// M(q) and h(q, qd) of a configured pose (one inverse-dynamics call for h with a closed-form M).
template <class Traits>
Status mass_matrix_and_bias(const typename Traits::Model& model, const typename Traits::Configuration& cfg,
                            const typename Traits::JointVector& qd, const typename Traits::Options& opt,
                            JointMatrix<Traits>& M, typename Traits::JointVector& h) noexcept {
  if constexpr (detail::has_mass_matrix<Traits>::value) {
    Status st = Traits::efforts(model, cfg, qd, Traits::JointVector::Zero(), opt, h);
    if (ok(st)) st = Traits::mass_matrix(model, cfg, opt, M);
    if (!ok(st)) {
      M.setZero();
      h.setZero();
    }
    return st;
  } else {
    return mass_matrix_and_bias_by_columns<Traits>(model, cfg, qd, opt, M, h);
  }
}

template <class Traits>
Status configure_checked(const typename Traits::Model& model, const typename Traits::JointVector& q,
                         typename Traits::Configuration& cfg, const typename Traits::Options& opt) noexcept {
  if (!detail::all_finite(q)) return Status::NonFiniteInput;
  return Traits::configure(model, q, cfg, opt);
}

template <class Traits>
Status mass_matrix(const typename Traits::Model& model, const typename Traits::JointVector& q,
                   JointMatrix<Traits>& M, const typename Traits::Options& opt = {}) noexcept {
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st)) st = configured_mass_matrix<Traits>(model, cfg, opt, M);
  if (!ok(st)) { M.setZero(); return st; }
  return detail::finite_or_zero(M);
}

// The column route from a joint vector, whatever the traits provide: the oracle of the
// closed forms (tests) and the reference of their speed (benchmarks).
template <class Traits>
Status mass_matrix_by_columns(const typename Traits::Model& model, const typename Traits::JointVector& q,
                              JointMatrix<Traits>& M, const typename Traits::Options& opt = {}) noexcept {
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  typename Traits::JointVector h;
  if (ok(st)) st = mass_matrix_and_bias_by_columns<Traits>(model, cfg, Traits::JointVector::Zero(), opt, M, h);
  if (!ok(st)) { M.setZero(); return st; }
  return detail::finite_or_zero(M);
}

// h(q, qd): Coriolis, centrifugal and gravity torques.
template <class Traits>
Status bias(const typename Traits::Model& model, const typename Traits::JointVector& q,
            const typename Traits::JointVector& qd, typename Traits::JointVector& h,
            const typename Traits::Options& opt = {}) noexcept {
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st) && !detail::all_finite(qd)) st = Status::NonFiniteInput;
  if (ok(st)) st = Traits::efforts(model, cfg, qd, Traits::JointVector::Zero(), opt, h);
  if (!ok(st)) { h.setZero(); return st; }
  return detail::finite_or_zero(h);
}

template <class Traits>
Status gravity_torques(const typename Traits::Model& model, const typename Traits::JointVector& q,
                       typename Traits::JointVector& tau_g, const typename Traits::Options& opt = {}) noexcept {
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st)) st = configured_gravity<Traits>(model, cfg, opt, tau_g);
  if (!ok(st)) { tau_g.setZero(); return st; }
  return detail::finite_or_zero(tau_g);
}

// tau = M qdd + h from a joint state.
template <class Traits>
Status inverse_dynamics_joint(const typename Traits::Model& model, const typename Traits::JointVector& q,
                              const typename Traits::JointVector& qd, const typename Traits::JointVector& qdd,
                              typename Traits::JointVector& tau, const typename Traits::Options& opt = {}) noexcept {
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st) && !(detail::all_finite(qd) && detail::all_finite(qdd))) st = Status::NonFiniteInput;
  if (ok(st)) st = Traits::efforts(model, cfg, qd, qdd, opt, tau);
  if (!ok(st)) { tau.setZero(); return st; }
  return detail::finite_or_zero(tau);
}

// qdd = M^-1 (tau - h). Singular when M is not numerically positive definite.
template <class Traits>
Status forward_dynamics(const typename Traits::Model& model, const typename Traits::JointVector& q,
                        const typename Traits::JointVector& qd, const typename Traits::JointVector& tau,
                        typename Traits::JointVector& qdd, const typename Traits::Options& opt = {}) noexcept {
  using V = typename Traits::JointVector;
  typename Traits::Configuration cfg;
  Status st = configure_checked<Traits>(model, q, cfg, opt);
  if (ok(st) && !(detail::all_finite(qd) && detail::all_finite(tau))) st = Status::NonFiniteInput;
  JointMatrix<Traits> M;
  V h;
  if (ok(st)) st = mass_matrix_and_bias<Traits>(model, cfg, qd, opt, M, h);
  if (!ok(st)) { qdd.setZero(); return st; }
  const detail::SmallCholesky<typename Traits::Scalar, Traits::kDof> llt(M);
  if (!llt.positive_definite()) { qdd.setZero(); return Status::Singular; }
  qdd = llt.solve(V(tau - h));
  if (!detail::all_finite(qdd)) { qdd.setZero(); return Status::Singular; }
  return Status::Ok;
}

}  // namespace pardyn
