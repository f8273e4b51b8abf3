// libFuzzer harness for identification (docs/robustness.md, "Fuzzing"; docs/identification.md):
// each family's regressor from a platform state and from a joint state, parameters() and
// from_parameters() ({delta,rps3,carpal}/regressor.hpp), core/rls.hpp (create, update, reset)
// and core/payload_estimator.hpp (create, update, payload_changed, reset); float and double.
// Asserts: no crash or UB, outputs finite when Ok and zeroed otherwise, a refused update leaves
// the estimate and covariance as they were, and, scale-free (relative to the magnitudes of the
// terms Y_kj pi_j and of the state's terms at the robot's parameter scale), Y pi equals the
// inverse dynamics in the robot's own units, for the model and for every model
// from_parameters() accepts, whose parameters() give back the vector it was made from.
#include <algorithm>
#include <cstring>

#include "fuzz_families.hpp"
#include "pardyn/carpal/regressor.hpp"
#include "pardyn/core/payload_estimator.hpp"
#include "pardyn/delta/regressor.hpp"
#include "pardyn/rps3/regressor.hpp"

namespace {

using namespace pardyn;
using pardyn_fuzz::amax;
using pardyn_fuzz::check_outputs;
using pardyn_fuzz::finite;
using pardyn_fuzz::Reader;
using pardyn_fuzz::tolerance;

template <class S, int F> struct Id;
template <class S> struct Id<S, 0> : delta::IdentificationTraits<S> {
  static Status tau(const delta::DeltaModel<S>& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, Vec3<S>& t,
                    const delta::DynamicsOptions<S>& opt) {
    return delta::inverse_dynamics(m, x, xd, xdd, t, opt);
  }
};
template <class S> struct Id<S, 1> : rps3::IdentificationTraits<S, rps3::Actuation::Revolute> {
  static Status tau(const rps3::RPS3Model<S>& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, Vec3<S>& t,
                    const rps3::DynamicsOptions<S>& opt) {
    return rps3::inverse_dynamics(m, rps3::Actuation::Revolute, x, xd, xdd, t, opt);
  }
};
template <class S> struct Id<S, 2> : rps3::IdentificationTraits<S, rps3::Actuation::Prismatic> {
  static Status tau(const rps3::RPS3Model<S>& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, Vec3<S>& t,
                    const rps3::DynamicsOptions<S>& opt) {
    return rps3::inverse_dynamics(m, rps3::Actuation::Prismatic, x, xd, xdd, t, opt);
  }
};
template <class S> struct Id<S, 3> : carpal::IdentificationTraits<S> {
  static Status tau(const carpal::CarpalModel<S>& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd,
                    Vec3<S>& t, const carpal::DynamicsOptions<S>& opt) {
    return carpal::inverse_dynamics(m, x, xd, xdd, t, opt);
  }
};

// |Y pi - tau| per actuator within tol of the computation's magnitudes, plus a floor for
// subnormal numbers. The magnitudes: the terms Y_kj pi_j and tau_k, and the state's own terms
// at the robot's parameter scale, sum_j |Y_kj| max_j |pi_j|: the kernels form the whole
// chain's motion (here the legs' terms reach 4e17, Y's leg columns) even where a body's
// parameters are small or zero, and their rounding is relative to those terms, not to the
// torque they cancel down to (the finding kept as tests/fuzz/corpus/identify/regress_float_cancellation: a Carpal
// Wrist with massless legs at rates whose leg columns reach 4e17 while the tool's torque is
// 6.6e4: double kept the torque to 9 (1e-4 relative, the last bits of terms ~1e17 that cancel),
// float gave 2^31). The comparison is in double, so a product that over- or underflows in S
// does not enter it. The subnormal floor: a parameter or a product of parameters the kernel
// forms below the normal range carries an absolute rounding error of up to denorm_min, not a
// relative one, which the state's factors then scale by up to |Y_kj| (the finding of
// tests/fuzz/corpus/identify/regress_subnormal_parameters: a model from_parameters() made of
// parameters scaled by 8e-320, whose torque at accelerations of 1e183 met Y pi to 5e-6, not 1e-7).
template <class YM, class PV>
void check_linear(const YM& Y, const PV& pi, const Vec3<typename PV::Scalar>& tau, double tol, const char* what) {
  const Eigen::MatrixXd Yd = Y.template cast<double>();
  const Eigen::VectorXd pd = pi.template cast<double>();
  const double tiny = double(std::numeric_limits<typename PV::Scalar>::denorm_min());
  const double pmax = pd.cwiseAbs().maxCoeff();
  for (int k = 0; k < 3; ++k) {
    double sum = 0, size = std::abs(double(tau(k))), reach = 0;
    for (int j = 0; j < Yd.cols(); ++j) {
      sum += Yd(k, j) * pd(j);
      size += std::abs(Yd(k, j) * pd(j));
      reach += std::abs(Yd(k, j));
    }
    size += reach * pmax;
    const double floor = 1e3 * tiny * (Yd.cols() + reach);
    PARDYN_FUZZ_CHECK(std::abs(sum - double(tau(k))) <= tol * size + floor, what);
  }
}

template <class Mat>
bool same_bits(const Mat& a, const Mat& b) {
  return std::memcmp(a.data(), b.data(), sizeof(typename Mat::Scalar) * a.size()) == 0;
}

template <class S>
void fuzz_rls(Reader& in, bool raw) {
  using Rls = RecursiveLeastSquares<S, 2, 3>;
  RlsOptions<S> o;
  if (in.byte() & 1) {
    o.forgetting = in.value<S>(raw, -0.1, 1.1);
    o.initial_variance = in.value<S>(raw, -1, 1e3);
    o.max_variance = in.value<S>(raw, -1, 1e9);
  }
  const typename Rls::Vector theta0 = in.vec<S, 2>(raw, -10, 10);
  Rls rls;
  const Status st = Rls::create(o, theta0, rls);
  if (!ok(st)) return;
  PARDYN_FUZZ_CHECK(finite(rls.estimate()) && finite(rls.covariance()), "rls create finite");
  const int n = in.byte() % 8;
  for (int k = 0; k < n && !in.empty(); ++k) {
    typename Rls::Rows Phi;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 2; ++j) Phi(i, j) = in.value<S>(raw, -10, 10);
    const Vec3<S> y = in.vec<S, 3>(raw, -100, 100);
    const typename Rls::Vector th = rls.estimate();
    const typename Rls::Matrix P = rls.covariance();
    const Status su = rls.update(Phi, y);
    if (ok(su)) {
      PARDYN_FUZZ_CHECK(finite(rls.estimate()) && finite(rls.covariance()), "rls update finite");
      PARDYN_FUZZ_CHECK(std::isfinite(double(rls.noise_variance())) && rls.noise_variance() >= S(0),
                        "rls noise variance finite, >= 0");
      PARDYN_FUZZ_CHECK(finite(rls.standard_deviation()), "rls standard deviation finite");
      PARDYN_FUZZ_CHECK(rls.covariance() == rls.covariance().transpose(), "rls covariance symmetric");
    } else {
      PARDYN_FUZZ_CHECK(same_bits(th, rls.estimate()) && same_bits(P, rls.covariance()),
                        "refused rls update leaves the state");
    }
  }
  rls.reset(theta0);
  PARDYN_FUZZ_CHECK(rls.estimate() == theta0 && rls.updates() == 0, "rls reset");
}

