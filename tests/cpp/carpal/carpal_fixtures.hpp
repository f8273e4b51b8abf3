#pragma once
// Random reachable, well-conditioned states of a Carpal Wrist, seeded so runs repeat.
#include <cmath>
#include <cstdlib>
#include <random>

#include <pardyn/carpal.hpp>

namespace pardyn_test {

using pardyn::Mat3;
using pardyn::Vec3;
using pardyn::carpal::CarpalModel;
using pardyn::carpal::CarpalParams;

// The source's prototype (tool-mass model) with gravity along -z.
inline CarpalModel<double> tool_only_wrist() { return CarpalModel<double>(); }

// The full model: every leg, node and rotor term switched on, an off-axis tool centre of
// mass, a full tool inertia tensor and gravity in a skew direction (a wrist on an arm).
inline CarpalModel<double> loaded_wrist() {
  CarpalParams<double> p;
  p.base_leg.mass = 0.060;
  p.base_leg.com = 0.030;
  p.base_leg.inertia = Vec3<double>(2e-6, 3.0e-5, 2.9e-5);
  p.distal_leg.mass = 0.045;
  p.distal_leg.com = 0.040;
  p.distal_leg.inertia = Vec3<double>(1.5e-6, 2.0e-5, 1.9e-5);
  p.node_mass = 0.015;
  p.rotor_inertia = 3e-6;
  p.tool_com = Vec3<double>(0.004, -0.003, 0.02);
  p.tool_inertia << 1.546e-3, 1e-5, -2e-5, 1e-5, 0.814e-3, 3e-5, -2e-5, 3e-5, 0.83e-3;
  p.gravity = Vec3<double>(2.0, -4.0, -8.5);
  CarpalModel<double> m;
  if (!pardyn::ok(CarpalModel<double>::create(p, m))) std::abort();  // a fixture that silently fell back would test nothing
  return m;
}

struct CarpalState {
  Vec3<double> theta, thetad, thetadd;
};

class CarpalSampler {
 public:
  explicit CarpalSampler(const CarpalModel<double>& m, unsigned seed = 2026, double min_measure = 0.05)
      : m_(m), rng_(seed), min_measure_(min_measure) {}

  // Tool-space coordinates (alpha, beta, p_d) of a reachable, well-conditioned pose.
  Vec3<double> tool() {
    std::uniform_real_distribution<double> ua(-3.14159265358979323846, 3.14159265358979323846), ub(0.0, 1.7), up(0.2 * m_.params().l, 0.8 * m_.params().l);
    for (;;) {
      const Vec3<double> x(ua(rng_), ub(rng_), up(rng_));
      pardyn::carpal::CarpalPose<double> pose;
      if (!pardyn::ok(pardyn::carpal::inverse_kinematics(m_, x, pose))) continue;
      pardyn::carpal::Tolerances<double> tol;
      tol.min_serial = min_measure_;
      tol.min_parallel = min_measure_;
      if (!pardyn::ok(pardyn::carpal::factorize(m_, pose, tol))) continue;
      return x;
    }
  }
  Vec3<double> theta() {
    pardyn::carpal::CarpalPose<double> pose;
    (void)pardyn::carpal::inverse_kinematics(m_, tool(), pose);
    return pose.theta;
  }
  Vec3<double> vector(double scale) {
    std::normal_distribution<double> n(0.0, scale);
    return Vec3<double>(n(rng_), n(rng_), n(rng_));
  }
  CarpalState state() { return CarpalState{theta(), vector(2.0), vector(20.0)}; }

 private:
  CarpalModel<double> m_;
  std::mt19937 rng_;
  double min_measure_;
};

}  // namespace pardyn_test
