#pragma once
// Online payload estimation for any family with a dynamic regressor (docs/identification.md,
// "Payload estimation"). The payload adds to the platform's standard parameters, the columns
// Y_P of the regressor from kPlatformBegin: the mass (every family), then its first moments
// m c (3) and its inertia about the platform's reference point (6) where the platform
// rotates (3-RPS, Carpal Wrist). With the known robot's parameters pi_0 (the model, plus any
// identified friction), each control cycle gives the measurement
//   tau - Y(q, qd, qdd) pi_0 = Y_P(q, qd, qdd) delta
// of the first K payload parameters delta, which recursive least squares (core/rls.hpp)
// follows. One regressor_joint and one RLS update per cycle; no heap.
//   Id: a family's IdentificationTraits (delta/regressor.hpp, rps3/regressor.hpp, ...).
//   K:  1 (mass), 4 (mass and centre of mass; the payload's own inertia neglected) or 10.
#include "pardyn/core/identification.hpp"
#include "pardyn/core/rls.hpp"

namespace pardyn {

template <class Id, int K = Id::kPlatformParams>
class PayloadEstimator {
  static_assert(K >= 1 && K <= Id::kPlatformParams, "K payload parameters among the platform's");

 public:
  using S = typename Id::Scalar;
  using Model = typename Id::Model;
  using Options = typename Id::Options;
  using Parameters = Eigen::Matrix<S, Id::kParams, 1>;
  using Estimate = Eigen::Matrix<S, K, 1>;
  using Rls = RecursiveLeastSquares<S, K, 3>;

  // The known robot is `m` without payload (its standard parameters, no friction: see
  // set_known_parameters). The estimate starts at zero payload.
  static Status create(const Model& m, const Options& dyn, const RlsOptions<S>& rls, PayloadEstimator& out) noexcept {
    Parameters known;
    Status st = Id::parameters(m, known);  // a model whose parameters overflow: NonFiniteInput
    if (ok(st)) st = Rls::create(rls, Estimate::Zero(), out.rls_);
    if (!ok(st)) return st;
    out.model_ = m;
    out.opt_ = dyn;
    out.known_ = known;
    return Status::Ok;
  }

  // The known robot's standard parameters (e.g. with identified friction); must be finite.
  Status set_known_parameters(const Parameters& pi) noexcept {
    if (!detail::all_finite(pi)) return Status::NonFiniteInput;
    known_ = pi;
    return Status::Ok;
  }

  // One cycle: measured joint state and actuator efforts. The regressor's status (a state
  // it refuses: NonFiniteInput, Singular, Unreachable) or the RLS's; no update then.
  Status update(const Vec3<S>& q, const Vec3<S>& qd, const Vec3<S>& qdd, const Vec3<S>& tau) noexcept {
    if (!detail::all_finite(tau)) return Status::NonFiniteInput;
    Eigen::Matrix<S, 3, Id::kParams> Y;
    const Status st = Id::regressor_joint(model_, q, qd, qdd, Y, opt_);
    if (!ok(st)) return st;
    const Vec3<S> y = tau - Y * known_;
    const Eigen::Matrix<S, 3, K> Phi = Y.template middleCols<K>(Id::kPlatformBegin);
    return rls_.update(Phi, y);
  }

  // The payload was changed (a pick or a place): keep the estimate, re-open the covariance.
  void payload_changed() noexcept { rls_.reset_covariance(); }
  void reset() noexcept { rls_.reset(Estimate::Zero()); }

  const S& mass() const noexcept { return rls_.estimate()(0); }
  S mass_std() const noexcept { return rls_.standard_deviation()(0); }
  // Centre of mass of the payload in the platform frame, (m c) / m; zero while K < 4 or
  // the mass estimate is not positive.
  Vec3<S> offset() const noexcept {
    if (K < 4 || !(mass() > S(0))) return Vec3<S>::Zero();
    const Vec3<S> mc = first_moment();
    const Vec3<S> c = mc / mass();
    return detail::all_finite(c) ? c : Vec3<S>(Vec3<S>::Zero());
  }
  Vec3<S> first_moment() const noexcept {
    Vec3<S> mc = Vec3<S>::Zero();
    for (int k = 1; k < K && k < 4; ++k) mc(k - 1) = rls_.estimate()(k);
    return mc;
  }
  const Estimate& estimate() const noexcept { return rls_.estimate(); }
  const Rls& rls() const noexcept { return rls_; }
  const Parameters& known_parameters() const noexcept { return known_; }
  // The dynamics options the regressor runs with; a family with an iterative forward
  // kinematics (the 3-RPS) takes its warm start here (opt.seed = the previous cycle's pose).
  const Options& dynamics_options() const noexcept { return opt_; }
  Options& dynamics_options() noexcept { return opt_; }

 private:
  Model model_;
  Options opt_;
  Parameters known_ = Parameters::Zero();
  Rls rls_;
};

}  // namespace pardyn
