#pragma once
// Random reachable, well-conditioned states of a Delta, seeded so runs repeat.
#include <random>

#include <pardyn/delta.hpp>

namespace pardyn_test {

using pardyn::Vec3;
using pardyn::delta::DeltaModel;

struct DeltaState {
  Vec3<double> p, pd, pdd;
};

class DeltaSampler {
 public:
  explicit DeltaSampler(const DeltaModel<double>& m, unsigned seed = 12345, double min_measure = 0.05)
      : m_(m), rng_(seed), min_measure_(min_measure) {}

  // A platform position with every leg reachable and both singularity measures above the floor.
  Vec3<double> position() {
    const auto& q = m_.params();
    // Below every elbow (z < -L) and half a forearm down: the working assembly mode, where
    // the forward kinematics' lower root is the platform.
    std::uniform_real_distribution<double> ux(-(q.L + q.l), q.L + q.l), uz(-(q.L + q.l), -std::max(q.L, q.l / 2));
    for (;;) {
      const Vec3<double> p(ux(rng_), ux(rng_), uz(rng_));
      pardyn::delta::DeltaPose<double> pose;
      if (!pardyn::ok(pardyn::delta::inverse_kinematics(m_, p, pose))) continue;
      pardyn::delta::Tolerances<double> tol{min_measure_, min_measure_};
      if (!pardyn::ok(pardyn::delta::factorize(m_, pose, tol))) continue;
      return p;
    }
  }
  Vec3<double> vector(double scale) {
    std::normal_distribution<double> n(0.0, scale);
    return Vec3<double>(n(rng_), n(rng_), n(rng_));
  }
  DeltaState state(double speed = 1.0, double acceleration = 10.0) {
    const Vec3<double> p = position();
    return DeltaState{p, vector(speed), vector(acceleration)};
  }
  Vec3<double> joints() {
    Vec3<double> th;
    pardyn::delta::inverse_kinematics(m_, position(), th);
    return th;
  }

 private:
  DeltaModel<double> m_;
  std::mt19937 rng_;
  double min_measure_;
};

inline int sample_count(int fallback) {
  if (const char* s = std::getenv("PARDYN_TEST_SAMPLES")) return std::atoi(s);
  return fallback;
}

}  // namespace pardyn_test
