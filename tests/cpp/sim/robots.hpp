#pragma once
// Robots the simulation tests run on, and an independent potential energy of the Delta.
#include <cmath>

#include "pardyn/delta.hpp"

namespace simtest {

using pardyn::Vec3;
constexpr double kPi = 3.14159265358979323846;

// The RUU Delta of the SimMechanics paper: Table 5 geometry (R = s_B sqrt(3)/6 to the base
// edge midpoints, r = s_P / sqrt(3) to the platform vertices), Table 2 masses.
inline pardyn::delta::DeltaParams<double> ruu_params(double payload = 0) {
  pardyn::delta::DeltaParams<double> p;
  p.R = 0.46072 * std::sqrt(3.0) / 6;
  p.r = 0.1645 / std::sqrt(3.0);
  p.L = 0.292;
  p.l = 0.372;
  p.gamma = Vec3<double>(-kPi / 2, kPi / 6, 5 * kPi / 6);
  p.m1 = 0.38278;
  p.m2 = 2 * 0.33927;
  p.mP = 0.75751 + payload;
  pardyn::delta::apply_default_inertia(p);
  return p;
}

// A Delta whose free motion under gravity stays regular: heavy arms hang as pendulums and
// the light platform hangs from them with slanted forearms (serial measure ~0.5 at rest).
inline pardyn::delta::DeltaParams<double> pendulum_params() {
  pardyn::delta::DeltaParams<double> p;
  p.R = 0.4;
  p.r = 0.05;
  p.L = 0.3;
  p.l = 0.6;
  p.m1 = 4.0;
  p.m2 = 0.2;
  p.mP = 0.3;
  pardyn::delta::apply_default_inertia(p);
  p.mE = 0.05;
  return p;
}

inline pardyn::delta::DeltaModel<double> model(const pardyn::delta::DeltaParams<double>& p) {
  pardyn::delta::DeltaModel<double> m;
  (void)pardyn::delta::DeltaModel<double>::create(p, m);
  return m;
}

// U = g0 * sum(m z) over arm centres of mass, elbow masses, forearm centres of mass (fraction
// s from the elbow) and the platform, from the forward kinematics.
inline double potential_energy(const pardyn::delta::DeltaModel<double>& m, const Vec3<double>& theta, double s = 0.5) {
  const auto& q = m.params();
  Vec3<double> p;
  (void)pardyn::delta::forward_kinematics(m, theta, p);
  double u = q.mP * p.z();
  for (int i = 0; i < 3; ++i) {
    const double elbow_z = -q.L * std::sin(theta(i));
    u += -q.m1 * q.c1 * std::sin(theta(i)) + q.mE * elbow_z + q.m2 * ((1 - s) * elbow_z + s * p.z());
  }
  return q.g0 * u;
}

}  // namespace simtest