template <class S, int F>
void run(Reader& in, std::uint8_t flags) {
  using Fam = pardyn_fuzz::Family<S, F>;
  using Tr = typename Fam::Traits;
  using I = Id<S, F>;
  using PV = Eigen::Matrix<S, I::kParams, 1>;
  using YM = Eigen::Matrix<S, 3, I::kParams>;
  const bool raw = flags & 2;
  typename Fam::Model m;
  typename Fam::Options opt;
  if (!Fam::read(in, raw, flags & 4, m, opt)) return;
  const double tol = 10 * tolerance<S>();
  const Vec3<S> q = in.vec<S, 3>(raw, Fam::q_lo, Fam::q_hi), qd = in.vec<S, 3>(raw, -3, 3),
                qdd = in.vec<S, 3>(raw, -30, 30);
  // The identity Y pi = tau is checked at mapped states (rates and accelerations in the
  // ranges above, any fuzzed robot); raw bit patterns test the contract only. A floating-point
  // identity holds to the rounding of the computation's intermediates, which raw states put
  // beyond any bound the oracle can form: campaign seed 2, a 3-RPS at rates whose leg columns
  // reach 1e255, where two legs' terms of 5e254 cancel to 1e229 in the kernel and to 3e253 in
  // Y pi (tests/fuzz/corpus/identify/regress_raw_rates_1e255).
  const bool identity = !raw;

  // A valid model's standard parameters are products of its values (m1 c1^2, ...), which can
  // overflow where the values do not (found at seed 1: parameters() returned inf): refused
  // then, zeroed.
  PV pi;
  const Status sp0 = I::parameters(m, pi);
  check_outputs(ok(sp0), pi, "parameters");
  if (!ok(sp0)) return;

  YM Y;
  Status sy = I::regressor_joint(m, q, qd, qdd, Y, opt);
  check_outputs(ok(sy), Y, "regressor_joint");
  Vec3<S> tau;
  Status st = inverse_dynamics_joint<Tr>(m, q, qd, qdd, tau, opt);
  check_outputs(ok(st), tau, "inverse_dynamics_joint");
  if (identity && ok(sy) && ok(st)) check_linear(Y, pi, tau, tol, "Y(q, qd, qdd) pi = tau");

  // The task-space regressor at the pose of those joints (or the raw numbers, unmapped).
  const std::uint8_t what = in.byte();
  if (what & 1) {
    const Vec3<S> x = in.vec<S, 3>(raw, Fam::x_lo, Fam::x_hi), xd = in.vec<S, 3>(raw, -3, 3), xdd = in.vec<S, 3>(raw, -30, 30);
    YM Yx;
    const Status sx = I::regressor(m, x, xd, xdd, Yx, opt);
    check_outputs(ok(sx), Yx, "regressor");
    Vec3<S> tx;
    const Status stx = I::tau(m, x, xd, xdd, tx, opt);
    check_outputs(ok(stx), tx, "inverse_dynamics");
    if (identity && ok(sx) && ok(stx)) check_linear(Yx, pi, tx, tol, "Y(x, xd, xdd) pi = tau");
  }

  // from_parameters: a scaled or perturbed vector (one entry, or all of a fuzzed scale).
  if (what & 2) {
    PV pi2 = pi;
    const S scale = in.value<S>(raw, -0.5, 3);
    const int k = in.byte() % I::kParams;
    const S dk = in.value<S>(raw, -1, 1);
    if (what & 4) pi2.template head<I::kFrictionBegin>() *= scale;
    if (what & 8) pi2(k) += dk;
    typename Fam::Model out;
    ParameterMask mask = ~ParameterMask(0);
    const Status sp = I::from_parameters(pi2, m, out, &mask);
    if (ok(sp)) {
      PARDYN_FUZZ_CHECK(mask == 0, "from_parameters Ok: nothing unmapped");
      PV back;
      PARDYN_FUZZ_CHECK(ok(I::parameters(out, back)) && finite(back), "parameters of from_parameters finite");
      PARDYN_FUZZ_CHECK(amax(back - pi2) <= tol * (amax(pi2) + amax(pi)), "parameters(from_parameters(pi)) = pi");
      if (ok(sy)) {
        Vec3<S> t2;
        st = inverse_dynamics_joint<Tr>(out, q, qd, qdd, t2, opt);
        check_outputs(ok(st), t2, "inverse_dynamics_joint of from_parameters");
        if (identity && ok(st)) check_linear(Y, back, t2, tol, "Y pi' = tau of from_parameters(pi')");
      }
    } else {
      PARDYN_FUZZ_CHECK(mask != 0, "from_parameters refused: some parameter named");
    }
  }

  // The payload estimator on the family's regressor: a few updates at fuzzed joint states.
  if (what & 16) {
    using PE = PayloadEstimator<I>;
    RlsOptions<S> ro;
    if (what & 32) {
      ro.forgetting = in.value<S>(raw, 0.5, 1.0);
      ro.initial_variance = in.value<S>(raw, 1e-3, 1e3);
    }
    PE pe;
    if (ok(PE::create(m, opt, ro, pe))) {
      const int n = 1 + in.byte() % 4;
      for (int j = 0; j < n && !in.empty(); ++j) {
        const Vec3<S> qj = in.vec<S, 3>(raw, Fam::q_lo, Fam::q_hi), qdj = in.vec<S, 3>(raw, -3, 3),
                      qddj = in.vec<S, 3>(raw, -30, 30), tj = in.vec<S, 3>(raw, -20, 20);
        const typename PE::Estimate e0 = pe.estimate();
        const Status su = pe.update(qj, qdj, qddj, tj);
        if (ok(su)) {
          PARDYN_FUZZ_CHECK(finite(pe.estimate()) && std::isfinite(double(pe.mass())), "payload estimate finite");
          PARDYN_FUZZ_CHECK(std::isfinite(double(pe.mass_std())) && finite(pe.offset()), "payload std, offset finite");
        } else {
          PARDYN_FUZZ_CHECK(same_bits(e0, pe.estimate()), "refused payload update leaves the estimate");
        }
        if (j == 1) pe.payload_changed();
      }
      pe.reset();
      PARDYN_FUZZ_CHECK(pe.estimate().isZero(0), "payload reset");
    }
  }
  if (what & 64) fuzz_rls<S>(in, raw);
}

}  // namespace

// flags: bit 0 float, bit 1 raw bit patterns, bit 2 fuzzed model parameters, bits 3-4 family.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  pardyn_fuzz::dispatch(flags, [&](auto s, auto f) { run<decltype(s), decltype(f)::value>(in, flags); });
  return 0;
}
