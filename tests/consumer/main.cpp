#include <pardyn/pardyn.hpp>

#include <cstdio>

int main() {
  pardyn::delta::DeltaModel<double> robot;  // brinker2015
  pardyn::Vec3<double> tau;
  const auto st = pardyn::delta::inverse_dynamics(robot, pardyn::Vec3<double>(0, 0, -0.9), pardyn::Vec3<double>::Zero(),
                                                  pardyn::Vec3<double>::Zero(), tau);
  std::printf("pardyn %s: %s, tau = %.6f %.6f %.6f\n", PARDYN_VERSION_STRING, pardyn::to_string(st), tau(0), tau(1), tau(2));
  return pardyn::ok(st) && tau(0) < 0 ? 0 : 1;
}
