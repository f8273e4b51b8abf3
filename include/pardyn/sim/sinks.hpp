#pragma once
// Where the runner writes its time series. A sink is any callable  bool sink(const Sample&)
// returning false once it can take no more. No sink allocates: BufferSink writes into
// arrays the caller owns (NumPy arrays from Python), FixedSeries carries its own storage of
// a compile-time capacity, CallbackSink forwards to the caller's function.
#include <array>

#include "pardyn/sim/state.hpp"

namespace pardyn {
namespace sim {

template <class S, int N>
struct Sample {
  S t = S(0);
  Vector<S, N> q = Vector<S, N>::Zero(), qd = Vector<S, N>::Zero();
  Vector<S, N> q_ref = Vector<S, N>::Zero(), qd_ref = Vector<S, N>::Zero();
  Vector<S, N> command = Vector<S, N>::Zero();  // controller output (V for motors, N m for torque sources)
  Vector<S, N> applied = Vector<S, N>::Zero();  // after actuator saturation
  Vector<S, N> tau = Vector<S, N>::Zero();      // actuator torque at the joints
  Vector<S, N> current = Vector<S, N>::Zero();
  Vec3<S> x = Vec3<S>::Zero(), x_ref = Vec3<S>::Zero();  // task-space point (e.g. platform) and its reference
  bool has_x = false, has_x_ref = false;
};

// Row-major arrays owned by the caller; any pointer may be null (that series is skipped).
template <class S, int N>
struct BufferSink {
  S* t = nullptr;
  S* q = nullptr;
  S* qd = nullptr;
  S* q_ref = nullptr;
  S* qd_ref = nullptr;
  S* command = nullptr;
  S* applied = nullptr;
  S* tau = nullptr;
  S* current = nullptr;
  S* x = nullptr;      // capacity x 3
  S* x_ref = nullptr;  // capacity x 3
  long capacity = 0;
  long size = 0;

  bool operator()(const Sample<S, N>& s) noexcept {
    if (size >= capacity) return false;
    const long k = size++;
    if (t) t[k] = s.t;
    put(q, k, s.q);
    put(qd, k, s.qd);
    put(q_ref, k, s.q_ref);
    put(qd_ref, k, s.qd_ref);
    put(command, k, s.command);
    put(applied, k, s.applied);
    put(tau, k, s.tau);
    put(current, k, s.current);
    put3(x, k, s.x);
    put3(x_ref, k, s.x_ref);
    return true;
  }

 private:
  static void put(S* dst, long k, const Vector<S, N>& v) noexcept {
    if (dst)
      for (int j = 0; j < N; ++j) dst[k * N + j] = v(j);
  }
  static void put3(S* dst, long k, const Vec3<S>& v) noexcept {
    if (dst)
      for (int j = 0; j < 3; ++j) dst[k * 3 + j] = v(j);
  }
};

// Samples kept in place, up to Capacity of them. Large: allocate it statically or once.
template <class S, int N, long Capacity>
struct FixedSeries {
  std::array<Sample<S, N>, static_cast<std::size_t>(Capacity)> samples{};
  long size = 0;
  bool operator()(const Sample<S, N>& s) noexcept {
    if (size >= Capacity) return false;
    samples[static_cast<std::size_t>(size++)] = s;
    return true;
  }
};

// Forwards each sample to f(sample) -> bool.
template <class F>
struct CallbackSink {
  F f;
  template <class Smp>
  bool operator()(const Smp& s) noexcept { return f(s); }
};

// Discards everything (benchmarks).
struct NullSink {
  template <class Smp>
  bool operator()(const Smp&) const noexcept { return true; }
};

}  // namespace sim
}  // namespace pardyn
