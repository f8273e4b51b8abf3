#pragma once
// Joint references: callables  Status ref(const S& t, JointReference<S, N>& out)  that the
// runner samples at each control tick. Task-space references of a family live in that
// family's adapter (sim/delta.hpp).
#include <cmath>

#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

// q_initial before t_step, q_final from t_step on (rates and accelerations zero).
template <class S, int N>
struct StepReference {
  Vector<S, N> q_initial = Vector<S, N>::Zero();
  Vector<S, N> q_final = Vector<S, N>::Zero();
  S t_step = S(0);

  Status operator()(const S& t, JointReference<S, N>& out) const noexcept {
    out = JointReference<S, N>();
    out.q = t < t_step ? q_initial : q_final;
    return Status::Ok;
  }
};

// Samples held by the caller (row-major, count x N each; qd and qdd may be null = zero),
// taken at t0 + k dt and held between samples (zero-order hold); held at the last sample
// after the end. Not owning.
template <class S, int N>
struct SampledReference {
  const S* q = nullptr;
  const S* qd = nullptr;
  const S* qdd = nullptr;
  const S* x = nullptr;  // optional task-space points, count x 3
  long count = 0;
  S t0 = S(0);
  S dt = S(1e-3);

  Status operator()(const S& t, JointReference<S, N>& out) const noexcept {
    using std::floor;
    out = JointReference<S, N>();
    if (!q || count <= 0 || !(dt > S(0)) || !pardyn::detail::is_finite(dt) || !pardyn::detail::is_finite(t0))
      return Status::InvalidParameters;
    if (!pardyn::detail::is_finite(t)) return Status::NonFiniteInput;
    // Small bias so that t = t0 + k dt computed in floating point lands on sample k. The
    // index is clamped before the conversion (a long cannot hold (t - t0) / dt = 1e300).
    const S pos = (t - t0) / dt + S(1e-6);
    long k = 0;
    if (!(pos < S(count))) k = count - 1;  // also an overflowing quotient
    else if (pos > S(0)) k = static_cast<long>(floor(pos));
    for (int j = 0; j < N; ++j) {
      out.q(j) = q[k * N + j];
      out.qd(j) = qd ? qd[k * N + j] : S(0);
      out.qdd(j) = qdd ? qdd[k * N + j] : S(0);
    }
    if (x) {
      out.x = Vec3<S>(x[k * 3], x[k * 3 + 1], x[k * 3 + 2]);
      out.has_x = true;
    }
    return Status::Ok;
  }
};

// A joint reference from any callable f(t, q, qd, qdd) (returning void).
template <class S, int N, class F>
struct FunctionReference {
  F f;
  Status operator()(const S& t, JointReference<S, N>& out) const noexcept {
    out = JointReference<S, N>();
    f(t, out.q, out.qd, out.qdd);
    return pardyn::detail::all_finite(out.q) && pardyn::detail::all_finite(out.qd) && pardyn::detail::all_finite(out.qdd)
               ? Status::Ok
               : Status::NonFiniteInput;
  }
};

}  // namespace sim
}  // namespace pardyn
